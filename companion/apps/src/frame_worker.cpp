// SPDX-License-Identifier: BSD-3-Clause
#include "frame_worker.hpp"

#include <utility>

namespace perch::companion {

FrameWorker::FrameWorker(Pipeline& pipeline) : pipeline_(pipeline), thread_([this] { run(); }) {}

FrameWorker::~FrameWorker() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

bool FrameWorker::busy() const {
  std::lock_guard<std::mutex> lock(mu_);
  return has_job_ || result_.has_value();
}

void FrameWorker::start(cv::Mat gray, int64_t capture_time_us,
                        std::optional<Eigen::Quaterniond> attitude) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    gray_ = std::move(gray);
    capture_time_us_ = capture_time_us;
    attitude_ = attitude;
    has_job_ = true;
  }
  cv_.notify_all();
}

std::optional<FrameResult> FrameWorker::take_result() {
  std::lock_guard<std::mutex> lock(mu_);
  std::optional<FrameResult> r = std::move(result_);
  result_.reset();
  return r;
}

void FrameWorker::run() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    cv_.wait(lock, [&] { return stop_ || (has_job_ && !result_); });
    if (stop_) return;
    const cv::Mat gray = gray_;
    const int64_t capture_us = capture_time_us_;
    const std::optional<Eigen::Quaterniond> attitude = attitude_;
    lock.unlock();
    FrameResult r = pipeline_.process(gray, capture_us, attitude);
    lock.lock();
    result_ = std::move(r);
    has_job_ = false;
  }
}

}  // namespace perch::companion
