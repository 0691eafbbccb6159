// SPDX-License-Identifier: BSD-3-Clause
// Latency compensation for an autopilot that ignores LANDING_TARGET.time_usec
// (stock ArduPilot), on the companion side (pure, time injected).
//
// Stock ArduCopter fuses each LANDING_TARGET at its ARRIVAL time minus the
// fixed parameter PLND_LAG, with its own attitude and velocity history at
// that instant. The capture-to-arrival latency of a camera pipeline is not
// fixed (the paper measured 49.3 ± 11.1 ms), so each observation is fused
// at the wrong instant by (latency − PLND_LAG), an error of relative speed
// times that. The hold makes the latency constant instead:
//
//   release_us = capture_us + total_latency_us        (companion clock)
//   arrival    = release_us + transit                 (FC clock)
//   fused at   = arrival − PLND_LAG = capture  iff  PLND_LAG = total_latency + transit
//
// so `plnd_lag_s()` is what the user sets. Each observation is then fused at
// its own capture instant with the FC's own (400 Hz, exact) attitude and
// velocity history: this is what ArduCopter would do with time_usec.
//
// Why a hold and not a forward prediction (propagating each observation to
// its send time with NavHistory and re-expressing it in the send time's body
// frame, with PLND_LAG = transit): the prediction uses the companion's copy
// of the FC's state, which is delayed (telemetry latency), slower (ATTITUDE
// 50 Hz, LOCAL_POSITION_NED 20 Hz) and has to be extrapolated to the send
// instant; a 0.5° attitude error at 5 m is 4 cm, ten times the lag error it
// removes. The hold needs no model of the vehicle at all, and its residual is
// only the timing error of the release: the loop's wake-up granularity
// (`release_delay`, measured and counted here; `perch-companion run` wakes
// for each release from its serial poll timeout, the detection on a worker
// thread: in `perch-hil land --fc ardupilot` on the loaded 2-core machine,
// mean 0.7-0.8 ms, worst 2.7-4.0 ms; it was mean 3 ms, worst 28 ms, while a
// release due during a detection waited for it),
// the serial transit jitter and ArduCopter's own 400 Hz quantisation of
// PLND_LAG (its inertial history has round(PLND_LAG · 400) slots, 2.5 ms):
// at the 0.1–0.3 m/s a vehicle drifts over a pad, ≈ 1 mm on average, < 1 cm
// at worst. Its cost is that every
// observation reaches the FC L instead of ~latency old; ArduCopter's filter
// carries it forward with its own inertial data, so the cost is a slightly
// older fix, not a bias.
//
// Late frames (capture older than total_latency_us when it is submitted):
// sent at once and counted (`late`, with the worst excess). Not dropped: a
// late frame is fused (excess) too late, an error of speed × excess (mm at
// pad speeds for the few frames above p99), while dropping a run of them
// during a latency spike starves ArduCopter's acquisition (an update at least
// every 0.5 s for 2 s) and its 1 s target-lost timeout. Choose L above the
// pipeline's p99 latency and the late count stays at ~1 %; a rising count is
// the operator's sign that L is too small.
//
// Clock edge cases, each counted and never a crash: a capture time in the
// future (more than `future_tolerance_us` after now: a wrong camera clock
// offset) is rejected, not held for longer than L; a hold longer than L
// cannot happen otherwise. Observations are released in release order even
// when their captures came out of order. The queue is bounded (`capacity`):
// when full, the oldest is released early and counted (`overflow`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "perch/mavlink/messages.hpp"

namespace perch::companion {

// The default L of `run` and `mission`: above the paper's pipeline p99
// (49.3 + 2.33 · 11.1 ≈ 75 ms), inside ArduPilot's PLND_LAG range (0.02–0.25 s).
constexpr int64_t kDefaultHoldLatencyUs = 80'000;
// The largest L whose PLND_LAG (L + transit) ArduPilot accepts.
constexpr int64_t kMaxHoldLatencyUs = 240'000;

struct LatencyHoldConfig {
  // Capture-to-release latency L [us]; 0 disables the hold (sent at once).
  int64_t total_latency_us = 0;
  // A capture time this far ahead of now is still taken as now (clock
  // rounding between the capture thread and the loop).
  int64_t future_tolerance_us = 2'000;
  std::size_t capacity = 16;  // 30 Hz frames held 250 ms at most need 8
};

struct LatencyHoldCounters {
  long submitted = 0;
  long held = 0;             // released at capture + L
  long late = 0;             // older than L when submitted: sent at once
  long rejected_future = 0;  // capture time in the future: not sent
  long overflow = 0;         // queue full: the oldest released early
  long released = 0;
  int64_t max_late_excess_us = 0;    // worst (age − L) of a late frame
  int64_t max_release_delay_us = 0;  // worst (now − release_us) when taken
  int64_t sum_release_delay_us = 0;  // over `held` releases, for the mean
};

enum class HoldVerdict { kHeld, kLate, kRejectedFuture, kPassThrough };
const char* to_string(HoldVerdict verdict);

class LatencyHold {
 public:
  explicit LatencyHold(LatencyHoldConfig config = {}) : config_(config) {}

  bool enabled() const { return config_.total_latency_us > 0; }
  // One LANDING_TARGET whose frame was captured at capture_us, ready now.
  // kLate and kPassThrough (hold disabled) are due at once: the next
  // take_due(now_us) returns them.
  HoldVerdict submit(const mav::LandingTarget& msg, int64_t capture_us, int64_t now_us);
  // Every message due at now_us, in release order.
  std::vector<mav::LandingTarget> take_due(int64_t now_us);
  // When the next held message is due (for the caller's wait), if any.
  bool next_release_us(int64_t* out) const;
  std::size_t pending() const { return queue_.size(); }
  void clear() { queue_.clear(); }

  const LatencyHoldConfig& config() const { return config_; }
  const LatencyHoldCounters& counters() const { return counters_; }

 private:
  struct Held {
    int64_t release_us;
    bool on_time;  // a hold (its release delay is measured)
    mav::LandingTarget msg;
  };
  LatencyHoldConfig config_;
  std::deque<Held> queue_;  // sorted by release_us
  LatencyHoldCounters counters_;
};

// What PLND_LAG must be for a hold of total_latency_us: the hold plus the
// transit of one LANDING_TARGET frame at `baud` (8N1: 10 bits a byte) [s].
double plnd_lag_s(int64_t total_latency_us, int baud);
// Bytes of one LANDING_TARGET frame as the companion sends it (MAVLink 2,
// unsigned, trailing zeros truncated at most: the full payload is the bound).
constexpr int kLandingTargetFrameBytes = 12 + 60;

}  // namespace perch::companion
