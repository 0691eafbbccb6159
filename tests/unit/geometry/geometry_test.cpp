// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "perch/companion/calibration.hpp"
#include "perch/companion/camera_geometry.hpp"
#include "perch/companion/pad.hpp"
#include "perch/geometry/camera_model.hpp"
#include "perch/geometry/camera_pose.hpp"
#include "perch/geometry/pad_view.hpp"
#include "perch/geometry/tag_bitmap.hpp"

namespace perch::geometry {
namespace {

companion::Calibration c270() {
  auto c = companion::load_calibration(companion::default_calibration_path());
  EXPECT_TRUE(c.ok()) << c.error();
  return *c;
}

// A strongly distorted 8-coefficient calibration, to exercise every term.
companion::Calibration wide() {
  companion::Calibration c = c270();
  c.distortion = {-0.28, 0.09, 0.0012, -0.0008, -0.012, 0.01, -0.004, 0.002};
  return c;
}

TEST(CameraModel, ProjectsAsOpenCvDoes) {
  for (const companion::Calibration& calib : {c270(), wide()}) {
    const CameraModel cam(companion::intrinsics_of(calib));
    std::vector<cv::Point3d> pts;
    for (int i = -6; i <= 6; ++i)
      for (int j = -5; j <= 5; ++j)
        pts.emplace_back(0.06 * i, 0.05 * j, 1.0 + 0.01 * (i + j));
    std::vector<cv::Point2d> cv_px;
    cv::projectPoints(pts, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(calib.camera_matrix()),
                      calib.distortion_mat(), cv_px);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Eigen::Vector2d p = cam.project_unchecked({pts[k].x, pts[k].y, pts[k].z});
      EXPECT_NEAR(p.x(), cv_px[k].x, 1e-9);
      EXPECT_NEAR(p.y(), cv_px[k].y, 1e-9);
    }
  }
}

TEST(CameraModel, UndistortInvertsDistortAndMatchesOpenCv) {
  const companion::Calibration calib = wide();
  const CameraIntrinsics k = companion::intrinsics_of(calib);
  std::vector<cv::Point2f> px;
  for (int u = 0; u < calib.width_px; u += 37)
    for (int v = 0; v < calib.height_px; v += 41)
      px.emplace_back(static_cast<float>(u), static_cast<float>(v));
  std::vector<cv::Point2f> rays;
  cv::undistortPoints(px, rays, cv::Mat(calib.camera_matrix()), calib.distortion_mat(),
                      cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-9));
  for (std::size_t i = 0; i < px.size(); ++i) {
    const Eigen::Vector2d xy = undistort_pixel(k, {px[i].x, px[i].y});
    EXPECT_NEAR(xy.x(), rays[i].x, 2e-6);
    EXPECT_NEAR(xy.y(), rays[i].y, 2e-6);
    const Eigen::Vector2d back = distort_normalised(k, xy);
    EXPECT_NEAR(back.x(), px[i].x, 1e-4);
    EXPECT_NEAR(back.y(), px[i].y, 1e-4);
  }
}

TEST(CameraModel, FieldOfViewFromIntrinsicsAndDistortion) {
  const companion::Calibration calib = c270();
  CameraIntrinsics pinhole = companion::intrinsics_of(calib);
  pinhole.distortion = {};
  const FieldOfView f0 = field_of_view(pinhole);
  // Pinhole: 2 atan(w / 2f) about the principal point.
  const double expect_h = std::atan((calib.width_px - 0.5 - calib.cx_px) / calib.fx_px) +
                          std::atan((calib.cx_px + 0.5) / calib.fx_px);
  EXPECT_NEAR(f0.horizontal_rad, expect_h, 1e-12);
  // The C270 calibration: about 43 degrees across, not the 60 once assumed.
  const FieldOfView f = field_of_view(companion::intrinsics_of(calib));
  EXPECT_GT(f.horizontal_rad * 180 / M_PI, 38.0);
  EXPECT_LT(f.horizontal_rad * 180 / M_PI, 50.0);
  EXPECT_LT(f.vertical_rad, f.horizontal_rad);
  // Barrel distortion (k1 < 0) widens the view over the pinhole's.
  const FieldOfView fw = field_of_view(companion::intrinsics_of(wide()));
  EXPECT_GT(fw.horizontal_rad, f0.horizontal_rad);
}

TEST(CameraModel, PointsBeyondTheLensRangeAreNotInView) {
  // With k1 < 0 the polynomial folds back: a point far outside the view
  // would "project" into the image.
  const CameraModel cam(companion::intrinsics_of(wide()));
  const Eigen::Vector3d far_out(2.42, 0.0, 1.0);  // 68 degrees off axis
  const Eigen::Vector2d folded = cam.project_unchecked(far_out);
  EXPECT_TRUE(cam.in_image(folded, 0.0)) << folded.transpose();
  EXPECT_FALSE(cam.project(far_out).has_value());
  EXPECT_FALSE(cam.project({0.0, 0.0, -1.0}).has_value());
  EXPECT_TRUE(cam.project({0.1, 0.1, 1.0}).has_value());
}

TEST(CameraPose, MountAndEulerCompose) {
  const Eigen::Isometry3d body = body_pose({1, 2, -3}, 0.0, 0.0, M_PI / 2);
  Eigen::Matrix3d r;
  r << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Eigen::Isometry3d cam = camera_pose(body, r, {0.1, 0, 0.05});
  // The lever arm 0.1 m forward of a vehicle facing east is 0.1 m east.
  EXPECT_TRUE(cam.translation().isApprox(Eigen::Vector3d(1, 2.1, -2.95), 1e-12));
  // Camera z looks down.
  EXPECT_TRUE((cam.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  const Eigen::Quaterniond q(body.linear());
  EXPECT_TRUE(body_pose({1, 2, -3}, q).isApprox(body, 1e-12));
}

TEST(TagBitmap, BorderAndCodes) {
  const auto b = tag_bitmap("tag36h11", 0);
  ASSERT_TRUE(b.has_value());
  ASSERT_EQ(b->width, 10);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(b->at(0, i), 255);  // white ring
    EXPECT_EQ(b->at(i, 9), 255);
    if (i >= 1 && i <= 8) {
      EXPECT_EQ(b->at(1, i), 0);  // black border
      EXPECT_EQ(b->at(i, 8), 0);
    }
  }
  EXPECT_NE(tag_bitmap("tag36h11", 1)->modules, b->modules);
  EXPECT_FALSE(tag_bitmap("tag36h11", 587).has_value());
  EXPECT_FALSE(tag_bitmap("tag36h11", -1).has_value());
  EXPECT_FALSE(tag_bitmap("nope", 0).has_value());
}

TEST(PadView, WholeTagsAndDecodableSize) {
  auto pad = companion::load_pad(companion::default_pad_path());
  ASSERT_TRUE(pad.ok()) << pad.error();
  const CameraModel cam(companion::intrinsics_of(c270()));
  const auto tags = companion::tag_outlines(*pad);
  auto camera_from_pad_at = [](double h, double x) {
    Eigen::Isometry3d c = Eigen::Isometry3d::Identity();  // camera looking down the pad's z
    c.translation() = Eigen::Vector3d(-x, 0, h);
    return c;
  };
  // 2 m above: every tag whole; the small ones too small to decode.
  const PadView near = pad_view(cam, camera_from_pad_at(2.0, 0.0), tags);
  EXPECT_TRUE(near.seen());
  int whole = 0;
  for (const TagView& t : near.tags)
    whole += t.whole_in_view;
  EXPECT_EQ(whole, static_cast<int>(tags.size()));
  // The biggest tag's projected side is f s / h on axis.
  const double f = cam.intrinsics().fx_px;
  double biggest = 0;
  for (const TagView& t : near.tags)
    biggest = std::max(biggest, t.min_side_px);
  EXPECT_NEAR(biggest, f * 0.224 / 2.0, 0.03 * biggest);
  // Offset sideways past the half-view: nothing whole.
  EXPECT_FALSE(pad_view(cam, camera_from_pad_at(2.0, 1.5), tags).seen());
  // 40 m up: whole but too small.
  const PadView far = pad_view(cam, camera_from_pad_at(40.0, 0.0), tags);
  EXPECT_FALSE(far.seen());
  EXPECT_TRUE(far.tags[0].whole_in_view);
  // Behind the camera.
  EXPECT_FALSE(pad_view(cam, camera_from_pad_at(-2.0, 0.0), tags).seen());
  // The angular extent grows as the camera comes down.
  const AngularExtent e2 = angular_extent(camera_from_pad_at(2.0, 0.0), tags);
  const AngularExtent e4 = angular_extent(camera_from_pad_at(4.0, 0.0), tags);
  EXPECT_GT(e2.x_rad, 1.8 * e4.x_rad);
  EXPECT_GT(e2.y_rad, 0.0);
}

}  // namespace
}  // namespace perch::geometry
