// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Hosting the firmware precision-landing library (perch::fw) exactly as a
// flight controller does (firmware/README.md, "Host API"): one step() per
// 400 Hz tick after the navigation solution, with the LANDING_TARGETs that
// arrived since the previous tick, converted to fw::Observation. In LAND the
// library's setpoints drive the position controller while they are active
// (its steered-to point as position target with its velocity and acceleration
// as feed-forward horizontally, its descent rate vertically, yaw to the pad); while they are
// inactive (an opportunistic landing that has not seen the pad, or the acquisition's land
// fallback) the controller lands vertically. Entering LAND starts a new landing
// (reset(set_land_target's value)).
//
// The library's parameters (PLND_*) are served as MAVLink parameters through
// param_source(); the camera lever arm is set from the airframe.
#include <vector>

#include "perch/fc/flight_controller.hpp"
#include "perch/fc/mavlink_endpoint.hpp"
#include "perch/fc/params.hpp"
#include "perch/fw/precland.hpp"

namespace perch::fc {

fw::Observation to_observation(const ReceivedLandingTarget& t);
fw::NavSample to_nav_sample(const FcInput& in);

class PrecLandHost {
 public:
  /// The airframe's mounting: the camera's lever arm (PLND_CAM_POS_*) and
  /// the depth of the landing gear's footprint below the CG (PLND_FOOT_Z).
  explicit PrecLandHost(const Eigen::Vector3d& cam_pos_body_m, double foot_z_m = 0.0);

  /// Call after fc.update() each tick (the nav sample is fc.last_input()),
  /// with the targets received since the previous call. Sets or clears the
  /// controller's land setpoint for its next tick.
  const fw::PrecLandOutput& step(FlightController& fc,
                                 const std::vector<ReceivedLandingTarget>& targets);

  /// What the next LAND asks of the target (fw::LandTarget): kRequired
  /// searches for a pad never seen; the default, kOpportunistic, lands as
  /// before (the flight controller's own descent until the pad is seen).
  void set_land_target(fw::LandTarget t) { land_target_ = t; }

  ParamSource param_source();
  fw::ParamError set_param(const char* name, float value) { return pl_.set_param(name, value); }
  const fw::PrecisionLanding& library() const { return pl_; }
  const fw::PrecLandOutput& output() const { return pl_.output(); }
  /// Results of the observations of the last step, in order.
  const std::vector<fw::ObserveResult>& last_results() const { return results_; }

 private:
  fw::PrecLand<> pl_;
  Mode last_mode_ = Mode::stabilize;
  fw::LandTarget land_target_ = fw::LandTarget::kOpportunistic;
  std::vector<fw::Observation> obs_;
  std::vector<fw::ObserveResult> results_;
};

}  // namespace perch::fc
