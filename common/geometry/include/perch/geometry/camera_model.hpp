// SPDX-License-Identifier: BSD-3-Clause
// The camera model shared by the companion and the simulator: a pinhole with
// OpenCV's plumb-bob (and rational) distortion, no OpenCV needed.
//
// Camera frame (DESIGN.md): x right, y down, z out of the lens. A point
// p_cam = (X, Y, Z), Z > 0, has the normalised coordinates (x, y) = (X/Z, Y/Z)
// and, with r^2 = x^2 + y^2,
//   x' = x (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6)
//        + 2 p1 x y + p2 (r^2 + 2 x^2)
//   y' = y (same radial factor) + p1 (r^2 + 2 y^2) + 2 p2 x y
//   pixel (u, v) = (fx x' + cx, fy y' + cy)
// term for term as cv::projectPoints computes it (which, like
// cv::undistortPoints, ignores the camera matrix's skew: so does this model,
// so that the renderer's rays and this projection are one model).
//
// Field of view. The distortion polynomial folds back beyond the lens's
// range: a point far outside the view can project into the image. Every
// pixel of the image undistorts to a normalised radius at most r_max (that
// of the farthest image corner), so a point is in view only when its
// normalised radius is within r_max and its distorted pixel is in the image.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace perch::geometry {

struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  // k1 k2 p1 p2 [k3 [k4 k5 k6]], OpenCV's order; missing terms are zero.
  std::array<double, 8> distortion{};
};

// k1 k2 p1 p2 [k3 [k4 k5 k6]] from a list of 4, 5 or 8 (fewer: padded with
// zeros; further terms, which this model does not have, are ignored).
std::array<double, 8> distortion_of(const std::vector<double>& coefficients);

// Distorted pixel of a normalised point (x, y) (no field-of-view check).
Eigen::Vector2d distort_normalised(const CameraIntrinsics& k, const Eigen::Vector2d& xy);

// Normalised point of a pixel (the inverse of distort_normalised, by the
// fixed-point iteration cv::undistortPoints uses; `iterations` as there).
Eigen::Vector2d undistort_pixel(const CameraIntrinsics& k, const Eigen::Vector2d& pixel,
                                int iterations = 20);

struct FieldOfView {
  double horizontal_rad = 0.0;  // through the principal point, edge to edge
  double vertical_rad = 0.0;
  double max_normalised_radius = 0.0;  // r_max of the farthest image corner
};

FieldOfView field_of_view(const CameraIntrinsics& k);

class CameraModel {
 public:
  explicit CameraModel(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return k_; }
  const FieldOfView& fov() const { return fov_; }

  // Distorted pixel of a camera-frame point; nullopt behind the camera
  // (Z <= 1e-6 m) or beyond the field of view (normalised radius > r_max,
  // where the polynomial is no longer the lens).
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_camera_m) const;
  // The same without the field-of-view check, for points known in view.
  Eigen::Vector2d project_unchecked(const Eigen::Vector3d& p_camera_m) const;

  // Whether a pixel lies inside the image with `margin_px` to spare
  // (pixel centres at integer coordinates: the image spans -0.5 .. w - 0.5).
  bool in_image(const Eigen::Vector2d& pixel, double margin_px) const;

 private:
  CameraIntrinsics k_;
  FieldOfView fov_;
};

}  // namespace perch::geometry
