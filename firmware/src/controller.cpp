// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/controller.hpp"

#include "perch/fw/time_us.hpp"

namespace perch::fw {

ControllerConfig controller_config(const ParamSet& p) {
  ControllerConfig c;
  c.pid = pid_config(p);
  c.descent = descent_config(p);
  c.lost = lost_policy_config(p);
  c.yaw_align = p.get_bool(ParamId::kYawToPad);
  c.yaw_offset_rad = p.get(ParamId::kYawOfsDeg) * (kPi / 180.0f);
  c.foot_z_m = p.get(ParamId::kFootZ);
  c.acquisition = acquisition_config(p);
  return c;
}

void SetpointController::configure(const ControllerConfig& cfg) {
  cfg_ = cfg;
  yaw_pad_rad_ = std::numeric_limits<float>::quiet_NaN();  // the offset may have changed
  step_ = pid_step(cfg_.pid, step_s_);
  zero_step_ = pid_step(cfg_.pid, 0.0f);
}

void SetpointController::reset(LandTarget target) {
  const ControllerConfig cfg = cfg_;
  *this = SetpointController{cfg};
  search_ = target == LandTarget::kRequired;
}

void SetpointController::update_transitions(const NavSample& nav, const Estimate& est,
                                            const EstimatorHealth& health, Setpoints* out) {
  // No time step (0) on the first update or when the clock did not advance.
  // The loop rate is constant: the constants change when the step does.
  const PidStep* k = &zero_step_;
  if (has_previous_time_ && nav.time_us > previous_time_us_) {
    const uint64_t dt_us = nav.time_us - previous_time_us_;
    if (dt_us != step_us_) {
      step_us_ = dt_us;
      step_s_ = seconds_since(previous_time_us_, nav.time_us);
      step_ = pid_step(cfg_.pid, step_s_);
    }
    k = &step_;
  }
  has_previous_time_ = true;
  previous_time_us_ = nav.time_us;
  // Tracking on a valid estimate, no transition, but a changed (or no) time
  // step: the fast path's own code with these constants.
  if (est.valid &&
      lost_.still_tracking(nav.time_us, health.initialised, health.last_fusion_us, cfg_.lost)) {
    if (k->step) {
      track<true>(nav, est, *k, out);
    } else {
      track<false>(nav, est, *k, out);
    }
    return;
  }

  const Vec2f vehicle_ne{nav.pos_ned_m.x, nav.pos_ned_m.y};
  // The pad's offset from the footprint (see the header); the estimate's own
  // offset is from the CG.
  const Vec2f error_ne_m = footprint_error_ne_m(est.pos_rel_ne_m, nav.q_body_to_ned, cfg_.foot_z_m);
  Setpoints& sp = *out;

  const TargetState before = lost_.state();
  LostPolicyInput in;
  in.now_us = nav.time_us;
  in.has_fusion = health.initialised;
  in.last_fusion_us = health.last_fusion_us;
  in.height_valid = est.valid;
  in.height_m = est.pos_rel_d_m;
  in.pos_d_m = nav.pos_ned_m.z;
  in.acquire = search_ && cfg_.acquisition.enabled();
  const TargetState state = lost_.update(in, cfg_.lost);

  sp = Setpoints{};
  sp.state = state;
  sp.retries = lost_.retries();
  if (is_acquisition(state)) {
    acquire(nav, state, *k, est, &sp);
    return;
  }
  // The search's integrator and derivative are not the landing's.
  if (is_acquisition(before)) pid_.reset();
  if (state == TargetState::kFailsafeLand && before != state) {
    hold_ne_m_ = vehicle_ne;
    has_hold_ = true;
  } else if (est.valid && state != TargetState::kFailsafeLand) {
    hold_ne_m_ = vehicle_ne + error_ne_m;
    has_hold_ = true;
  }
  if (!has_hold_) {
    pid_.reset();
    return;
  }
  sp.active = true;
  sp.pos_ne_m = hold_ne_m_;

  const bool on_estimate =
      est.valid && (state == TargetState::kTracking || state == TargetState::kContinuing);
  switch (state) {
    case TargetState::kRetryClimb:
      sp.vel_d_mps = -cfg_.lost.climb_mps;
      break;
    case TargetState::kBlindLand:
    case TargetState::kFailsafeLand:
      sp.vel_d_mps = cfg_.descent.final_mps;
      break;
    default:
      break;
  }
  steer(on_estimate ? error_ne_m : hold_ne_m_ - vehicle_ne, *k, est, on_estimate, &sp);
}

}  // namespace perch::fw

namespace perch::fw {

void SetpointController::acquire(const NavSample& nav, TargetState state, const PidStep& k,
                                 const Estimate& est, Setpoints* sp) {
  const Vec2f vehicle_ne{nav.pos_ned_m.x, nav.pos_ned_m.y};
  if (!has_start_) {
    has_start_ = true;
    start_ne_m_ = vehicle_ne;
    start_d_m_ = nav.pos_ned_m.z;
  }
  const AcquisitionConfig& a = cfg_.acquisition;
  if (!search_ || !a.enabled() || state == TargetState::kAcquireLand) {
    pid_.reset();
    return;
  }
  AcquisitionTarget t;
  if (state == TargetState::kSearching) {
    t = acquisition_target(seconds_since(lost_.search_start_us(), nav.time_us), start_d_m_, a);
  } else {  // ACQUIRE_HOLD, ACQUIRE_FAILED: the start point at the search height
    t.pos_d_m = start_d_m_ - a.climb_m;
  }
  sp->active = true;
  sp->pos_ne_m = start_ne_m_ + t.offset_ne_m;
  sp->vel_d_mps = acquisition_vel_d_mps(nav.pos_ned_m.z, t.pos_d_m, a.climb_mps);
  steer(sp->pos_ne_m - vehicle_ne, k, est, false, sp);
}

}  // namespace perch::fw
