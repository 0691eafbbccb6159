// SPDX-License-Identifier: BSD-3-Clause
// Accelerometer + wireless sensing node, like the paper's (Section 4.2).
//
// Signal chain for one node, applied to the true acceleration a(t) [m/s^2] at its position,
// itself computed at the simulation rate f_sim:
//   1. anti-alias filter: Butterworth low-pass (order, cutoff) at f_sim;
//   2. sampling at f_s = 100 Hz on the node's own clock. The node clock reads
//      t_node = t_ref + clock_offset_s, so row n of a record (reference time n / f_s) holds the
//      value at reference time n / f_s - clock_offset_s, interpolated between simulation steps
//      by the cubic through the 4 nearest steps (Lagrange; at f_sim = 1 kHz its error is below
//      1e-4 of the amplitude at 43 Hz, where linear interpolation would lose up to 1 %);
//   3. sensor noise: white Gaussian, noise_rms_g [g RMS] per sample (1 mg);
//   4. range: values beyond +/- range_g are clipped (and counted);
//   5. ADC: adc_bits over [-range_g, +range_g), code = round(a / LSB), LSB = 2 range / 2^bits
//      (12 bits over +/- 2 g: LSB = 0.977 mg); the output is code * LSB in m/s^2.
#pragma once

#include <cstdint>
#include <random>

#include "perch/structure/butterworth.hpp"

namespace perch::structure {

inline constexpr double kStandardGravity_mps2 = 9.80665;

struct NodeParams {
  double sample_rate_hz = 100.0;
  double range_g = 2.0;
  double noise_rms_g = 1e-3;
  int adc_bits = 12;
  int anti_alias_order = 4;
  double anti_alias_cutoff_hz = 45.0;
};

/// Applies steps 3-5 to one sample. clipped is set when the range was exceeded.
double digitise_mps2(double acc_mps2, const NodeParams& params, std::mt19937_64& rng,
                     bool* clipped);

/// Steps 1-2: filters the simulation-rate signal and emits node samples.
class NodeSampler {
 public:
  NodeSampler(const NodeParams& params, double sim_rate_hz, double clock_offset_s);

  /// Feeds the true acceleration at simulation time t_s (uniform steps).
  void push(double t_s, double acc_mps2);
  /// True when a sample at reference time n / f_s became available with the last push.
  bool has_sample() const { return ready_; }
  double sample_mps2() const { return sample_; }
  int64_t sample_index() const { return next_index_ - 1; }

 private:
  NodeParams params_;
  ButterworthLowPass filter_;
  double clock_offset_s_;
  double t_s_[4] = {0.0, 0.0, 0.0, 0.0};  // last four steps, oldest first
  double value_[4] = {0.0, 0.0, 0.0, 0.0};
  int filled_ = 0;
  int64_t next_index_ = 0;
  bool ready_ = false;
  double sample_ = 0.0;
};

}  // namespace perch::structure
