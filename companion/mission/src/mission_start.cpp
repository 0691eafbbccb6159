// SPDX-License-Identifier: BSD-3-Clause
// The states before the first location: PREFLIGHT (the checks of
// failing_preflight_checks, or take over a vehicle already flying after a
// companion restart), ARMING (GUIDED, then arm, each acknowledged or
// retried) and TAKING_OFF (NAV_TAKEOFF to the search height above the
// arming point). See the table in mission.hpp.
#include <algorithm>
#include <string>
#include <vector>

#include "mission_internal.hpp"
#include "perch/mission/mission.hpp"

namespace perch::mission {

using detail::us;

std::vector<std::string> Mission::failing_preflight_checks() const {
  std::vector<std::string> failing;
  const LinkStatus& link = in_->link;
  const VehicleStatus& v = in_->vehicle;
  if (!link_ok()) failing.emplace_back("no heartbeat");
  if (!link.time_synced) failing.emplace_back("time not synced");
  if (link.last_frame_us == 0 ||
      (now_us_ > link.last_frame_us &&
       now_us_ - link.last_frame_us > us(config_.failsafe.camera_timeout_s))) {
    failing.emplace_back("no camera frames");
  }
  if (!v.ready) failing.emplace_back("flight controller not ready");
  if (!v.pos_ned_m) failing.emplace_back("no position estimate");
  if (!v.on_ground) failing.emplace_back("not on the ground");
  if (!v.battery_remaining_pct) {
    failing.emplace_back("battery unknown");
  } else if (*v.battery_remaining_pct < config_.failsafe.battery_reserve_pct) {
    failing.emplace_back("battery below reserve");
  }
  return failing;
}

void Mission::start_airborne() {
  // Flying already: the companion restarted mid-mission. The flight
  // controller kept the vehicle safe; only link and position are needed to
  // take it over again.
  if (!link_ok() || !has_position()) {
    if (elapsed_s() > config_.limits.preflight_s) {
      abort(std::string("restarted in flight without ") + (link_ok() ? "position" : "heartbeat"));
    }
    return;
  }
  hold_yaw_rad_ = in_->vehicle.yaw_rad;
  if (config_.failsafe.on_restart == RestartAction::kResume &&
      first_location_ < static_cast<int>(config_.locations.size())) {
    start_location(first_location_);
    return;
  }
  skip_pending("companion restarted in flight");
  enter(State::kReturnHome, "companion restarted in flight");
}

void Mission::run_preflight() {
  if (in_->vehicle.armed && !in_->vehicle.on_ground) return start_airborne();
  if (first_location_ >= static_cast<int>(config_.locations.size())) {
    return enter(State::kDone, "no location left");
  }
  const std::vector<std::string> failing = failing_preflight_checks();
  if (failing.empty()) {
    const Gate g = gate(first_location_);
    if (g == Gate::kTimedOut) return abort(waited_text(first_location_));
    if (g == Gate::kNever) {
      // Not flown for nothing: skip it, and the next one is checked next step.
      skip_location(first_location_, never_text(first_location_));
      ++first_location_;
      return;
    }
    if (g == Gate::kWait) {
      state_entry_us_ = now_us_;  // the preflight limit is for failing checks, not for waiting
      return;
    }
    after_takeoff_ = AfterTakeoff::kTransit;
    next_location_ = first_location_;
    enter(State::kArming, "preflight checks passed");
    return;
  }
  if (elapsed_s() > config_.limits.preflight_s) {
    std::string list;
    for (const std::string& f : failing)
      list += (list.empty() ? "" : ", ") + f;
    abort("preflight failed: " + list);
  }
}

void Mission::run_arming() {
  if (elapsed_s() > config_.limits.arm_s) {
    if (in_->vehicle.armed) out_->intents.push_back(ArmDisarmIntent{false});
    abort("arming timed out");
    return;
  }
  if (at(ArmingStep::kRequestGuided) || at(ArmingStep::kAwaitGuided)) {
    const auto st = ensure_guided(ArmingStep::kArm);
    if (st == CommandTracker::Status::kFailed) return abort(tracker_.failure_reason());
    if (st != CommandTracker::Status::kAccepted) return;
  }
  if (at(ArmingStep::kArm)) {
    if (in_->vehicle.armed) return enter_taking_off();
    send_tracked(ArmDisarmIntent{true});
    go(ArmingStep::kAwaitArmed);
  }
  if (at(ArmingStep::kAwaitArmed)) {
    const auto st = track(in_->vehicle.armed);
    if (st == CommandTracker::Status::kFailed) return abort(tracker_.failure_reason());
    if (st == CommandTracker::Status::kAccepted) enter_taking_off();
  }
}

void Mission::enter_taking_off() {
  arming_pos_ned_m_ = in_->vehicle.pos_ned_m;
  enter(State::kTakingOff, "armed");
}

void Mission::run_taking_off() {
  const VehicleStatus& v = in_->vehicle;
  if (elapsed_s() > config_.limits.takeoff_s) {
    if (v.on_ground) {
      out_->intents.push_back(ArmDisarmIntent{false});
      abort("takeoff timed out on the ground");
    } else {
      enter(State::kReturnHome, "takeoff timed out");
    }
    return;
  }
  // ArduCopter climbs p7 above its home, which it sets where it arms (on a
  // pad, not at the mission's home): ask for the search height's distance
  // above the arming point. The loader keeps every pad below the search
  // height; the floor only guards a hand-made config.
  const float arming_z_m = arming_pos_ned_m_ ? (*arming_pos_ned_m_)[2] : 0.0F;
  if (at(TakeoffStep::kRequestTakeoff)) {
    hold_yaw_rad_ = v.yaw_rad;
    takeoff_above_arming_m_ =
        std::max(config_.search_height_m + arming_z_m, config_.approach_height_m);
    send_tracked(TakeoffIntent{takeoff_above_arming_m_});
    go(TakeoffStep::kAwaitTakeoff);
  }
  if (at(TakeoffStep::kAwaitTakeoff)) {
    const auto st = track(!v.on_ground);  // leaving the ground confirms a lost ack
    if (st == CommandTracker::Status::kFailed) {
      if (v.on_ground) {
        out_->intents.push_back(ArmDisarmIntent{false});
        return abort(tracker_.failure_reason());
      }
      return enter(State::kReturnHome, tracker_.failure_reason());
    }
    if (st != CommandTracker::Status::kAccepted) return;
    go(TakeoffStep::kClimb);
  }
  // Complete when the climb the FC was asked for is done, measured from the
  // same arming point: the FC's hold height and this check cannot disagree.
  if (at(TakeoffStep::kClimb) && has_position() && !v.on_ground &&
      arming_z_m - position()[2] >= takeoff_above_arming_m_ - config_.tolerance.altitude_m) {
    if (after_takeoff_ == AfterTakeoff::kReturnHome || battery_rtl_) {
      enter(State::kReturnHome, "at search height, returning home");
    } else {
      start_location(next_location_);
    }
  }
}

}  // namespace perch::mission
