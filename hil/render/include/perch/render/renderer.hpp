// SPDX-License-Identifier: BSD-3-Clause
// Camera renderer: what a calibrated camera sees of AprilTag pads lying on a
// textured ground (and of extra tags anywhere in the world).
//
// Geometry. World frame: local NED, the ground is the plane z = ground_z_m
// (z down, so a camera 3 m up has z = -3 + ground_z_m). Each surface (pad
// board, single tag) has its own frame: its plane is z = 0, z points into the
// surface, coordinates (x, y) as in the pad frame (perch/companion/pad.hpp).
// A camera pose is world_from_camera with the OpenCV camera frame.
//
// Inverse mapping. For every sample of the image the undistorted normalised
// ray r = (x_n, y_n, 1) is precomputed once per calibration
// (cv::undistortPoints inverts the plumb-bob model). A plane with
// camera_from_surface = (R, o) is hit at depth t = (n.o) / (n.r), n = R e_z,
// and its surface coordinates are q = t R^T r - R^T o: a plane homography
// per sample, no ray casting of a scene. The nearest surface whose extent
// contains q wins (pads over the ground at equal depth).
//
// Sampling. Pass 1 takes one sample per pixel centre: boards are hit
// exactly inside their projected bounding boxes, the ground (smooth at
// pixel scale) is shaded on every other pixel centre and interpolated
// bilinearly. Pass 2 supersamples (supersample^2 per pixel) only the pixels
// inside the boards' boxes whose 3x3 neighbourhood of centres does not see
// one class (ground, paper, ink, sky: an edge passes), and every pixel of a
// tag whose modules are under 2 px (centres alone would alias it).
//
// Radiometry. albedo (ink 0.06, paper 0.88, ground value noise 0.25..0.6)
// x illumination (1, times the scene's lighting where the ray crosses the
// ground plane: the shadow disc, a straight shadow edge, a linear gradient)
// x exposure x 255 x vignetting, then the imaging chain of imaging.hpp
// (defocus, sub-frame motion and rolling shutter, shot and read noise drawn
// from a table of N(0, 1) values made once per renderer and read from an
// offset set by the seed, tone curve, 8 bits, JPEG).
// Deterministic: the ground texture depends on ground.seed, the noise on
// the seed given to render().
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "perch/companion/calibration.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/geometry/camera_model.hpp"
#include "perch/geometry/camera_pose.hpp"
#include "perch/render/imaging.hpp"

namespace perch::render {

struct PadPlacement {
  companion::PadLayout pad;
  Eigen::Isometry3d world_from_pad = Eigen::Isometry3d::Identity();
  double margin_m = 0.02;  // white board around the tags' outer squares
};

// A lone tag (on another vehicle, a wall...): a one-tag pad whose board is
// exactly its white border.
struct TagPlacement {
  std::string family = "tag36h11";
  int id = 0;
  double side_m = 0.1;
  Eigen::Isometry3d world_from_tag = Eigen::Isometry3d::Identity();
};

struct GroundConfig {
  double ground_z_m = 0.0;
  uint64_t seed = 1;
  double coarse_cell_m = 0.37;  // value-noise lattice pitches
  double fine_cell_m = 0.043;
  double albedo_mean = 0.42;
  double albedo_contrast = 0.16;
};

// A soft dark disc on the ground plane (e.g. the vehicle's own shadow).
struct Shadow {
  Eigen::Vector2d centre_ned_m = Eigen::Vector2d::Zero();
  double radius_m = 0.4;
  double factor = 0.45;  // illumination inside
  double softness_m = 0.05;
};

// A straight-edged shadow (a structure's, a mast's) across the ground: the
// illumination is `factor` on the side the normal points to, with a soft
// edge of `softness_m`.
struct ShadowEdge {
  Eigen::Vector2d point_ned_m = Eigen::Vector2d::Zero();  // on the edge
  double normal_rad = 0.0;                                // towards the shadow, from north
  double factor = 0.5;
  double softness_m = 0.03;
};

// Uneven light across the ground plane: 1 + gradient_per_m (d . (p - origin))
// along direction_rad from north (clamped at 0), times the shadows.
struct Lighting {
  double gradient_per_m = 0.0;
  double direction_rad = 0.0;
  Eigen::Vector2d origin_ned_m = Eigen::Vector2d::Zero();
  std::optional<ShadowEdge> shadow_edge;
};

struct Scene {
  std::vector<PadPlacement> pads;
  std::vector<TagPlacement> tags;
  GroundConfig ground;
  std::optional<Shadow> shadow;
  Lighting lighting;
};

// How the camera moves during the exposure: its linear velocity (world
// frame) and angular velocity (camera frame), constant over the frame. The
// sub-frame pose at time tau from the frame's reference time is
// world_from_camera(tau) = [R0 Exp(omega tau), c0 + v tau].
struct CameraMotion {
  Eigen::Vector3d velocity_world_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_camera_radps = Eigen::Vector3d::Zero();
};

struct RendererOptions {
  int supersample = 2;  // samples per pixel along each axis (anti-aliasing)
};

class Renderer {
 public:
  // Precomputes the undistorted ray of every sample (~0.1 s at 640x480).
  explicit Renderer(companion::Calibration calib, RendererOptions options = {});

  const companion::Calibration& calibration() const { return calib_; }

  // One 8-bit gray frame of width x height of the calibration, through the
  // imaging chain (imaging.hpp). world_from_camera is the pose at the
  // frame's reference time (the middle of the exposure of the middle row);
  // without a motion a still camera (motion_blur_px then smears it).
  cv::Mat render(const Scene& scene, const Eigen::Isometry3d& world_from_camera,
                 const Imaging& imaging, uint64_t noise_seed) const {
    return render(scene, world_from_camera, std::nullopt, imaging, noise_seed);
  }
  cv::Mat render(const Scene& scene, const Eigen::Isometry3d& world_from_camera,
                 const std::optional<CameraMotion>& motion, const Imaging& imaging,
                 uint64_t noise_seed) const;

  // The motion of the last stage of the chain for a frame: how many
  // sub-frame poses, and the longest image displacement (px) over the
  // exposure (for tests and benchmarks).
  struct MotionPlan {
    int samples = 0;         // 0: no motion term; where a board can be seen
    int ground_samples = 0;  // elsewhere (the ground alone), <= samples
    double max_smear_px = 0.0;
    double max_shift_px = 0.0;  // farthest a sample lies from its pixel
  };
  MotionPlan motion_plan(const Scene& scene, const Eigen::Isometry3d& world_from_camera,
                         const std::optional<CameraMotion>& motion, const Imaging& imaging) const;

  // Pixel of a world point (with distortion, perch::geometry's model);
  // nullopt behind the camera (no field-of-view check: see CameraModel).
  std::optional<Eigen::Vector2d> project(const Eigen::Isometry3d& world_from_camera,
                                         const Eigen::Vector3d& point_world_m) const;

 private:
  companion::Calibration calib_;
  geometry::CameraModel camera_;
  RendererOptions options_;
  std::vector<cv::Point2f> rays_;           // normalised (x, y) per sample, row major
  std::vector<cv::Point2f> centre_rays_;    // per pixel centre
  std::vector<cv::Point2f> ground_rays_;    // every other pixel centre (ground nodes)
  std::vector<float> gaussian_;             // N(0, 1) draws for the sensor noise
  std::vector<Eigen::Vector3d> grid_rays_;  // every kGrid-th pixel, for the motion maps
  int grid_w_ = 0;
  int grid_h_ = 0;
  // render() is these passes in turn (renderer.cpp): the geometry and
  // visibility of the ground and the boards, the shading of the pixel
  // centres, the supersampling of the edges, and the imaging chain (defocus,
  // motion, noise, tone, JPEG).
  struct Frame;
  Frame frame_geometry(const Scene& scene, const Eigen::Isometry3d& world_from_camera,
                       const Imaging& imaging) const;
  void add_board(Frame& frame, const companion::PadLayout& pad,
                 const Eigen::Isometry3d& world_from_camera,
                 const Eigen::Isometry3d& camera_from_world,
                 const Eigen::Isometry3d& world_from_pad, double margin_m) const;
  void shade_centres(const Frame& frame, cv::Mat& radiance, cv::Mat& classes) const;
  void supersample_edges(const Frame& frame, const cv::Mat& classes, cv::Mat& radiance) const;
  cv::Mat develop(cv::Mat& radiance, const Scene& scene, const Eigen::Isometry3d& world_from_camera,
                  const std::optional<CameraMotion>& motion, const Imaging& imaging,
                  uint64_t noise_seed, const cv::Rect& boards_px) const;
  void add_noise(cv::Mat& radiance, const Imaging& imaging, uint64_t noise_seed) const;
  cv::Mat tone_and_quantise(const cv::Mat& radiance, const Imaging& imaging) const;
  // The sub-frame warp (render_motion.cpp): motion_plan with the grid maps
  // of where each node's ray lands as its row's exposure opens and closes,
  // which apply_motion warps with.
  MotionPlan plan_motion(const Scene& scene, const Eigen::Isometry3d& world_from_camera,
                         const std::optional<CameraMotion>& motion, const Imaging& imaging,
                         std::vector<Eigen::Vector2f>& open,
                         std::vector<Eigen::Vector2f>& close) const;
  void apply_motion(cv::Mat& radiance, const Scene& scene,
                    const Eigen::Isometry3d& world_from_camera,
                    const std::optional<CameraMotion>& motion, const Imaging& imaging,
                    const cv::Rect& boards_px) const;
  // Tag bitmaps by (family, id), made on first use (render() is const and
  // may run on several threads: the cache is locked).
  cv::Mat cached_bitmap(const std::string& family, int id) const;
  mutable std::map<std::pair<std::string, int>, cv::Mat> bitmaps_;
  mutable std::mutex bitmaps_mutex_;
  int sample_w_ = 0;
  int sample_h_ = 0;
};

// An 8-bit gray frame encoded as JPEG at `quality` (1..100) and decoded
// (OpenCV's libjpeg), as an MJPEG webcam's frames arrive.
cv::Mat jpeg_round_trip(const cv::Mat& gray, int quality);

// world_from_camera of a camera on a vehicle: world_from_body (NED, FRD)
// composed with the mount (rotation + lever arm), geometry::camera_pose.
Eigen::Isometry3d camera_pose(const Eigen::Isometry3d& world_from_body,
                              const companion::CameraMount& mount);

// The camera's motion during an exposure from the body's: the body's
// velocity plus the lever arm's (world frame), and the body rates in camera
// axes.
CameraMotion camera_motion(const Eigen::Quaterniond& q_ned_body, const Eigen::Vector3d& vel_ned_mps,
                           const Eigen::Vector3d& rate_body_radps,
                           const companion::CameraMount& mount);

// world_from_body from a position and ZYX Euler angles (geometry::body_pose).
using geometry::body_pose;

}  // namespace perch::render
