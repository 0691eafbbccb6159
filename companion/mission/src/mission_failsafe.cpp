// SPDX-License-Identifier: BSD-3-Clause
// The mission's failsafes: the global checks run before every state
// (battery reserve, heartbeat, foreign mode change, operator abort, lost
// position) and the states they lead to: LINK_LOST (hold), RETURN_HOME (RTL)
// and LANDING (LAND). See the table in mission.hpp.
#include <algorithm>
#include <cmath>

#include "mission_internal.hpp"
#include "perch/mission/mission.hpp"

namespace perch::mission {

using detail::fixed;
using detail::us;
using detail::uses_setpoint;

// Intents are emplaced here: GCC 12 reports push_back of a variant
// temporary holding a std::string alternative as maybe-uninitialized.

// ---- failsafes -------------------------------------------------------------

void Mission::global_failsafes() {
  if (finished() || state_ == State::kIdle) return;
  const bool airborne = airborne_state();
  const bool returning = state_ == State::kReturnHome || state_ == State::kLanding;

  if (in_->abort_requested && !returning) {
    if (airborne) {
      skip_pending("operator abort");
      enter(State::kReturnHome, "operator abort");
    } else if (on_pad()) {
      skip_pending("operator abort");
      after_takeoff_ = AfterTakeoff::kReturnHome;
      enter(State::kArming, "operator abort: leaving pad to return home");
    } else if (state_ != State::kArming || !in_->vehicle.armed) {
      abort("operator abort");
    } else {
      out_->intents.emplace_back(std::in_place_type<ArmDisarmIntent>, ArmDisarmIntent{false});
      abort("operator abort");
    }
    return;
  }

  if (airborne && !returning && state_ != State::kLinkLost && !link_ok()) {
    interrupted_ = state_;
    enter(State::kLinkLost, "heartbeat lost");
    return;
  }

  const auto& battery = in_->vehicle.battery_remaining_pct;
  if (battery && *battery < config_.failsafe.battery_reserve_pct && !battery_rtl_ &&
      (airborne || on_pad()) && !returning) {
    battery_rtl_ = true;
    const std::string why =
        "battery " + fixed(static_cast<double>(*battery), 0) + "% below reserve";
    skip_pending(why);
    if (on_pad()) {
      after_takeoff_ = AfterTakeoff::kReturnHome;
      enter(State::kArming, why);
    } else {
      enter(State::kReturnHome, why);
    }
    return;
  }

  if (airborne && state_ != State::kLinkLost && link_ok() && expected_mode_ && !awaited_mode_ &&
      !mode_is(*expected_mode_)) {
    abort("mode changed to " + std::to_string(in_->vehicle.custom_mode) +
          " outside the mission (pilot or FC failsafe)");
    return;
  }

  if (uses_setpoint(state_) && !has_position()) {
    enter(State::kLanding, "no position estimate");
  }
}

// ---- failsafe states ---------------------------------------------------------

void Mission::run_link_lost() {
  if (at(LinkLostStep::kFreeze)) {
    init_setpoint_if_needed();
    *setpoint_ned_m_ = position();
    setpoint_vel_ned_mps_ = {0, 0, 0};
    setpoint_dirty_ = true;
    go(LinkLostStep::kHold);
  }
  if (link_ok()) {
    const State resume = interrupted_;
    enter(resume, "link restored, resuming");
    // A takeoff already under way is not commanded again.
    if (resume == State::kTakingOff && !in_->vehicle.on_ground) go(TakeoffStep::kClimb);
    return;
  }
  if (elapsed_s() > config_.limits.link_hold_s) {
    skip_pending("link lost");
    enter(State::kReturnHome,
          "link lost for " + fixed(static_cast<double>(config_.limits.link_hold_s), 0) + " s");
  }
}

// ArduCopter re-homes at every arming, so its RTL would end on the last pad.
// The mission's home is the local origin: fly there in GUIDED (climb to the
// search height first, then level, like a transit) and LAND. RTL is only the
// fallback when GUIDED is refused or there is no position to steer by.
void Mission::run_return_home() {
  if (at(ReturnHomeStep::kStart)) {
    skip_pending("returned home");
    out_->intents.emplace_back(std::in_place_type<LandingTargetStreamIntent>,
                               LandingTargetStreamIntent{false, -1});
    if (!has_position()) {
      go(ReturnHomeStep::kRequestRtl);
    } else if (mode_is(CopterMode::kGuided)) {
      go(ReturnHomeStep::kPlanPath);
    } else {
      send_tracked(SetModeIntent{CopterMode::kGuided});
      go(ReturnHomeStep::kAwaitGuided);
    }
  }
  if (elapsed_s() > config_.limits.return_home_s) {
    return enter(State::kLanding, "return home timed out");
  }
  const bool rtl =
      at(ReturnHomeStep::kRequestRtl) || at(ReturnHomeStep::kAwaitRtl) || at(ReturnHomeStep::kRtl);
  if (!rtl) return return_home_guided();
  return_home_rtl();
}

void Mission::return_home_guided() {
  const VehicleStatus& v = in_->vehicle;
  if (at(ReturnHomeStep::kAwaitGuided)) {
    const auto st = track(mode_is(CopterMode::kGuided));
    if (st == CommandTracker::Status::kFailed) {
      emit_status(Severity::kWarning, tracker_.failure_reason() + ": falling back to RTL");
      tracker_.clear();
      go(ReturnHomeStep::kRequestRtl);
      return return_home_rtl();
    }
    if (st != CommandTracker::Status::kAccepted) return;
    go(ReturnHomeStep::kPlanPath);
  }
  if ((at(ReturnHomeStep::kPlanPath) || at(ReturnHomeStep::kFlyHome)) && !has_position()) {
    return enter(State::kLanding, "no position estimate");
  }
  if (at(ReturnHomeStep::kPlanPath)) {
    init_setpoint_if_needed();
    const Vec3f p = *setpoint_ned_m_;
    const float z = std::min(p[2], -config_.search_height_m);  // never descend on the way
    path_ = PathFollower({p, {p[0], p[1], z}, {0.0F, 0.0F, z}}, config_.transit_speed_mps,
                         2.0F * config_.tolerance.waypoint_m + 0.5F);
    go(ReturnHomeStep::kFlyHome);
  }
  if (at(ReturnHomeStep::kFlyHome)) {
    // Over home and steady, as before a pad landing: LAND descends vertically.
    follow_path();
    const Vec3f& end = path_.setpoint_ned_m();
    if (!settled(path_.at_end() && distance_m(position(), end) <= config_.tolerance.hover_m)) {
      return;
    }
    setpoint_ned_m_.reset();
    send_tracked(SetModeIntent{CopterMode::kLand});
    go(ReturnHomeStep::kAwaitLand);
  }
  if (at(ReturnHomeStep::kAwaitLand)) {
    const auto st = track(mode_is(CopterMode::kLand));
    if (st == CommandTracker::Status::kFailed) {
      return enter(State::kLanding, tracker_.failure_reason());
    }
    if (st == CommandTracker::Status::kAccepted) go(ReturnHomeStep::kLand);
  }
  if (at(ReturnHomeStep::kLand) && v.on_ground && !v.armed) enter(State::kDone, "home");
}

void Mission::return_home_rtl() {
  const VehicleStatus& v = in_->vehicle;
  if (at(ReturnHomeStep::kRequestRtl)) {
    setpoint_ned_m_.reset();
    send_tracked(SetModeIntent{CopterMode::kRtl});
    go(ReturnHomeStep::kAwaitRtl);
  }
  if (at(ReturnHomeStep::kAwaitRtl)) {
    const auto st = track(mode_is(CopterMode::kRtl));
    if (st == CommandTracker::Status::kFailed) {
      return enter(State::kLanding, tracker_.failure_reason());
    }
    if (st == CommandTracker::Status::kAccepted) go(ReturnHomeStep::kRtl);
  }
  if (at(ReturnHomeStep::kRtl) && v.on_ground && !v.armed)
    enter(State::kDone, "home (RTL: where it last armed)");
}

void Mission::run_landing() {
  const VehicleStatus& v = in_->vehicle;
  if (at(LandingStep::kRequestLand)) {
    send_tracked(SetModeIntent{CopterMode::kLand});
    go(LandingStep::kAwaitLand);
  }
  if (at(LandingStep::kAwaitLand)) {
    const auto st = track(mode_is(CopterMode::kLand));
    if (st == CommandTracker::Status::kFailed) return abort(tracker_.failure_reason());
    if (st == CommandTracker::Status::kAccepted) go(LandingStep::kDescend);
  }
  if (at(LandingStep::kDescend) && v.on_ground && !v.armed)
    return enter(State::kDone, "landed away from home");
  if (elapsed_s() > config_.limits.land_s) abort("emergency landing did not complete");
}

}  // namespace perch::mission
