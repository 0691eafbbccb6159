// SPDX-License-Identifier: BSD-3-Clause
// Registration from synthetic scenes: a structure with tags, a landed UAV
// with a top tag and a sensor below it, a camera above both. Poses seen by
// the camera are computed from the truth, then perturbed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "perch/mission/registration.hpp"

namespace perch::mission {
namespace {

using Eigen::AngleAxisd;
using Eigen::Isometry3d;
using Eigen::Vector3d;

Isometry3d pose(const Vector3d& t, double roll, double pitch, double yaw) {
  Isometry3d p = Isometry3d::Identity();
  p.linear() = (AngleAxisd(yaw, Vector3d::UnitZ()) * AngleAxisd(pitch, Vector3d::UnitY()) *
                AngleAxisd(roll, Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = t;
  return p;
}

struct Scene {
  // Structure frame: beam pads along x at z = 0 (NED-like, z into the surface).
  std::vector<Isometry3d> structure_from_tag;
  Isometry3d structure_from_top_tag;              // the landed UAV's top tag, 9 cm above the beam
  Vector3d sensor_in_top_tag_m{0.0, 0.01, 0.09};  // sensor on the beam under the tag
  Isometry3d structure_from_camera;

  Scene() {
    for (double x : {0.35, 0.55, 0.75}) {
      structure_from_tag.push_back(pose({x, 0.10, 0.0}, 0, 0, 0.0));
      structure_from_tag.push_back(pose({x, -0.10, 0.0}, 0, 0, 0.0));
    }
    structure_from_top_tag =
        pose({0.456, 0.0, -0.09}, 0.02, -0.03, 0.4);  // landed, slightly tilted
    // Camera 1 m above, looking down (camera z = structure z), tilted a little.
    structure_from_camera = pose({0.5, 0.05, -1.0}, 0.05, -0.04, 1.2);
  }
  Vector3d sensor_truth() const { return structure_from_top_tag * sensor_in_top_tag_m; }
  Isometry3d camera_from(const Isometry3d& structure_from_x) const {
    return structure_from_camera.inverse(Eigen::Isometry) * structure_from_x;
  }
};

Isometry3d perturb(const Isometry3d& p, std::mt19937& rng, double rot_rad, double trans_m) {
  std::normal_distribution<double> n(0.0, 1.0);
  // One draw per statement, last component first: the order in which a call's
  // arguments are evaluated is unspecified (GCC takes them right to left on
  // x86-64, left to right on aarch64), and this is x86-64's order.
  const double az = n(rng), ay = n(rng), ax = n(rng);
  const Vector3d axis(ax, ay, az);
  Isometry3d d = Isometry3d::Identity();
  d.linear() = AngleAxisd(rot_rad * n(rng), axis.normalized()).toRotationMatrix();
  Isometry3d out = p * d;
  const double tz = n(rng), ty = n(rng), tx = n(rng);  // as above
  out.translation() += trans_m * Vector3d(tx, ty, tz);
  return out;
}

TEST(Registration, ExactPosesGiveTheExactSensorPosition) {
  const Scene s;
  std::vector<StructureReference> refs;
  for (const Isometry3d& t : s.structure_from_tag)
    refs.push_back({s.camera_from(t), t});
  const auto r =
      register_sensor(refs, s.camera_from(s.structure_from_top_tag), s.sensor_in_top_tag_m);
  ASSERT_TRUE(std::holds_alternative<Registration>(r)) << std::get<std::string>(r);
  const Registration& g = std::get<Registration>(r);
  EXPECT_LT((g.sensor_structure_m - s.sensor_truth()).norm(), 1e-9);
  EXPECT_EQ(g.references_used, 6);
  EXPECT_LT(g.spread_m, 1e-9);
}

TEST(Registration, OneReferenceIsEnough) {
  const Scene s;
  const auto r =
      register_sensor({{s.camera_from(s.structure_from_tag[0]), s.structure_from_tag[0]}},
                      s.camera_from(s.structure_from_top_tag), s.sensor_in_top_tag_m);
  ASSERT_TRUE(std::holds_alternative<Registration>(r));
  EXPECT_LT((std::get<Registration>(r).sensor_structure_m - s.sensor_truth()).norm(), 1e-9);
}

TEST(Registration, TheSensorOffsetIsApplied) {
  const Scene s;
  const std::vector<StructureReference> refs = {
      {s.camera_from(s.structure_from_tag[0]), s.structure_from_tag[0]}};
  const auto with =
      register_sensor(refs, s.camera_from(s.structure_from_top_tag), s.sensor_in_top_tag_m);
  const auto without =
      register_sensor(refs, s.camera_from(s.structure_from_top_tag), Vector3d::Zero());
  const Vector3d d = std::get<Registration>(with).sensor_structure_m -
                     std::get<Registration>(without).sensor_structure_m;
  EXPECT_NEAR(d.norm(), s.sensor_in_top_tag_m.norm(), 1e-9);
  EXPECT_LT(
      (std::get<Registration>(without).sensor_structure_m - s.structure_from_top_tag.translation())
          .norm(),
      1e-9);
}

TEST(Registration, PadTagPoseFromCentreAndYaw) {
  const Isometry3d t = pad_from_tag({0.1, -0.2}, M_PI / 2.0);
  const Vector3d p = t * Vector3d(1.0, 0.0, 0.0);  // tag x turns to pad y
  EXPECT_NEAR(p.x(), 0.1, 1e-12);
  EXPECT_NEAR(p.y(), 0.8, 1e-12);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
}

// Tag pose noise typical of a 640x480 camera at 1 m: 0.5 deg and 3 mm per
// tag. The registration must stay well inside the paper's 2 cm.
TEST(Registration, StaysWithinTwoCentimetresUnderTagPoseNoise) {
  const Scene s;
  std::mt19937 rng(42);
  const double rot = 0.5 * M_PI / 180.0;
  const double trans = 0.003;
  double worst = 0.0;
  double sum_sq = 0.0;
  const int trials = 2000;
  for (int k = 0; k < trials; ++k) {
    std::vector<StructureReference> refs;
    for (const Isometry3d& t : s.structure_from_tag) {
      refs.push_back({perturb(s.camera_from(t), rng, rot, trans), t});
    }
    const Isometry3d top = perturb(s.camera_from(s.structure_from_top_tag), rng, rot, trans);
    const auto r = register_sensor(refs, top, s.sensor_in_top_tag_m);
    ASSERT_TRUE(std::holds_alternative<Registration>(r));
    const double e = (std::get<Registration>(r).sensor_structure_m - s.sensor_truth()).norm();
    worst = std::max(worst, e);
    sum_sq += e * e;
  }
  const double rms = std::sqrt(sum_sq / trials);
  RecordProperty("rms_mm", std::to_string(rms * 1e3));
  RecordProperty("worst_mm", std::to_string(worst * 1e3));
  EXPECT_LT(rms, 0.01) << "rms " << rms;
  EXPECT_LT(worst, 0.02) << "worst " << worst;
  // Averaging helps: with one reference the same noise gives a larger error.
  double one_sq = 0.0;
  for (int k = 0; k < trials; ++k) {
    const Isometry3d& t = s.structure_from_tag[0];
    const Isometry3d top = perturb(s.camera_from(s.structure_from_top_tag), rng, rot, trans);
    const auto r = register_sensor({{perturb(s.camera_from(t), rng, rot, trans), t}}, top,
                                   s.sensor_in_top_tag_m);
    const double e = (std::get<Registration>(r).sensor_structure_m - s.sensor_truth()).norm();
    one_sq += e * e;
  }
  EXPECT_GT(std::sqrt(one_sq / trials), rms);
}

TEST(Registration, ABadReferenceShowsInTheSpread) {
  const Scene s;
  std::vector<StructureReference> refs;
  for (const Isometry3d& t : s.structure_from_tag)
    refs.push_back({s.camera_from(t), t});
  refs[2].structure_from_ref.translation().x() += 0.30;  // wrong id / wrong survey
  const auto r =
      register_sensor(refs, s.camera_from(s.structure_from_top_tag), s.sensor_in_top_tag_m);
  EXPECT_GT(std::get<Registration>(r).spread_m, 0.2);
}

TEST(Registration, ErrorsAreValues) {
  const Scene s;
  const auto none =
      register_sensor({}, s.camera_from(s.structure_from_top_tag), s.sensor_in_top_tag_m);
  ASSERT_TRUE(std::holds_alternative<std::string>(none));
  EXPECT_EQ(std::get<std::string>(none), "no structure reference in view");
  Isometry3d bad = Isometry3d::Identity();
  bad.translation().x() = std::nan("");
  const auto nan_top =
      register_sensor({{s.camera_from(s.structure_from_tag[0]), s.structure_from_tag[0]}}, bad,
                      s.sensor_in_top_tag_m);
  EXPECT_EQ(std::get<std::string>(nan_top), "top-tag pose or sensor offset not finite");
  const auto nan_ref =
      register_sensor({{bad, s.structure_from_tag[0]}}, s.camera_from(s.structure_from_top_tag),
                      s.sensor_in_top_tag_m);
  EXPECT_EQ(std::get<std::string>(nan_ref), "no finite structure reference");
}

}  // namespace
}  // namespace perch::mission
