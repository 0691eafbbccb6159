// SPDX-License-Identifier: BSD-3-Clause
// One camera model: the HIL's synthetic camera (geometry::pad_view on the
// companion's calibration, mount and pad) and the rendered camera (the
// renderer at the same pose, the companion's pipeline with real
// libapriltag) agree on whether the pad is seen, over a sweep of heights,
// tilts, yaws and offsets around the pad's edge of view.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "perch/companion/calibration.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/companion/pipeline.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/hil/synthetic_camera.hpp"
#include "perch/render/renderer.hpp"

namespace perch::hil {
namespace {

TEST(CameraAgreement, SyntheticAndRenderedAgreeOnSeen) {
  Scenario s;  // pad at the origin, yaw 0, the default pad file
  const companion::CameraMount mount = companion::default_mount();
  auto cfg = synthetic_camera_config(s, mount.lever_arm_body_m);
  ASSERT_TRUE(cfg.ok()) << cfg.error();
  auto calib = companion::load_calibration(companion::default_calibration_path());
  auto pad = companion::load_pad(companion::default_pad_path());
  ASSERT_TRUE(calib.ok() && pad.ok());
  // As the lockstep's rendered source: one sample per pixel, default imaging.
  const render::Renderer renderer(*calib, render::RendererOptions{1});
  auto pipeline = companion::Pipeline::create(*calib, *pad, mount, companion::PipelineConfig{});
  ASSERT_TRUE(pipeline.ok()) << pipeline.error();

  std::mt19937_64 rng(20261219);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kPoses = 240;
  int agree = 0, both = 0, neither = 0, synthetic_only = 0, rendered_only = 0;
  for (int i = 0; i < kPoses; ++i) {
    const double h = 0.3 * std::pow(12.0 / 0.3, u(rng));  // log-uniform 0.3 .. 12 m
    const double tilt = 25.0 * M_PI / 180 * u(rng);
    const double tilt_dir = 2 * M_PI * u(rng);
    const double yaw = 2 * M_PI * u(rng);
    // Offsets out to about the edge of the C270's view, so that about half
    // the poses see the pad.
    const double r = (0.35 * h + 0.1) * std::sqrt(u(rng)) * 1.6;
    const double a = 2 * M_PI * u(rng);
    const Eigen::Vector3d pos(r * std::cos(a), r * std::sin(a), -h);
    const Eigen::Isometry3d world_from_body =
        render::body_pose(pos, tilt * std::cos(tilt_dir), tilt * std::sin(tilt_dir), yaw);
    const Eigen::Quaterniond q(world_from_body.linear());

    const bool synthetic = synthetic_pad_view(*cfg, pos, q).seen();

    render::Scene scene;
    scene.pads.push_back({*pad, Eigen::Isometry3d::Identity(), 0.02});
    scene.ground.seed = static_cast<uint64_t>(i) + 1;
    const cv::Mat gray = renderer.render(scene, render::camera_pose(world_from_body, mount),
                                         render::Imaging{}, static_cast<uint64_t>(i));
    pipeline->reset();
    const bool rendered = pipeline->process(gray, 0, q).ok();

    agree += synthetic == rendered;
    both += synthetic && rendered;
    neither += !synthetic && !rendered;
    synthetic_only += synthetic && !rendered;
    rendered_only += !synthetic && rendered;
    if (synthetic != rendered) {
      std::printf("disagree: h %.2f m tilt %.1f deg offset %.2f m: synthetic %d rendered %d\n", h,
                  tilt * 180 / M_PI, r, synthetic, rendered);
    }
  }
  const double rate = static_cast<double>(agree) / kPoses;
  std::printf(
      "agreement %d / %d = %.1f %% (both seen %d, neither %d, synthetic only %d, "
      "rendered only %d)\n",
      agree, kPoses, 100 * rate, both, neither, synthetic_only, rendered_only);
  // Both outcomes are exercised, or the sweep proves nothing.
  EXPECT_GT(both, kPoses / 5);
  EXPECT_GT(neither, kPoses / 5);
  EXPECT_GE(rate, 0.98);
}

}  // namespace
}  // namespace perch::hil
