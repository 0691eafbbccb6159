// SPDX-License-Identifier: BSD-3-Clause
// The renderer against libapriltag itself: bitmaps equal the library's, the
// rendered pad is detected with corners where the geometry says, frames are
// deterministic for a seed.
#include <gtest/gtest.h>

#include <map>

extern "C" {
#include <apriltag.h>
#include <tag36h11.h>
}

#include "perch/render/renderer.hpp"
#include "perch/render/tag_bitmap.hpp"

namespace perch::render {
namespace {

using companion::Calibration;
using companion::PadLayout;

struct Detected {
  int id;
  int hamming;
  std::array<Eigen::Vector2d, 4> corners;
};

std::vector<Detected> detect(const cv::Mat& gray) {
  apriltag_family_t* fam = tag36h11_create();
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family_bits(td, fam, 0);
  td->quad_decimate = 1.0f;
  td->nthreads = 1;
  image_u8_t im{gray.cols, gray.rows, static_cast<int32_t>(gray.step[0]),
                const_cast<uint8_t*>(gray.ptr<uint8_t>())};
  zarray_t* dets = apriltag_detector_detect(td, &im);
  std::vector<Detected> out;
  for (int i = 0; i < zarray_size(dets); ++i) {
    apriltag_detection_t* d;
    zarray_get(dets, i, &d);
    Detected x{d->id, d->hamming, {}};
    // libapriltag puts pixel centres at +0.5 (pixel (0,0) spans [0,1]);
    // OpenCV, and the renderer, put them at integers.
    for (int k = 0; k < 4; ++k)
      x.corners[k] = {d->p[k][0] - 0.5, d->p[k][1] - 0.5};
    out.push_back(x);
  }
  apriltag_detections_destroy(dets);
  apriltag_detector_destroy(td);
  tag36h11_destroy(fam);
  return out;
}

Calibration calib() {
  auto c = companion::load_calibration(companion::default_calibration_path());
  EXPECT_TRUE(c.ok()) << c.error();
  return *c;
}

PadLayout pad() {
  auto p = companion::load_pad(companion::default_pad_path());
  EXPECT_TRUE(p.ok()) << p.error();
  return *p;
}

TEST(TagBitmap, EqualsLibapriltagsOwnRendering) {
  apriltag_family_t* fam = tag36h11_create();
  for (int id : {0, 1, 2, 3, 17, 586}) {
    auto mine = tag_bitmap("tag36h11", id);
    ASSERT_TRUE(mine.ok()) << mine.error();
    image_u8_t* ref = apriltag_to_image(fam, id);
    ASSERT_EQ(mine->rows, ref->height);
    ASSERT_EQ(mine->cols, ref->width);
    for (int y = 0; y < ref->height; ++y) {
      for (int x = 0; x < ref->width; ++x) {
        ASSERT_EQ(mine->at<uint8_t>(y, x), ref->buf[y * ref->stride + x])
            << "id " << id << " module " << x << "," << y;
      }
    }
    // image_u8_destroy is not exported by Debian's libapriltag; it frees
    // the pixel buffer and the header, both calloc'ed.
    free(ref->buf);
    free(ref);
  }
  tag36h11_destroy(fam);
  EXPECT_FALSE(tag_bitmap("tag36h11", 587).ok());
  EXPECT_FALSE(tag_bitmap("nosuch", 0).ok());
}

TEST(Renderer, PadIsDetectedWithCornersWhereGeometrySays) {
  const Renderer renderer(calib());
  Scene scene;
  scene.pads.push_back({pad(), Eigen::Isometry3d::Identity(), 0.02});
  // 1.5 m above the landing point, yawed and tilted a little.
  const Eigen::Isometry3d cam =
      camera_pose(body_pose({0.0, 0.0, -1.5}, 0.05, -0.08, 0.4), companion::default_mount());
  const cv::Mat frame = renderer.render(scene, cam, Imaging{}, 7);
  ASSERT_EQ(frame.cols, 640);
  ASSERT_EQ(frame.rows, 480);
  const auto dets = detect(frame);
  std::map<int, Detected> by_id;
  for (const auto& d : dets)
    by_id[d.id] = d;
  // 22.4, 11.2 and 5.6 cm tags are all whole and large at 1.5 m.
  for (int id : {0, 1, 2}) {
    ASSERT_TRUE(by_id.count(id)) << "tag " << id << " not detected";
    const auto* tag = scene.pads[0].pad.find(id);
    const auto corners = companion::tag_corners_pad_m(*tag, tag->side_m);
    for (int k = 0; k < 4; ++k) {
      auto px = renderer.project(cam, corners[k]);
      ASSERT_TRUE(px.has_value());
      EXPECT_LT((*px - by_id[id].corners[k]).norm(), 0.2)
          << "tag " << id << " corner " << k << " d " << (by_id[id].corners[k] - *px).transpose();
    }
  }
}

TEST(Renderer, DeterministicForASeedAndNoiseDependsOnIt) {
  const Renderer renderer(calib());
  Scene scene;
  scene.pads.push_back({pad(), Eigen::Isometry3d::Identity(), 0.02});
  scene.shadow = Shadow{};
  const Eigen::Isometry3d cam =
      camera_pose(body_pose({0.3, -0.2, -3.0}, 0.0, 0.1, 1.0), companion::default_mount());
  const cv::Mat a = renderer.render(scene, cam, Imaging{}, 42);
  const cv::Mat b = renderer.render(scene, cam, Imaging{}, 42);
  const cv::Mat c = renderer.render(scene, cam, Imaging{}, 43);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_INF), 0.0);
}

TEST(Renderer, ShadowExposureAndExtraTags) {
  const Renderer renderer(calib());
  Scene scene;
  // A lone tag 1 m above the ground (on another vehicle), seen from 4 m.
  TagPlacement other;
  other.id = 42;
  other.side_m = 0.3;
  other.world_from_tag.translation() = Eigen::Vector3d(0.0, 0.0, -1.0);
  scene.tags.push_back(other);
  const Eigen::Isometry3d cam =
      camera_pose(body_pose({0.0, 0.0, -4.0}, 0.0, 0.0, 0.0), companion::default_mount());
  Imaging clean;
  clean.noise_sigma_dn = 0.0;
  const cv::Mat lit = renderer.render(scene, cam, clean, 1);
  const auto dets = detect(lit);
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].id, 42);
  // The tag is at 3 m from the camera, so it spans fx * 0.3 / 3 px.
  const double span = (dets[0].corners[0] - dets[0].corners[1]).norm();
  EXPECT_NEAR(span, calib().fx_px * 0.3 / 3.0, 2.0);

  scene.shadow = Shadow{{1.0, 1.0}, 0.8, 0.4, 0.05};
  const cv::Mat shaded = renderer.render(scene, cam, clean, 1);
  auto px = renderer.project(cam, {1.0, 1.0, 0.0});
  ASSERT_TRUE(px.has_value());
  const cv::Rect patch(static_cast<int>(px->x()) - 5, static_cast<int>(px->y()) - 5, 10, 10);
  EXPECT_LT(cv::mean(shaded(patch))[0], 0.5 * cv::mean(lit(patch))[0]);

  Imaging bright = clean;
  bright.exposure = 1.5;
  EXPECT_GT(cv::mean(renderer.render(scene, cam, bright, 1))[0], 1.3 * cv::mean(shaded)[0]);
}

}  // namespace
}  // namespace perch::render
