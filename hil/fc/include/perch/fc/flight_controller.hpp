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
#include "perch/fc/land_detector.hpp"
#include "perch/fc/mixer.hpp"
#include "perch/fc/modes.hpp"
#include "perch/fc/params.hpp"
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
  double pilot_yaw_rate_max_rps = 3.14;
};

/// One tick of input. Everything is the navigation solution, never truth.
struct FcInput {
  uint64_t time_us = 0;
  Eigen::Quaterniond q_ned_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d gyro_body_rps = Eigen::Vector3d::Zero();  // bias-corrected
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
  Eigen::Vector3d rate_target_body_rps = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_target_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_target_ned_mps = Eigen::Vector3d::Zero();
  bool precland_active = false;
  bool touchdown_suspected = false;  // horizontal control softened
  TouchdownCounters touchdown;       // latches and releases by reason
  uint64_t mixer_saturations = 0;
  uint32_t crash_disarms = 0;  // crash check fired ("Crash: Disarming")
};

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
  const FcParams& params() const { return p_; }
  /// LAND_SPEED, LAND_ALT_LOW, RTL_ALT, RTL_LOIT_TIME, DISARM_DELAY,
  /// WPNAV_SPEED, WPNAV_SPEED_UP, WPNAV_SPEED_DN, ANGLE_MAX, MOT_THST_HOVER
  /// in ArduCopter units (cm, cm/s, cdeg, ms, s), live.
  ParamSource param_source();
  size_t motor_count() const { return mixer_.motor_count(); }

 private:
  enum class GuidedSub { idle, takeoff, position, velocity };
  enum class RtlSub { climb, ret, loiter, land };

  void text(uint8_t severity, std::string t);
  void enter_mode(Mode m);
  void hold_here();
  void run_flight(double dt_s);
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
  // Targets of the running mode.
  GuidedSub guided_ = GuidedSub::idle;
  RtlSub rtl_ = RtlSub::climb;
  double rtl_timer_s_ = 0;
  uint64_t guided_vel_time_us_ = 0;
  Eigen::Vector3d pos_target_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_target_ = Eigen::Vector3d::Zero();
  double yaw_target_ = 0;
};

}  // namespace perch::fc
