// SPDX-License-Identifier: BSD-3-Clause
#include "perch/structure/sensor_node.hpp"

#include <cmath>

namespace perch::structure {

double digitise_mps2(double acc_mps2, const NodeParams& params, std::mt19937_64& rng,
                     bool* clipped) {
  std::normal_distribution<double> noise(0.0, params.noise_rms_g);
  double acc_g = acc_mps2 / kStandardGravity_mps2 + noise(rng);
  *clipped = false;
  const double lsb_g = 2.0 * params.range_g / std::ldexp(1.0, params.adc_bits);
  const double max_code = std::ldexp(1.0, params.adc_bits - 1) - 1.0;
  double code = std::round(acc_g / lsb_g);
  if (code > max_code) {
    code = max_code;
    *clipped = true;
  } else if (code < -max_code - 1.0) {
    code = -max_code - 1.0;
    *clipped = true;
  }
  return code * lsb_g * kStandardGravity_mps2;
}

NodeSampler::NodeSampler(const NodeParams& params, double sim_rate_hz, double clock_offset_s)
    : params_(params),
      filter_(params.anti_alias_order, params.anti_alias_cutoff_hz, sim_rate_hz),
      clock_offset_s_(clock_offset_s) {}

void NodeSampler::push(double t_s, double acc_mps2) {
  for (int i = 0; i < 3; ++i) {
    t_s_[i] = t_s_[i + 1];
    value_[i] = value_[i + 1];
  }
  t_s_[3] = t_s;
  value_[3] = filter_.filter(acc_mps2);
  filled_ = filled_ < 4 ? filled_ + 1 : 4;
  ready_ = false;
  if (filled_ < 4) return;
  // The sample due in the middle interval (t_1, t_2] is interpolated with all four points,
  // one step late. The simulation starts early enough (warm-up > |clock offset|) that no due
  // instant falls before the first full history; one step is shorter than a sample period.
  const double due_s = static_cast<double>(next_index_) / params_.sample_rate_hz - clock_offset_s_;
  if (due_s > t_s_[2]) return;
  double v = 0.0;
  for (int i = 0; i < 4; ++i) {
    double w = 1.0;
    for (int j = 0; j < 4; ++j) {
      if (j != i) w *= (due_s - t_s_[j]) / (t_s_[i] - t_s_[j]);
    }
    v += w * value_[i];
  }
  sample_ = v;
  ready_ = true;
  ++next_index_;
}

}  // namespace perch::structure
