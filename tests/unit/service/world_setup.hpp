// SPDX-License-Identifier: BSD-3-Clause
// Shared setup of the service tests: the default camera at 320x240 (fast to
// render, still 20 px across an 80 mm tag at 1.5 m), the default mount, the
// beam pads of hil/missions, and a small one-vehicle mission on the ground.
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "perch/companion/calibration.hpp"
#include "perch/companion/mission_companion_config.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/render/renderer.hpp"

namespace perch::companion::testing {

inline std::string source_dir() {
  const char* d = std::getenv("PERCH_SOURCE_DIR");
  return d != nullptr ? d : ".";
}

inline Calibration small_camera() {
  auto c = load_calibration(default_calibration_path());
  EXPECT_TRUE(c.ok()) << c.error();
  auto fitted = fit_calibration(*c, 320, 240, SizePolicy::kScale);
  EXPECT_TRUE(fitted.ok()) << fitted.error();
  return *fitted;
}

inline PadLayout beam_pad(int n) {
  auto p = load_pad(source_dir() + "/hil/missions/pads/beam-l" + std::to_string(n) + ".yaml");
  EXPECT_TRUE(p.ok()) << p.error();
  return *p;
}

inline Eigen::Isometry3d placed(const Eigen::Vector3d& pos_ned_m, double yaw_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = pos_ned_m;
  return t;
}

inline mission::MissionConfig ground_mission() {
  mission::MissionConfig m;
  m.name = "service-test";
  m.search_height_m = 1.5F;
  m.approach_height_m = 0.8F;
  m.transit_speed_mps = 1.0F;
  m.search_speed_mps = 0.5F;
  m.approach_speed_mps = 0.3F;
  m.search.half_width_m = 0.4F;
  m.search.lane_spacing_m = 0.4F;
  m.tolerance.hover_m = 0.05F;
  m.tolerance.settle_s = 0.5F;
  m.failsafe.target_lost_s = 1.0F;
  m.failsafe.min_visible_height_m = 0.25F;
  return m;
}

inline mission::Location land_at(const std::string& name, const std::array<float, 3>& approx,
                                 const PadLayout& pad, float dwell_s) {
  mission::Location l;
  l.name = name;
  l.pad_file = pad.source;
  for (const PadTag& t : pad.tags)
    l.tag_ids.push_back(t.id);
  l.approx_pos_ned_m = approx;
  l.dwell_s = dwell_s;
  return l;
}

inline MissionCompanionConfig companion_config(const std::string& vehicle, mission::MissionConfig m,
                                               std::vector<PadLayout> pads) {
  MissionCompanionConfig c;
  c.vehicle.name = vehicle;
  c.vehicle.config = std::move(m);
  c.location_pads = std::move(pads);
  c.calib = small_camera();
  c.mount = default_mount();
  return c;
}

}  // namespace perch::companion::testing
