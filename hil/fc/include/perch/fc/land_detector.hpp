// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Land detector (ArduCopter land_detector.cpp form): the vehicle is landed
// when, continuously for LAND_DETECTOR_TRIGGER_SEC, the collective is at its
// lower limit (the controller wants less thrust than it may give), the
// low-passed (1 Hz) acceleration magnitude is under 1 m/s², the body rates
// are under 20 °/s and the descent rate under 1 m/s. "Maybe landed" fires
// after a fifth of that time (used to relax the attitude controller).
#include <cstdint>

#include <Eigen/Core>

namespace perch::fc {

struct LandDetectorParams {
  double trigger_s = 1.0;
  double accel_max_mps2 = 1.0;
  double rate_max_radps = 0.349;  // 20 °/s
  double descent_max_mps = 1.0;
  double accel_filter_hz = 1.0;
};

class LandDetector {
 public:
  explicit LandDetector(const LandDetectorParams& p) : p_(p) {}

  /// `throttle_at_lower_limit`: the z controller's demand is at or below the
  /// mixer's floor. Returns landed().
  bool update(bool throttle_at_lower_limit, const Eigen::Vector3d& accel_ned_mps2,
              const Eigen::Vector3d& rate_body_radps, double vel_down_mps, double dt_s);
  bool landed() const { return landed_; }
  bool maybe_landed() const { return maybe_; }
  /// Force the state (boot on the ground; takeoff).
  void set_landed(bool landed);

 private:
  LandDetectorParams p_;
  Eigen::Vector3d accel_f_ = Eigen::Vector3d::Zero();
  double timer_s_ = 0;
  bool landed_ = true, maybe_ = true;
};

}  // namespace perch::fc
