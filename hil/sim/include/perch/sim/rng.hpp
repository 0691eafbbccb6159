// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Deterministic random numbers for the simulation.
//
// xoshiro256** seeded through splitmix64, and Box–Muller normals. The
// standard library's distributions are implementation-defined, so a campaign
// seeded on one toolchain would not replay on another; these are fully
// specified here. Each consumer (wind, IMU, navigation, rangefinder, ...)
// owns its own stream derived from the campaign seed and a stream id, so
// switching one disturbance on or off never changes the draws of another.
#include <cstdint>

namespace perch::sim {

class Rng {
 public:
  /// A stream for `seed`; different `stream_id`s give independent streams.
  explicit Rng(uint64_t seed, uint64_t stream_id = 0);

  uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform();
  /// Standard normal N(0, 1).
  double normal();
  /// N(mean, sigma^2).
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

 private:
  uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// Stream ids used by the simulation; the harness may use ids >= 100.
enum class Stream : uint64_t {
  wind = 1,
  imu = 2,
  nav = 3,
  rangefinder = 4,
  battery = 5,
};

inline Rng make_rng(uint64_t seed, Stream s) {
  return Rng(seed, static_cast<uint64_t>(s));
}

}  // namespace perch::sim
