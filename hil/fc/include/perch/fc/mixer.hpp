// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Motor mixer in the form of ArduCopter's AP_MotorsMatrix.
//
// Each motor i at arm angle θ_i (from the nose, clockwise) has factors
//   roll_i = cos(θ_i + 90°), pitch_i = cos(θ_i), yaw_i = +1 (CCW) / −1 (CW),
// each set normalised so its largest magnitude is 0.5. The demanded thrust
// fraction of motor i is  t_i = T + r·roll_i + p·pitch_i + y·yaw_i  with
// roll/pitch/yaw demands in [−1, 1] and collective T in [0, 1]. On
// saturation yaw gives way first, then the collective is moved, then roll
// and pitch are scaled down together (attitude has priority over altitude,
// as in ArduCopter). The output stage linearises thrust (inverse of
// MOT_THST_EXPO) and maps it into [MOT_SPIN_MIN, MOT_SPIN_MAX] of the ESC
// range.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace perch::fc {

enum class FrameClass { quad_x, octa_quad_x };

struct MotorFactor {
  double roll, pitch, yaw;
};

/// ArduCopter's motor tables (same order as perch::sim's presets).
std::vector<MotorFactor> frame_factors(FrameClass f);

struct OutputParams {
  double thrust_expo = 0.65;  // MOT_THST_EXPO
  double spin_min = 0.15;     // MOT_SPIN_MIN
  double spin_max = 0.95;     // MOT_SPIN_MAX
  double spin_arm = 0.10;     // MOT_SPIN_ARM
};

struct MixerLimits {
  bool roll_pitch = false;
  bool yaw = false;
  bool throttle_lower = false;
  bool throttle_upper = false;
};

class Mixer {
 public:
  Mixer(FrameClass f, const OutputParams& out);

  size_t motor_count() const { return factors_.size(); }
  /// ESC commands in [0, 1] for the demands; sets limits().
  std::vector<double> mix(double roll, double pitch, double yaw, double throttle,
                          bool throttle_priority = false);
  /// Every motor at MOT_SPIN_ARM (armed on the ground) or stopped.
  std::vector<double> idle(bool armed) const;
  const MixerLimits& limits() const { return limits_; }
  /// ESC command for a thrust fraction (the linearised output stage).
  double thrust_to_actuator(double thrust) const;
  const std::vector<MotorFactor>& factors() const { return factors_; }
  uint64_t saturation_count() const { return saturations_; }

 private:
  std::vector<MotorFactor> factors_;
  OutputParams out_;
  MixerLimits limits_;
  uint64_t saturations_ = 0;
};

}  // namespace perch::fc
