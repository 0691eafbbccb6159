// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Optional downward rangefinder (a LiDAR like the LightWare SF11 or TFmini
// class): distance along body +z from its mount to the surface below,
// valid within [min, max] and while the tilt is under `max_tilt_rad`,
// Gaussian noise, updated at `rate_hz`.
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "perch/sim/ground.hpp"
#include "perch/sim/rigid_body.hpp"
#include "perch/sim/rng.hpp"

namespace perch::sim {

struct RangefinderConfig {
  bool enabled = false;
  double rate_hz = 20.0;
  double min_m = 0.2;
  double max_m = 14.0;
  double noise_sigma_m = 0.02;
  double max_tilt_rad = 0.5;
  Eigen::Vector3d pos_body_m = Eigen::Vector3d::Zero();
};

struct RangeSample {
  uint64_t time_us = 0;
  double distance_m = 0;
};

class Rangefinder {
 public:
  Rangefinder(const RangefinderConfig& cfg, Rng rng);
  /// A new sample when one is due and valid, nothing otherwise.
  std::optional<RangeSample> update(uint64_t time_us, const RigidBodyState& truth,
                                    const Terrain& terrain);
  const RangefinderConfig& config() const { return cfg_; }

 private:
  RangefinderConfig cfg_;
  Rng rng_;
  uint64_t next_us_ = 0;
};

}  // namespace perch::sim
