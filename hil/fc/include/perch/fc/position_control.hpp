// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Position control (ArduCopter AC_PosControl form), NED.
//
// Horizontal: position error → sqrt controller (PSC_POSXY_P, WPNAV_ACCEL)
// → velocity target (≤ WPNAV_SPEED) + feed-forward → velocity PID
// (PSC_VELXY_P/I/D) → acceleration target limited by the lean angle
// (g·tan ANGLE_MAX); the flight controller turns it into an attitude.
// Vertical: position error → sqrt controller (PSC_POSZ_P, WPNAV_ACCEL_Z) →
// climb-rate target (≤ WPNAV_SPEED_UP / _DN) → velocity P (PSC_VELZ_P) →
// acceleration target → acceleration PID (PSC_ACCZ_P/I, output in throttle)
// + learnt hover throttle (MOT_THST_HOVER, MOT_HOVER_LEARN).
// ArduCopter works in cm and a throttle range of 1000: its PSC_ACCZ_P 0.5 and
// _I 1.0 are 0.05 and 0.1 here (thrust fraction per m/s²).
#include <optional>

#include <Eigen/Core>

#include "perch/fc/control_math.hpp"

namespace perch::fc {

struct PositionParams {
  double posxy_p = 1.0;
  PidGains velxy{2.0, 1.0, 0.5, 0, 10.0, 5.0, 5.0};
  double speed_xy_mps = 5.0;   // WPNAV_SPEED 500
  double accel_xy_mps2 = 2.5;  // WPNAV_ACCEL 250
  double posz_p = 1.0;
  double velz_p = 5.0;
  PidGains accz{0.05, 0.1, 0.0, 0, 0.8, 20.0, 20.0};
  double speed_up_mps = 2.5;     // WPNAV_SPEED_UP 250
  double speed_dn_mps = 1.5;     // WPNAV_SPEED_DN 150
  double accel_z_mps2 = 2.5;     // PSC_ACC_Z / WPNAV_ACCEL_Z 250
  double lean_max_rad = 0.5236;  // ANGLE_MAX 3000 cd
  double thr_hover = 0.35;       // MOT_THST_HOVER initial
  bool hover_learn = true;       // MOT_HOVER_LEARN
  double hover_learn_tau_s = 2.0;
};

class PositionControl {
 public:
  explicit PositionControl(const PositionParams& p);

  /// Horizontal acceleration target (NE, m/s²). Without a position target
  /// the velocity feed-forward alone is tracked.
  Eigen::Vector2d update_xy(const std::optional<Eigen::Vector2d>& pos_target_ne_m,
                            const Eigen::Vector2d& vel_ff_ne_mps, const Eigen::Vector2d& pos_ne_m,
                            const Eigen::Vector2d& vel_ne_mps, double dt_s,
                            const Eigen::Vector2d& accel_ff_ne_mps2 = Eigen::Vector2d::Zero());
  /// Collective thrust fraction before tilt compensation. `pos_target_down_m`
  /// absent: the climb rate `vel_ff_down_mps` alone is tracked.
  double update_z(const std::optional<double>& pos_target_down_m, double vel_ff_down_mps,
                  double pos_down_m, double vel_down_mps, double accel_down_mps2, double dt_s,
                  bool throttle_lower_limited, bool throttle_upper_limited);
  /// Hover-throttle learning, called in stable flight with the output.
  void learn_hover(double throttle, double vel_down_mps, double dt_s);

  /// Start from the current motion so that entering a mode does not jerk.
  void reset_xy();
  void reset_z(double throttle_now);

  double thr_hover() const { return thr_hover_; }
  void set_thr_hover(double t) { thr_hover_ = t; }
  const Eigen::Vector2d& vel_target_ne_mps() const { return vel_target_ne_; }
  double vel_target_down_mps() const { return vel_target_d_; }
  double accel_target_down_mps2() const { return accel_target_d_; }
  bool xy_accel_limited() const { return xy_limited_; }
  const PositionParams& params() const { return p_; }
  PositionParams& params() { return p_; }
  /// Velocity-loop gains (PSC_VELXY_*) for both axes, integrators kept.
  void set_velxy_gains(const PidGains& g);

 private:
  PositionParams p_;
  Pid vel_n_, vel_e_, acc_z_;
  double thr_hover_;
  Eigen::Vector2d vel_target_ne_ = Eigen::Vector2d::Zero();
  double vel_target_d_ = 0, accel_target_d_ = 0;
  bool xy_limited_ = false;
};

}  // namespace perch::fc
