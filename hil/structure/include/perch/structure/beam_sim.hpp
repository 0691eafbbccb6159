// SPDX-License-Identifier: BSD-3-Clause
// One measurement setup on the beam: excitation -> modal response -> sensor nodes -> record.
//
// Excitation (either or both):
//  - ambient: a load field q(x, t) white in space and band-limited white in time. Its
//    projections g_k = integral phi_k q dx on the sine basis are independent, each with the
//    one-sided PSD ambient_psd_n2phz [N^2/Hz] below ambient_band_hz (Butterworth, order 4).
//    Modal forces are f = T^T g (T: Ritz vectors), so with no added mass the modes are driven
//    by uncorrelated forces of equal intensity, the textbook FDD assumption. The white
//    sequence is drawn at f_sim with variance G f_sim / 2 and held linearly between steps.
//  - hammer: an impulse J [N s] at x_h at time t_h: eta_i' += psi_i(x_h) J.
// Modal damping ratio zeta for every mode. The simulation runs at f_sim (default 1 kHz) from
// -warmup_s (so that the ambient response is stationary at t = 0) to duration_s, and each
// sensor's true acceleration a(x_s, t) = sum_i psi_i(x_s) eta_i''(t) feeds its node model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perch/structure/beam.hpp"
#include "perch/structure/sensor_node.hpp"

namespace perch::structure {

struct SensorPlacement {
  std::string name;             // column name stem, e.g. "s1"
  int location = 0;             // pad / location id (1-based)
  double nominal_pos_m = 0.0;   // where the pad is, what the base station believes
  double true_pos_m = 0.0;      // where the sensor actually landed
  double clock_offset_s = 0.0;  // node clock minus reference clock
};

struct Excitation {
  bool ambient = true;
  double ambient_psd_n2phz = 1e-3;
  double ambient_band_hz = 60.0;
  bool hammer = false;
  double hammer_impulse_ns = 5.0;
  double hammer_pos_m = 0.6;
  double hammer_time_s = 1.0;
};

struct SimParams {
  double duration_s = 600.0;
  double sim_rate_hz = 1000.0;
  double warmup_s = 20.0;
  double damping_ratio = 0.02;
};

struct SetupRecord {
  int setup = 1;
  double sample_rate_hz = 100.0;
  std::vector<SensorPlacement> sensors;
  std::vector<std::vector<double>> acc_mps2;  // [sensor][sample]
  int64_t clipped_samples = 0;
};

/// Simulates one setup. modes must already include any added masses.
SetupRecord simulate_setup(int setup, const BeamModes& modes,
                           const std::vector<SensorPlacement>& sensors, const NodeParams& node,
                           const Excitation& excitation, const SimParams& sim, uint64_t seed);

}  // namespace perch::structure
