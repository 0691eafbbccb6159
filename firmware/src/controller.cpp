#include "perch/fw/controller.hpp"

#include "perch/fw/time_us.hpp"

namespace perch::fw {

ControllerConfig controller_config(const ParamSet& p) {
  ControllerConfig c;
  c.pid = pid_config(p);
  c.descent = descent_config(p);
  c.lost = lost_policy_config(p);
  c.yaw_align = p.get_bool(ParamId::kYawAlign);
  c.yaw_offset_rad = p.get(ParamId::kYawOfsDeg) * (kPi / 180.0f);
  return c;
}

// The horizontal command, descent and yaw, common to every steering state.
// `descend` is false where the state's own vertical rule applies.
inline void SetpointController::steer(const Vec2f& error_ne_m, float dt_s, const Estimate& est,
                                      const ControllerConfig& cfg, bool descend, Setpoints* sp) {
  const HorizontalCommand cmd = pid_.update(error_ne_m, dt_s, cfg.pid);
  sp->vel_ne_mps = cmd.vel_ne_mps;
  sp->accel_ne_mps2 = cmd.accel_ne_mps2;
  if (descend) {
    const DescentCommand d =
        descent_rate_sq(dot(error_ne_m, error_ne_m), est.pos_rel_d_m, cfg.descent);
    sp->vel_d_mps = d.vel_d_mps;
    sp->in_cone = d.in_cone;
  }
  if (cfg.yaw_align && est.has_pad_yaw) {
    sp->yaw_valid = true;
    sp->yaw_rad = aligned_yaw_rad(est.pad_yaw_rad, cfg.yaw_offset_rad);
  }
}

void SetpointController::update(const NavSample& nav, const Estimate& est,
                                const EstimatorHealth& health, const ControllerConfig& cfg,
                                Setpoints* out) {
  // No time step (0) on the first update or when the clock did not advance.
  // The loop rate is constant: the conversion happens when the step changes.
  float dt_s = 0.0f;
  if (has_previous_time_ && nav.time_us > previous_time_us_) {
    const uint64_t dt_us = nav.time_us - previous_time_us_;
    if (dt_us != step_us_) {
      step_us_ = dt_us;
      step_s_ = seconds_since(previous_time_us_, nav.time_us);
    }
    dt_s = step_s_;
  }
  has_previous_time_ = true;
  previous_time_us_ = nav.time_us;
  const Vec2f vehicle_ne{nav.pos_ned_m.x, nav.pos_ned_m.y};
  Setpoints& sp = *out;

  // The common tick: tracking on a valid estimate, no transition.
  if (est.valid &&
      lost_.still_tracking(nav.time_us, health.initialised, health.last_fusion_us, cfg.lost)) {
    hold_ne_m_ = vehicle_ne + est.pos_rel_ne_m;
    has_hold_ = true;
    sp = Setpoints{};
    sp.state = TargetState::kTracking;
    sp.retries = lost_.retries();
    sp.active = true;
    sp.pos_ne_m = hold_ne_m_;
    steer(est.pos_rel_ne_m, dt_s, est, cfg, true, &sp);
    return;
  }

  const TargetState before = lost_.state();
  LostPolicyInput in;
  in.now_us = nav.time_us;
  in.has_fusion = health.initialised;
  in.last_fusion_us = health.last_fusion_us;
  in.height_valid = est.valid;
  in.height_m = est.pos_rel_d_m;
  in.pos_d_m = nav.pos_ned_m.z;
  const TargetState state = lost_.update(in, cfg.lost);

  sp = Setpoints{};
  sp.state = state;
  sp.retries = lost_.retries();
  if (state == TargetState::kFailsafeLand && before != state) {
    hold_ne_m_ = vehicle_ne;
    has_hold_ = true;
  } else if (est.valid && state != TargetState::kFailsafeLand) {
    hold_ne_m_ = vehicle_ne + est.pos_rel_ne_m;
    has_hold_ = true;
  }
  if (state == TargetState::kSearching || !has_hold_) {
    pid_.reset();
    return;
  }
  sp.active = true;
  sp.pos_ne_m = hold_ne_m_;

  const bool on_estimate =
      est.valid && (state == TargetState::kTracking || state == TargetState::kContinuing);
  switch (state) {
    case TargetState::kRetryClimb:
      sp.vel_d_mps = -cfg.lost.climb_mps;
      break;
    case TargetState::kBlindLand:
    case TargetState::kFailsafeLand:
      sp.vel_d_mps = cfg.descent.final_mps;
      break;
    default:
      break;
  }
  steer(on_estimate ? est.pos_rel_ne_m : hold_ne_m_ - vehicle_ne, dt_s, est, cfg, on_estimate, &sp);
}

}  // namespace perch::fw
