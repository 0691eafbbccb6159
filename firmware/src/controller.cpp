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

void SetpointController::update(const NavSample& nav, const Estimate& est,
                                const EstimatorHealth& health, const ControllerConfig& cfg,
                                Setpoints* out) {
  // No time step (0) on the first update or when the clock did not advance.
  const float dt_s = has_previous_time_ && nav.time_us > previous_time_us_
                         ? seconds_since(previous_time_us_, nav.time_us)
                         : 0.0f;
  has_previous_time_ = true;
  previous_time_us_ = nav.time_us;

  LostPolicyInput in;
  in.now_us = nav.time_us;
  in.has_fusion = health.initialised;
  in.last_fusion_us = health.last_fusion_us;
  in.height_valid = est.valid;
  in.height_m = est.pos_rel_d_m;
  in.pos_d_m = nav.pos_ned_m.z;
  const TargetState before = lost_.state();
  const TargetState state = lost_.update(in, cfg.lost);

  Setpoints& sp = *out;
  sp = Setpoints{};
  sp.state = state;
  sp.retries = lost_.retries();
  const Vec2f vehicle_ne{nav.pos_ned_m.x, nav.pos_ned_m.y};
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

  const bool steer_on_estimate =
      est.valid && (state == TargetState::kTracking || state == TargetState::kContinuing);
  const Vec2f error_ne_m = steer_on_estimate ? est.pos_rel_ne_m : hold_ne_m_ - vehicle_ne;
  const HorizontalCommand cmd = pid_.update(error_ne_m, dt_s, cfg.pid);
  sp.vel_ne_mps = cmd.vel_ne_mps;
  sp.accel_ne_mps2 = cmd.accel_ne_mps2;

  switch (state) {
    case TargetState::kTracking:
    case TargetState::kContinuing:
      if (est.valid) {
        const DescentCommand d =
            descent_rate_sq(dot(error_ne_m, error_ne_m), est.pos_rel_d_m, cfg.descent);
        sp.vel_d_mps = d.vel_d_mps;
        sp.in_cone = d.in_cone;
      }
      break;
    case TargetState::kRetryClimb:
      sp.vel_d_mps = -cfg.lost.climb_mps;
      break;
    case TargetState::kBlindLand:
    case TargetState::kFailsafeLand:
      sp.vel_d_mps = cfg.descent.final_mps;
      break;
    case TargetState::kSearching:
    case TargetState::kRetryWait:
    case TargetState::kFailsafeHold:
      break;
  }
  if (cfg.yaw_align && est.has_pad_yaw) {
    sp.yaw_valid = true;
    sp.yaw_rad = aligned_yaw_rad(est.pad_yaw_rad, cfg.yaw_offset_rad);
  }
}

}  // namespace perch::fw
