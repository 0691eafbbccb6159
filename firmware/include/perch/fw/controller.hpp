// Setpoints for the flight controller's position controller, from the
// estimate: horizontal PID (pid.hpp), descent schedule and yaw alignment
// (descent.hpp), all governed by the target-lost policy (lost_policy.hpp).
//
// Horizontal reference per state: TRACKING and CONTINUING (estimate valid)
// steer on the estimated offset of the pad; every other state steers to a
// hold point, the pad's last estimated position in local NED (for
// FAILSAFE_LAND: where the vehicle was when it entered it).
// Vertical (positive down): TRACKING/CONTINUING follow the cone schedule,
// RETRY_CLIMB climbs at PLND_CLIMB_SPD, RETRY_WAIT and FAILSAFE_HOLD hold,
// BLIND_LAND and FAILSAFE_LAND descend at PLND_FINAL_SPD.
#pragma once

#include <cstdint>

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
};
ControllerConfig controller_config(const ParamSet& p);

struct Setpoints {
  TargetState state = TargetState::kSearching;
  uint8_t retries = 0;
  bool active = false;     // false while SEARCHING: the host keeps its own mode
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
  void reset() { *this = SetpointController{}; }
  void update(const NavSample& nav, const Estimate& est, const EstimatorHealth& health,
              const ControllerConfig& cfg, Setpoints* out);
  Setpoints update(const NavSample& nav, const Estimate& est, const EstimatorHealth& health,
                   const ControllerConfig& cfg) {
    Setpoints sp;
    update(nav, est, health, cfg, &sp);
    return sp;
  }
  const LostPolicy& lost_policy() const { return lost_; }

 private:
  void steer(const Vec2f& error_ne_m, float dt_s, const Estimate& est, const ControllerConfig& cfg,
             bool descend, Setpoints* sp);

  HorizontalPid pid_;
  LostPolicy lost_;
  bool has_hold_ = false;
  Vec2f hold_ne_m_;
  bool has_previous_time_ = false;
  uint64_t previous_time_us_ = 0;
  uint64_t step_us_ = 0;  // the last time step, and in seconds
  float step_s_ = 0.0f;
};

}  // namespace perch::fw
