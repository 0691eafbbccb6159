// SPDX-License-Identifier: BSD-3-Clause
// A vehicle flies over another one landed on pad L1 and registers its
// sensor from its top tag and the structure pads in the same frames: real
// renderer, real detector and pose solver, real MAVLink.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <iostream>
#include <sstream>

#include "fc_world.hpp"
#include "perch/companion/mission_companion.hpp"
#include "perch/companion/sensor_registrar.hpp"
#include "world_setup.hpp"

namespace perch::companion::testing {
namespace {

constexpr double kDeg = 3.14159265358979 / 180.0;

// The structure (two pads 0.5 m apart along its axis) turned by
// structure_yaw_rad from north.
void registers_a_landed_vehicles_sensor(double structure_yaw_rad) {
  const PadLayout l1 = beam_pad(1);
  const PadLayout l2 = beam_pad(2);
  const Eigen::Matrix3d site_from_structure =
      Eigen::AngleAxisd(structure_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d l1_site(1.5, 0.0, 0.0);
  const Eigen::Vector3d l2_site = l1_site + site_from_structure * Eigen::Vector3d(0.5, 0.0, 0.0);
  // The landed vehicle sits 1.5 cm along the axis, 1 cm to its left of L1's
  // landing point, turned by 8 degrees from it; its 10 cm top tag is 10 cm
  // above the pad.
  const Eigen::Vector3d sensor_in_l1(0.015, -0.010, 0.0);
  const Eigen::Vector3d sensor_true = l1_site + site_from_structure * sensor_in_l1;
  const double landed_yaw = structure_yaw_rad + 8.0 * kDeg;

  mission::MissionConfig m = ground_mission();
  m.approach_height_m = 1.0F;
  mission::Location r1;
  r1.name = "R1";
  r1.action = mission::LocationAction::kRegister;
  r1.tag_ids = {100};
  r1.approx_pos_ned_m = {1.5F, 0.0F, -0.1F};
  r1.dwell_s = 3.0F;
  m.locations.push_back(r1);

  PadLayout top;
  top.name = "uav1 top tag";
  top.family = tag_family_info("tag36h11");
  top.tags.push_back(PadTag{100, 0.10, Eigen::Vector2d::Zero(), 0.0});
  MissionCompanionConfig cfg = companion_config("uav2", m, {top});
  cfg.structure = {{"L1", l1, placed(l1_site, structure_yaw_rad)},
                   {"L2", l2, placed(l2_site, structure_yaw_rad)}};
  cfg.axis = StructureAxis{l1_site, site_from_structure * Eigen::Vector3d::UnitX()};
  cfg.sensor_in_top_tag_m = Eigen::Vector3d(0.0, 0.0, 0.10);

  render::Scene scene;
  scene.pads.push_back({l1, placed(l1_site, structure_yaw_rad), 0.02});
  scene.pads.push_back({l2, placed(l2_site, structure_yaw_rad), 0.02});
  render::TagPlacement tag;
  tag.id = 100;
  tag.side_m = 0.10;
  tag.world_from_tag = placed(sensor_true + Eigen::Vector3d(0, 0, -0.10), landed_yaw);
  scene.tags.push_back(tag);

  std::ostringstream jsonl;
  auto c = MissionCompanion::create(cfg, jsonl, nullptr);
  ASSERT_TRUE(c.ok()) << c.error();
  MissionCompanion& mc = c.value();
  FcWorld world(cfg.calib, cfg.mount, scene);
  ASSERT_TRUE(world.run(mc, 150.0));
  EXPECT_EQ(mc.mission().state(), mission::State::kDone);
  EXPECT_EQ(mc.mission().outcomes()[0].result, mission::LocationOutcome::Result::kRegistered);

  ASSERT_EQ(mc.registrations().size(), 1U);
  const SensorRegistration& r = mc.registrations()[0];
  EXPECT_EQ(r.location, "R1");
  EXPECT_EQ(r.target, "uav1 top tag");
  EXPECT_GT(r.frames, 10);
  EXPECT_GE(r.registration.references_used, 1);
  std::cout << "registered " << r.frames << " frames, " << r.registration.references_used
            << " pads, error " << (r.registration.sensor_structure_m - sensor_true).norm() * 1000
            << " mm, spread " << r.registration.spread_m * 1000 << " mm\n";
  EXPECT_LT((r.registration.sensor_structure_m - sensor_true).head<2>().norm(), 0.02)
      << r.registration.sensor_structure_m.transpose();
  EXPECT_NEAR(r.registration.sensor_structure_m.z(), 0.0, 0.03);
  EXPECT_LT(r.registration.spread_m, 0.02);
  EXPECT_EQ(r.pad, "L1");
  ASSERT_TRUE(r.sensor_pad_m.has_value());
  EXPECT_LT((r.sensor_pad_m->head<2>() - sensor_in_l1.head<2>()).norm(), 0.02);
  ASSERT_TRUE(r.along_axis_m.has_value());
  EXPECT_NEAR(*r.along_axis_m, 0.015, 0.02);

  // In the log as its own record and in the summary of its location.
  const mission::MissionSummary s = mc.finish(world.now_us());
  ASSERT_TRUE(s.locations[0].registration.has_value());
  EXPECT_EQ(s.locations[0].registration->frames, r.frames);
  std::istringstream in(jsonl.str());
  std::string line;
  int registration_lines = 0;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.at("type") != "registration") continue;
    ++registration_lines;
    EXPECT_EQ(j.at("pad"), "L1");
    EXPECT_NEAR(j.at("sensor_structure_m")[0].get<double>(), sensor_true.x(), 0.02);
    EXPECT_NEAR(j.at("sensor_structure_m")[1].get<double>(), sensor_true.y(), 0.02);
  }
  EXPECT_EQ(registration_lines, 1);
}

TEST(MissionCompanion, RegistersALandedVehiclesSensor) {
  registers_a_landed_vehicles_sensor(0.0);
}

TEST(MissionCompanion, RegistersOnAStructureThatDoesNotRunNorth) {
  registers_a_landed_vehicles_sensor(90.0 * kDeg);
}

TEST(SensorRegistrar, NeedsAStructurePadInTheSameFrame) {
  const Calibration calib = small_camera();
  const CameraMount mount = default_mount();
  const PadLayout l1 = beam_pad(1);
  auto registrar =
      SensorRegistrar::create({{"L1", l1, placed({1.5, 0.0, 0.0}, 0.0)}}, std::nullopt,
                              Eigen::Vector3d(0, 0, 0.1), DetectorConfig{}, PoseConfig{});
  ASSERT_TRUE(registrar.ok()) << registrar.error();
  render::Renderer renderer(calib, render::RendererOptions{1});
  // Only the top tag in view: L1 lies 3 m away.
  render::Scene scene;
  scene.pads.push_back({l1, placed({4.5, 0.0, 0.0}, 0.0), 0.02});
  const Eigen::Isometry3d body = render::body_pose({1.5, 0.0, -1.0}, 0.0, 0.0, 0.0);
  const cv::Mat gray = renderer.render(scene, render::camera_pose(body, mount), {}, 1);
  registrar->begin("R1", "top tag");
  const auto r = registrar->add_frame(gray, calib, Eigen::Isometry3d::Identity(), std::nullopt);
  ASSERT_TRUE(std::holds_alternative<std::string>(r));
  EXPECT_EQ(std::get<std::string>(r), "no structure reference in view");
  EXPECT_EQ(registrar->frames_tried(), 1);
  EXPECT_EQ(registrar->frames_registered(), 0);
  EXPECT_FALSE(registrar->end().has_value());  // nothing to average
  EXPECT_FALSE(registrar->active());
}

}  // namespace
}  // namespace perch::companion::testing
