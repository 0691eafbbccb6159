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
// ground under them; parallax off the plane is ignored). q(p) is mapped at
// the opening and the closing of p's exposure on a grid every kGrid pixels
// (bilinear between nodes: the flow is smooth at that scale), and q_k(p)
// lies on the segment between them (the path's curvature over one exposure
// is far below a pixel). The samples are spaced along the longest smear by
// half a pixel on a sharp frame and up to a pixel on a defocused one
// (motion_plan), at most kMaxSamples, at least 1 (a rolling shutter alone
// shifts rows without blur). Pixels whose samples cannot reach a board see
// only the ground, whose finest feature (the fine texture cell, a shadow's
// soft edge) spans several pixels: they are sampled every half of that
// feature at the ground's farthest visible depth, often once.
//
// A frame rendered without a motion, with motion_blur_px > 0, moves by a
// rotation about the axis perpendicular to motion_blur_angle_rad that
// carries the image centre motion_blur_px over the exposure.
#include <algorithm>
#include <cmath>
#include <limits>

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

// Where each grid node's ray lands in the reference frame at time
// slice x exposure after its row's reference time (slice -1/2: the row's
// exposure opens, +1/2: it closes); nodes whose ray misses the plane keep
// their own pixel.
static void grid_map(const std::vector<Eigen::Vector3d>& rays, int gw, int gh, int height_px,
                     const geometry::CameraModel& camera, const Plane& plane,
                     const Eigen::Isometry3d& world_from_camera, const Motion& mo, double slice,
                     std::vector<Eigen::Vector2f>& out) {
  out.resize(static_cast<std::size_t>(gw) * gh);
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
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

// The farthest depth (camera z, m) at which a grid node's ray meets the
// ground plane at the reference pose; infinity when any node sees past it.
static double farthest_ground_depth_m(const std::vector<Eigen::Vector3d>& rays,
                                      const Eigen::Isometry3d& world_from_camera,
                                      double ground_z_m) {
  const Eigen::Vector3d c = world_from_camera.translation();
  double farthest = 0.0;
  for (const Eigen::Vector3d& r : rays) {
    const Eigen::Vector3d d = world_from_camera.linear() * r;
    if (!(std::abs(d.z()) > 1e-12)) return std::numeric_limits<double>::infinity();
    const double t = (ground_z_m - c.z()) / d.z();  // r has z = 1: t is the depth
    if (!(t > 0.0)) return std::numeric_limits<double>::infinity();
    farthest = std::max(farthest, t);
  }
  return farthest;
}

Renderer::MotionPlan Renderer::motion_plan(const Scene& scene,
                                           const Eigen::Isometry3d& world_from_camera,
                                           const std::optional<CameraMotion>& motion,
                                           const Imaging& imaging) const {
  std::vector<Eigen::Vector2f> open, close;
  return plan_motion(scene, world_from_camera, motion, imaging, open, close);
}

Renderer::MotionPlan Renderer::plan_motion(const Scene& scene,
                                           const Eigen::Isometry3d& world_from_camera,
                                           const std::optional<CameraMotion>& motion,
                                           const Imaging& imaging,
                                           std::vector<Eigen::Vector2f>& open,
                                           std::vector<Eigen::Vector2f>& close) const {
  MotionPlan plan;
  const Motion mo = effective_motion(motion, imaging, calib_.fx_px);
  if (!mo.active()) return plan;
  const Plane plane = reference_plane(scene);
  grid_map(grid_rays_, grid_w_, grid_h_, calib_.height_px, camera_, plane, world_from_camera, mo,
           -0.5, open);
  grid_map(grid_rays_, grid_w_, grid_h_, calib_.height_px, camera_, plane, world_from_camera, mo,
           0.5, close);
  double longest = 0.0, farthest = 0.0;
  for (std::size_t i = 0; i < open.size(); ++i) {
    longest = std::max(longest, static_cast<double>((close[i] - open[i]).norm()));
    const Eigen::Vector2f own(static_cast<float>((i % grid_w_) * kGrid),
                              static_cast<float>((i / grid_w_) * kGrid));
    farthest = std::max({farthest, static_cast<double>((open[i] - own).norm()),
                         static_cast<double>((close[i] - own).norm())});
  }
  plan.max_smear_px = longest;
  plan.max_shift_px = farthest;
  // Sample spacing along the smear: half a pixel on a sharp frame; on a
  // defocused one 1.4 sigma, at most a pixel (the Gaussian leaves a ripple
  // of exp(-2 pi^2 sigma^2 / spacing^2) < 1e-4 of the edge's step).
  const double spacing = std::clamp(1.4 * imaging.defocus_sigma_px, 0.5, 1.0);
  plan.samples =
      std::clamp(static_cast<int>(std::ceil(plan.max_smear_px / spacing)), 1, kMaxSamples);
  // The ground away from the boards: its finest feature (the fine texture
  // cell, a shadow's soft edge) at its farthest visible depth, sampled
  // every half of that.
  double feature_m = scene.ground.fine_cell_m;
  if (scene.shadow) feature_m = std::min(feature_m, scene.shadow->softness_m);
  if (scene.lighting.shadow_edge)
    feature_m = std::min(feature_m, scene.lighting.shadow_edge->softness_m);
  const double depth_m =
      farthest_ground_depth_m(grid_rays_, world_from_camera, scene.ground.ground_z_m);
  const double ground_spacing = std::max(spacing, 0.5 * feature_m * calib_.fx_px / depth_m);
  plan.ground_samples =
      std::clamp(static_cast<int>(std::ceil(plan.max_smear_px / ground_spacing)), 1, plan.samples);
  return plan;
}

namespace {

// A full-resolution map from the grid, bilinear between nodes (kGrid apart;
// the last row and column of nodes lie at or beyond the image's edge): each
// row's nodes first, then kGrid pixels per node interval.
void expand_grid(const std::vector<Eigen::Vector2f>& grid, int gw, int gh, cv::Mat& map_x,
                 cv::Mat& map_y) {
  const int w = map_x.cols, h = map_x.rows;
  std::vector<float> row_x(static_cast<std::size_t>(gw)), row_y(static_cast<std::size_t>(gw));
  for (int y = 0; y < h; ++y) {
    const int j = y / kGrid;
    const float fy = static_cast<float>(y - j * kGrid) / kGrid;
    const Eigen::Vector2f* g0 = &grid[static_cast<std::size_t>(j) * gw];
    const Eigen::Vector2f* g1 = &grid[static_cast<std::size_t>(std::min(j + 1, gh - 1)) * gw];
    for (int i = 0; i < gw; ++i) {
      row_x[i] = g0[i].x() + (g1[i].x() - g0[i].x()) * fy;
      row_y[i] = g0[i].y() + (g1[i].y() - g0[i].y()) * fy;
    }
    float* mx = map_x.ptr<float>(y);
    float* my = map_y.ptr<float>(y);
    for (int i = 0; i * kGrid < w; ++i) {
      const int i1 = std::min(i + 1, gw - 1);
      const float x0 = row_x[i], dx = row_x[i1] - x0;
      const float y0 = row_y[i], dy = row_y[i1] - y0;
      const int n = std::min(kGrid, w - i * kGrid);
      for (int t = 0; t < n; ++t) {
        const float f = static_cast<float>(t) / kGrid;
        mx[i * kGrid + t] = x0 + dx * f;
        my[i * kGrid + t] = y0 + dy * f;
      }
    }
  }
}

// One thread's working images for the motion pass, kept between frames
// (render() may run on several threads at once).
struct MotionScratch {
  cv::Mat open_x, open_y, step_x, step_y, map_x, map_y, warped, sum, out;
};

// The mean over n sub-frame slices of the reference frame, in the rectangle
// `area` of the output: slice k samples at open + (k + 1/2) / n (close - open).
void mean_of_slices(const cv::Mat& reference, MotionScratch& s, int n, const cv::Rect& area) {
  cv::Mat map_x = s.map_x(area), map_y = s.map_y(area), warped = s.warped(area), sum = s.sum(area);
  for (int k = 0; k < n; ++k) {
    const double f = (k + 0.5) / n;
    cv::scaleAdd(s.step_x(area), f, s.open_x(area), map_x);
    cv::scaleAdd(s.step_y(area), f, s.open_y(area), map_y);
    cv::remap(reference, k == 0 ? sum : warped, map_x, map_y, cv::INTER_LINEAR,
              cv::BORDER_REPLICATE);
    if (k > 0) sum += warped;
  }
  cv::Mat dst = s.out(area);
  sum.convertTo(dst, CV_32FC1, 1.0 / n);
}

}  // namespace

void Renderer::apply_motion(cv::Mat& radiance, const Scene& scene,
                            const Eigen::Isometry3d& world_from_camera,
                            const std::optional<CameraMotion>& motion, const Imaging& imaging,
                            const cv::Rect& boards_px) const {
  std::vector<Eigen::Vector2f> open, close;
  const MotionPlan plan = plan_motion(scene, world_from_camera, motion, imaging, open, close);
  if (plan.samples == 0) return;
  const int w = radiance.cols, h = radiance.rows;
  thread_local MotionScratch scratch;
  MotionScratch& s = scratch;
  for (cv::Mat* m :
       {&s.open_x, &s.open_y, &s.step_x, &s.step_y, &s.map_x, &s.map_y, &s.warped, &s.sum, &s.out})
    m->create(h, w, CV_32FC1);  // no-op when the size is the same as last frame's
  expand_grid(open, grid_w_, grid_h_, s.open_x, s.open_y);
  expand_grid(close, grid_w_, grid_h_, s.step_x, s.step_y);
  cv::subtract(s.step_x, s.open_x, s.step_x);
  cv::subtract(s.step_y, s.open_y, s.step_y);
  const cv::Rect image(0, 0, w, h);
  // Pixels whose slices can reach a board get every slice; the rest of the
  // image, ground only, the ground's (fewer) slices.
  const int reach = static_cast<int>(std::ceil(plan.max_shift_px)) + 3;
  const cv::Rect detail =
      boards_px.empty() ? cv::Rect()
                        : cv::Rect(boards_px.x - reach, boards_px.y - reach,
                                   boards_px.width + 2 * reach, boards_px.height + 2 * reach) &
                              image;
  if (plan.ground_samples == plan.samples || detail == image) {
    mean_of_slices(radiance, s, plan.samples, image);
  } else if (detail.empty()) {
    mean_of_slices(radiance, s, plan.ground_samples, image);
  } else {
    mean_of_slices(radiance, s, plan.samples, detail);
    // The ground around it: the bands above and below, then either side.
    const cv::Rect bands[] = {cv::Rect(0, 0, w, detail.y),
                              cv::Rect(0, detail.br().y, w, h - detail.br().y),
                              cv::Rect(0, detail.y, detail.x, detail.height),
                              cv::Rect(detail.br().x, detail.y, w - detail.br().x, detail.height)};
    for (const cv::Rect& band : bands) {
      if (!band.empty()) mean_of_slices(radiance, s, plan.ground_samples, band);
    }
  }
  // The result replaces the frame, and the frame's buffer (made per frame
  // by render()) becomes this thread's output buffer for the next one.
  cv::swap(radiance, s.out);
}

}  // namespace perch::render
