// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/capture_thread.hpp"

#include <chrono>

namespace perch::companion {

CaptureThread::CaptureThread(std::unique_ptr<FrameSource> source, std::function<int64_t()> clock_us,
                             int64_t offset_us)
    : source_(std::move(source)), clock_us_(std::move(clock_us)), offset_us_(offset_us) {}

CaptureThread::~CaptureThread() {
  stop();
}

void CaptureThread::start() {
  if (thread_.joinable()) return;
  stop_ = false;
  thread_ = std::thread([this] { run(); });
}

void CaptureThread::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  // A blocked grab returns at the next frame, or now for sources that can
  // be interrupted (the HIL channel).
  if (thread_.joinable()) {
    source_->interrupt();
    thread_.join();
  }
}

void CaptureThread::run() {
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) return;
    }
    CameraFrame frame;
    const GrabResult r = source_->grab(frame);
    const int64_t grabbed_us = clock_us_();
    std::lock_guard<std::mutex> lock(mutex_);
    if (r.status == GrabStatus::kEnd) {
      stats_.ended = true;
      cv_.notify_all();
      return;
    }
    if (r.status == GrabStatus::kError) {
      ++stats_.errors;
      stats_.last_error = r.message;
      stats_.ended = true;
      cv_.notify_all();
      return;
    }
    if (!frame.has_capture_time) {
      frame.capture_time_us = grabbed_us - offset_us_;
      frame.has_capture_time = true;
    }
    ++stats_.grabbed;
    if (newest_) ++stats_.overwritten;
    newest_ = std::move(frame);
    cv_.notify_all();
  }
}

std::optional<CameraFrame> CaptureThread::take_newest(int timeout_ms) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
               [this] { return newest_.has_value() || stats_.ended || stop_; });
  std::optional<CameraFrame> out;
  out.swap(newest_);
  return out;
}

CaptureStats CaptureThread::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace perch::companion
