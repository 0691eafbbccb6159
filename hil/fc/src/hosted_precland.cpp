// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/hosted_precland.hpp"

#include <algorithm>

namespace perch::fc {
namespace {

AcPrecLandParams ac_params_for(const Eigen::Vector3d& cam_pos_body_m) {
  AcPrecLandParams p;
  p.cam_pos_body_m = cam_pos_body_m;
  return p;
}

}  // namespace

HostedPrecLand::HostedPrecLand(PrecLandKind kind, const Eigen::Vector3d& cam_pos_body_m,
                               double foot_z_m)
    : kind_(kind), perch_(cam_pos_body_m, foot_z_m), ac_(ac_params_for(cam_pos_body_m)) {}

const PrecLandTick& HostedPrecLand::step(FlightController& fc,
                                         const std::vector<ReceivedLandingTarget>& targets) {
  tick_ = PrecLandTick{};
  if (ardupilot()) {
    const uint64_t fused_before = ac_.counters().fused;
    const AcEstimate& est = ac_.step(fc, targets);
    tick_.fused = ac_.counters().fused - fused_before;
    tick_.rejected = targets.size() - std::min<uint64_t>(tick_.fused, targets.size());
    tick_.est_valid = est.acquired();
    tick_.est_pos_rel_ne_m = est.pos_rel_ne_m;
    tick_.state = to_string(est.state);
    if (const auto sp = ac_.land_setpoint(fc.last_input()))
      tick_.sp_vel_ned_mps.head<2>() = sp->vel_ne_mps;
    return tick_;
  }
  const fw::PrecLandOutput& pl = perch_.step(fc, targets);
  tick_.est_valid = pl.estimate.valid;
  tick_.est_pos_rel_ne_m = Eigen::Vector2d(pl.estimate.pos_rel_ne_m.x, pl.estimate.pos_rel_ne_m.y);
  tick_.state = fw::to_string(pl.setpoints.state);
  tick_.sp_vel_ned_mps =
      Eigen::Vector3d(pl.setpoints.vel_ne_mps.x, pl.setpoints.vel_ne_mps.y, pl.setpoints.vel_d_mps);
  tick_.last_reject = fw::to_string(pl.last_reject);
  for (const fw::ObserveResult& o : perch_.last_results())
    (o.fused() ? tick_.fused : tick_.rejected)++;
  return tick_;
}

ParamSource HostedPrecLand::param_source() {
  return ardupilot() ? ac_.param_source() : perch_.param_source();
}

std::string HostedPrecLand::final_state() const {
  return ardupilot() ? std::string(to_string(ac_.estimate().state))
                     : std::string(fw::to_string(perch_.output().setpoints.state));
}

}  // namespace perch::fc
