// SPDX-License-Identifier: BSD-3-Clause
#include "perch/structure/beam_sim.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "perch/structure/butterworth.hpp"
#include "perch/structure/modal_oscillator.hpp"

namespace perch::structure {

SetupRecord simulate_setup(int setup, const BeamModes& modes,
                           const std::vector<SensorPlacement>& sensors, const NodeParams& node,
                           const Excitation& excitation, const SimParams& sim, uint64_t seed) {
  double max_offset_s = 0.0;
  for (const SensorPlacement& s : sensors)
    max_offset_s = std::max(max_offset_s, std::abs(s.clock_offset_s));
  if (sim.warmup_s <= max_offset_s + 1.0 / sim.sim_rate_hz) {
    throw std::invalid_argument("simulate_setup: warm-up must exceed the clock offsets");
  }
  if (sim.sim_rate_hz < 2.0 * node.sample_rate_hz) {
    throw std::invalid_argument("simulate_setup: simulation rate below twice the sample rate");
  }
  const double h = 1.0 / sim.sim_rate_hz;
  const int n_modes = modes.count();
  const auto n_basis = static_cast<Eigen::Index>(n_modes);

  std::vector<ModalOscillator> osc;
  for (int i = 0; i < n_modes; ++i)
    osc.emplace_back(modes.omega_radps(i), sim.damping_ratio, h);

  // psi_i at each sensor's true position.
  Eigen::MatrixXd psi_sensor(static_cast<Eigen::Index>(sensors.size()), n_basis);
  for (size_t s = 0; s < sensors.size(); ++s) {
    for (int i = 0; i < n_modes; ++i) {
      psi_sensor(static_cast<Eigen::Index>(s), i) = modes.shape(i, sensors[s].true_pos_m);
    }
  }

  std::mt19937_64 rng_load(seed);
  std::mt19937_64 rng_noise(seed ^ 0x9E3779B97F4A7C15ULL);
  std::normal_distribution<double> white(
      0.0, std::sqrt(excitation.ambient_psd_n2phz * sim.sim_rate_hz / 2.0));
  std::vector<ButterworthLowPass> band;
  for (int k = 0; k < n_modes; ++k)
    band.emplace_back(4, excitation.ambient_band_hz, sim.sim_rate_hz);

  std::vector<NodeSampler> samplers;
  for (const SensorPlacement& s : sensors)
    samplers.emplace_back(node, sim.sim_rate_hz, s.clock_offset_s);

  const Eigen::MatrixXd tt = modes.ritz_vectors().transpose();
  Eigen::VectorXd hammer_modal(n_basis);
  for (int i = 0; i < n_modes; ++i)
    hammer_modal(i) = modes.shape(i, excitation.hammer_pos_m) * excitation.hammer_impulse_ns;

  SetupRecord rec;
  rec.setup = setup;
  rec.sample_rate_hz = node.sample_rate_hz;
  rec.sensors = sensors;
  rec.acc_mps2.assign(sensors.size(), {});
  const auto n_samples = static_cast<size_t>(std::llround(sim.duration_s * node.sample_rate_hz));
  for (auto& ch : rec.acc_mps2)
    ch.reserve(n_samples);

  // Scratch vectors allocated once: the loop below runs ~10^6 times per setup.
  Eigen::VectorXd g(n_basis);
  auto draw_force = [&](Eigen::VectorXd* force) {
    if (!excitation.ambient) {
      force->setZero();
      return;
    }
    for (Eigen::Index k = 0; k < n_basis; ++k) {
      g(k) = band[static_cast<size_t>(k)].filter(white(rng_load));
    }
    force->noalias() = tt * g;
  };

  const auto warm_steps = static_cast<int64_t>(std::ceil(sim.warmup_s * sim.sim_rate_hz));
  const auto hammer_step =
      static_cast<int64_t>(std::llround(excitation.hammer_time_s * sim.sim_rate_hz));
  Eigen::VectorXd u_now(n_basis), u_next(n_basis), acc_modal(n_basis);
  Eigen::VectorXd acc(static_cast<Eigen::Index>(sensors.size()));
  draw_force(&u_now);
  for (int64_t step = -warm_steps;; ++step) {
    const double t_s = static_cast<double>(step) * h;
    if (excitation.hammer && step == hammer_step) {
      for (int i = 0; i < n_modes; ++i)
        osc[static_cast<size_t>(i)].add_impulse(hammer_modal(i));
    }
    for (int i = 0; i < n_modes; ++i)
      acc_modal(i) = osc[static_cast<size_t>(i)].acceleration(u_now(i));
    acc.noalias() = psi_sensor * acc_modal;
    bool done = true;
    for (size_t s = 0; s < sensors.size(); ++s) {
      samplers[s].push(t_s, acc(static_cast<Eigen::Index>(s)));
      if (samplers[s].has_sample() && rec.acc_mps2[s].size() < n_samples) {
        bool clipped = false;
        rec.acc_mps2[s].push_back(
            digitise_mps2(samplers[s].sample_mps2(), node, rng_noise, &clipped));
        if (clipped) ++rec.clipped_samples;
      }
      done = done && rec.acc_mps2[s].size() >= n_samples;
    }
    if (done) break;
    draw_force(&u_next);
    for (int i = 0; i < n_modes; ++i)
      osc[static_cast<size_t>(i)].step(u_now(i), u_next(i));
    u_now.swap(u_next);
  }
  return rec;
}

}  // namespace perch::structure
