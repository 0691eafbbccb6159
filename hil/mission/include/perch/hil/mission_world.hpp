// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One simulated world with one or more vehicles, each a 6-DoF vehicle
// (perch::sim) with its ArduCopter-like flight controller (perch::fc), its
// precision-landing library host and its MAVLink endpoint, all at 400 Hz in
// lockstep (one tick = one IMU period, 2.5 ms, for every vehicle at once).
//
// Frames. Each vehicle is simulated in its own local NED frame, origin on
// the ground under its home, because that is the frame its flight
// controller reports (LOCAL_POSITION_NED) and the mission file's positions
// are shifted into: p_local = p_site - home_site. Its terrain (the ground and
// the structure) is expressed in that frame. The renderer's world is the
// site frame; a vehicle's pose there is its local truth + home_site.
//
// Truth stays here: the companions only get MAVLink bytes and camera frames.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perch/fc/hosted_precland.hpp"
#include "perch/fc/mavlink_endpoint.hpp"
#include "perch/hil/closed_loop.hpp"
#include "perch/hil/mission_world_config.hpp"
#include "perch/mission/mission_yaml.hpp"
#include "perch/render/renderer.hpp"

namespace perch::hil {

struct WorldVehicleSpec {
  std::string name;
  // The tag on its top (tag36h11), seen by the other vehicles' cameras: id
  // (-1: none), outer side of its black border, and its height above the
  // surface the vehicle stands on; centred over the CG, level with the body.
  int top_tag_id = -1;
  double top_tag_side_m = 0.10;
  double top_tag_height_m = 0.10;
  Eigen::Vector3d home_site_ned_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;  // heading at rest on its home
  // Its FC starts with every telemetry stream off (a stock ArduCopter
  // companion port): the companion must ask.
  bool fc_streams_off = false;
  // Its FC's precision landing: perch's firmware library, or stock
  // ArduCopter's (hosted_precland.hpp; the FC then also identifies as a
  // stock ArduPilot: no "perchhil" in AUTOPILOT_VERSION).
  fc::PrecLandKind fc = fc::PrecLandKind::perch;
};

/// The world's vehicles from the fleet file (mission::load_fleet_file): the
/// one place the fleet's vehicles become simulated ones (name, top tag id,
/// side and height, home in the site frame). Pure.
std::vector<WorldVehicleSpec> to_world_specs(const std::vector<mission::VehicleMission>& fleet);

/// One vehicle: simulation, flight controller, precision-landing host and
/// MAVLink endpoint. Not movable (the endpoint refers to the controller).
class WorldVehicle {
 public:
  WorldVehicle(const WorldVehicleSpec& spec, const sim::SimConfig& sim_cfg,
               const fc::FcParams& fc_params);
  WorldVehicle(const WorldVehicle&) = delete;
  WorldVehicle& operator=(const WorldVehicle&) = delete;

  /// Bytes from the companion, at flight-controller time now.
  void receive(const std::vector<std::uint8_t>& bytes, std::uint64_t now_us);
  /// Controller tick, library step, telemetry, then one sensor period.
  void step();
  /// Telemetry and acks written since the last call.
  std::vector<std::uint8_t> take_output() { return endpoint_.take_output(); }

  const WorldVehicleSpec& spec() const { return spec_; }
  const sim::Simulation& sim() const { return loop_.sim(); }
  const fc::FlightController& fc() const { return loop_.fc(); }
  const fc::HostedPrecLand& precland() const { return precland_; }
  /// The FC's parameter table (its own and the precision landing's PLND_*).
  fc::ParamStore& params() { return params_; }
  const fc::MavlinkEndpoint& endpoint() const { return endpoint_; }
  std::uint64_t time_us() const { return loop_.sim().time_us(); }

  /// Truth in the site frame: body pose (FRD) and CG position.
  Eigen::Isometry3d site_from_body() const;
  Eigen::Vector3d cg_site_ned_m() const;
  /// Where it touches the surface under its CG (the sensor), site frame.
  Eigen::Vector3d sensor_site_ned_m() const;
  Eigen::Isometry3d site_from_top_tag() const;
  /// At rest on its feet, motors stopped.
  bool resting() const;

 private:
  WorldVehicleSpec spec_;
  ClosedLoop loop_;
  fc::ParamStore params_;
  fc::HostedPrecLand precland_;
  fc::MavlinkEndpoint endpoint_;
  std::optional<sim::RangeSample> range_;
};

class MissionWorld {
 public:
  /// `seed` seeds every vehicle's wind, IMU and navigation noise (vehicle i
  /// gets its own stream).
  MissionWorld(WorldConfig config, const std::vector<WorldVehicleSpec>& vehicles,
               std::uint64_t seed);

  /// One 2.5 ms tick of every vehicle.
  void step();
  std::uint64_t time_us() const { return vehicles_.front()->time_us(); }
  std::uint32_t tick_us() const { return vehicles_.front()->sim().sensor_period_us(); }

  std::size_t size() const { return vehicles_.size(); }
  WorldVehicle& vehicle(std::size_t i) { return *vehicles_[i]; }
  const WorldVehicle& vehicle(std::size_t i) const { return *vehicles_[i]; }
  const WorldConfig& config() const { return config_; }

  /// What vehicle i's camera sees now: the pads (less those occluded for
  /// it) and the other vehicles' top tags at their true poses, site frame.
  render::Scene scene_for(std::size_t i, const Eigen::Isometry3d& site_from_camera) const;

 private:
  WorldConfig config_;
  std::vector<std::unique_ptr<WorldVehicle>> vehicles_;
  render::Scene static_scene_;
};

/// The terrain (ground and structure box) in a frame whose origin is at
/// `origin_site_ned_m` of the site frame.
sim::Terrain terrain_in_frame(const WorldStructure& s, const Eigen::Vector3d& origin_site_ned_m);

}  // namespace perch::hil
