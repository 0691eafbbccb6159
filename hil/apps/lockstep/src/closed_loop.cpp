// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/closed_loop.hpp"

namespace perch::hil {

fc::FcInput to_fc_input(const sim::SensorFrame& s,
                        const std::optional<sim::RangeSample>& last_range) {
  fc::FcInput in;
  in.time_us = s.nav.time_us;
  in.q_ned_body = s.nav.q_ned_body;
  in.gyro_body_radps = s.nav.rate_body_radps;
  in.vel_ned_mps = s.nav.vel_ned_mps;
  in.pos_ned_m = s.nav.pos_ned_m;
  in.accel_ned_mps2 = s.nav.accel_ned_mps2;
  in.nav_healthy = s.nav.healthy;
  if (last_range && s.nav.time_us - last_range->time_us <= 200000)
    in.range_m = last_range->distance_m;
  return in;
}

ClosedLoop::ClosedLoop(const sim::SimConfig& sim_cfg, const fc::FcParams& fc_params)
    : sim_(sim_cfg), fc_(fc_params) {
  // The controller boots with one sensor frame so that arming sees a valid
  // navigation solution.
  sim_.step(std::vector<double>(sim_cfg.airframe.rotors.size(), 0.0));
  fc_.update(to_fc_input(sim_.sensors(), std::nullopt));
}

void ClosedLoop::step() {
  if (sim_.sensors().range) range_ = sim_.sensors().range;
  const std::vector<double>& u = fc_.update(to_fc_input(sim_.sensors(), range_));
  sim_.step(u);
}

void ClosedLoop::run_for(double seconds) {
  const uint64_t end = sim_.time_us() + static_cast<uint64_t>(seconds * 1e6);
  while (sim_.time_us() < end)
    step();
}

}  // namespace perch::hil
