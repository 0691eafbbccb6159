// SPDX-License-Identifier: BSD-3-Clause
// Rendered views of the default pad with known pose, shared by the vision
// tests and the benchmarks: the camera's optical axis is aimed near the
// centre of the tag best sized for the height (as during a descent), with a
// random tilt up to max_tilt and a random yaw.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>

#include "perch/render/renderer.hpp"

namespace perch::testing {

struct PadView {
  double height_m = 0.0;
  double tilt_rad = 0.0;
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  // Ground truth, pad at the world origin (level, pad x = north).
  Eigen::Vector3d landing_point_camera_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_camera_from_pad = Eigen::Matrix3d::Identity();
};

// Tag whose outer square fills at most ~60 % of the short image side.
inline const companion::PadTag& aim_tag(const companion::PadLayout& pad,
                                        const companion::Calibration& calib, double height_m) {
  const companion::PadTag* best = &pad.tags.front();
  double best_side = 0.0;
  for (const auto& t : pad.tags) {
    const double px = calib.fy_px * pad.outer_side_m(t) / height_m;
    if (px <= 0.6 * calib.height_px && t.side_m > best_side) {
      best = &t;
      best_side = t.side_m;
    }
  }
  if (best_side == 0.0) {  // even the smallest is too big: take it anyway
    for (const auto& t : pad.tags) {
      if (best_side == 0.0 || t.side_m < best_side) {
        best = &t;
        best_side = t.side_m;
      }
    }
  }
  return *best;
}

inline PadView make_view(const companion::PadLayout& pad, const companion::Calibration& calib,
                         const companion::CameraMount& mount, double height_m, double max_tilt_rad,
                         std::mt19937_64& rng, bool aim_jitter = true) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  PadView v;
  v.height_m = height_m;
  const double yaw = 2.0 * M_PI * uni(rng);
  v.tilt_rad = max_tilt_rad * std::sqrt(uni(rng));
  const double dir = 2.0 * M_PI * uni(rng);
  const double roll = v.tilt_rad * std::cos(dir);
  const double pitch = v.tilt_rad * std::sin(dir);
  Eigen::Isometry3d body = render::body_pose(Eigen::Vector3d::Zero(), roll, pitch, yaw);
  Eigen::Isometry3d cam = render::camera_pose(body, mount);
  const companion::PadTag& tag = aim_tag(pad, calib, height_m);
  const double jitter = aim_jitter ? 0.15 * tag.side_m : 0.0;
  // One draw per statement, y first: the order in which a call's arguments
  // are evaluated is unspecified (GCC takes them right to left on x86-64,
  // left to right on aarch64), and this is x86-64's order.
  const double jitter_y = jitter * (2 * uni(rng) - 1);
  const double jitter_x = jitter * (2 * uni(rng) - 1);
  const Eigen::Vector3d aim(tag.centre_pad_m.x() + jitter_x, tag.centre_pad_m.y() + jitter_y, 0.0);
  const Eigen::Vector3d axis = cam.linear().col(2);  // optical axis in NED
  const double d = height_m / axis.z();
  const Eigen::Vector3d cam_pos = aim - d * axis;
  body.translation() += cam_pos - cam.translation();
  v.world_from_body = body;
  v.world_from_camera = render::camera_pose(body, mount);
  const Eigen::Isometry3d camera_from_world = v.world_from_camera.inverse();
  v.landing_point_camera_m = camera_from_world.translation();
  v.rotation_camera_from_pad = camera_from_world.linear();
  return v;
}

inline render::Scene pad_scene(const companion::PadLayout& pad, uint64_t ground_seed = 5) {
  render::Scene scene;
  scene.pads.push_back({pad, Eigen::Isometry3d::Identity(), 0.02});
  scene.ground.seed = ground_seed;
  return scene;
}

// The default calibration, pad and camera mount with a renderer for them,
// loaded once per test program.
struct DefaultPad {
  companion::Calibration calib =
      *companion::load_calibration(companion::default_calibration_path());
  companion::PadLayout pad = *companion::load_pad(companion::default_pad_path());
  companion::CameraMount mount = companion::default_mount();
  render::Renderer renderer{calib};
};

inline DefaultPad& default_pad() {
  static DefaultPad f;
  return f;
}

// The attitude r as an IMU would give it: rotated by a random small angle
// of sigma_rad per axis. One draw per statement, last component first: the
// order in which a call's arguments are evaluated is unspecified (GCC takes
// them right to left on x86-64, left to right on aarch64), and this is
// x86-64's order.
inline Eigen::Quaterniond noisy_attitude(const Eigen::Matrix3d& r, std::mt19937_64& rng,
                                         double sigma_rad) {
  std::normal_distribution<double> n(0.0, sigma_rad);
  const double ez = n(rng), ey = n(rng), ex = n(rng);
  const Eigen::Vector3d e(ex, ey, ez);
  return Eigen::Quaterniond(r * Eigen::AngleAxisd(e.norm(), e.normalized()).toRotationMatrix());
}

}  // namespace perch::testing
