// SPDX-License-Identifier: BSD-3-Clause
// A thread that grabs frames as fast as the source delivers them and keeps
// only the newest, so processing never works through a stale queue.
//
// Each frame is stamped on grab: capture_time_us = clock() - offset_us,
// where offset_us is the exposure-to-grab latency (half the exposure plus
// driver and USB transfer, measured once per camera). Frames that carry
// their own capture time (the HIL channel) keep it.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "perch/companion/frame_source.hpp"

namespace perch::companion {

struct CaptureStats {
  long grabbed = 0;
  long overwritten = 0;  // newest frame replaced before anyone took it
  long errors = 0;
  bool ended = false;
  std::string last_error;
};

class CaptureThread {
 public:
  CaptureThread(std::unique_ptr<FrameSource> source, std::function<int64_t()> clock_us,
                int64_t offset_us);
  ~CaptureThread();  // stops and joins

  void start();
  void stop();
  // The newest frame not yet taken; waits up to timeout_ms for one. nullopt
  // on timeout or when the source has ended (see stats()).
  std::optional<CameraFrame> take_newest(int timeout_ms);
  CaptureStats stats() const;

 private:
  void run();

  std::unique_ptr<FrameSource> source_;
  std::function<int64_t()> clock_us_;
  int64_t offset_us_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<CameraFrame> newest_;
  CaptureStats stats_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace perch::companion
