// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/link_core.hpp"

#include <cmath>
#include <cstdio>

namespace perch::companion {

const char* to_string(HoldMode mode) {
  switch (mode) {
    case HoldMode::kAuto:
      return "auto";
    case HoldMode::kOn:
      return "on";
    case HoldMode::kOff:
      return "off";
  }
  return "?";
}

LinkCore::LinkCore(LinkConfig config)
    : config_(config), timesync_(config.timesync), streams_(config.streams), hold_(config.hold) {
  if (config_.fc_system_id != 0) {
    fc_ = FcIdentity{config_.fc_system_id, config_.fc_component_id, 0, 0, false};
  }
}

bool LinkCore::from_fc(const mav::Frame& frame) const {
  return fc_ && frame.system_id == fc_->system_id && frame.component_id == fc_->component_id;
}

FrameVerdict LinkCore::on_frame(const mav::Frame& frame, int64_t now_us, Endpoint& out) {
  ++counters_.frames_in;
  FrameVerdict v;
  if (frame.msgid == mav::Heartbeat::kId && !fc_) {
    const auto hb = mav::Heartbeat::unpack(frame.payload);
    if (hb.autopilot != static_cast<uint8_t>(mav::MavAutopilot::kInvalid)) {
      fc_ = FcIdentity{frame.system_id, frame.component_id, hb.autopilot, hb.type, true};
    }
  }
  v.from_fc = from_fc(frame);
  if (v.from_fc) streams_.on_frame(frame, now_us);
  mav::visit(frame, [&](const auto& msg) {
    using M = std::decay_t<decltype(msg)>;
    if constexpr (std::is_same_v<M, mav::Heartbeat>) {
      if (v.from_fc) {
        last_fc_heartbeat_us_ = now_us;
        fc_->autopilot = msg.autopilot;
        fc_->type = msg.type;
      }
    } else if constexpr (std::is_same_v<M, mav::Timesync>) {
      // A reply must come from the FC and be for us (or broadcast: older
      // autopilots leave the target 0); a request is answered only to it.
      const bool for_us =
          (msg.target_system == 0 || msg.target_system == config_.system_id) &&
          (msg.target_component == 0 || msg.target_component == config_.component_id);
      if (!v.from_fc || (msg.tc1 != 0 && !for_us)) {
        ++counters_.foreign_timesync;
        return;
      }
      if (auto reply = timesync_.on_timesync(msg, now_us)) {
        reply->target_system = fc_->system_id;
        reply->target_component = fc_->component_id;
        out.send(*reply);
      }
    } else if constexpr (std::is_same_v<M, mav::Attitude> ||
                         std::is_same_v<M, mav::AttitudeQuaternion>) {
      if (!v.from_fc) {
        ++counters_.foreign_nav;
        return;
      }
      // The FC clock until TIMESYNC answers (TimesyncEstimator's fallback).
      timesync_.on_fc_timestamp(static_cast<int64_t>(msg.time_boot_ms) * 1000, now_us);
      ++counters_.attitudes_in;
    } else if constexpr (std::is_same_v<M, mav::LocalPositionNed> ||
                         std::is_same_v<M, mav::GlobalPositionInt>) {
      if (!v.from_fc) ++counters_.foreign_nav;
    }
  });
  if (const auto event = timesync_.take_event()) {
    on_clock_event(*event, out);
    v.clock_reset = true;
    // A rebooted FC forgot every requested rate (and asking again after a
    // mere jump costs a few frames).
    streams_.restart();
  }
  return v;
}

void LinkCore::on_clock_event(const ClockEvent& event, Endpoint& out) {
  ++counters_.clock_resets;
  mav::Statustext text;
  text.severity = static_cast<uint8_t>(mav::MavSeverity::kWarning);
  std::snprintf(text.text.data(), text.text.size(), "perch: FC clock %s %+.3f s, reset",
                to_string(event.kind), static_cast<double>(event.step_us) * 1e-6);
  out.send(text);
}

void LinkCore::poll(int64_t now_us, Endpoint& out) {
  if (config_.heartbeat && (!next_heartbeat_us_ || now_us >= *next_heartbeat_us_)) {
    next_heartbeat_us_ = now_us + config_.heartbeat_period_us;
    mav::Heartbeat hb;
    hb.type = static_cast<uint8_t>(mav::MavType::kOnboardController);
    hb.autopilot = static_cast<uint8_t>(mav::MavAutopilot::kInvalid);
    hb.system_status = static_cast<uint8_t>(mav::MavState::kActive);
    out.send(hb);
    ++counters_.heartbeats_out;
  }
  for (const mav::LandingTarget& msg : hold_.take_due(now_us)) {
    out.send(msg);
    ++counters_.landing_targets_out;
  }
  if (!fc_) return;  // requests are addressed to the FC: none before it is known
  streams_.poll(now_us, fc_->system_id, fc_->component_id, out);
  if (auto req = timesync_.poll(now_us)) {
    req->target_system = fc_->system_id;
    req->target_component = fc_->component_id;
    out.send(*req);
  }
}

bool LinkCore::landing_target(const std::optional<geometry::PadMeasurement>& measurement,
                              int64_t now_us, Endpoint& out) {
  if (!measurement) return false;
  const auto fc_us = timesync_.to_fc_us(measurement->capture_time_us, now_us);
  const auto msg = build_landing_target(*measurement, fc_us.value_or(0), config_.landing_target);
  if (!msg) return false;
  if (!fc_us) ++counters_.landing_targets_unsynced;
  if (holding()) {
    const HoldVerdict v = hold_.submit(*msg, measurement->capture_time_us, now_us);
    if (v == HoldVerdict::kRejectedFuture) return false;
    for (const mav::LandingTarget& due : hold_.take_due(now_us)) {  // a late one: at once
      out.send(due);
      ++counters_.landing_targets_out;
    }
    return true;
  }
  out.send(*msg);
  ++counters_.landing_targets_out;
  return true;
}

bool LinkCore::holding() const {
  if (!hold_.enabled()) return false;
  switch (config_.hold_mode) {
    case HoldMode::kOn:
      return true;
    case HoldMode::kOff:
      return false;
    case HoldMode::kAuto:
      return !honours_time_usec(streams_.profile());
  }
  return false;
}

bool LinkCore::fc_alive(int64_t now_us) const {
  return last_fc_heartbeat_us_ && now_us - *last_fc_heartbeat_us_ <= config_.fc_silent_after_us;
}

}  // namespace perch::companion
