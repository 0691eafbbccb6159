// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/latency_hold.hpp"

#include <algorithm>

namespace perch::companion {

const char* to_string(HoldVerdict verdict) {
  switch (verdict) {
    case HoldVerdict::kHeld:
      return "held";
    case HoldVerdict::kLate:
      return "late";
    case HoldVerdict::kRejectedFuture:
      return "rejected (capture time in the future)";
    case HoldVerdict::kPassThrough:
      return "pass-through";
  }
  return "?";
}

HoldVerdict LatencyHold::submit(const mav::LandingTarget& msg, int64_t capture_us, int64_t now_us) {
  ++counters_.submitted;
  if (!enabled()) {
    queue_.push_front({now_us, false, msg});
    return HoldVerdict::kPassThrough;
  }
  const int64_t age_us = now_us - capture_us;
  if (age_us < -config_.future_tolerance_us) {
    ++counters_.rejected_future;
    return HoldVerdict::kRejectedFuture;
  }
  HoldVerdict verdict = HoldVerdict::kHeld;
  int64_t release_us = capture_us + config_.total_latency_us;
  if (age_us >= config_.total_latency_us) {
    verdict = HoldVerdict::kLate;
    ++counters_.late;
    counters_.max_late_excess_us =
        std::max(counters_.max_late_excess_us, age_us - config_.total_latency_us);
    release_us = now_us;
  }
  if (queue_.size() >= config_.capacity) {
    // The oldest goes now rather than the newest being lost.
    ++counters_.overflow;
    queue_.front().release_us = std::min(queue_.front().release_us, now_us);
    queue_.front().on_time = false;
  }
  // Sorted by release: a frame captured out of order still goes at its own
  // capture + L, not behind a later one.
  auto at = std::upper_bound(queue_.begin(), queue_.end(), release_us,
                             [](int64_t t, const Held& h) { return t < h.release_us; });
  queue_.insert(at, {release_us, verdict == HoldVerdict::kHeld, msg});
  return verdict;
}

std::vector<mav::LandingTarget> LatencyHold::take_due(int64_t now_us) {
  std::vector<mav::LandingTarget> out;
  while (!queue_.empty() && queue_.front().release_us <= now_us) {
    const Held& h = queue_.front();
    if (h.on_time) {
      ++counters_.held;
      const int64_t delay = now_us - h.release_us;
      counters_.max_release_delay_us = std::max(counters_.max_release_delay_us, delay);
      counters_.sum_release_delay_us += delay;
    }
    out.push_back(h.msg);
    ++counters_.released;
    queue_.pop_front();
  }
  return out;
}

bool LatencyHold::next_release_us(int64_t* out) const {
  if (queue_.empty()) return false;
  *out = queue_.front().release_us;
  return true;
}

double plnd_lag_s(int64_t total_latency_us, int baud) {
  const double transit_s = baud > 0 ? kLandingTargetFrameBytes * 10.0 / baud : 0.0;
  return static_cast<double>(total_latency_us) * 1e-6 + transit_s;
}

}  // namespace perch::companion
