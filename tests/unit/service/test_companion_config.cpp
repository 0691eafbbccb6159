// SPDX-License-Identifier: BSD-3-Clause
// load_mission_companion_config on the committed two-vehicle beam mission.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "perch/companion/mission_companion_config.hpp"
#include "world_setup.hpp"

namespace perch::companion::testing {
namespace {

std::string two_uav() {
  return source_dir() + "/hil/missions/beam-two-uav.yaml";
}

TEST(MissionCompanionConfig, LoadsOneVehicleOfTheFleetWithTheStructure) {
  auto c = load_mission_companion_config(two_uav(), "uav2", small_camera(), default_mount());
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_EQ(c->vehicle.name, "uav2");
  ASSERT_EQ(c->location_pads.size(), 3U);  // R1, L2, R3
  // Register locations solve uav1's top tag (id 100) as a one-tag pad.
  ASSERT_EQ(c->location_pads[0].tags.size(), 1U);
  EXPECT_EQ(c->location_pads[0].tags[0].id, 100);
  EXPECT_NEAR(c->location_pads[0].tags[0].side_m, 0.10, 1e-6);
  EXPECT_EQ(c->location_pads[1].name, "beam-l2");
  EXPECT_NEAR(c->sensor_in_top_tag_m.z(), 0.10, 1e-6);
  // Every landing pad of the fleet, in the site frame (uav2's home is at
  // east -1.5 m, its local frame is not the site frame).
  ASSERT_EQ(c->structure.size(), 3U);
  EXPECT_EQ(c->structure[0].location, "L1");
  EXPECT_NEAR(c->structure[0].site_from_pad.translation().x(), 2.456, 1e-5);
  EXPECT_NEAR(c->structure[0].site_from_pad.translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(c->structure[2].site_from_pad.translation().x(), 2.913, 1e-5);
  EXPECT_NEAR(c->structure[2].site_from_pad.translation().y(), 0.0, 1e-6);
  EXPECT_NEAR(c->vehicle.config.locations[1].approx_pos_ned_m[1], 1.5F, 1e-5F);
  ASSERT_TRUE(c->axis.has_value());
  EXPECT_NEAR(c->axis->direction.x(), 1.0, 1e-9);  // north, along the beam
  EXPECT_NEAR(c->axis->origin_site_m.x(), 2.456, 1e-5);
}

// A structure that does not run north: the pads' surveyed yaw is their pose
// in the structure frame that the registration refers to.
TEST(MissionCompanionConfig, StructurePadsTakeTheirSurveyedYaw) {
  const std::string dir = ::testing::TempDir() + "perch_companion_config_yaw";
  std::filesystem::create_directories(dir);
  const std::string pads = source_dir() + "/hil/missions/pads/";
  const std::string file = dir + "/east-beam.yaml";
  std::ofstream(file) << "name: east-beam\nsearch_height_m: 5\nlocations:\n"
                         "  - {name: L1, pad: "
                      << pads
                      << "beam-l1.yaml, approx_ned_m: [0, 1, -3], yaw_deg: 90, dwell_s: 5}\n"
                      << "  - {name: L2, pad: " << pads
                      << "beam-l2.yaml, approx_ned_m: [0, 2, -3], yaw_deg: 90, dwell_s: 5}\n";
  auto c = load_mission_companion_config(file, "east-beam", small_camera(), default_mount());
  ASSERT_TRUE(c.ok()) << c.error();
  ASSERT_EQ(c->structure.size(), 2U);
  // Pad x (along the beam) is east: R = Rz(90 deg).
  const Eigen::Matrix3d r = c->structure[1].site_from_pad.linear();
  EXPECT_NEAR(r(0, 0), 0.0, 1e-6);
  EXPECT_NEAR(r(1, 0), 1.0, 1e-6);
  EXPECT_NEAR(r(0, 1), -1.0, 1e-6);
  EXPECT_NEAR(r(2, 2), 1.0, 1e-6);
  EXPECT_NEAR(c->structure[1].site_from_pad.translation().y(), 2.0, 1e-6);
  ASSERT_TRUE(c->axis.has_value());
  EXPECT_NEAR(c->axis->direction.y(), 1.0, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(MissionCompanionConfig, NamesAnUnknownVehicleAndTheKnownOnes) {
  auto c = load_mission_companion_config(two_uav(), "uav3", small_camera(), default_mount());
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error(), two_uav() + ": no vehicle 'uav3' (vehicles: uav1, uav2)");
}

TEST(MissionCompanionConfig, ReportsABadFleetFileWithFileAndKey) {
  auto c = load_mission_companion_config(source_dir() + "/tests/unit/mission/data/bad-mission.yaml",
                                         "x", small_camera(), default_mount());
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().find("bad-mission.yaml:"), std::string::npos) << c.error();
  auto missing = load_mission_companion_config("/nonexistent/fleet.yaml", "uav1", small_camera(),
                                               default_mount());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error(), "/nonexistent/fleet.yaml: cannot open: No such file or directory");
}

}  // namespace
}  // namespace perch::companion::testing
