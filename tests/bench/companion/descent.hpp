// SPDX-License-Identifier: BSD-3-Clause
// A rendered descent over the default pad: the vehicle drifts and tilts
// smoothly from 12 m to 0.3 m camera height, as during a precision landing,
// so successive frames are related and region tracking can work.
#pragma once

#include <cmath>
#include <vector>

#include "pad_views.hpp"

namespace perch::bench {

struct Descent {
  companion::Calibration calib;
  companion::PadLayout pad;
  companion::CameraMount mount;
  std::vector<cv::Mat> frames;
  std::vector<Eigen::Quaterniond> attitudes;
  std::vector<Eigen::Isometry3d> cameras;  // world_from_camera per frame
};

// 640x480 uses the committed calibration; other sizes a pinhole with the
// same horizontal field of view and the same distortion.
inline companion::Calibration calibration_for(int width, int height) {
  auto c = *companion::load_calibration(companion::default_calibration_path());
  if (width == c.width_px && height == c.height_px) return c;
  const double s = static_cast<double>(width) / c.width_px;
  c.fx_px *= s;
  c.fy_px *= s;
  c.cx_px = (width - 1) / 2.0;
  c.cy_px = (height - 1) / 2.0;
  c.width_px = width;
  c.height_px = height;
  return c;
}

inline Descent make_descent(int width, int height, int frames) {
  Descent d;
  d.calib = calibration_for(width, height);
  d.pad = *companion::load_pad(companion::default_pad_path());
  d.mount = companion::default_mount();
  const render::Renderer renderer(d.calib);
  for (int i = 0; i < frames; ++i) {
    const double a = static_cast<double>(i) / (frames - 1);
    const double h = 12.0 * std::pow(0.3 / 12.0, a);  // geometric: even time per octave
    const double roll = 0.08 * std::sin(7.0 * a);
    const double pitch = 0.06 * std::cos(5.0 * a);
    const double yaw = 0.3 + 0.5 * a;
    // Drift a little around the landing point, less when low.
    const Eigen::Vector3d cg(0.15 * h * std::sin(3.0 * a), 0.1 * h * std::cos(4.0 * a),
                             -h - d.mount.lever_arm_body_m.z());
    const Eigen::Isometry3d body = render::body_pose(cg, roll, pitch, yaw);
    d.cameras.push_back(render::camera_pose(body, d.mount));
    d.frames.push_back(renderer.render(testing::pad_scene(d.pad), d.cameras.back(),
                                       render::Imaging{}, static_cast<uint64_t>(i)));
    d.attitudes.emplace_back(body.linear());
  }
  return d;
}

}  // namespace perch::bench
