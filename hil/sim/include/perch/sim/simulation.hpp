// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The simulated world at a fixed step: vehicle, wind, IMU, navigation
// solution and rangefinder, all seeded from one campaign seed.
//
// Time advances only through step(): one sensor period (the IMU period,
// 2500 µs at 400 Hz) made of equal physics substeps (625 µs by default, so
// RK4 runs at 1.6 kHz). Nothing reads a clock; the same seed and commands
// give the same trajectory bit for bit.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "perch/sim/imu.hpp"
#include "perch/sim/nav.hpp"
#include "perch/sim/rangefinder.hpp"
#include "perch/sim/vehicle.hpp"
#include "perch/sim/wind.hpp"

namespace perch::sim {

struct SimConfig {
  Airframe airframe;
  Terrain terrain;
  WindConfig wind;
  ImuConfig imu;
  NavConfig nav;
  RangefinderConfig rangefinder;
  uint64_t seed = 1;
  uint32_t physics_dt_us = 625;
  RigidBodyState initial;
};

/// Empty when valid, otherwise what is wrong (field and value).
std::string validate(const SimConfig& c);

struct SensorFrame {
  ImuSample imu;
  NavSolution nav;
  std::optional<RangeSample> range;
  BatteryState battery;  // power module
};

/// Ground truth, for the harness only.
struct Truth {
  uint64_t time_us = 0;
  RigidBodyState body;
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d wind_ned_mps = Eigen::Vector3d::Zero();
  int feet_in_contact = 0;
  /// Set at the first foot contact after having been airborne.
  std::optional<uint64_t> touchdown_time_us;
  Eigen::Vector3d touchdown_pos_ned_m = Eigen::Vector3d::Zero();
};

class Simulation {
 public:
  /// `cfg` must satisfy validate(); throws std::invalid_argument otherwise.
  explicit Simulation(const SimConfig& cfg);

  /// Holds `motor_command` for one sensor period and returns the sensors at
  /// its end.
  const SensorFrame& step(const std::vector<double>& motor_command);

  uint64_t time_us() const { return time_us_; }
  uint32_t sensor_period_us() const { return sensor_period_us_; }
  const SensorFrame& sensors() const { return sensors_; }
  const Truth& truth() const { return truth_; }
  const Vehicle& vehicle() const { return vehicle_; }
  const Wind& wind() const { return wind_; }
  const Imu& imu() const { return imu_; }
  const NavFilter& nav() const { return nav_; }
  const SimConfig& config() const { return cfg_; }

 private:
  SimConfig cfg_;
  Vehicle vehicle_;
  Wind wind_;
  Imu imu_;
  NavFilter nav_;
  Rangefinder rangefinder_;
  Battery battery_;
  uint32_t sensor_period_us_;
  uint64_t time_us_ = 0;
  SensorFrame sensors_;
  Truth truth_;
  uint64_t airborne_since_us_ = 0;
  bool airborne_ = false;
};

}  // namespace perch::sim
