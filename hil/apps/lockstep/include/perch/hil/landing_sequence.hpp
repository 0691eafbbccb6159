// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The flight a HIL landing asks of the flight controller, shared by the
// lockstep run (landing_run.cpp) and the real-time pty run (hil/realtime):
//
//   start():  GUIDED, arm, NAV_TAKEOFF to the start height.
//   takeoff → hold: when airborne, GUIDED position hold at the start point
//             (navigation frame) and the start yaw.
//   hold:     once the firmware library has a valid estimate, the hold point
//             follows the pad: vehicle position + estimated offset (as
//             ArduCopter's precision loiter does), so wind does not carry the
//             pad out of the camera's view before LAND. After `hold_s`: LAND.
//   land:     the flight controller lands (precision landing while the
//             library's setpoints are active) and disarms → done.
//
// It also keeps the landing's figures: the horizontal estimate error against
// truth while the estimate is valid in LAND (RMSE), LAND-to-touchdown time,
// and whether the library's setpoints were flying at touchdown. Truth enters
// only through update()'s `truth_pos_ned_m`, for those figures.
#include <cstdint>

#include <Eigen/Core>

#include "perch/fc/flight_controller.hpp"
#include "perch/fw/precland.hpp"

namespace perch::hil {

/// The flight controller's estimate of the pad, relative to the vehicle
/// (NED horizontal, m), from whichever precision landing runs.
struct PadEstimate {
  bool valid = false;
  Eigen::Vector2d pos_rel_ne_m = Eigen::Vector2d::Zero();
};

struct LandingSequenceConfig {
  double takeoff_alt_m = 5.0;  // above the surface under the start
  double start_yaw_rad = 0.0;
  double hold_s = 3.0;
  bool hold_over_pad = true;  // false: hold the start point (the old GUIDED hold)
  Eigen::Vector3d pad_ned_m = Eigen::Vector3d::Zero();  // truth, for the figures
};

class LandingSequence {
 public:
  enum class Phase { idle, takeoff, hold, land, done };
  static const char* to_string(Phase p);

  explicit LandingSequence(const LandingSequenceConfig& cfg) : cfg_(cfg) {}

  /// GUIDED, arm, take off. False if the controller refused a step.
  bool start(fc::FlightController& fc);
  /// Once per tick after fc.update() and the library's step.
  void update(double time_s, fc::FlightController& fc, const fc::FcInput& nav,
              const PadEstimate& est, const Eigen::Vector3d& truth_pos_ned_m,
              const std::optional<uint64_t>& touchdown_time_us);
  /// The same with the firmware library's output.
  void update(double time_s, fc::FlightController& fc, const fc::FcInput& nav,
              const fw::PrecLandOutput& pl, const Eigen::Vector3d& truth_pos_ned_m,
              const std::optional<uint64_t>& touchdown_time_us);

  Phase phase() const { return phase_; }
  bool done() const { return phase_ == Phase::done; }
  double land_start_s() const { return land_t0_s_; }
  /// Time in LAND so far (0 before LAND).
  double time_in_land_s(double now_s) const {
    return phase_ >= Phase::land ? now_s - land_t0_s_ : 0.0;
  }
  double time_to_land_s() const { return time_to_land_s_; }
  bool precision_at_touchdown() const { return precision_; }
  /// NaN when the estimate was never valid in LAND.
  double est_rmse_m() const;
  /// Horizontal distance of the pre-LAND hold point from the pad (truth) at
  /// the switch to LAND.
  double hold_offset_at_land_m() const { return hold_offset_at_land_m_; }

 private:
  LandingSequenceConfig cfg_;
  Phase phase_ = Phase::idle;
  double phase_t0_s_ = 0, land_t0_s_ = 0;
  double hold_z_m_ = 0;
  double est_sq_ = 0;
  uint64_t est_n_ = 0;
  double time_to_land_s_ = 0;
  bool precision_ = false;
  double hold_offset_at_land_m_ = 0;
};

}  // namespace perch::hil
