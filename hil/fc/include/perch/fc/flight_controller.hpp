// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The simulated flight controller's core: an ArduCopter-like 400 Hz loop.
//
// Pure: the host hands it the time and the navigation solution each tick and
// gets ESC commands back; commands (arm, mode, takeoff, guided targets) come
// in as calls and return a MAVLink-compatible result. Nothing here reads a
// clock, a port or a file. The MAVLink endpoint and the precision-landing
// host are adapters around this class.
//
// Modes (ArduCopter custom_mode numbers): STABILIZE 0 (pilot sticks, level
// when centred), GUIDED 4 (takeoff, position and velocity targets; a velocity
// target times out after GUID_TIMEOUT), LOITER 5 (hold the stopping point),
// RTL 6 (climb to RTL_ALT, return home, loiter RTL_LOIT_TIME, land), LAND 9
// (descend at WPNAV_SPEED_DN above LAND_ALT_LOW, LAND_SPEED below, holding
// the entry position, or following an external horizontal setpoint: the
// precision-landing hook). LAND and RTL disarm at touchdown; otherwise an
// armed vehicle idling on the ground disarms after DISARM_DELAY.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perch/fc/attitude_control.hpp"
#include "perch/fc/fc_types.hpp"
#include "perch/fc/flight_modes.hpp"
#include "perch/fc/land_detector.hpp"
#include "perch/fc/mixer.hpp"
#include "perch/fc/modes.hpp"
#include "perch/fc/params.hpp"
#include "perch/fc/position_control.hpp"
#include "perch/fc/touchdown.hpp"

namespace perch::fc {

class FlightController {
 public:
  explicit FlightController(const FcParams& p);

  /// One loop tick; returns the ESC commands, one per motor, in [0, 1].
  const std::vector<double>& update(const FcInput& in);

  CommandResult arm();
  CommandResult disarm(bool force = false);
  CommandResult set_mode(Mode m);
  /// MAV_CMD_NAV_TAKEOFF: GUIDED, armed, on the ground; altitude above home.
  CommandResult takeoff(double alt_m);
  /// SET_POSITION_TARGET_LOCAL_NED in GUIDED.
  CommandResult set_guided_position(const Eigen::Vector3d& pos_ned_m,
                                    std::optional<double> yaw_rad);
  CommandResult set_guided_velocity(const Eigen::Vector3d& vel_ned_mps,
                                    std::optional<double> yaw_rad);
  void set_pilot(const PilotInput& p) { pilot_ = p; }
  /// The precision-landing hook: set every tick while a target is valid,
  /// std::nullopt otherwise (LAND then descends vertically).
  void set_land_setpoint(const std::optional<LandSetpoint>& s) { land_sp_ = s; }

  const FcStatus& status() const { return status_; }
  const FcInput& last_input() const { return in_; }
  std::vector<StatusText> take_status_texts();
  /// An event of a hosted component (precision landing) for STATUSTEXT.
  void notify(uint8_t severity, std::string t);
  const FcParams& params() const { return p_; }
  /// LAND_SPEED, LAND_ALT_LOW, RTL_ALT, RTL_LOIT_TIME, DISARM_DELAY,
  /// WPNAV_SPEED, WPNAV_SPEED_UP, WPNAV_SPEED_DN, ANGLE_MAX, MOT_THST_HOVER
  /// in ArduCopter units (cm, cm/s, cdeg, ms, s), live.
  ParamSource param_source();
  size_t motor_count() const { return mixer_.motor_count(); }

 private:
  void text(uint8_t severity, std::string t);
  void enter_mode(Mode m);
  void hold_here();
  FlightMode& active_mode();
  const FlightMode& active_mode() const;
  /// The running mode's demand through the cascade to the motors.
  void run_flight(double dt_s);
  /// Touchdown suspected this tick (touchdown.hpp), from the mode's demand.
  bool touchdown_update(const ModeDemand& d, double dt_s);
  /// True when it disarmed the vehicle this tick.
  bool crash_check(double dt_s);
  double land_descent_mps() const;

  FcParams p_;
  Mixer mixer_;
  AttitudeControl att_;
  PositionControl pos_;
  LandDetector land_;
  TouchdownDetector touchdown_;
  FcInput in_;
  FcStatus status_;
  PilotInput pilot_;
  std::optional<LandSetpoint> land_sp_;
  std::vector<double> out_;
  std::deque<StatusText> texts_;
  bool have_time_ = false;
  bool flying_ = false;  // spooled and controlling (not idling on the ground)
  double landed_idle_s_ = 0;
  double crash_timer_s_ = 0;
  // The modes (one object each; the running one is status_.mode) and the
  // targets they share with the command handlers.
  StabilizeMode stabilize_;
  GuidedMode guided_;
  LoiterMode loiter_;
  RtlMode rtl_;
  LandMode land_mode_;
  ModeTargets targets_;
  std::vector<std::string> mode_events_;
};

}  // namespace perch::fc
