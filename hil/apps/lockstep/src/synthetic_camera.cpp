// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/synthetic_camera.hpp"

#include <algorithm>
#include <cmath>

#include "perch/companion/calibration.hpp"
#include "perch/companion/camera_geometry.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/geometry/camera_pose.hpp"

namespace perch::hil {
namespace {
constexpr uint64_t kCameraStream = 101;
}

companion::Expected<SyntheticCameraConfig> synthetic_camera_config(const Scenario& s,
                                                                   const Eigen::Vector3d& cam) {
  const std::string pad_path = s.pad.layout.empty() ? companion::default_pad_path() : s.pad.layout;
  auto pad = companion::load_pad(pad_path);
  if (!pad) return companion::make_error("synthetic camera: pad: " + pad.error());
  auto calib = companion::load_calibration(companion::default_calibration_path());
  if (!calib) return companion::make_error("synthetic camera: calibration: " + calib.error());
  SyntheticCameraConfig c;
  c.intrinsics = companion::intrinsics_of(*calib);
  c.rotation_body_from_camera = companion::default_mount().rotation_body_from_camera;
  c.pad_tags = companion::tag_outlines(*pad);
  c.rate_hz = s.camera.rate_hz;
  c.latency_mean_s = s.camera.latency_mean_ms * 1e-3;
  c.latency_std_s = s.camera.latency_std_ms * 1e-3;
  c.drop_rate = s.camera.drop_rate;
  c.blackout_rate_hz = s.camera.blackout_rate_hz;
  c.blackout_s = s.camera.blackout_s;
  c.cam_pos_body_m = cam;
  c.pad_ned_m = {s.pad.pos_ned_m[0], s.pad.pos_ned_m[1], s.pad.pos_ned_m[2]};
  c.pad_yaw_rad = s.pad.yaw_deg * M_PI / 180;
  return c;
}

namespace {

Eigen::Isometry3d world_from_pad_of(const SyntheticCameraConfig& cfg) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(cfg.pad_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = cfg.pad_ned_m;
  return t;
}

Eigen::Isometry3d camera_from_pad_of(const SyntheticCameraConfig& cfg,
                                     const Eigen::Vector3d& pos_ned_m,
                                     const Eigen::Quaterniond& q_ned_body) {
  const Eigen::Isometry3d world_from_camera =
      geometry::camera_pose(geometry::body_pose(pos_ned_m, q_ned_body),
                            cfg.rotation_body_from_camera, cfg.cam_pos_body_m);
  return world_from_camera.inverse() * world_from_pad_of(cfg);
}

}  // namespace

geometry::PadView synthetic_pad_view(const SyntheticCameraConfig& cfg,
                                     const Eigen::Vector3d& pos_ned_m,
                                     const Eigen::Quaterniond& q_ned_body) {
  return geometry::pad_view(geometry::CameraModel(cfg.intrinsics),
                            camera_from_pad_of(cfg, pos_ned_m, q_ned_body), cfg.pad_tags,
                            cfg.visibility);
}

SyntheticCamera::SyntheticCamera(const SyntheticCameraConfig& cfg, uint64_t seed)
    : cfg_(cfg), camera_(cfg.intrinsics), rng_(seed, kCameraStream) {
  if (cfg_.blackout_rate_hz > 0)
    next_blackout_us_ =
        static_cast<uint64_t>(-std::log(1 - rng_.uniform()) / cfg_.blackout_rate_hz * 1e6);
}

bool SyntheticCamera::in_blackout(uint64_t t) const {
  return t >= blackout_start_us_ && t < blackout_end_us_;
}

void SyntheticCamera::update(uint64_t now_us, const sim::RigidBodyState& truth,
                             const Eigen::Quaterniond& /*nav_q_ned_body*/) {
  while (now_us >= next_blackout_us_) {
    blackout_start_us_ = next_blackout_us_;
    blackout_end_us_ = blackout_start_us_ + static_cast<uint64_t>(cfg_.blackout_s * 1e6);
    next_blackout_us_ = blackout_end_us_ + static_cast<uint64_t>(-std::log(1 - rng_.uniform()) /
                                                                 cfg_.blackout_rate_hz * 1e6);
  }
  if (now_us < next_frame_us_) return;
  next_frame_us_ += static_cast<uint64_t>(1e6 / cfg_.rate_hz);
  if (next_frame_us_ <= now_us) next_frame_us_ = now_us + static_cast<uint64_t>(1e6 / cfg_.rate_hz);
  ++counters_.frames;

  // Draw every random number of a frame whatever happens to it, so that one
  // disturbance does not shift the others' sequences.
  const double n1 = rng_.normal(), n2 = rng_.normal(), n3 = rng_.normal(), n4 = rng_.normal();
  const double u_drop = rng_.uniform();
  const double n_lat = rng_.normal();
  const double n_sync = rng_.normal();

  const Eigen::Matrix3d r_nb = truth.q_ned_body.toRotationMatrix();
  const Eigen::Vector3d cam_ned = truth.pos_ned_m + r_nb * cfg_.cam_pos_body_m;
  const Eigen::Vector3d m_body = r_nb.transpose() * (cfg_.pad_ned_m - cam_ned);
  const Eigen::Matrix3d r_cb = cfg_.rotation_body_from_camera.transpose();
  const double d = m_body.norm();
  const Eigen::Isometry3d camera_from_pad =
      camera_from_pad_of(cfg_, truth.pos_ned_m, truth.q_ned_body);
  if (!geometry::pad_view(camera_, camera_from_pad, cfg_.pad_tags, cfg_.visibility).seen()) {
    ++counters_.out_of_view;
    return;
  }
  if (u_drop < cfg_.drop_rate) {
    ++counters_.dropped;
    return;
  }
  if (in_blackout(now_us)) {
    ++counters_.blacked_out;
    return;
  }
  CameraObservation o;
  o.capture_us = now_us;
  o.stamp_us = static_cast<uint64_t>(
      std::max(0.0, static_cast<double>(now_us) + cfg_.timesync_sigma_us * n_sync));
  const double latency_s = std::max(0.005, cfg_.latency_mean_s + cfg_.latency_std_s * n_lat);
  o.arrival_us = std::max(now_us + static_cast<uint64_t>(latency_s * 1e6), last_arrival_us_ + 1000);
  last_arrival_us_ = o.arrival_us;
  const double s = cfg_.noise_frac * d;
  geometry::PadMeasurement& pm = o.measurement;
  pm.capture_time_us = static_cast<int64_t>(o.stamp_us);
  pm.landing_point_body_m = m_body + Eigen::Vector3d(s * n1, s * n2, s * n3);
  pm.landing_point_camera_m = r_cb * pm.landing_point_body_m;
  const Eigen::Quaterniond q_ned_pad(
      Eigen::AngleAxisd(cfg_.pad_yaw_rad + cfg_.yaw_noise_rad * n4, Eigen::Vector3d::UnitZ()));
  pm.q_body_from_pad = truth.q_ned_body.conjugate() * q_ned_pad;
  // The pad's size in the image at the true pose.
  const geometry::AngularExtent e = geometry::angular_extent(camera_from_pad, cfg_.pad_tags);
  pm.size_x_rad = e.x_rad;
  pm.size_y_rad = e.y_rad;
  in_flight_.push_back(o);
  ++counters_.delivered;
}

std::deque<CameraObservation> SyntheticCamera::take_arrived(uint64_t now_us) {
  std::deque<CameraObservation> out;
  while (!in_flight_.empty() && in_flight_.front().arrival_us <= now_us) {
    out.push_back(in_flight_.front());
    in_flight_.pop_front();
  }
  return out;
}

}  // namespace perch::hil
