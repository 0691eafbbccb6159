// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/mission_world.hpp"

#include "perch/hil/scenario_setup.hpp"

namespace perch::hil {

std::vector<WorldVehicleSpec> to_world_specs(const std::vector<mission::VehicleMission>& fleet) {
  std::vector<WorldVehicleSpec> specs;
  for (const mission::VehicleMission& v : fleet) {
    WorldVehicleSpec w;
    w.name = v.name;
    w.top_tag_id = v.top_tag_id;
    w.top_tag_side_m = static_cast<double>(v.top_tag_side_m);
    w.top_tag_height_m = static_cast<double>(v.top_tag_height_m);
    w.home_site_ned_m = {v.home_site_ned_m[0], v.home_site_ned_m[1], v.home_site_ned_m[2]};
    specs.push_back(w);
  }
  return specs;
}
namespace {

// Body z of the feet: the plane the vehicle stands on.
double feet_z_body_m(const sim::Airframe& a) {
  double z = 0;
  for (const Eigen::Vector3d& f : a.contact.feet_body_m)
    z = std::max(z, f.z());
  return z;
}

// The vehicle's own noise streams: a mission seed and a vehicle index give
// seeds that no other vehicle or run shares.
std::uint64_t vehicle_seed(std::uint64_t seed, std::size_t index) {
  return seed * 1000003ULL + 7919ULL * (index + 1);
}

}  // namespace

sim::Terrain terrain_in_frame(const WorldStructure& s, const Eigen::Vector3d& origin_site_ned_m) {
  sim::Terrain t;
  t.ground_down_m = -origin_site_ned_m.z();
  sim::TerrainBox b;
  const Eigen::Vector3d centre =
      s.site_from_structure() * Eigen::Vector3d(s.length_m / 2, 0, 0) - origin_site_ned_m;
  b.center_ne_m = centre.head<2>();
  b.yaw_rad = s.yaw_rad;
  b.length_m = s.length_m;
  b.width_m = s.width_m;
  b.top_down_m = centre.z();
  t.boxes.push_back(b);
  return t;
}

WorldVehicle::WorldVehicle(const WorldVehicleSpec& spec, const sim::SimConfig& sim_cfg,
                           const fc::FcParams& fc_params)
    : spec_(spec),
      loop_(sim_cfg, fc_params),
      precland_(spec.fc, sim_cfg.airframe.camera_pos_body_m,
                sim::footprint_depth_m(sim_cfg.airframe.contact)),
      endpoint_(loop_.fc(), params_, [&] {
        fc::EndpointConfig e;
        e.mav_type = sim_cfg.airframe.rotors.size() == 8 ? 14 : 2;
        e.battery_cells = sim_cfg.airframe.battery.cells;
        e.battery_capacity_mah = sim_cfg.airframe.battery.capacity_mah;
        e.perch_version = spec.fc != fc::PrecLandKind::ardupilot;
        if (spec.fc_streams_off) e.stock_companion_port();
        return e;
      }()) {
  params_.add(loop_.fc().param_source());
  params_.add(precland_.param_source());
}

void WorldVehicle::receive(const std::vector<std::uint8_t>& bytes, std::uint64_t now_us) {
  if (!bytes.empty()) endpoint_.receive(bytes.data(), bytes.size(), now_us);
}

void WorldVehicle::step() {
  sim::Simulation& sim = loop_.sim();
  fc::FlightController& fc = loop_.fc();
  if (sim.sensors().range) range_ = sim.sensors().range;
  const std::vector<double> u = fc.update(to_fc_input(sim.sensors(), range_));
  precland_.step(fc, endpoint_.take_landing_targets());
  const sim::BatteryState& b = sim.sensors().battery;
  endpoint_.tick(sim.time_us(), {b.voltage_v, b.current_a, b.consumed_mah, b.remaining});
  sim.step(u);
}

Eigen::Isometry3d WorldVehicle::site_from_body() const {
  const sim::RigidBodyState& s = loop_.sim().truth().body;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = s.q_ned_body.toRotationMatrix();
  t.translation() = s.pos_ned_m + spec_.home_site_ned_m;
  return t;
}

Eigen::Vector3d WorldVehicle::cg_site_ned_m() const {
  return loop_.sim().truth().body.pos_ned_m + spec_.home_site_ned_m;
}

Eigen::Vector3d WorldVehicle::sensor_site_ned_m() const {
  return site_from_body() * Eigen::Vector3d(0, 0, feet_z_body_m(loop_.sim().config().airframe));
}

Eigen::Isometry3d WorldVehicle::site_from_top_tag() const {
  Eigen::Isometry3d t = site_from_body();
  const double z = feet_z_body_m(loop_.sim().config().airframe) - spec_.top_tag_height_m;
  t.translation() += t.linear() * Eigen::Vector3d(0, 0, z);
  return t;
}

bool WorldVehicle::resting() const {
  return !loop_.fc().status().armed && loop_.sim().truth().feet_in_contact >= 3 &&
         loop_.sim().truth().body.vel_ned_mps.norm() < 0.05;
}

MissionWorld::MissionWorld(WorldConfig config, const std::vector<WorldVehicleSpec>& vehicles,
                           std::uint64_t seed)
    : config_(std::move(config)) {
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const WorldVehicleSpec& v = vehicles[i];
    sim::SimConfig c = sim_config(config_.conditions, 0);
    c.terrain = terrain_in_frame(config_.structure, v.home_site_ned_m);
    c.seed = vehicle_seed(seed, i);
    if (config_.navigation.pos_h_sigma_m) c.nav.pos_h_sigma_m = *config_.navigation.pos_h_sigma_m;
    if (config_.navigation.pos_v_sigma_m) c.nav.pos_v_sigma_m = *config_.navigation.pos_v_sigma_m;
    c.initial = sim::Vehicle::resting(c.airframe, c.terrain, 0.0, 0.0, v.yaw_rad);
    vehicles_.push_back(std::make_unique<WorldVehicle>(v, c, fc_params(config_.conditions)));
  }
  for (const WorldPad& p : config_.pads)
    static_scene_.pads.push_back({p.layout, p.site_from_pad(), 0.02});
  static_scene_.ground.seed = seed;
}

void MissionWorld::step() {
  for (auto& v : vehicles_)
    v->step();
}

render::Scene MissionWorld::scene_for(std::size_t i,
                                      const Eigen::Isometry3d& site_from_camera) const {
  render::Scene scene = static_scene_;
  if (!config_.occlusions.empty()) {
    std::vector<render::PadPlacement> shown;
    for (std::size_t k = 0; k < config_.pads.size(); ++k) {
      const WorldPad& p = config_.pads[k];
      bool hidden = false;
      for (const Occlusion& o : config_.occlusions)
        hidden |= o.pad == p.name &&
                  p.pos_site_ned_m.z() - site_from_camera.translation().z() < o.below_height_m;
      if (!hidden) shown.push_back(static_scene_.pads[k]);
    }
    scene.pads = std::move(shown);
  }
  for (std::size_t k = 0; k < vehicles_.size(); ++k) {
    const WorldVehicle& other = *vehicles_[k];
    if (k == i || other.spec().top_tag_id < 0) continue;
    scene.tags.push_back({"tag36h11", other.spec().top_tag_id, other.spec().top_tag_side_m,
                          other.site_from_top_tag()});
  }
  return scene;
}

}  // namespace perch::hil
