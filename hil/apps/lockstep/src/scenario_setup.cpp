// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/scenario_setup.hpp"

#include <cmath>

#include "perch/fc/tuning.hpp"
#include "perch/sim/presets.hpp"
#include "perch/sim/rng.hpp"

namespace perch::hil {
namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr uint64_t kStartStream = 100;
}  // namespace

uint64_t run_seed(const Scenario& s, uint32_t run) {
  return s.seed * 1000003ULL + run;
}

sim::Terrain terrain(const Scenario& s) {
  sim::Terrain t;
  if (s.pad.structure) {
    const Structure& st = *s.pad.structure;
    sim::TerrainBox b;
    b.center_ne_m = {s.pad.pos_ned_m[0], s.pad.pos_ned_m[1]};
    b.yaw_rad = st.yaw_deg * kDeg;
    b.length_m = st.length_m;
    b.width_m = st.width_m;
    b.top_down_m = -st.top_height_m;
    t.boxes.push_back(b);
  }
  return t;
}

Eigen::Vector3d start_ned_m(const Scenario& s, uint32_t run) {
  Eigen::Vector3d p(s.start.pos_ned_m[0], s.start.pos_ned_m[1], s.start.pos_ned_m[2]);
  if (s.start.scatter_m > 0) {
    sim::Rng rng(run_seed(s, run), kStartStream);
    const double r = s.start.scatter_m * std::sqrt(rng.uniform());
    const double a = 2 * M_PI * rng.uniform();
    p.x() += r * std::cos(a);
    p.y() += r * std::sin(a);
  }
  return p;
}

sim::SimConfig sim_config(const Scenario& s, uint32_t run) {
  sim::SimConfig c;
  c.airframe = s.vehicle == VehicleKind::x8 ? sim::preset_x8() : sim::preset_qav210();
  c.terrain = terrain(s);
  c.wind.mean_mps = s.wind.mean_mps;
  c.wind.gust_mps = s.wind.gust_mps;
  c.wind.direction_deg = s.wind.direction_deg;
  c.wind.shear_roughness_m = s.wind.shear_roughness_m;
  c.imu.gyro_noise_density_radps_rthz *= s.sensors.imu_noise_scale;
  c.imu.accel_noise_density_mps2_rthz *= s.sensors.imu_noise_scale;
  c.nav.vel_h_sigma_mps = s.sensors.nav_vel_sigma_mps;
  c.nav.vel_v_sigma_mps = s.sensors.nav_vel_sigma_mps;
  c.nav.pos_h_sigma_m = s.sensors.nav_pos_sigma_m;
  c.rangefinder.enabled = s.sensors.rangefinder;
  c.rangefinder.pos_body_m = c.airframe.rangefinder_pos_body_m;
  c.seed = run_seed(s, run);
  const Eigen::Vector3d start = start_ned_m(s, run);
  c.initial =
      sim::Vehicle::resting(c.airframe, c.terrain, start.x(), start.y(), s.start.yaw_deg * kDeg);
  return c;
}

fc::FcParams fc_params(const Scenario& s) {
  return s.vehicle == VehicleKind::x8 ? fc::params_x8() : fc::params_qav210();
}

}  // namespace perch::hil
