// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The flight modes of the simulated flight controller, one class each, each
// with its sub-phase as a typed enum (ArduCopter's mode classes in spirit:
// ModeGuided, ModeRTL, ModeLand, ...). A mode turns the navigation input and
// the shared targets into a demand for the position controller:
//
//   horizontal: a position target (or none: velocity only) with velocity and
//               acceleration feed-forward, NE, m, m/s, m/s²;
//   vertical:   a position target (down, m) or a climb-rate feed-forward
//               (down positive, m/s);
//   manual:     the pilot's sticks fly the attitude and collective directly.
//
// The controller (flight_controller.cpp) owns the cascade, the touchdown
// handling, the land detector and the arming logic; a mode owns only what
// decides where to go next. Modes do not read clocks: time is in the input
// and in `dt_s`.
//
//   mode       sub-phases (in order)
//   STABILIZE  —
//   GUIDED     idle → takeoff → position | velocity (→ position on GUID_TIMEOUT)
//   LOITER     —
//   RTL        climb → return → loiter (RTL_LOIT_TIME) → land
//   LAND       —
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "perch/fc/fc_types.hpp"

namespace perch::fc {

/// What the running mode steers to, shared between the command handlers
/// (takeoff, guided targets) and the modes.
struct ModeTargets {
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_ned_mps = Eigen::Vector3d::Zero();
  double yaw_rad = 0;

  /// Hold where the vehicle is now: position, zero velocity, current yaw.
  void hold(const FcInput& in);
};

/// One tick's view of the controller for a mode.
struct ModeContext {
  const FcInput& in;
  const FcParams& params;
  const Eigen::Vector3d& home_ned_m;
  /// The precision-landing hook (set_land_setpoint), when a library flies LAND.
  const std::optional<LandSetpoint>& land_setpoint;
  /// LAND's descent schedule for the current height (WPNAV_SPEED_DN / LAND_SPEED).
  double land_descent_mps;
  double dt_s;
  ModeTargets& targets;
  /// Info-severity events for STATUSTEXT ("Takeoff complete").
  std::vector<std::string>& events;
};

/// The position controller's demand for one tick.
struct ModeDemand {
  std::optional<Eigen::Vector2d> pos_ne_m;
  Eigen::Vector2d vel_ff_ne_mps = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel_ff_ne_mps2 = Eigen::Vector2d::Zero();
  std::optional<double> pos_down_m;
  double vel_ff_down_mps = 0;
  bool manual = false;
  bool precland_active = false;  // the land setpoint is being flown
};

/// Hold the targets' position (horizontal and vertical).
ModeDemand hold_targets(const ModeTargets& t);
/// The landing descent over `hold_ne_m`, or following the precision-landing
/// setpoint while one is set (its yaw replaces the yaw target).
ModeDemand landing_demand(ModeContext& c, const Eigen::Vector2d& hold_ne_m);

class FlightMode {
 public:
  virtual ~FlightMode() = default;
  virtual Mode id() const = 0;
  virtual ModeDemand run(ModeContext& c) = 0;
  /// In a landing descent (touchdown handling on, MAV_LANDED_STATE_LANDING).
  virtual bool landing() const { return false; }
  /// Climbing away from the ground by command (MAV_LANDED_STATE_TAKEOFF).
  virtual bool taking_off() const { return false; }
};

/// STABILIZE: the pilot's sticks (the controller applies them).
class StabilizeMode final : public FlightMode {
 public:
  Mode id() const override { return Mode::stabilize; }
  ModeDemand run(ModeContext& c) override;
};

enum class GuidedPhase : uint8_t { idle, takeoff, position, velocity };
std::string_view to_string(GuidedPhase p);

/// GUIDED: NAV_TAKEOFF, then position or velocity targets; a velocity target
/// older than GUID_TIMEOUT becomes a hold where the vehicle is.
class GuidedMode final : public FlightMode {
 public:
  Mode id() const override { return Mode::guided; }
  ModeDemand run(ModeContext& c) override;
  bool taking_off() const override { return phase_ == GuidedPhase::takeoff; }

  GuidedPhase phase() const { return phase_; }
  void reset() { phase_ = GuidedPhase::idle; }
  void start_takeoff() { phase_ = GuidedPhase::takeoff; }
  void set_position() { phase_ = GuidedPhase::position; }
  void set_velocity(uint64_t time_us) {
    phase_ = GuidedPhase::velocity;
    velocity_time_us_ = time_us;
  }

 private:
  GuidedPhase phase_ = GuidedPhase::idle;
  uint64_t velocity_time_us_ = 0;  // when the last velocity target came
};

/// LOITER: hold the position at entry.
class LoiterMode final : public FlightMode {
 public:
  Mode id() const override { return Mode::loiter; }
  ModeDemand run(ModeContext& c) override;
};

enum class RtlPhase : uint8_t { climb, ret, loiter, land };
std::string_view to_string(RtlPhase p);

/// RTL: climb to RTL_ALT (the entry target), return over home, loiter
/// RTL_LOIT_TIME, land over home.
class RtlMode final : public FlightMode {
 public:
  Mode id() const override { return Mode::rtl; }
  ModeDemand run(ModeContext& c) override;
  bool landing() const override { return phase_ == RtlPhase::land; }

  RtlPhase phase() const { return phase_; }
  void reset() {
    phase_ = RtlPhase::climb;
    loiter_s_ = 0;
  }

 private:
  RtlPhase phase_ = RtlPhase::climb;
  double loiter_s_ = 0;  // time over home so far
};

/// LAND: descend over the entry position, or follow the precision-landing
/// setpoint while one is set.
class LandMode final : public FlightMode {
 public:
  Mode id() const override { return Mode::land; }
  ModeDemand run(ModeContext& c) override;
  bool landing() const override { return true; }
};

}  // namespace perch::fc
