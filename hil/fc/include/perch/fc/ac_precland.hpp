// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Stock ArduCopter's precision landing (AC_PrecLand with the MAVLink
// back end, PLND_TYPE 1), rebuilt from its documented and observable
// behaviour for the HIL flight controller's `--fc ardupilot`. It does not use
// perch's firmware library: it is the baseline that library is compared with.
//
// What it does, as ArduCopter does:
//   - Each LANDING_TARGET is fused at its ARRIVAL time minus PLND_LAG
//     (time_usec is ignored): the filter runs PLND_LAG behind the vehicle on
//     a history of navigation samples, and its output is carried forward to
//     now with the vehicle's own motion since then.
//   - The target is the vector x, y, z from the camera in MAV_FRAME_BODY_FRD
//     (position_valid = 1), or the line of sight (−tan angle_y, tan angle_x, 1)
//     scaled to `distance` (or, without a distance, to the height above home).
//     PLND_YAW_ALIGN rotates the sensor about body z; q is ignored (no yaw
//     alignment). Rotated to NED with the attitude PLND_LAG ago, plus the
//     camera's lever arm PLND_CAM_POS_* (body, m): the target relative to
//     the centre of gravity.
//   - Output (what LAND steers to): the target position minus the camera's
//     horizontal lever arm (the lens, not the CG, lands on the target) plus
//     PLND_LAND_OFS_X/Y (cm, body forward/right, rotated by the current
//     attitude): "the camera lands that far forward/right of the target".
//   - Estimator PLND_EST_TYPE: 0 raw sensor (the last measurement, moved by
//     the vehicle's motion; relative velocity = −vehicle velocity), 1 Kalman
//     filter (default): per horizontal axis, state [relative position,
//     relative velocity], predicted with the vehicle's velocity change,
//     process noise PLND_ACC_P_NSE (m/s²) on it, measurement noise
//     σ = 2 cm + 1 % of the distance · (1 + body rate in rad/s); an
//     observation with NIS > 3 on either axis is rejected unless the last
//     three were (then it is fused: the old estimate was wrong).
//   - Acquisition: the first observation starts the estimator; it counts as
//     acquired once observations kept coming, none more than 0.5 s apart, for
//     2 s (a longer gap fails the initialisation: "PrecLand: Init Failed"
//     while landing). An acquired target is lost when no observation came for
//     `lost_timeout_s` (1 s).
//   - LAND while acquired: the position controller steers to the output with
//     the target's velocity (≈ 0) as feed-forward, LAND's normal descent
//     schedule (LAND_SPEED below LAND_ALT_LOW). LAND entered without a
//     target: "PrecLand: Init Failed"-equivalent STATUSTEXT and a normal
//     landing over the entry position; a target acquired later in the
//     descent is still used (ArduCopter decides every loop).
//
// Not modelled: the retry state machine of ArduCopter 4.2+ (PLND_STRICT,
// PLND_RET_MAX, PLND_TIMEOUT, PLND_RET_BEHAVE, PLND_ALT_MIN/MAX): a target
// lost during LAND continues a normal landing over the entry position (as
// PLND_STRICT 0); PLND_XY_DIST_MAX; the rangefinder-based slow-down in the
// last 2 m; moving targets (PLND_OPTIONS); PLND_ORIENT other than down.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perch/fc/flight_controller.hpp"
#include "perch/fc/mavlink_endpoint.hpp"
#include "perch/fc/params.hpp"

namespace perch::fc {

/// PLND_EST_TYPE.
enum class AcEstimatorType : uint8_t { raw_sensor = 0, kalman_filter = 1 };

struct AcPrecLandParams {
  bool enabled = true;  // PLND_ENABLED
  // PLND_TYPE: only 1 (MAVLink) is modelled; any other type has no MAVLink
  // back end, so LANDING_TARGETs go unused (as on ArduCopter).
  int type = 1;
  int orient = 25;  // PLND_ORIENT: only 25 (down) is modelled; kept for PARAM_VALUE
  AcEstimatorType est_type = AcEstimatorType::kalman_filter;  // PLND_EST_TYPE
  double lag_s = 0.02;                                        // PLND_LAG
  Eigen::Vector3d cam_pos_body_m = Eigen::Vector3d::Zero();   // PLND_CAM_POS_X/Y/Z
  Eigen::Vector2d land_ofs_body_m = Eigen::Vector2d::Zero();  // PLND_LAND_OFS_X/Y (cm)
  double acc_noise_mps2 = 2.5;                                // PLND_ACC_P_NSE
  double yaw_align_rad = 0.0;                                 // PLND_YAW_ALIGN (cdeg)
  // Timing of acquisition and loss (s).
  double init_time_s = 2.0;     // updates for this long to count as acquired
  double init_max_gap_s = 0.5;  // a longer gap while initialising fails it
  double lost_timeout_s = 1.0;  // no update for this long: lost
};

/// Where the target stands in its acquisition.
enum class AcTargetState : uint8_t { none, initialising, acquired };
std::string_view to_string(AcTargetState s);

struct AcPrecLandCounters {
  uint64_t received = 0;       // LANDING_TARGET messages handed in
  uint64_t fused = 0;          // used by the estimator
  uint64_t outliers = 0;       // rejected by the NIS gate
  uint64_t bad_frame = 0;      // not MAV_FRAME_BODY_FRD
  uint64_t bad_value = 0;      // not finite, or no usable distance
  uint32_t init_failures = 0;  // a gap > init_max_gap_s while initialising
  uint32_t acquisitions = 0;
  uint32_t losses = 0;       // acquired, then no update for lost_timeout_s
  uint32_t blind_lands = 0;  // LAND entered without an acquired target (lands where it is)
};

/// The target as estimated now (PLND_LAG carried forward), relative to the
/// vehicle's centre of gravity, NED horizontal.
struct AcEstimate {
  AcTargetState state = AcTargetState::none;
  Eigen::Vector2d pos_rel_ne_m = Eigen::Vector2d::Zero();    // target − CG
  Eigen::Vector2d vel_rel_ne_mps = Eigen::Vector2d::Zero();  // target − vehicle
  /// What LAND steers the CG to (lens over target, land offset applied).
  Eigen::Vector2d land_pos_ne_m = Eigen::Vector2d::Zero();
  bool acquired() const { return state == AcTargetState::acquired; }
};

/// The per-axis Kalman filter of PLND_EST_TYPE 1 (two states, one axis).
struct AcAxisFilter {
  double pos_m = 0, vel_mps = 0;     // relative position and velocity
  double p00 = 0, p01 = 0, p11 = 0;  // covariance
  void init(double pos, double pos_var, double vel, double vel_var);
  /// Vehicle velocity change dv over dt; accelerometer noise sigma_a.
  void predict(double dt_s, double dv_mps, double sigma_a_mps2);
  /// Normalised innovation squared of a position measurement.
  double nis(double meas_m, double var_m2) const;
  void fuse(double meas_m, double var_m2);
};

class AcPrecLand {
 public:
  explicit AcPrecLand(const AcPrecLandParams& p = {}) : p_(p) {}

  /// Call after fc.update() each tick with the targets received since the
  /// previous call (their arrival times). Sets or clears the controller's
  /// land setpoint for its next tick and reports events as STATUSTEXT.
  const AcEstimate& step(FlightController& fc, const std::vector<ReceivedLandingTarget>& targets);
  /// The same without a controller (tests): nav sample and targets in;
  /// `in_land` says whether LAND is running (for the events); the height
  /// scales an angles-only target without a distance (no rangefinder).
  const AcEstimate& update(const FcInput& nav, const std::vector<ReceivedLandingTarget>& targets,
                           bool in_land, double height_above_home_m = 0.0);

  const AcEstimate& estimate() const { return est_; }
  const AcPrecLandCounters& counters() const { return n_; }
  const AcPrecLandParams& params() const { return p_; }
  AcPrecLandParams& params() { return p_; }
  /// The land setpoint while acquired (pos = land_pos, vel = target velocity).
  std::optional<LandSetpoint> land_setpoint(const FcInput& nav) const;
  /// Events ("PrecLand: Init Failed", "PrecLand: Target Acquired", ...).
  std::vector<std::string> take_events();

  /// PLND_ENABLED, PLND_TYPE, PLND_EST_TYPE, PLND_LAG, PLND_CAM_POS_X/Y/Z,
  /// PLND_LAND_OFS_X/Y, PLND_ACC_P_NSE, PLND_YAW_ALIGN, PLND_ORIENT in
  /// ArduPilot's units (what the companion's PLND_* check reads).
  ParamSource param_source();

 private:
  struct NavRecord {
    uint64_t time_us;
    Eigen::Quaterniond q_ned_body;
    Eigen::Vector3d vel_ned_mps, pos_ned_m;
    double height_m;  // above home (no rangefinder): the LOS distance fallback
    double rate_radps;
  };
  /// The target relative to the CG in NED from one message, with the
  /// attitude of `at`; nullopt (counted) when unusable.
  std::optional<Eigen::Vector3d> measure(const mav::LandingTarget& m, const NavRecord& at);
  void advance_delayed(const NavRecord& d);
  void fuse(const Eigen::Vector3d& rel_ned_m, const NavRecord& at);
  void start(const Eigen::Vector3d& rel_ned_m, const NavRecord& at, uint64_t now_us);
  void drop();
  void compute_output(const NavRecord& now);

  AcPrecLandParams p_;
  AcEstimate est_;
  AcPrecLandCounters n_;
  std::deque<NavRecord> history_;
  std::optional<NavRecord> delayed_;  // the filter's time horizon
  AcAxisFilter kf_[2];
  int outlier_run_ = 0;
  uint64_t first_update_us_ = 0, last_update_us_ = 0;
  bool in_land_ = false;
  std::vector<std::string> events_;
};

}  // namespace perch::fc
