// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/mission_companion_config.hpp"

#include <cmath>
#include <variant>

#include "perch/util/paths.hpp"

namespace perch::companion {

namespace {

// A landing location's pad in the site frame: its surveyed landing point
// (approx_ned_m, in the vehicle's frame, plus the vehicle's home) and yaw.
Eigen::Isometry3d site_from_pad(const mission::VehicleMission& v, const mission::Location& l) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::AngleAxisd(static_cast<double>(l.yaw_deg) * M_PI / 180.0, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  for (int i = 0; i < 3; ++i) {
    t.translation()[i] = static_cast<double>(l.approx_pos_ned_m[static_cast<std::size_t>(i)] +
                                             v.home_site_ned_m[static_cast<std::size_t>(i)]);
  }
  return t;
}

PadLayout top_tag_pad(const mission::VehicleMission& v) {
  PadLayout p;
  p.name = v.name + " top tag";
  p.family = tag_family_info("tag36h11");
  PadTag t;
  t.id = v.top_tag_id;
  t.side_m = static_cast<double>(v.top_tag_side_m);
  p.tags.push_back(t);
  p.source = v.name + ".top_tag_id";
  return p;
}

}  // namespace

Expected<MissionCompanionConfig> load_mission_companion_config(const std::string& fleet_path,
                                                               const std::string& vehicle_name,
                                                               Calibration calib,
                                                               CameraMount mount) {
  const mission::FleetLoad load = mission::load_fleet_file(fleet_path);
  if (const auto* errors = std::get_if<std::vector<mission::ConfigError>>(&load)) {
    std::string text;
    for (const mission::ConfigError& e : *errors)
      text += (text.empty() ? "" : "\n") + e.message();
    return make_error(text);
  }
  const auto& fleet = std::get<std::vector<mission::VehicleMission>>(load);
  const mission::VehicleMission* me = nullptr;
  std::string names;
  for (const mission::VehicleMission& v : fleet) {
    if (v.name == vehicle_name) me = &v;
    names += (names.empty() ? "" : ", ") + v.name;
  }
  if (me == nullptr) {
    return make_error(fleet_path + ": no vehicle '" + vehicle_name + "' (vehicles: " + names + ")");
  }
  const std::string base = util::directory_of(fleet_path);

  MissionCompanionConfig c;
  c.vehicle = *me;
  c.calib = std::move(calib);
  c.pipeline.detector.response_gamma = c.calib.response_gamma;
  c.mount = std::move(mount);
  for (const mission::Location& l : me->config.locations) {
    if (l.action == mission::LocationAction::kRegister) {
      const mission::VehicleMission* target = nullptr;
      for (const mission::VehicleMission& v : fleet) {
        if (l.tag_ids.size() == 1 && v.top_tag_id == l.tag_ids.front()) target = &v;
      }
      if (target == nullptr) {
        return make_error(fleet_path + ": " + vehicle_name + " location " + l.name +
                          ": a register location's tag_ids must be one vehicle's top_tag_id");
      }
      c.location_pads.push_back(top_tag_pad(*target));
      // The sensor sits below the target's top tag, not ours.
      c.sensor_in_top_tag_m =
          Eigen::Vector3d(0.0, 0.0, static_cast<double>(target->top_tag_height_m));
      continue;
    }
    if (l.pad_file.empty()) {
      return make_error(fleet_path + ": " + vehicle_name + " location " + l.name +
                        ": the companion needs a pad file (tag_ids alone give no geometry)");
    }
    auto pad = load_pad(util::resolve_path(base, l.pad_file));
    if (!pad) return make_error(pad.error());
    c.location_pads.push_back(*pad);
  }
  for (const mission::VehicleMission& v : fleet) {
    for (const mission::Location& l : v.config.locations) {
      if (l.action != mission::LocationAction::kLand || l.pad_file.empty()) continue;
      bool known = false;
      for (const StructurePad& s : c.structure)
        known = known || s.location == l.name;
      if (known) continue;
      auto pad = load_pad(util::resolve_path(base, l.pad_file));
      if (!pad) return make_error(pad.error());
      c.structure.push_back({l.name, *pad, site_from_pad(v, l)});
    }
  }
  // The axis through the two structure pads farthest apart.
  double longest = 0.0;
  for (std::size_t i = 0; i < c.structure.size(); ++i) {
    for (std::size_t j = i + 1; j < c.structure.size(); ++j) {
      const Eigen::Vector3d d =
          c.structure[j].site_from_pad.translation() - c.structure[i].site_from_pad.translation();
      if (d.norm() > longest) {
        longest = d.norm();
        c.axis = StructureAxis{c.structure[i].site_from_pad.translation(), d.normalized()};
      }
    }
  }
  return c;
}

}  // namespace perch::companion
