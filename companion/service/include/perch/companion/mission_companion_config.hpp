// SPDX-License-Identifier: BSD-3-Clause
// Everything one vehicle's companion needs to fly its part of a mission:
// the vehicle's mission (from the fleet file), one pad layout per location,
// the structure references and top tags used by registration, the camera,
// and the MAVLink identities. Built by load_mission_companion_config() from a
// fleet file, or field by field by a test or the HIL.
//
// Frames: `vehicle.config` is in the vehicle's local NED frame (origin at its
// home, as its flight controller reports); the structure frame S of the
// registration is the site frame of the fleet file (NED, metres), in which
// each landing location's pad lies at its `approx_ned_m` with its x axis
// north (the pad files' convention, hil/missions/pads/*.yaml).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perch/companion/calibration.hpp"
#include "perch/companion/endpoint.hpp"
#include "perch/companion/expected.hpp"
#include "perch/companion/link_core.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/companion/pipeline.hpp"
#include "perch/mission/mavlink_adapter.hpp"
#include "perch/mission/mission_yaml.hpp"

namespace perch::companion {

// A pad of the structure with its surveyed pose: a registration reference.
struct StructurePad {
  std::string location;  // the landing location it marks
  PadLayout pad;
  Eigen::Isometry3d site_from_pad = Eigen::Isometry3d::Identity();
};

// The line along which registered positions are also reported (a beam's
// axis): along_m = (p_S - origin) . direction.
struct StructureAxis {
  Eigen::Vector3d origin_site_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
};

struct MissionCompanionConfig {
  mission::VehicleMission vehicle;
  // One per vehicle.config.locations entry: the landing pad, or for a
  // `register` location the target's top tag as a one-tag pad (centre 0).
  std::vector<PadLayout> location_pads;
  // Every landing pad of the fleet (all vehicles), site frame.
  std::vector<StructurePad> structure;
  std::optional<StructureAxis> axis;
  // The registered sensor in the top tag's frame (z into the vehicle, down
  // when level): the point where the landed vehicle touches the structure.
  Eigen::Vector3d sensor_in_top_tag_m = Eigen::Vector3d(0.0, 0.0, 0.10);

  Calibration calib;
  CameraMount mount;
  PipelineConfig pipeline;
  LinkConfig link;
  int serial_baud = 921600;  // for PLND_LAG's serial transit (plnd_check.hpp)
  mission::MavlinkAdapterConfig adapter;
  // MAVLink 2 signing of the one endpoint (nullopt: unsigned, every frame
  // accepted): every frame sent signed, only verified frames handled.
  std::optional<EndpointSigning> signing;

  int64_t mission_period_us = 50'000;  // Mission::step at 20 Hz
  bool auto_start = true;              // request the start on the first step
  // Vehicle position/attitude samples farther than this from a capture time
  // are not used for it (the newest is used, and counted, without TIMESYNC).
  int64_t nav_match_us = 60'000;
};

// Loads the fleet (or single-mission) file, picks `vehicle_name`, loads each
// location's pad (relative to the fleet file), the structure pads of every
// vehicle's landing locations, the top tags of register targets (size and
// height from the target vehicle's `top_tag_side_m` / `top_tag_height_m`),
// and the axis through the two structure pads farthest apart (origin at the
// one that comes first in the file). Errors name the file, line and key, or
// the unknown vehicle and the names there are.
Expected<MissionCompanionConfig> load_mission_companion_config(const std::string& fleet_path,
                                                               const std::string& vehicle_name,
                                                               Calibration calib,
                                                               CameraMount mount);

}  // namespace perch::companion
