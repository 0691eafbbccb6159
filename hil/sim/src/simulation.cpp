// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/simulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace perch::sim {

std::string validate(const SimConfig& c) {
  std::ostringstream e;
  if (!(c.airframe.mass.mass_kg > 0)) e << "airframe.mass_kg must be > 0; ";
  if (c.airframe.rotors.empty()) e << "airframe.rotors is empty; ";
  if (!(c.imu.rate_hz > 0)) e << "imu.rate_hz must be > 0; ";
  if (c.physics_dt_us == 0) e << "physics_dt_us must be > 0; ";
  const double period = 1e6 / c.imu.rate_hz;
  if (c.imu.rate_hz > 0 && c.physics_dt_us > 0) {
    if (std::abs(period - std::round(period)) > 1e-9 ||
        static_cast<uint64_t>(std::round(period)) % c.physics_dt_us != 0) {
      e << "imu period " << period << " us is not a multiple of physics_dt_us " << c.physics_dt_us
        << "; ";
    }
  }
  if (c.wind.mean_mps < 0) e << "wind.mean_mps " << c.wind.mean_mps << " is negative; ";
  if (c.wind.gust_mps < c.wind.mean_mps)
    e << "wind.gust_mps " << c.wind.gust_mps << " is below wind.mean_mps; ";
  return e.str();
}

Simulation::Simulation(const SimConfig& cfg)
    : cfg_(cfg),
      vehicle_(cfg.airframe, cfg.terrain, cfg.initial),
      wind_(cfg.wind, make_rng(cfg.seed, Stream::wind)),
      imu_(cfg.imu, make_rng(cfg.seed, Stream::imu)),
      nav_(cfg.nav, make_rng(cfg.seed, Stream::nav)),
      rangefinder_(cfg.rangefinder, make_rng(cfg.seed, Stream::rangefinder)),
      battery_(cfg.airframe.battery),
      sensor_period_us_(0) {
  const std::string err = validate(cfg);
  if (!err.empty()) throw std::invalid_argument("SimConfig: " + err);
  sensor_period_us_ = static_cast<uint32_t>(std::lround(1e6 / cfg.imu.rate_hz));
  truth_.body = vehicle_.state();
  airborne_ = false;
}

const SensorFrame& Simulation::step(const std::vector<double>& motor_command) {
  const uint32_t n = sensor_period_us_ / cfg_.physics_dt_us;
  const double h = cfg_.physics_dt_us * 1e-6;
  Eigen::Vector3d rate_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero();
  for (uint32_t i = 0; i < n; ++i) {
    const Eigen::Vector3d wind = wind_.step(h, vehicle_.cg_agl_m());
    vehicle_.step(h, motor_command, wind);
    time_us_ += cfg_.physics_dt_us;
    rate_sum += vehicle_.state().rate_body_radps;
    force_sum += vehicle_.specific_force_body_mps2();

    const int feet = vehicle_.feet_in_contact();
    if (feet == 0) {
      if (!airborne_ && time_us_ - airborne_since_us_ >= 200000) airborne_ = true;
    } else {
      airborne_since_us_ = time_us_;
      if (airborne_) {
        airborne_ = false;
        truth_.touchdown_time_us = time_us_;
        truth_.touchdown_pos_ned_m = vehicle_.state().pos_ned_m;
      }
    }
  }
  const double dt = sensor_period_us_ * 1e-6;
  const bool spinning = vehicle_.rotors().total_thrust_n() > 0.05 * cfg_.airframe.mass.mass_kg;
  sensors_.imu = imu_.sample(time_us_, dt, rate_sum / n, force_sum / n, spinning);
  sensors_.nav = nav_.update(time_us_, dt, vehicle_.state(), sensors_.imu, imu_.gyro_bias_radps());
  std::vector<double> thrust(vehicle_.rotors().size());
  for (size_t i = 0; i < thrust.size(); ++i)
    thrust[i] = vehicle_.rotors().thrust_n(i);
  sensors_.battery = battery_.step(dt, thrust);
  sensors_.range = rangefinder_.update(time_us_, vehicle_.state(), vehicle_.terrain());

  truth_.time_us = time_us_;
  truth_.body = vehicle_.state();
  truth_.specific_force_body_mps2 = vehicle_.specific_force_body_mps2();
  truth_.wind_ned_mps = wind_.current_ned_mps();
  truth_.feet_in_contact = vehicle_.feet_in_contact();
  return sensors_;
}

}  // namespace perch::sim
