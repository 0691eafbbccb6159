// SPDX-License-Identifier: BSD-3-Clause
#include "perch/geometry/camera_model.hpp"

#include <algorithm>
#include <cmath>

namespace perch::geometry {

std::array<double, 8> distortion_of(const std::vector<double>& coefficients) {
  std::array<double, 8> d{};
  for (std::size_t i = 0; i < d.size() && i < coefficients.size(); ++i)
    d[i] = coefficients[i];
  return d;
}

Eigen::Vector2d distort_normalised(const CameraIntrinsics& k, const Eigen::Vector2d& xy) {
  const auto& d = k.distortion;
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double a1 = 2 * x * y, a2 = r2 + 2 * x * x, a3 = r2 + 2 * y * y;
  const double cdist = 1 + d[0] * r2 + d[1] * r4 + d[4] * r6;
  const double icdist2 = 1.0 / (1 + d[5] * r2 + d[6] * r4 + d[7] * r6);
  const double xd = x * cdist * icdist2 + d[2] * a1 + d[3] * a2;
  const double yd = y * cdist * icdist2 + d[2] * a3 + d[3] * a1;
  return {xd * k.fx_px + k.cx_px, yd * k.fy_px + k.cy_px};
}

Eigen::Vector2d undistort_pixel(const CameraIntrinsics& k, const Eigen::Vector2d& pixel,
                                int iterations) {
  const auto& d = k.distortion;
  const double x0 = (pixel.x() - k.cx_px) / k.fx_px;
  const double y0 = (pixel.y() - k.cy_px) / k.fy_px;
  double x = x0, y = y0;
  for (int i = 0; i < iterations; ++i) {
    const double r2 = x * x + y * y;
    const double icdist =
        (1 + ((d[7] * r2 + d[6]) * r2 + d[5]) * r2) / (1 + ((d[4] * r2 + d[1]) * r2 + d[0]) * r2);
    const double dx = 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
    const double dy = d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
    x = (x0 - dx) * icdist;
    y = (y0 - dy) * icdist;
  }
  return {x, y};
}

FieldOfView field_of_view(const CameraIntrinsics& k) {
  FieldOfView f;
  const double w = k.width_px - 1.0, h = k.height_px - 1.0;
  const Eigen::Vector2d left = undistort_pixel(k, {-0.5, k.cy_px});
  const Eigen::Vector2d right = undistort_pixel(k, {w + 0.5, k.cy_px});
  const Eigen::Vector2d top = undistort_pixel(k, {k.cx_px, -0.5});
  const Eigen::Vector2d bottom = undistort_pixel(k, {k.cx_px, h + 0.5});
  f.horizontal_rad = std::atan(right.x()) - std::atan(left.x());
  f.vertical_rad = std::atan(bottom.y()) - std::atan(top.y());
  for (const Eigen::Vector2d& c :
       {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(w + 0.5, -0.5), Eigen::Vector2d(-0.5, h + 0.5),
        Eigen::Vector2d(w + 0.5, h + 0.5)})
    f.max_normalised_radius = std::max(f.max_normalised_radius, undistort_pixel(k, c).norm());
  return f;
}

CameraModel::CameraModel(const CameraIntrinsics& intrinsics)
    : k_(intrinsics), fov_(field_of_view(intrinsics)) {}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 1e-6)) return std::nullopt;
  const Eigen::Vector2d xy(p.x() / p.z(), p.y() / p.z());
  // A hair of slack: a pixel on the image's corner undistorts to r_max.
  if (xy.norm() > fov_.max_normalised_radius * (1.0 + 1e-6)) return std::nullopt;
  return distort_normalised(k_, xy);
}

Eigen::Vector2d CameraModel::project_unchecked(const Eigen::Vector3d& p) const {
  return distort_normalised(k_, {p.x() / p.z(), p.y() / p.z()});
}

bool CameraModel::in_image(const Eigen::Vector2d& px, double margin_px) const {
  return px.x() >= -0.5 + margin_px && px.y() >= -0.5 + margin_px &&
         px.x() <= k_.width_px - 0.5 - margin_px && px.y() <= k_.height_px - 0.5 - margin_px;
}

}  // namespace perch::geometry
