// SPDX-License-Identifier: BSD-3-Clause
// Motion blur and rolling shutter by sub-frame poses.
//
// The frame is rendered once, at the reference pose (world_from_camera,
// time 0). Pixel p of row y is exposed over tau in
// [t_y - T/2, t_y + T/2], t_y = readout (y / (h - 1) - 1/2), T the exposure
// time. For N sub-frame times tau_k (midpoints of N equal slices of that
// window) the camera's pose is [R0 Exp(omega tau_k), c0 + v tau_k]; p's ray
// at that pose meets the scene's reference plane (the first pad's, else the
// ground) at X, and X projects to q_k(p) in the reference frame (the
// calibration's distortion both ways). The output is the mean over k of the
// reference frame sampled at q_k(p) (bilinear). This is exact for any
// rotation and, for translation, on the reference plane (the pads and the
// ground under them; parallax off the plane is ignored). The maps are made
// on a grid every kGrid pixels and interpolated bilinearly (the flow is
// smooth at that scale); N is the longest smear over the grid in half
// pixels (at least 1: a rolling shutter alone shifts rows without blur),
// at most kMaxSamples.
//
// A frame rendered without a motion, with motion_blur_px > 0, moves by a
// rotation about the axis perpendicular to motion_blur_angle_rad that
// carries the image centre motion_blur_px over the exposure.
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "perch/render/renderer.hpp"

namespace perch::render {
namespace {

constexpr int kGrid = 8;
constexpr int kMaxSamples = 16;

struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

Plane reference_plane(const Scene& scene) {
  Plane p;
  if (!scene.pads.empty()) {
    p.point = scene.pads.front().world_from_pad.translation();
    p.normal = scene.pads.front().world_from_pad.linear().col(2);
  } else {
    p.point = Eigen::Vector3d(0, 0, scene.ground.ground_z_m);
  }
  return p;
}

// The effective motion and exposure: the given one, or for a still frame the
// rotation that makes motion_blur_px.
struct Motion {
  CameraMotion m;
  double exposure_s = 0.0;
  double readout_s = 0.0;
  bool active() const { return exposure_s > 0.0 || readout_s > 0.0; }
};

Motion effective_motion(const std::optional<CameraMotion>& motion, const Imaging& im,
                        double focal_px) {
  Motion out;
  out.readout_s = im.readout_s;
  out.exposure_s = im.exposure_s;
  if (motion) {
    out.m = *motion;
    return out;
  }
  if (im.motion_blur_px > 0.0) {
    // Image velocity at the centre is f (-omega_y, omega_x).
    if (!(out.exposure_s > 0.0)) out.exposure_s = 0.010;
    const double w = im.motion_blur_px / (focal_px * out.exposure_s);
    out.m.angular_velocity_camera_radps = Eigen::Vector3d(
        w * std::sin(im.motion_blur_angle_rad), -w * std::cos(im.motion_blur_angle_rad), 0.0);
  } else {
    out.exposure_s = 0.0;  // still: exposure time alone blurs nothing
  }
  out.readout_s = motion || im.motion_blur_px > 0.0 ? im.readout_s : 0.0;
  return out;
}

Eigen::Isometry3d pose_at(const Eigen::Isometry3d& world_from_camera, const CameraMotion& m,
                          double tau) {
  Eigen::Isometry3d t = world_from_camera;
  const double angle = m.angular_velocity_camera_radps.norm() * tau;
  if (angle != 0.0) {
    t.linear() =
        world_from_camera.linear() *
        Eigen::AngleAxisd(angle, m.angular_velocity_camera_radps.normalized()).toRotationMatrix();
  }
  t.translation() += m.velocity_world_mps * tau;
  return t;
}

}  // namespace

// Where each grid node's ray at sub-frame slice k (of n) lands in the
// reference frame; nodes whose ray misses the plane keep their own pixel.
static void grid_map(const std::vector<Eigen::Vector3d>& rays, int gw, int gh, int height_px,
                     const geometry::CameraModel& camera, const Plane& plane,
                     const Eigen::Isometry3d& world_from_camera, const Motion& mo, int k, int n,
                     std::vector<Eigen::Vector2f>& out) {
  out.resize(static_cast<std::size_t>(gw) * gh);
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  const double slice = (k + 0.5) / n - 0.5;  // of the exposure
  for (int j = 0; j < gh; ++j) {
    const double y = std::min(j * kGrid, height_px - 1);
    const double row_t = mo.readout_s * (y / std::max(height_px - 1, 1) - 0.5);
    const Eigen::Isometry3d pose = pose_at(world_from_camera, mo.m, row_t + slice * mo.exposure_s);
    const double n_dot = plane.normal.dot(plane.point - pose.translation());
    for (int i = 0; i < gw; ++i) {
      const std::size_t idx = static_cast<std::size_t>(j) * gw + i;
      const Eigen::Vector3d d = pose.linear() * rays[idx];
      const double nd = plane.normal.dot(d);
      const Eigen::Vector2f own(static_cast<float>(i * kGrid), static_cast<float>(j * kGrid));
      out[idx] = own;
      if (std::abs(nd) < 1e-12) continue;
      const double t = n_dot / nd;
      if (!(t > 0.0)) continue;
      const Eigen::Vector3d p_ref = camera_from_world * (pose.translation() + t * d);
      if (!(p_ref.z() > 1e-6)) continue;
      out[idx] = camera.project_unchecked(p_ref).cast<float>();
    }
  }
}

Renderer::MotionPlan Renderer::motion_plan(const Scene& scene,
                                           const Eigen::Isometry3d& world_from_camera,
                                           const std::optional<CameraMotion>& motion,
                                           const Imaging& imaging) const {
  MotionPlan plan;
  const Motion mo = effective_motion(motion, imaging, calib_.fx_px);
  if (!mo.active()) return plan;
  const Plane plane = reference_plane(scene);
  // The smear: slices 0 and 1 of 2 (a quarter and three quarters of the
  // exposure), row by row.
  std::vector<Eigen::Vector2f> first, last;
  grid_map(grid_rays_, grid_w_, grid_h_, calib_.height_px, camera_, plane, world_from_camera, mo, 0,
           2, first);
  grid_map(grid_rays_, grid_w_, grid_h_, calib_.height_px, camera_, plane, world_from_camera, mo, 1,
           2, last);
  double longest = 0.0;
  for (std::size_t i = 0; i < first.size(); ++i)
    longest = std::max(longest, static_cast<double>((last[i] - first[i]).norm()));
  // Slices 0 and 1 of 2 are a half exposure apart: the whole smear is twice.
  plan.max_smear_px = 2.0 * longest;
  plan.samples = std::clamp(static_cast<int>(std::ceil(plan.max_smear_px / 0.5)), 1, kMaxSamples);
  return plan;
}

void Renderer::apply_motion(cv::Mat& radiance, const Scene& scene,
                            const Eigen::Isometry3d& world_from_camera,
                            const std::optional<CameraMotion>& motion,
                            const Imaging& imaging) const {
  const MotionPlan plan = motion_plan(scene, world_from_camera, motion, imaging);
  if (plan.samples == 0) return;
  const Motion mo = effective_motion(motion, imaging, calib_.fx_px);
  const Plane plane = reference_plane(scene);
  const int w = radiance.cols, h = radiance.rows;
  cv::Mat map_x(h, w, CV_32FC1), map_y(h, w, CV_32FC1), warped;
  cv::Mat sum = cv::Mat::zeros(h, w, CV_32FC1);
  std::vector<Eigen::Vector2f> grid;
  for (int k = 0; k < plan.samples; ++k) {
    grid_map(grid_rays_, grid_w_, grid_h_, h, camera_, plane, world_from_camera, mo, k,
             plan.samples, grid);
    // Bilinear between grid nodes (kGrid apart; the last row and column of
    // nodes lie at or beyond the image's edge).
    for (int y = 0; y < h; ++y) {
      const int j = y / kGrid;
      const float fy = static_cast<float>(y - j * kGrid) / kGrid;
      const Eigen::Vector2f* g0 = &grid[static_cast<std::size_t>(j) * grid_w_];
      const Eigen::Vector2f* g1 =
          &grid[static_cast<std::size_t>(std::min(j + 1, grid_h_ - 1)) * grid_w_];
      float* mx = map_x.ptr<float>(y);
      float* my = map_y.ptr<float>(y);
      for (int x = 0; x < w; ++x) {
        const int i = x / kGrid;
        const int i1 = std::min(i + 1, grid_w_ - 1);
        const float fx = static_cast<float>(x - i * kGrid) / kGrid;
        const Eigen::Vector2f top = g0[i] + (g0[i1] - g0[i]) * fx;
        const Eigen::Vector2f bottom = g1[i] + (g1[i1] - g1[i]) * fx;
        const Eigen::Vector2f q = top + (bottom - top) * fy;
        mx[x] = q.x();
        my[x] = q.y();
      }
    }
    cv::remap(radiance, warped, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    sum += warped;
  }
  radiance = sum * (1.0 / plan.samples);
}

}  // namespace perch::render
