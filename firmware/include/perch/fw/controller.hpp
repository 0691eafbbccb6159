// SPDX-License-Identifier: BSD-3-Clause
// Setpoints for the flight controller's position controller, from the
// estimate: horizontal PID (pid.hpp), descent schedule and yaw alignment
// (descent.hpp), all governed by the target-lost policy (lost_policy.hpp).
//
// Horizontal reference per state: TRACKING and CONTINUING (estimate valid)
// steer on the estimated offset of the pad; every other state steers to a
// hold point, the pad's last estimated position in local NED (for
// FAILSAFE_LAND: where the vehicle was when it entered it).
// The point steered is the landing gear's footprint (PLND_FOOT_Z below the
// CG along body down): the CG's setpoint is the pad minus the footprint's
// horizontal offset, h * (R e_z)_NE. Leaning into the wind by θ puts the feet
// h·sin θ downwind of the CG; the frame levels on them at touchdown, so
// steering the CG would leave it that far downwind at rest.
// SEARCHING, ACQUIRE_HOLD and ACQUIRE_FAILED steer to the acquisition
// search's carrot (acquisition.hpp) and hold its height; ACQUIRE_LAND (and
// SEARCHING with PLND_ACQ_TIME_S 0) leave the setpoints inactive.
// Vertical (positive down): TRACKING/CONTINUING follow the cone schedule,
// RETRY_CLIMB climbs at PLND_CLIMB_SPD, RETRY_WAIT and FAILSAFE_HOLD hold,
// BLIND_LAND and FAILSAFE_LAND descend at PLND_FINAL_SPD.
#pragma once

#include <cstdint>
#include <limits>

#include "perch/fw/acquisition.hpp"
#include "perch/fw/descent.hpp"
#include "perch/fw/estimator.hpp"
#include "perch/fw/lost_policy.hpp"
#include "perch/fw/pid.hpp"

namespace perch::fw {

struct ControllerConfig {
  PidConfig pid;
  DescentConfig descent;
  LostPolicyConfig lost;
  bool yaw_align = true;
  float yaw_offset_rad = 0.0f;
  float foot_z_m = 0.0f;  // PLND_FOOT_Z: the footprint's depth below the CG, body down
  AcquisitionConfig acquisition;
};
ControllerConfig controller_config(const ParamSet& p);

struct Setpoints {
  TargetState state = TargetState::kSearching;
  uint8_t retries = 0;
  bool active = false;     // false: the host keeps its own mode (see the header)
  Vec2f pos_ne_m;          // the point steered to (pad estimate or hold point), local NED
  Vec2f vel_ne_mps;        // velocity setpoint
  Vec2f accel_ne_mps2;     // acceleration feed-forward
  float vel_d_mps = 0.0f;  // vertical speed setpoint, positive down
  bool in_cone = false;
  bool yaw_valid = false;
  float yaw_rad = 0.0f;  // NED yaw setpoint
};

class SetpointController {
 public:
  explicit SetpointController(const ControllerConfig& cfg = ControllerConfig{}) { configure(cfg); }
  // New parameters; the per-step constants are derived here, not per tick.
  void configure(const ControllerConfig& cfg);
  const ControllerConfig& config() const { return cfg_; }
  // Forgets the loop state (PID, lost policy, hold point); keeps the config.
  // `target`: whether this landing searches for a pad never seen (acquisition.hpp).
  void reset(LandTarget target = LandTarget::kOpportunistic);

  // One tick. Inline: the common tick (tracking, constant loop rate) is the
  // few lines below plus track(); everything else is out of line.
  void update(const NavSample& nav, const Estimate& est, const EstimatorHealth& health,
              Setpoints* out) {
    // step_us_ is 0 until a first step is seen (has_previous_time_ then holds).
    if (nav.time_us > previous_time_us_ && nav.time_us - previous_time_us_ == step_us_ &&
        est.valid &&
        lost_.still_tracking(nav.time_us, health.initialised, health.last_fusion_us, cfg_.lost)) {
      previous_time_us_ = nav.time_us;
      track<true>(nav, est, step_, out);
      return;
    }
    update_transitions(nav, est, health, out);
  }
  Setpoints update(const NavSample& nav, const Estimate& est, const EstimatorHealth& health) {
    Setpoints sp;
    update(nav, est, health, &sp);
    return sp;
  }
  const LostPolicy& lost_policy() const { return lost_; }

 private:
  void update_transitions(const NavSample& nav, const Estimate& est, const EstimatorHealth& health,
                          Setpoints* out);
  // kStep must equal k.step (the 400 Hz tick always has a step).
  template <bool kStep>
  void track(const NavSample& nav, const Estimate& est, const PidStep& k, Setpoints* sp);
  template <bool kStep>
  void steer(const Vec2f& error_ne_m, const PidStep& k, const Estimate& est, bool descend,
             Setpoints* sp);
  void steer(const Vec2f& error_ne_m, const PidStep& k, const Estimate& est, bool descend,
             Setpoints* sp) {
    if (k.step) {
      steer<true>(error_ne_m, k, est, descend, sp);
    } else {
      steer<false>(error_ne_m, k, est, descend, sp);
    }
  }
  float aligned_yaw(float pad_yaw_rad);
  // The search and its fallbacks (is_acquisition(state)); *sp is cleared.
  void acquire(const NavSample& nav, TargetState state, const PidStep& k, const Estimate& est,
               Setpoints* sp);

  ControllerConfig cfg_;
  PidStep step_;       // of cfg_.pid and step_s_
  PidStep zero_step_;  // of cfg_.pid and no time step (first tick, clock not advancing)
  HorizontalPid pid_;
  LostPolicy lost_;
  bool has_hold_ = false;
  Vec2f hold_ne_m_;
  bool search_ = false;     // LandTarget::kRequired since the last reset
  bool has_start_ = false;  // the acquisition's start point, at the first update
  Vec2f start_ne_m_;
  float start_d_m_ = 0.0f;
  bool has_previous_time_ = false;
  uint64_t previous_time_us_ = 0;
  uint64_t step_us_ = 0;  // the last time step (> 0 once set), and in seconds
  float step_s_ = 0.0f;
  // aligned_yaw_rad(yaw_pad_rad_, cfg_.yaw_offset_rad): the pad's yaw changes
  // only at fusions, so the wrap runs then, not per tick.
  // NaN: equal to no pad yaw, so the first one computes.
  float yaw_pad_rad_ = std::numeric_limits<float>::quiet_NaN();
  float yaw_setpoint_rad_ = 0.0f;
};

// The pad's offset from the footprint: the estimated offset from the CG
// minus the CG-to-footprint offset, foot_z times the N and E components of
// the body's down axis (the third column of R(q)). A host that steers the CG
// (PLND_FOOT_Z 0) pays one predictable branch for it.
inline Vec2f footprint_error_ne_m(const Vec2f& pos_rel_ne_m, const Quatf& q, float foot_z_m) {
  if (foot_z_m == 0.0f) return pos_rel_ne_m;
  const float k = 2.0f * foot_z_m;
  return {pos_rel_ne_m.x - k * (q.x * q.z + q.w * q.y),
          pos_rel_ne_m.y - k * (q.y * q.z - q.w * q.x)};
}

inline float SetpointController::aligned_yaw(float pad_yaw_rad) {
  if (pad_yaw_rad != yaw_pad_rad_) {
    yaw_pad_rad_ = pad_yaw_rad;
    yaw_setpoint_rad_ = aligned_yaw_rad(pad_yaw_rad, cfg_.yaw_offset_rad);
  }
  return yaw_setpoint_rad_;
}

// The horizontal command, descent and yaw, common to every steering state.
// `descend` is false where the state's own vertical rule applies.
template <bool kStep>
inline void SetpointController::steer(const Vec2f& error_ne_m, const PidStep& k,
                                      const Estimate& est, bool descend, Setpoints* sp) {
  pid_.step<kStep>(error_ne_m, k, &sp->vel_ne_mps, &sp->accel_ne_mps2);
  if (descend) {
    descent_rate_sq(dot(error_ne_m, error_ne_m), est.pos_rel_d_m, cfg_.descent, &sp->vel_d_mps,
                    &sp->in_cone);
  }
  if (cfg_.yaw_align && est.has_pad_yaw) {
    sp->yaw_valid = true;
    sp->yaw_rad = aligned_yaw(est.pad_yaw_rad);
  } else {
    sp->yaw_valid = false;
    sp->yaw_rad = 0.0f;
  }
}

// Tracking on a valid estimate, no transition: steer on the estimated offset.
// Writes every field of *sp.
template <bool kStep>
inline void SetpointController::track(const NavSample& nav, const Estimate& est, const PidStep& k,
                                      Setpoints* sp) {
  const Vec2f error_ne_m = footprint_error_ne_m(est.pos_rel_ne_m, nav.q_body_to_ned, cfg_.foot_z_m);
  hold_ne_m_ = Vec2f{nav.pos_ned_m.x, nav.pos_ned_m.y} + error_ne_m;
  has_hold_ = true;
  sp->state = TargetState::kTracking;
  sp->retries = lost_.retries();
  sp->active = true;
  sp->pos_ne_m = hold_ne_m_;
  steer<kStep>(error_ne_m, k, est, true, sp);
}

}  // namespace perch::fw
