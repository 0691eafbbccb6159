// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The flight controller's value types: command results, landed state,
// parameters, the per-tick input, the precision-landing setpoint and the
// status it reports. Shared by the controller (flight_controller.hpp) and its
// modes (flight_modes.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perch/fc/attitude_control.hpp"
#include "perch/fc/land_detector.hpp"
#include "perch/fc/mixer.hpp"
#include "perch/fc/modes.hpp"
#include "perch/fc/position_control.hpp"
#include "perch/fc/touchdown.hpp"

namespace perch::fc {

/// MAV_RESULT values.
enum class CommandResult : uint8_t {
  accepted = 0,
  temporarily_rejected = 1,
  denied = 2,
  unsupported = 3,
  failed = 4,
};
std::string_view to_string(CommandResult r);

/// MAV_LANDED_STATE values.
enum class LandedState : uint8_t {
  undefined = 0,
  on_ground = 1,
  in_air = 2,
  takeoff = 3,
  landing = 4
};

struct FcParams {
  FrameClass frame = FrameClass::quad_x;
  OutputParams output;
  AttitudeParams attitude;
  PositionParams position;
  LandDetectorParams land_detector;
  TouchdownParams touchdown;
  double land_speed_mps = 0.5;    // LAND_SPEED 50
  double land_alt_low_m = 10.0;   // LAND_ALT_LOW 1000
  double rtl_alt_m = 15.0;        // RTL_ALT 1500
  double rtl_loit_time_s = 5.0;   // RTL_LOIT_TIME 5000
  double disarm_delay_s = 10.0;   // DISARM_DELAY
  double guided_timeout_s = 3.0;  // GUID_TIMEOUT
  /// Touchdown suspected (touchdown.hpp): time to unload the collective from hover to idle
  /// while levelling (ArduCopter spools down within a few tenths).
  double touchdown_spool_s = 0.15;
  /// Crash check (ArduCopter crash_check.cpp): attitude error, time, speed.
  double crash_angle_rad = 0.5236;    // CRASH_CHECK_ANGLE_DEVIATION_DEG 30
  double crash_trigger_s = 2.0;       // CRASH_CHECK_TRIGGER_SEC
  double crash_speed_max_mps = 10.0;  // CRASH_CHECK_SPEED_MAX
  double pilot_angle_max_rad = 0.5236;
  double pilot_yaw_rate_max_radps = 3.14;
};

/// One tick of input. Everything is the navigation solution, never truth.
struct FcInput {
  uint64_t time_us = 0;
  Eigen::Quaterniond q_ned_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_body_radps = Eigen::Vector3d::Zero();  // bias-corrected
  Eigen::Vector3d vel_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ned_mps2 = Eigen::Vector3d::Zero();  // kinematic
  bool nav_healthy = true;
  std::optional<double> range_m;
};

/// Pilot sticks for STABILIZE (centred in HIL unless a test moves them).
struct PilotInput {
  double roll = 0, pitch = 0, yaw = 0;  // [−1, 1]
  double throttle = 0;                  // [0, 1]
};

/// A horizontal setpoint for LAND from a precision-landing library.
/// Without a position the velocity (and acceleration feed-forward) is flown
/// directly, as the firmware library's setpoints are meant to be.
struct LandSetpoint {
  std::optional<Eigen::Vector2d> pos_ne_m;
  Eigen::Vector2d vel_ne_mps = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel_ne_mps2 = Eigen::Vector2d::Zero();
  std::optional<double> yaw_rad;
  std::optional<double> descent_mps;  // overrides the land speed schedule
};

struct StatusText {
  uint8_t severity;  // MAV_SEVERITY
  std::string text;
};

/// What the controller reports (telemetry) — from the navigation solution.
struct FcStatus {
  uint64_t time_us = 0;
  Mode mode = Mode::stabilize;
  bool armed = false;
  LandedState landed_state = LandedState::on_ground;
  Eigen::Vector3d home_ned_m = Eigen::Vector3d::Zero();
  double throttle = 0;  // collective thrust fraction
  double thr_hover = 0;
  Eigen::Quaterniond attitude_target = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rate_target_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_target_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_target_ned_mps = Eigen::Vector3d::Zero();
  bool precland_active = false;
  bool touchdown_suspected = false;  // horizontal control softened
  TouchdownCounters touchdown;       // latches and releases by reason
  uint64_t mixer_saturations = 0;
  uint32_t crash_disarms = 0;  // crash check fired ("Crash: Disarming")
};

}  // namespace perch::fc
