// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The camera of the real-time HIL: renders what the vehicle's camera sees
// at each capture instant and delivers the frame over the HIL frame channel
// (companion/camera/README.md) at its delivery time, stamped with its
// capture time in the companion's CLOCK_MONOTONIC.
//
// The 400 Hz loop only posts a job (pose at the capture instant, capture and
// delivery times); one worker thread renders and sends, in order, so the
// rendering cost never stalls the flight controller (the worker runs at
// nice +5). A job posted while two
// are still waiting is skipped (counted), as a camera drops frames when its
// consumer falls behind. A frame whose delivery time has passed when it is
// rendered goes out at once (counted as late).
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <thread>

#include <Eigen/Geometry>

#include "perch/companion/frame_channel.hpp"
#include "perch/render/renderer.hpp"

namespace perch::hil {

struct FrameJob {
  uint64_t index = 0;
  int64_t capture_mono_us = 0;  // stamp sent with the frame
  int64_t deliver_mono_us = 0;  // when it may reach the companion
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  render::CameraMotion motion;  // during the exposure (motion blur, rolling shutter)
};

struct FrameStreamStats {
  uint64_t posted = 0, skipped_busy = 0, sent = 0, late = 0, send_errors = 0;
  double render_ms_sum = 0, render_ms_max = 0;
};

class FrameStreamer {
 public:
  FrameStreamer(const render::Renderer& renderer, render::Scene scene, render::Imaging imaging,
                companion::FrameChannelServer& server);
  FrameStreamer(const FrameStreamer&) = delete;
  FrameStreamer& operator=(const FrameStreamer&) = delete;
  ~FrameStreamer();

  /// False when the job was skipped (worker busy).
  bool post(const FrameJob& job);
  void stop();
  FrameStreamStats stats() const;

 private:
  void work();
  const render::Renderer& renderer_;
  render::Scene scene_;
  render::Imaging imaging_;
  companion::FrameChannelServer& server_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<FrameJob> jobs_;
  FrameStreamStats stats_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace perch::hil
