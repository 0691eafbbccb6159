// SPDX-License-Identifier: BSD-3-Clause
// Mission files (YAML) -> MissionConfig. Every key is checked: unknown keys,
// missing required keys, wrong types and out-of-range values are reported
// with file, line and dotted key, all of them at once. Pad files are resolved
// relative to the mission file and loaded for their tag ids.
//
// The schema, with defaults, is documented in companion/mission/README.md
// and exercised by hil/missions/*.yaml.
#pragma once

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "perch/mission/config.hpp"
#include "perch/mission/config_error.hpp"

namespace perch::mission {

using MissionLoad = std::variant<MissionConfig, std::vector<ConfigError>>;

MissionLoad load_mission_file(const std::string& path);

// One vehicle of a multi-vehicle file. Positions in the file are in the site
// frame (NED, metres); `config` is in the vehicle's own local NED frame
// (origin at its home, as its flight controller reports), i.e. shifted by
// -home_ned_m. `home_site_ned_m` keeps the home in the site frame.
struct VehicleMission {
  std::string name;
  int top_tag_id = -1;             // tag on the vehicle's top, seen by others (-1: none)
  float top_tag_side_m = 0.10F;    // its black border's outer side
  float top_tag_height_m = 0.10F;  // above the surface the vehicle stands on
  std::array<float, 3> home_site_ned_m{};
  MissionConfig config;
};

using FleetLoad = std::variant<std::vector<VehicleMission>, std::vector<ConfigError>>;

// A file with `vehicles:` (and optional `defaults:` merged into each), or a
// single-vehicle mission file (one vehicle, named by the mission's name).
FleetLoad load_fleet_file(const std::string& path);
FleetLoad parse_fleet(const std::string& yaml_text, const std::string& file,
                      const std::string& base_dir);

// From text; `file` names it in errors and pad paths resolve against `base_dir`.
MissionLoad parse_mission(const std::string& yaml_text, const std::string& file,
                          const std::string& base_dir);

}  // namespace perch::mission
