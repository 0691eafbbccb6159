// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/rangefinder.hpp"

#include <cmath>

namespace perch::sim {

Rangefinder::Rangefinder(const RangefinderConfig& cfg, Rng rng) : cfg_(cfg), rng_(rng) {}

std::optional<RangeSample> Rangefinder::update(uint64_t time_us, const RigidBodyState& truth,
                                               const Terrain& terrain) {
  if (!cfg_.enabled || time_us < next_us_) return std::nullopt;
  next_us_ = time_us + static_cast<uint64_t>(1e6 / cfg_.rate_hz);
  const Eigen::Matrix3d r = truth.q_ned_body.toRotationMatrix();
  const double cos_tilt = r(2, 2);
  if (cos_tilt < std::cos(cfg_.max_tilt_rad)) return std::nullopt;
  const Eigen::Vector3d p = truth.pos_ned_m + r * cfg_.pos_body_m;
  // The beam's footprint is taken at the vertical under the sensor: terrain
  // steps within the few centimetres the beam is displaced by tilt are ignored.
  const double height = terrain.surface_down_m(p.x(), p.y()) - p.z();
  const double noise = rng_.normal();
  const double d = height / cos_tilt + cfg_.noise_sigma_m * noise;
  if (d < cfg_.min_m || d > cfg_.max_m) return std::nullopt;
  return RangeSample{time_us, d};
}

}  // namespace perch::sim
