// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The precision landing a simulated flight controller flies, either perch's
// firmware library (PrecLandHost) or stock ArduCopter's (AcPrecLand), behind
// one interface for the three hosts: the lockstep landing run
// (hil/apps/lockstep), the real-time pty flight controller (hil/realtime)
// and the mission world (hil/mission). Each tick after fc.update() the host
// hands it the LANDING_TARGETs the endpoint received; the one of `kind`
// consumes them and sets (or clears) the controller's LAND setpoint. The
// other is never stepped. Only the active one's PLND_* table is served.
//
// ArduCopter's is set up as its user sets it up: PLND_CAM_POS_* = the
// airframe's lever arm, everything else at ArduPilot's defaults until a
// parameter says otherwise.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "perch/fc/ac_precland.hpp"
#include "perch/fc/precland_host.hpp"

namespace perch::fc {

/// perch's firmware library hosted in the FC, or stock ArduCopter's.
enum class PrecLandKind { perch, ardupilot };

/// One tick of whichever precision landing flies, as a host logs it.
struct PrecLandTick {
  bool est_valid = false;  // perch: estimate valid; ArduCopter: target acquired
  Eigen::Vector2d est_pos_rel_ne_m = Eigen::Vector2d::Zero();  // pad − vehicle
  std::string_view state = "none";                             // fw::TargetState or AcTargetState
  Eigen::Vector3d sp_vel_ned_mps = Eigen::Vector3d::Zero();
  std::string_view last_reject = "none";  // perch only
  uint64_t fused = 0, rejected = 0;       // of this tick's targets
};

class HostedPrecLand {
 public:
  HostedPrecLand(PrecLandKind kind, const Eigen::Vector3d& cam_pos_body_m, double foot_z_m);

  /// After fc.update(), with the targets received since the previous call.
  const PrecLandTick& step(FlightController& fc, const std::vector<ReceivedLandingTarget>& targets);

  PrecLandKind kind() const { return kind_; }
  bool ardupilot() const { return kind_ == PrecLandKind::ardupilot; }
  /// The active one's PLND_* parameters.
  ParamSource param_source();
  const PrecLandTick& last() const { return tick_; }
  /// The active one's target state now ("tracking", "acquired", ...).
  std::string final_state() const;

  PrecLandHost& perch() { return perch_; }
  const PrecLandHost& perch() const { return perch_; }
  AcPrecLand& ac() { return ac_; }
  const AcPrecLand& ac() const { return ac_; }

 private:
  PrecLandKind kind_;
  PrecLandHost perch_;
  AcPrecLand ac_;
  PrecLandTick tick_;
};

}  // namespace perch::fc
