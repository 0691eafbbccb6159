// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/delay_line.hpp"

#include <algorithm>

namespace perch::hil {

void ByteDelayLine::push(std::uint64_t now_us, std::vector<std::uint8_t> bytes) {
  if (bytes.empty()) return;
  const std::uint64_t due = std::max(now_us + latency_us_, last_due_us_);
  last_due_us_ = due;
  carried_ += bytes.size();
  chunks_.push_back({due, std::move(bytes)});
}

std::vector<std::uint8_t> ByteDelayLine::take_due(std::uint64_t now_us) {
  std::vector<std::uint8_t> out;
  while (!chunks_.empty() && chunks_.front().due_us <= now_us) {
    const std::vector<std::uint8_t>& b = chunks_.front().bytes;
    out.insert(out.end(), b.begin(), b.end());
    chunks_.pop_front();
  }
  return out;
}

void FrameDelayLine::push(DelayedFrame frame) {
  frame.due_us = std::max(frame.due_us, last_due_us_ + 1000);
  last_due_us_ = frame.due_us;
  frames_.push_back(std::move(frame));
}

bool FrameDelayLine::pop_due(std::uint64_t now_us, DelayedFrame* out) {
  if (frames_.empty() || frames_.front().due_us > now_us) return false;
  *out = std::move(frames_.front());
  frames_.pop_front();
  return true;
}

}  // namespace perch::hil
