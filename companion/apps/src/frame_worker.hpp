// SPDX-License-Identifier: BSD-3-Clause
// perch-companion run's detection thread: one frame at a time through the
// Pipeline, off the serial loop's thread, so that the loop keeps its own
// timing while a detection runs (10-30 ms on a Raspberry Pi class CPU).
//
// Why: the latency hold (companion/link latency_hold.hpp) releases each
// LANDING_TARGET at capture + L; a release that falls due while the loop is
// inside Pipeline::process() used to wait for the detection to end (worst
// +28 ms measured in perch-hil land). Now the loop only hands a frame over
// and takes the result; it wakes for the next release from its own poll
// timeout.
//
// Ownership: the loop owns the Pipeline; the worker touches it only between
// start() and the take_result() that returns its result, and the loop
// touches it only while the worker is idle (busy() false). So there is no
// shared state beyond the job and its result, both behind the mutex.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "perch/companion/pipeline.hpp"

namespace perch::companion {

class FrameWorker {
 public:
  explicit FrameWorker(Pipeline& pipeline);
  FrameWorker(const FrameWorker&) = delete;
  FrameWorker& operator=(const FrameWorker&) = delete;
  ~FrameWorker();  // waits for a detection in progress, then joins

  // A job handed over and its result not yet taken.
  bool busy() const;
  // Hands a frame over (only when !busy()); `attitude` is the FC's at the
  // capture time, looked up by the caller (NavHistory is the loop's).
  void start(cv::Mat gray, int64_t capture_time_us, std::optional<Eigen::Quaterniond> attitude);
  // The result once the detection is done (then !busy()); nullopt before.
  std::optional<FrameResult> take_result();

 private:
  void run();

  Pipeline& pipeline_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool has_job_ = false, stop_ = false;
  cv::Mat gray_;
  int64_t capture_time_us_ = 0;
  std::optional<Eigen::Quaterniond> attitude_;
  std::optional<FrameResult> result_;
  std::thread thread_;
};

}  // namespace perch::companion
