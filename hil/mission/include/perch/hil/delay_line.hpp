// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What travels between the flight controller and a companion in lockstep:
// bytes with a delivery time, and rendered frames with their capture and
// delivery times. Both are FIFOs: delivery times never go backwards, so a
// later item never overtakes an earlier one (a serial line and a camera
// keep order).
#include <cstdint>
#include <deque>
#include <vector>

#include <opencv2/core.hpp>

namespace perch::hil {

class ByteDelayLine {
 public:
  explicit ByteDelayLine(std::uint64_t latency_us) : latency_us_(latency_us) {}
  void push(std::uint64_t now_us, std::vector<std::uint8_t> bytes);
  /// Everything due at `now_us`, in order, as one block.
  std::vector<std::uint8_t> take_due(std::uint64_t now_us);
  void clear() { chunks_.clear(); }
  std::uint64_t bytes_carried() const { return carried_; }

 private:
  struct Chunk {
    std::uint64_t due_us;
    std::vector<std::uint8_t> bytes;
  };
  std::uint64_t latency_us_;
  std::deque<Chunk> chunks_;
  std::uint64_t last_due_us_ = 0;
  std::uint64_t carried_ = 0;
};

struct DelayedFrame {
  std::uint64_t capture_us = 0;  // FC time
  std::uint64_t due_us = 0;      // FC time of delivery to the companion
  cv::Mat gray;
};

class FrameDelayLine {
 public:
  /// `due_us` is raised to keep the order (and 1 ms after the previous).
  void push(DelayedFrame frame);
  /// The oldest frame due at `now_us`, if any.
  bool pop_due(std::uint64_t now_us, DelayedFrame* out);
  void clear() { frames_.clear(); }

 private:
  std::deque<DelayedFrame> frames_;
  std::uint64_t last_due_us_ = 0;
};

}  // namespace perch::hil
