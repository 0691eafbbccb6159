// SPDX-License-Identifier: BSD-3-Clause
// The states at a location: approach, yaw alignment, precision landing and
// its retries, registration fly-over, dwell on the pad (see mission.hpp).
#include <cmath>

#include "mission_internal.hpp"
#include "perch/mission/mission.hpp"

namespace perch::mission {

using detail::fixed;
using detail::us;

void Mission::run_approach() {
  if (at(ApproachStep::kStartStream)) {
    out_->intents.push_back(LandingTargetStreamIntent{true, location_});
    go(ApproachStep::kApproach);
  }
  if (elapsed_s() > config_.limits.approach_s) return location_failed("approach timed out");
  if (!pad_fresh()) return enter(State::kSearch, "pad lost during approach");
  const Vec3f target = hover_point_over_pad();
  slew_setpoint_toward(target, config_.approach_speed_mps, hold_yaw_rad_);
  const bool inside = horizontal_distance_m(position(), target) <= config_.tolerance.hover_m &&
                      std::fabs(position()[2] - target[2]) <= config_.tolerance.altitude_m;
  if (!settled(inside)) return;
  if (config_.locations[static_cast<std::size_t>(location_)].action == LocationAction::kRegister) {
    enter(State::kRegister, "hovering over target");
  } else {
    enter(State::kAlignYaw, "hovering over pad");
  }
}

void Mission::run_align_yaw() {
  if (elapsed_s() > config_.limits.align_yaw_s) {
    const bool short_track =
        acquisition_gate_on() && pad_tracked_s() < config_.acquisition.tracked_s;
    return location_failed(short_track
                               ? "yaw alignment timed out, the pad tracked only " +
                                     fixed(static_cast<double>(pad_tracked_s()), 1) + " s of " +
                                     fixed(static_cast<double>(config_.acquisition.tracked_s), 1) +
                                     " s without a gap"
                               : "yaw alignment timed out");
  }
  if (!pad_fresh()) return enter(State::kSearch, "pad lost during yaw alignment");
  const Vec3f target = hover_point_over_pad();
  const float yaw_target = wrap_pi(pad_->pad_yaw_rad);
  slew_setpoint_toward(target, config_.approach_speed_mps, yaw_target);
  const bool inside =
      horizontal_distance_m(position(), target) <= config_.tolerance.hover_m &&
      std::fabs(wrap_pi(in_->vehicle.yaw_rad - yaw_target)) <= config_.tolerance.yaw_rad;
  // ArduCopter does not turn to the pad: the heading is ours to set first.
  // Its precision landing acquires the target only after 2 s of updates;
  // LAND before that lands blind beside the pad, so the hover goes on until
  // the pad has been tracked that long (the gap resets it).
  const bool gate = acquisition_gate_on();
  const bool tracked = !gate || pad_tracked_s() >= config_.acquisition.tracked_s;
  if (settled(inside) && tracked) {
    hold_yaw_rad_ = yaw_target;
    enter(State::kPrecisionLand, gate ? "aligned with pad, tracked " +
                                            fixed(static_cast<double>(pad_tracked_s()), 1) + " s"
                                      : "aligned with pad");
  }
}

void Mission::retry_landing(const std::string& why) {
  ++land_retries_used_;
  if (land_retries_used_ > config_.failsafe.land_retries) {
    return location_failed(why + ", " + std::to_string(config_.failsafe.land_retries) +
                           " retries spent");
  }
  enter(State::kReacquire, why + " (retry " + std::to_string(land_retries_used_) + ")");
}

void Mission::run_precision_land() {
  const VehicleStatus& v = in_->vehicle;
  if (at(PrecisionLandStep::kRequestLand)) {
    ++outcomes_[static_cast<std::size_t>(location_)].landing_attempts;
    out_->intents.push_back(LandingTargetStreamIntent{true, location_});
    send_tracked(SetModeIntent{CopterMode::kLand});
    go(PrecisionLandStep::kAwaitLand);
  }
  if (at(PrecisionLandStep::kAwaitLand)) {
    const auto st = track(mode_is(CopterMode::kLand));
    if (st == CommandTracker::Status::kFailed) return location_failed(tracker_.failure_reason());
    if (st == CommandTracker::Status::kAccepted) go(PrecisionLandStep::kDescend);
  }
  if (v.on_ground) return enter(State::kLanded, "touchdown");
  // The FC's precision landing gave up on the target (a stock ArduCopter then
  // lands where it is): back up and try again while it can still see the pad.
  if (in_->fc_precland_lost && acquisition_gate_on() && has_position() &&
      height_over_pad_m() > config_.failsafe.min_visible_height_m) {
    return retry_landing("flight controller: " + *in_->fc_precland_lost + " at " +
                         fixed(static_cast<double>(height_over_pad_m()), 2) + " m");
  }
  if (!pad_fresh() && has_position() &&
      height_over_pad_m() > config_.failsafe.min_visible_height_m) {
    return retry_landing("pad lost at " + fixed(static_cast<double>(height_over_pad_m()), 2) +
                         " m");
  }
  if (elapsed_s() > config_.limits.land_s) retry_landing("landing timed out");
}

void Mission::run_reacquire() {
  if (elapsed_s() > config_.limits.approach_s) return location_failed("reacquire timed out");
  if (at(ReacquireStep::kRequestGuided) || at(ReacquireStep::kAwaitGuided)) {
    const auto st = ensure_guided(ReacquireStep::kClimb);
    if (st == CommandTracker::Status::kFailed) {
      return enter(State::kReturnHome, tracker_.failure_reason());
    }
    if (st != CommandTracker::Status::kAccepted) return;
    setpoint_ned_m_.reset();  // start the climb from where the vehicle is
  }
  const Vec3f target = hover_point_over_pad();
  slew_setpoint_toward(target, config_.approach_speed_mps, hold_yaw_rad_);
  if (std::fabs(position()[2] - target[2]) <= config_.tolerance.altitude_m &&
      horizontal_distance_m(position(), target) <= config_.tolerance.waypoint_m) {
    if (pad_fresh()) return enter(State::kApproach, "pad reacquired");
    enter(State::kSearch, "pad not in view after climb");
  }
}

void Mission::run_landed() {
  const VehicleStatus& v = in_->vehicle;
  LocationOutcome& o = outcomes_[static_cast<std::size_t>(location_)];
  const Location& loc = config_.locations[static_cast<std::size_t>(location_)];
  if (at(LandedStep::kTouchdown)) {
    out_->intents.push_back(LandingTargetStreamIntent{false, -1});
    if (o.result == LocationOutcome::Result::kPending) {
      o.result = LocationOutcome::Result::kLanded;
      o.landed_time_us = now_us_;
      o.battery_landed_pct = v.battery_remaining_pct;
      o.touchdown_ned_m = v.pos_ned_m;
      o.pad_estimate_ned_m = pad_ ? std::optional<Vec3f>(pad_->pad_pos_ned_m) : std::nullopt;
      out_->events.push_back("landed " + loc.name);
    }
    armed_on_ground_since_us_ = now_us_;
    disarm_sent_ = false;
    go(LandedStep::kDwell);
  }
  // ArduCopter disarms by itself after LAND; if it does not, ask once.
  if (v.armed && !disarm_sent_ &&
      now_us_ - armed_on_ground_since_us_ >= us(config_.failsafe.disarm_wait_s)) {
    send_tracked(ArmDisarmIntent{false});
    disarm_sent_ = true;
  }
  if (tracker_.status() == CommandTracker::Status::kWaiting &&
      track(!v.armed) == CommandTracker::Status::kFailed) {
    emit_status(Severity::kWarning, tracker_.failure_reason());
    tracker_.clear();
  }

  const bool dwell_over = elapsed_s() >= loc.dwell_s;
  const bool leave =
      loc.wait_for_measurement_done ? (in_->measurement_done || dwell_over) : dwell_over;
  if (!leave) return;
  if (!link_ok()) return;  // safe on the pad: wait for the link before flying
  if (loc.wait_for_measurement_done && !in_->measurement_done) {
    emit_status(Severity::kWarning, loc.name + ": no measurement-done before dwell limit");
  }

  if (config_.adaptive_layout) {
    ++o.setups;
    out_->events.push_back("measured " + loc.name);
    return enter(State::kReplan, "measurement done: asking for the next layout");
  }
  leave_pad("dwell complete", location_ + 1);
}

// Leaves the pad for the first location from `next_from` whose wait is open (or finishes).
void Mission::leave_pad(const std::string& event, int next_from) {
  const Location& loc = config_.locations[static_cast<std::size_t>(location_)];
  LocationOutcome& o = outcomes_[static_cast<std::size_t>(location_)];
  const int count = static_cast<int>(config_.locations.size());
  int next = next_from;
  while (next < count) {
    if (outcomes_[static_cast<std::size_t>(next)].result != LocationOutcome::Result::kPending) {
      ++next;
      continue;
    }
    const Gate g = gate(next);
    if (g == Gate::kWait) return;
    if (g == Gate::kTimedOut) {
      skip_pending(waited_text(next));
      next = count;
    } else if (g == Gate::kNever) {
      skip_location(next, never_text(next));
      ++next;
      continue;
    }
    break;
  }
  o.leave_time_us = now_us_;
  out_->events.push_back("left " + loc.name);
  if (next < count) {
    after_takeoff_ = AfterTakeoff::kTransit;
    next_location_ = next;
    enter(State::kArming, event);
  } else if (config_.failsafe.finish == FinishAction::kStayLanded) {
    enter(State::kDone, "mission complete, staying on " + loc.name);
  } else {
    after_takeoff_ = AfterTakeoff::kReturnHome;
    enter(State::kArming, event + ", last location");
  }
}

// REPLAN: on the pad, disarmed, waiting for the layout order of the next setup. The order is
// logged by the caller before this step (MissionSession); what the step made of it is
// returned in StepOutput::layout.
void Mission::run_replan() {
  const Location& loc = config_.locations[static_cast<std::size_t>(location_)];
  // An order that arrives while the link is down is kept until it is back.
  if (in_->layout_order) pending_order_ = in_->layout_order;
  if (!link_ok()) return;  // safe on the pad: wait for the link before flying
  const int count = static_cast<int>(config_.locations.size());
  if (pending_order_) {
    const LayoutOrder order = *pending_order_;
    pending_order_.reset();
    StepOutput::LayoutStep step{order, loc.name, ""};
    if (order.action == LayoutOrder::Action::kStay) {
      step.outcome = "stay " + loc.name;
      out_->layout.push_back(step);
      return enter(State::kLanded,
                   "layout: stay on " + loc.name + " for setup " + std::to_string(order.setup));
    }
    if (order.action == LayoutOrder::Action::kFinish) {
      step.outcome = "finish";
      out_->layout.push_back(step);
      for (int k = 0; k < count; ++k) {
        if (outcomes_[static_cast<std::size_t>(k)].result == LocationOutcome::Result::kPending)
          skip_location(k, "not in the layout plan");
      }
      return leave_pad("layout: finish", count);
    }
    int index = -1;
    for (int k = 0; k < count; ++k) {
      if (config_.locations[static_cast<std::size_t>(k)].name == order.location) index = k;
    }
    std::string refused;
    if (index < 0) {
      refused = "'" + order.location + "' is not a location of this mission";
    } else if (config_.locations[static_cast<std::size_t>(index)].action != LocationAction::kLand) {
      refused = order.location + " is not a landing location";
    } else if (outcomes_[static_cast<std::size_t>(index)].result !=
               LocationOutcome::Result::kPending) {
      refused = order.location + " was already " +
                to_string(outcomes_[static_cast<std::size_t>(index)].result);
    }
    if (!refused.empty()) {
      step.outcome = "refused: " + refused;
      out_->layout.push_back(step);
      emit_status(Severity::kWarning, "layout order refused: " + refused);
    } else {
      step.outcome = "move " + loc.name + " -> " + order.location;
      out_->layout.push_back(step);
      return leave_pad(
          "layout: move to " + order.location + " for setup " + std::to_string(order.setup), index);
    }
  }
  if (elapsed_s() >= config_.limits.replan_s) {
    StepOutput::LayoutStep step{LayoutOrder{}, loc.name, ""};
    step.outcome = "timeout: no layout order in " +
                   fixed(static_cast<double>(config_.limits.replan_s), 0) +
                   " s, next listed location";
    step.order.reason = step.outcome;
    out_->layout.push_back(step);
    leave_pad("no layout order in " + fixed(static_cast<double>(config_.limits.replan_s), 0) + " s",
              location_ + 1);
  }
}

void Mission::run_register() {
  // Hold over the landed UAV while the pipeline registers its top tag; the
  // hold point stays at the last estimate if the view is briefly lost.
  const Location& loc = config_.locations[static_cast<std::size_t>(location_)];
  slew_setpoint_toward(hover_point_over_pad(), config_.approach_speed_mps, hold_yaw_rad_);
  if (elapsed_s() < loc.dwell_s) return;
  LocationOutcome& o = outcomes_[static_cast<std::size_t>(location_)];
  o.result = LocationOutcome::Result::kRegistered;
  o.leave_time_us = now_us_;
  o.pad_estimate_ned_m = pad_->pad_pos_ned_m;
  out_->events.push_back("registered " + loc.name);
  out_->intents.push_back(LandingTargetStreamIntent{false, -1});
  const int next = location_ + 1;
  if (next < static_cast<int>(config_.locations.size())) return start_location(next);
  enter(State::kReturnHome, "registration complete, last location");
}

}  // namespace perch::mission
