// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/frame_streamer.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>

#include "perch/companion/frame_source.hpp"
#include "perch/hil/clock.hpp"

namespace perch::hil {

FrameStreamer::FrameStreamer(const render::Renderer& renderer, render::Scene scene,
                             render::Imaging imaging, companion::FrameChannelServer& server)
    : renderer_(renderer),
      scene_(std::move(scene)),
      imaging_(imaging),
      server_(server),
      thread_([this] { work(); }) {}

FrameStreamer::~FrameStreamer() {
  stop();
}

bool FrameStreamer::post(const FrameJob& job) {
  std::lock_guard<std::mutex> lock(mu_);
  ++stats_.posted;
  if (jobs_.size() >= 2) {
    ++stats_.skipped_busy;
    return false;
  }
  jobs_.push_back(job);
  cv_.notify_one();
  return true;
}

void FrameStreamer::stop() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

FrameStreamStats FrameStreamer::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

void FrameStreamer::work() {
  // Rendering yields to the 400 Hz loop (per-thread nice on Linux).
  ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 5);
  bool connected = true;
  for (;;) {
    FrameJob job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
      if (stop_) return;
      job = jobs_.front();
    }
    const int64_t t0 = companion::monotonic_us();
    const cv::Mat gray =
        renderer_.render(scene_, job.world_from_camera, job.motion, imaging_, job.index);
    const int64_t t1 = companion::monotonic_us();
    const bool late = t1 > job.deliver_mono_us;
    if (!late) sleep_until_mono_us(job.deliver_mono_us);
    const bool sent = connected && server_.send(gray, job.index, job.capture_mono_us).ok();
    connected = connected && sent;
    std::lock_guard<std::mutex> lock(mu_);
    jobs_.pop_front();
    const double ms = static_cast<double>(t1 - t0) * 1e-3;
    stats_.render_ms_sum += ms;
    stats_.render_ms_max = std::max(stats_.render_ms_max, ms);
    stats_.late += late ? 1 : 0;
    (sent ? stats_.sent : stats_.send_errors) += 1;
  }
}

}  // namespace perch::hil
