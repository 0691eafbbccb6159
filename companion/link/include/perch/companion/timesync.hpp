// SPDX-License-Identifier: BSD-3-Clause
// Clock offset between the companion and the flight controller (pure).
//
// TIMESYNC exchange: the companion sends {tc1 = 0, ts1 = t1} (its time, ns);
// the FC answers {tc1 = T (its time), ts1 = t1}; the reply arrives at t2.
// With symmetric delays the FC time at the reply's midpoint is T, so
//   offset = T - (t1 + t2) / 2,   rtt = t2 - t1,
// and fc_time = companion_time + offset. Asymmetric or delayed replies bias
// the offset by at most rtt / 2, so the estimate is the offset of the
// smallest-rtt sample among the last `window` good replies: one fast reply
// per window is enough and delayed ones are outvoted. Replies to unknown
// requests (ts1 not one of ours), with rtt <= 0 or above max_rtt_us are
// rejected and counted. Requests from the FC (tc1 = 0) are answered.
//
// Fallback: with no good reply for `stale_after_us`, the offset comes from
// FC timestamps in other messages (e.g. ATTITUDE.time_boot_ms) taken as
// stamped `fallback_lag_us` before they arrived; with neither, no estimate.
//
// Reboots and clock jumps: an FC timestamp more than `backwards_us` older
// than the previous one is a reboot; an FC timestamp or a TIMESYNC reply
// whose offset differs from the current estimate by more than `jump_us` is
// a jump (link delays move a sample by far less; a TIMESYNC reply that far
// back is counted as a reboot). Either resets the
// estimator (samples, outstanding requests, fallback) before the new sample
// is taken, so the estimate follows the new clock at once instead of
// mixing both for a window; the event is counted and can be taken once
// (take_event) for the operator. The sender's identity is the caller's
// check (LinkCore): only the flight controller's messages get here.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "perch/mavlink/messages.hpp"

namespace perch::companion {

struct TimesyncConfig {
  int64_t request_period_us = 1000000;
  int window = 10;
  int64_t max_rtt_us = 100000;
  int64_t stale_after_us = 10000000;
  int64_t fallback_lag_us = 20000;
  int outstanding = 8;             // requests remembered
  int64_t backwards_us = 100'000;  // FC time going back more than this: reboot
  int64_t jump_us = 1'000'000;     // offset moving more than this: clock jump
};

enum class ClockSource { kNone, kTimesync, kFallback };
const char* to_string(ClockSource source);

struct ClockEstimate {
  ClockSource source = ClockSource::kNone;
  int64_t offset_us = 0;  // fc = companion + offset
  int64_t rtt_us = 0;     // of the sample used (timesync)
};

struct TimesyncCounters {
  long requests = 0;
  long replies = 0;
  long rejected_unknown = 0;
  long rejected_rtt = 0;
  long answered = 0;  // FC requests answered
  long reboots = 0;   // FC time went backwards: estimator reset
  long jumps = 0;     // FC clock moved by more than jump_us: estimator reset
};

// Why the estimator was reset, and by how much the FC clock moved against
// the companion's (new offset - old offset).
struct ClockEvent {
  enum class Kind { kReboot, kJump } kind = Kind::kJump;
  int64_t step_us = 0;
};
const char* to_string(ClockEvent::Kind kind);

class TimesyncEstimator {
 public:
  explicit TimesyncEstimator(TimesyncConfig config = {}) : config_(config) {}

  // A request to send now, when one is due.
  std::optional<mav::Timesync> poll(int64_t now_us);
  // A received TIMESYNC; returns a reply to send for FC requests.
  std::optional<mav::Timesync> on_timesync(const mav::Timesync& msg, int64_t now_us);
  // An FC timestamp from another message, received at now_us.
  void on_fc_timestamp(int64_t fc_time_us, int64_t now_us);
  // The last reboot/jump reset since the previous call, if any.
  std::optional<ClockEvent> take_event();

  ClockEstimate estimate(int64_t now_us) const;
  // FC time of a companion time, when an estimate exists.
  std::optional<int64_t> to_fc_us(int64_t companion_us, int64_t now_us) const;
  const TimesyncCounters& counters() const { return counters_; }

 private:
  void reset(ClockEvent event);

  struct Sample {
    int64_t offset_us;
    int64_t rtt_us;
    int64_t at_us;
  };
  TimesyncConfig config_;
  std::deque<int64_t> pending_ns_;
  std::deque<Sample> samples_;
  std::optional<int64_t> next_request_us_;
  std::optional<Sample> fallback_;
  std::optional<int64_t> last_fc_time_us_;
  std::optional<ClockEvent> event_;
  TimesyncCounters counters_;
};

}  // namespace perch::companion
