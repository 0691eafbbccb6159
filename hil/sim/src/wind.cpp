// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/wind.hpp"

#include <algorithm>
#include <cmath>

namespace perch::sim {
namespace {

constexpr double kFt = 0.3048;

struct Scales {
  double l_u_m, l_w_m, sigma_u, sigma_w;
};

double clamp_ft(double agl_m) {
  return std::clamp(agl_m / kFt, 10.0, 1000.0);
}

Scales scales(double sigma_u, double agl_m) {
  const double h_ft = clamp_ft(agl_m);
  const double k = 0.177 + 0.000823 * h_ft;
  Scales s;
  s.l_w_m = h_ft * kFt;
  s.l_u_m = dryden_length_u_m(agl_m);
  s.sigma_u = sigma_u;
  s.sigma_w = s.sigma_u * std::pow(k, 0.4);
  return s;
}

// Exact OU step for y' = (x − y)/T driven to variance... see header.
double ou(double y, double a, double sigma_stationary, double z) {
  return a * y + sigma_stationary * std::sqrt(1 - a * a) * z;
}

}  // namespace

double dryden_length_u_m(double agl_m) {
  const double h_ft = clamp_ft(agl_m);
  return h_ft / std::pow(0.177 + 0.000823 * h_ft, 1.2) * kFt;
}

GustConversion gust_to_sigma(const WindConfig& cfg) {
  GustConversion g;
  const double excess = std::max(0.0, cfg.gust_mps - cfg.mean_mps);
  const double t_u = dryden_length_u_m(cfg.ref_height_m) / std::max(1.0, cfg.mean_mps);
  const double tau = cfg.gust_duration_s;
  const double x = tau / t_u;
  // Per unit σ_u² (both ratios are independent of σ_u).
  g.averaging_ratio = tau > 0 ? 2 / (x * x) * (x - 1 + std::exp(-x)) : 1.0;
  const double var_rate = tau > 0 ? 2 * (1 - std::exp(-x)) / (tau * tau) : 2 / (t_u * t_u);
  g.upcrossing_hz = std::sqrt(var_rate / g.averaging_ratio) / (2 * M_PI);
  const double a = std::sqrt(2 * std::log(std::max(g.upcrossing_hz * cfg.record_s, 1.0 + 1e-9)));
  g.peak_factor = a + 0.5772 / a;
  g.sigma_u_mps = excess / (g.peak_factor * std::sqrt(g.averaging_ratio));
  return g;
}

Wind::Wind(const WindConfig& cfg, Rng rng)
    : cfg_(cfg), rng_(rng), sigma_u_(gust_to_sigma(cfg).sigma_u_mps) {}

Eigen::Vector3d Wind::sigma_mps(double agl_m) const {
  const Scales s = scales(sigma_u_, agl_m);
  return {s.sigma_u, s.sigma_u, s.sigma_w};
}

Eigen::Vector3d Wind::step(double dt_s, double agl_m) {
  const Scales sc = scales(sigma_u_, agl_m);
  const double v_adv = std::max(1.0, cfg_.mean_mps);
  if (!started_) {
    // Start from the stationary distribution so that a run has no warm-up.
    u_ = sc.sigma_u * rng_.normal();
    v1_ = sc.sigma_u * rng_.normal();
    v2_ = v1_;
    w1_ = sc.sigma_w * rng_.normal();
    w2_ = w1_;
    started_ = true;
  }
  // Along-wind: OU with T = L_u/V and stationary σ_u.
  const double a_u = std::exp(-dt_s * v_adv / sc.l_u_m);
  u_ = ou(u_, a_u, sc.sigma_u, rng_.normal());
  // Cross and vertical: second-order shape. The first stage is an OU process
  // of stationary variance S0/(2T); the second stage filters it exactly under a
  // zero-order hold. With S0 = σ² T (so the output variance is σ²), the first
  // stage has stationary σ1 = σ/√2.
  auto second_order = [&](double& y1, double& y2, double sigma, double l_m) {
    const double a = std::exp(-dt_s * v_adv / l_m);
    const double y1_prev = y1;
    y1 = ou(y1, a, sigma / std::sqrt(2.0), rng_.normal());
    y2 = a * y2 + (1 - a) * 0.5 * (y1 + y1_prev);
    return std::sqrt(3.0) * y1 + (1 - std::sqrt(3.0)) * y2;
  };
  const double v = second_order(v1_, v2_, sc.sigma_u, sc.l_u_m);
  const double w = second_order(w1_, w2_, sc.sigma_w, sc.l_w_m);

  double mean = cfg_.mean_mps;
  if (cfg_.shear_roughness_m > 0) {
    const double z0 = cfg_.shear_roughness_m;
    const double h = std::max(agl_m, 2 * z0);
    mean *= std::log(h / z0) / std::log(cfg_.ref_height_m / z0);
  }
  // Direction the wind blows toward, in NED.
  const double to = (cfg_.direction_deg + 180.0) * M_PI / 180.0;
  const Eigen::Vector3d along(std::cos(to), std::sin(to), 0);
  const Eigen::Vector3d cross(-std::sin(to), std::cos(to), 0);
  // w is positive up in the Dryden convention; NED down is −w.
  current_ = (mean + u_) * along + v * cross + Eigen::Vector3d(0, 0, -w);
  return current_;
}

}  // namespace perch::sim
