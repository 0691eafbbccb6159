// SPDX-License-Identifier: BSD-3-Clause
// Clutter frames with no pad in them, for the false-tag checks (issue 14):
// textured ground from hil/render with tags of other families (tag25h9,
// tag16h5, drawn from libapriltag's bit patterns) and foreign tag36h11 ids
// lying on it, plus random shapes painted over the linear frame: filled
// rectangles and polygons, lines, checkerboards, and tag-like grids (a
// black border around random modules, 6x6 or 4x4, warped by a random
// homography), then a camera imaging chain (imaging_chain.hpp). Any pad id
// detected in such a frame is a false tag.
#pragma once

#include <random>

#include "imaging_chain.hpp"
#include "pad_views.hpp"

namespace perch::testing {

struct ClutterFrame {
  cv::Mat image;  // after the imaging chain
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
};

inline void paint_tag_like_grid(cv::Mat& img, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const int data = uni(rng) < 0.5 ? 6 : 4;
  const int total = data + 4;  // white ring, black border, data, border, ring
  const int k = 8;             // px per module of the patch
  cv::Mat patch(total * k, total * k, CV_8UC1, cv::Scalar(224));
  cv::rectangle(patch, cv::Rect(k, k, (total - 2) * k, (total - 2) * k), cv::Scalar(15),
                cv::FILLED);
  for (int y = 0; y < data; ++y) {
    for (int x = 0; x < data; ++x) {
      if (uni(rng) < 0.5) {
        cv::rectangle(patch, cv::Rect((x + 2) * k, (y + 2) * k, k, k), cv::Scalar(224), cv::FILLED);
      }
    }
  }
  // A call's arguments are drawn in statements of their own, in x86-64's
  // order: the order in which they are evaluated is unspecified (GCC takes
  // them right to left on x86-64, left to right on aarch64), and the clutter
  // set must be the same frames on both.
  const double side = 12 + 100 * uni(rng) * uni(rng);
  const float cy = static_cast<float>(img.rows * uni(rng));
  const cv::Point2f c(static_cast<float>(img.cols * uni(rng)), cy);
  const double a = 2 * M_PI * uni(rng);
  cv::Point2f src[4] = {{0, 0},
                        {static_cast<float>(patch.cols), 0},
                        {static_cast<float>(patch.cols), static_cast<float>(patch.rows)},
                        {0, static_cast<float>(patch.rows)}};
  cv::Point2f dst[4];
  for (int i = 0; i < 4; ++i) {
    const double ang = a + M_PI / 4 + i * M_PI / 2;
    const double r = side / std::sqrt(2.0) * (0.85 + 0.3 * uni(rng));
    dst[i] = c + cv::Point2f(static_cast<float>(r * std::cos(ang)),
                             static_cast<float>(r * std::sin(ang)));
  }
  const cv::Mat h = cv::getPerspectiveTransform(src, dst);
  cv::Mat mask(patch.size(), CV_8UC1, cv::Scalar(255)), warped, warped_mask;
  cv::warpPerspective(patch, warped, h, img.size(), cv::INTER_LINEAR);
  cv::warpPerspective(mask, warped_mask, h, img.size(), cv::INTER_NEAREST);
  warped.copyTo(img, warped_mask);
}

inline void paint_clutter(cv::Mat& img, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  // Draws sequenced in x86-64's order, as in paint_tag_like_grid.
  auto pt = [&] {
    const int y = static_cast<int>(img.rows * uni(rng));
    return cv::Point(static_cast<int>(img.cols * uni(rng)), y);
  };
  auto shade = [&] {
    return cv::Scalar(uni(rng) < 0.5 ? 10 + 40 * uni(rng) : 150 + 90 * uni(rng));
  };
  const int shapes = 3 + static_cast<int>(8 * uni(rng));
  for (int i = 0; i < shapes; ++i) {
    const double kind = uni(rng);
    if (kind < 0.25) {
      const cv::Scalar colour = shade();
      const cv::Point b = pt();
      cv::rectangle(img, cv::Rect(pt(), b), colour, cv::FILLED);
    } else if (kind < 0.4) {
      std::vector<cv::Point> poly{pt(), pt(), pt(), pt()};
      cv::fillConvexPoly(img, poly, shade());
    } else if (kind < 0.55) {
      const int width = 1 + static_cast<int>(6 * uni(rng));
      const cv::Scalar colour = shade();
      const cv::Point b = pt();
      cv::line(img, pt(), b, colour, width);
    } else if (kind < 0.7) {
      const cv::Point o = pt();
      const int cell = 3 + static_cast<int>(20 * uni(rng));
      for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
          if ((x + y) % 2) continue;
          cv::rectangle(img, cv::Rect(o.x + x * cell, o.y + y * cell, cell, cell), cv::Scalar(20),
                        cv::FILLED);
        }
      }
    } else {
      paint_tag_like_grid(img, rng);
    }
  }
}

// One clutter frame seen from 0.5..12 m, tilt <= 25 deg.
inline ClutterFrame make_clutter_frame(const DefaultPad& s, const Degradation& d,
                                       std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double h = 0.5 + 11.5 * uni(rng) * uni(rng);
  const double tilt = 25.0 * M_PI / 180 * std::sqrt(uni(rng));
  const double dir = 2 * M_PI * uni(rng);
  Eigen::Isometry3d body = render::body_pose({0, 0, -h}, tilt * std::cos(dir), tilt * std::sin(dir),
                                             2 * M_PI * uni(rng));
  render::Scene scene;
  scene.ground.seed = rng();
  const int tags = 2 + static_cast<int>(6 * uni(rng));
  for (int i = 0; i < tags; ++i) {
    render::TagPlacement t;
    const double fam = uni(rng);
    if (fam < 0.35) {
      t.family = "tag25h9";
      t.id = static_cast<int>(35 * uni(rng));
    } else if (fam < 0.7) {
      t.family = "tag16h5";
      t.id = static_cast<int>(30 * uni(rng));
    } else {
      t.family = "tag36h11";
      t.id = 4 + static_cast<int>(583 * uni(rng));  // not the default pad's 0..3
    }
    t.side_m = (0.03 + 0.3 * uni(rng)) * std::max(0.3, h / 3.0);
    const double spread = 0.35 * h;
    t.world_from_tag = Eigen::Isometry3d::Identity();
    t.world_from_tag.rotate(Eigen::AngleAxisd(2 * M_PI * uni(rng), Eigen::Vector3d::UnitZ()));
    const double ty = spread * (2 * uni(rng) - 1);  // sequenced, y first (x86-64's order)
    t.world_from_tag.translation() = Eigen::Vector3d(spread * (2 * uni(rng) - 1), ty, 0.0);
    scene.tags.push_back(t);
  }
  const Eigen::Isometry3d cam = render::camera_pose(body, s.mount);
  cv::Mat lin = s.renderer.render(scene, cam, linear_sharp_imaging(), rng());
  paint_clutter(lin, rng);
  return {degrade(lin, d, rng), body};
}

}  // namespace perch::testing
