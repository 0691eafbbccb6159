// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/corner_refiner.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace perch::companion {
namespace {

// The template's black-border corners in libapriltag's p[0..3] order.
std::array<cv::Point2f, 4> border_corners(const TagTemplate& t) {
  const float k = static_cast<float>(t.px_per_module);
  const float lo = static_cast<float>(t.border_start_module) * k - 0.5f;
  const float hi = static_cast<float>(t.border_start_module + t.width_at_border) * k - 0.5f;
  return {cv::Point2f(lo, hi), cv::Point2f(hi, hi), cv::Point2f(hi, lo), cv::Point2f(lo, lo)};
}

cv::Point2d apply(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

}  // namespace

TagTemplate make_tag_template(const cv::Mat& bitmap, int width_at_border, int px_per_module) {
  TagTemplate t;
  t.px_per_module = std::max(1, px_per_module);
  t.width_at_border = width_at_border;
  t.border_start_module = (bitmap.cols - width_at_border) / 2;
  cv::Mat binary = bitmap != 0;  // 0 / 255
  cv::resize(binary, t.image, cv::Size(), t.px_per_module, t.px_per_module, cv::INTER_NEAREST);
  return t;
}

std::optional<RefinedCorners> refine_corners(const cv::Mat& gray, const TagTemplate& tmpl,
                                             const std::array<cv::Point2d, 4>& corners_px,
                                             const CornerRefineConfig& config) {
  if (gray.type() != CV_8UC1 || tmpl.image.empty()) return std::nullopt;
  double side_px = 0.0;
  for (int k = 0; k < 4; ++k)
    side_px += 0.25 * cv::norm(corners_px[k] - corners_px[(k + 1) % 4]);
  const double template_px_per_image_px = tmpl.px_per_module * tmpl.width_at_border / side_px;
  // The template without the outer half of the white ring, whose
  // surroundings are unknown, seen through a blur of sigma image px.
  const int cut = tmpl.px_per_module / 2;
  cv::Mat sharp;
  tmpl.image(cv::Rect(cut, cut, tmpl.image.cols - 2 * cut, tmpl.image.rows - 2 * cut))
      .convertTo(sharp, CV_32F);
  auto blurred = [&](double sigma_px) {
    cv::Mat out;
    const double s = sigma_px * template_px_per_image_px;
    if (s > 0.1) {
      cv::GaussianBlur(sharp, out, cv::Size(0, 0), s, s, cv::BORDER_REPLICATE);
    } else {
      out = sharp.clone();
    }
    return out;
  };

  auto model = border_corners(tmpl);
  for (auto& m : model)
    m -= cv::Point2f(static_cast<float>(cut), static_cast<float>(cut));
  std::array<cv::Point2f, 4> image;
  for (int k = 0; k < 4; ++k)
    image[k] =
        cv::Point2f(static_cast<float>(corners_px[k].x), static_cast<float>(corners_px[k].y));
  const cv::Matx33d h0(cv::getPerspectiveTransform(model.data(), image.data()));

  // The image crop holding the template plus a margin for the alignment's
  // moves.
  const double e = sharp.cols - 0.5;
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const cv::Point2d& c :
       {cv::Point2d(-0.5, -0.5), cv::Point2d(e, -0.5), cv::Point2d(e, e), cv::Point2d(-0.5, e)}) {
    const cv::Point2d p = apply(h0, c);
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  constexpr int kMargin = 3;
  const cv::Rect crop(static_cast<int>(std::floor(x0)) - kMargin,
                      static_cast<int>(std::floor(y0)) - kMargin,
                      static_cast<int>(std::ceil(x1 - x0)) + 2 * kMargin + 1,
                      static_cast<int>(std::ceil(y1 - y0)) + 2 * kMargin + 1);
  if ((crop & cv::Rect(0, 0, gray.cols, gray.rows)) != crop) return std::nullopt;
  cv::Mat input;
  gray(crop).convertTo(input, CV_32F);

  // Warp: template px -> crop px.
  const cv::Matx33d to_crop(1, 0, -crop.x, 0, 1, -crop.y, 0, 0, 1);
  cv::Mat warp(to_crop * h0);
  warp.convertTo(warp, CV_32F);
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                              config.max_iterations, 1e-5);
  double correlation = 0.0;
  double sigma = config.psf_sigma_px;
  try {
    correlation = cv::findTransformECC(blurred(sigma), input, warp, cv::MOTION_HOMOGRAPHY, stop,
                                       cv::noArray(), 1);
    if (config.fit_psf) {
      // The blur that best explains the aligned tag (golden-section search
      // of the correlation at the fixed warp), then the alignment again.
      cv::Mat aligned;
      cv::warpPerspective(input, aligned, warp, sharp.size(),
                          cv::INTER_LINEAR | cv::WARP_INVERSE_MAP);
      auto score = [&](double s) { return cv::computeECC(blurred(s), aligned); };
      constexpr double kGolden = 0.6180339887498949;
      double lo = config.psf_min_px, hi = config.psf_max_px;
      double a = hi - kGolden * (hi - lo), b = lo + kGolden * (hi - lo);
      double fa = score(a), fb = score(b);
      while (hi - lo > 0.04) {
        if (fa > fb) {
          hi = b;
          b = a;
          fb = fa;
          a = hi - kGolden * (hi - lo);
          fa = score(a);
        } else {
          lo = a;
          a = b;
          fa = fb;
          b = lo + kGolden * (hi - lo);
          fb = score(b);
        }
      }
      const double fitted = 0.5 * (lo + hi);
      if (std::abs(fitted - sigma) > 0.05) {
        correlation = cv::findTransformECC(blurred(fitted), input, warp, cv::MOTION_HOMOGRAPHY,
                                           stop, cv::noArray(), 1);
      }
      sigma = fitted;
    }
  } catch (const cv::Exception&) {
    return std::nullopt;  // did not converge
  }
  if (!(correlation >= config.min_correlation)) return std::nullopt;

  cv::Mat warp_d;
  warp.convertTo(warp_d, CV_64F);
  const cv::Matx33d h = to_crop.inv() * cv::Matx33d(warp_d.ptr<double>());
  RefinedCorners out;
  out.correlation = correlation;
  out.psf_sigma_px = sigma;
  for (int k = 0; k < 4; ++k) {
    out.corners_px[k] = apply(h, cv::Point2d(model[k].x, model[k].y));
    out.max_shift_px = std::max(out.max_shift_px, cv::norm(out.corners_px[k] - corners_px[k]));
  }
  if (!(out.max_shift_px <= config.max_shift_px)) return std::nullopt;
  const double c = 0.5 * static_cast<double>(model[0].x + model[1].x);
  out.centre_px = apply(h, cv::Point2d(c, c));
  return out;
}

}  // namespace perch::companion
