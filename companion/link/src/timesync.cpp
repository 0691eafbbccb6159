// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/timesync.hpp"

#include <algorithm>
#include <cstdlib>

namespace perch::companion {

const char* to_string(ClockSource source) {
  switch (source) {
    case ClockSource::kNone:
      return "none";
    case ClockSource::kTimesync:
      return "timesync";
    case ClockSource::kFallback:
      return "fallback";
  }
  return "?";
}

const char* to_string(ClockEvent::Kind kind) {
  return kind == ClockEvent::Kind::kReboot ? "reboot" : "jump";
}

void TimesyncEstimator::reset(ClockEvent event) {
  samples_.clear();
  pending_ns_.clear();
  fallback_.reset();
  last_fc_time_us_.reset();
  ++(event.kind == ClockEvent::Kind::kReboot ? counters_.reboots : counters_.jumps);
  event_ = event;
}

std::optional<ClockEvent> TimesyncEstimator::take_event() {
  std::optional<ClockEvent> e;
  e.swap(event_);
  return e;
}

std::optional<mav::Timesync> TimesyncEstimator::poll(int64_t now_us) {
  if (next_request_us_ && now_us < *next_request_us_) return std::nullopt;
  next_request_us_ = now_us + config_.request_period_us;
  mav::Timesync req;
  req.tc1 = 0;
  req.ts1 = now_us * 1000;
  pending_ns_.push_back(req.ts1);
  while (static_cast<int>(pending_ns_.size()) > config_.outstanding)
    pending_ns_.pop_front();
  ++counters_.requests;
  return req;
}

std::optional<mav::Timesync> TimesyncEstimator::on_timesync(const mav::Timesync& msg,
                                                            int64_t now_us) {
  if (msg.tc1 == 0) {  // the FC asks: answer with our time
    mav::Timesync reply;
    reply.tc1 = now_us * 1000;
    reply.ts1 = msg.ts1;
    ++counters_.answered;
    return reply;
  }
  const auto it = std::find(pending_ns_.begin(), pending_ns_.end(), msg.ts1);
  if (it == pending_ns_.end()) {
    ++counters_.rejected_unknown;
    return std::nullopt;
  }
  pending_ns_.erase(it);
  const int64_t t1_us = msg.ts1 / 1000;
  const int64_t rtt_us = now_us - t1_us;
  if (rtt_us <= 0 || rtt_us > config_.max_rtt_us) {
    ++counters_.rejected_rtt;
    return std::nullopt;
  }
  // offset = T - (t1 + t2) / 2, in microseconds.
  const int64_t offset_us = msg.tc1 / 1000 - (t1_us + now_us) / 2;
  const ClockEstimate before = estimate(now_us);
  if (before.source != ClockSource::kNone &&
      std::llabs(offset_us - before.offset_us) > config_.jump_us) {
    // A clock that went back this far restarted (a reboot heard only through
    // TIMESYNC, when no timestamped stream is coming yet).
    const int64_t step_us = offset_us - before.offset_us;
    reset({step_us < 0 ? ClockEvent::Kind::kReboot : ClockEvent::Kind::kJump, step_us});
  }
  samples_.push_back({offset_us, rtt_us, now_us});
  while (static_cast<int>(samples_.size()) > config_.window)
    samples_.pop_front();
  ++counters_.replies;
  return std::nullopt;
}

void TimesyncEstimator::on_fc_timestamp(int64_t fc_time_us, int64_t now_us) {
  const int64_t offset_us = fc_time_us + config_.fallback_lag_us - now_us;
  const ClockEstimate before = estimate(now_us);
  if (last_fc_time_us_ && fc_time_us < *last_fc_time_us_ - config_.backwards_us) {
    reset({ClockEvent::Kind::kReboot, offset_us - before.offset_us});
  } else if (before.source != ClockSource::kNone &&
             std::llabs(offset_us - before.offset_us) > config_.jump_us) {
    reset({ClockEvent::Kind::kJump, offset_us - before.offset_us});
  }
  last_fc_time_us_ = std::max(fc_time_us, last_fc_time_us_.value_or(fc_time_us));
  fallback_ = Sample{offset_us, 0, now_us};
}

ClockEstimate TimesyncEstimator::estimate(int64_t now_us) const {
  ClockEstimate e;
  if (!samples_.empty() && now_us - samples_.back().at_us <= config_.stale_after_us) {
    const auto best =
        std::min_element(samples_.begin(), samples_.end(),
                         [](const Sample& a, const Sample& b) { return a.rtt_us < b.rtt_us; });
    e.source = ClockSource::kTimesync;
    e.offset_us = best->offset_us;
    e.rtt_us = best->rtt_us;
    return e;
  }
  if (fallback_) {
    e.source = ClockSource::kFallback;
    e.offset_us = fallback_->offset_us;
  }
  return e;
}

std::optional<int64_t> TimesyncEstimator::to_fc_us(int64_t companion_us, int64_t now_us) const {
  const ClockEstimate e = estimate(now_us);
  if (e.source == ClockSource::kNone) return std::nullopt;
  return companion_us + e.offset_us;
}

}  // namespace perch::companion
