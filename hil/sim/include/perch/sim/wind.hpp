// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Wind: mean wind plus Dryden turbulence, low-altitude model.
//
// Mean: `mean_mps` blowing from `direction_deg` (meteorological convention,
// 0 = from the north, 90 = from the east), optionally with the logarithmic
// shear profile W(h) = W_ref ln(h / z0) / ln(h_ref / z0) (off when
// `shear_roughness_m` = 0).
//
// Turbulence (MIL-HDBK-1797 / MIL-F-8785C low-altitude Dryden, h < 1000 ft,
// evaluated in feet then converted): along-wind u, cross-wind v, vertical w,
//   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2
//   σ_u = σ_v,  σ_w = σ_u · (0.177 + 0.000823 h)^0.4
//   H_u(s) = σ_u sqrt(2 L_u / (π V)) / (1 + (L_u/V) s)
//   H_v(s) = σ_v sqrt(L_v / (π V)) (1 + √3 (L_v/V) s) / (1 + (L_v/V) s)²   (w alike)
// with V the mean wind speed (frozen turbulence advected past a hovering
// vehicle; V ≥ 1 m/s) and h clamped to [10 ft, 1000 ft].
//
// Intensity from a reported gust. A weather report's gust is the highest
// τ = 3 s running mean in a T = 600 s record (WMO-No. 8, the "Guide to
// Instruments and Methods of Observation"). With the peak-factor convention
// of wind engineering (Davenport 1964, the expected largest value of a
// stationary Gaussian process):
//   U_gust = U + g σ_τ,   g = √(2 ln νT) + 0.5772 / √(2 ln νT)
// where σ_τ is the standard deviation of the τ-s running mean of the
// along-wind speed and ν its mean zero up-crossing rate. For the first-order
// along-wind process above, with T_u = L_u/V evaluated at the reference
// height (20 ft, where W20 is specified),
//   σ_τ² = r σ_u²,  r = 2 (T_u/τ)² (τ/T_u − 1 + e^(−τ/T_u))
//   ν = (1/2π) √(var ẏ / var y),  var ẏ = 2 σ_u² (1 − e^(−τ/T_u)) / τ²
// so σ_u = (U_gust − U) / (g √r). The paper's conditions (U = 5.4 m/s, gusts
// to 6.7 m/s) give g ≈ 2.8, r ≈ 0.88 and σ_u ≈ 0.50 m/s.
//
// The first-order filter is discretised exactly (Ornstein–Uhlenbeck); the
// second-order one as two cascaded exact first-order stages y1, y2 with output
// √3 y1 + (1 − √3) y2, which equals the transfer function above. Driving
// noise is scaled so that each component has variance σ² in steady state
// (for the second-order shape, var = S0 / T with S0 the two-sided PSD of the
// driving white noise and T = L/V).
#include <Eigen/Core>

#include "perch/sim/rng.hpp"

namespace perch::sim {

struct WindConfig {
  double mean_mps = 0.0;
  double gust_mps = 0.0;  // reported gust (peak τ-s mean in a T-s record); ≥ mean_mps
  double direction_deg = 0.0;
  double ref_height_m = 6.096;     // 20 ft, the reference height of W20
  double shear_roughness_m = 0.0;  // z0; 0 disables the shear profile
  double gust_duration_s = 3.0;    // τ, WMO gust averaging time
  double record_s = 600.0;         // T, the report's averaging period
};

/// The gust-to-turbulence conversion of the header, at the reference height.
struct GustConversion {
  double peak_factor = 0;      // g
  double averaging_ratio = 1;  // r = σ_τ² / σ_u²
  double upcrossing_hz = 0;    // ν
  double sigma_u_mps = 0;      // σ_u
};
GustConversion gust_to_sigma(const WindConfig& cfg);
/// Along-wind integral length (m) of the low-altitude Dryden model at `agl_m`.
double dryden_length_u_m(double agl_m);

class Wind {
 public:
  Wind(const WindConfig& cfg, Rng rng);

  /// Advances the turbulence by dt at height `agl_m` above ground and
  /// returns the air velocity (NED, m/s) at the vehicle.
  Eigen::Vector3d step(double dt_s, double agl_m);
  Eigen::Vector3d current_ned_mps() const { return current_; }
  /// Turbulence intensities (along, cross, vertical) at `agl_m`.
  Eigen::Vector3d sigma_mps(double agl_m) const;
  const WindConfig& config() const { return cfg_; }

 private:
  WindConfig cfg_;
  Rng rng_;
  double sigma_u_;
  double u_ = 0;            // along-wind, first order
  double v1_ = 0, v2_ = 0;  // cross-wind, two stages
  double w1_ = 0, w2_ = 0;  // vertical, two stages
  Eigen::Vector3d current_ = Eigen::Vector3d::Zero();
  bool started_ = false;
};

}  // namespace perch::sim
