// SPDX-License-Identifier: BSD-3-Clause
// A small camera imaging chain applied to hil/render frames, for the vision
// tests and benchmarks (independent of the renderer's own chain, so the
// detector is not measured only on the blur model its refiner fits).
//
// Input: an 8-bit frame rendered with no blur and no noise (linear
// intensity: DN proportional to radiance). Chain, in this order:
//   1. defocus: Gaussian of sigma defocus_sigma_px (linear intensity);
//   2. motion: a straight smear of motion_px at motion_angle_rad (image x
//      toward y), a line kernel with sub-pixel end weights (linear);
//   3. tone curve: DN_out = 255 (DN_lin / 255)^(1 / gamma) (gamma 1: linear
//      camera, 2.2: a webcam's sRGB-like response);
//   4. additive Gaussian noise of noise_dn (output DN), rounding to 8 bits;
//   5. JPEG encode/decode at jpeg_quality (cv::imencode, 4:2:0 irrelevant
//      for gray; 0: none).
// The named profiles are the (issue 14): clean, webcam, harsh.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perch/render/renderer.hpp"

namespace perch::testing {

struct Degradation {
  std::string name = "clean";
  double defocus_sigma_px = 0.0;
  double motion_px = 0.0;
  bool motion_random_direction = true;  // angle drawn per frame
  double motion_angle_rad = 0.0;        // used when not random
  double gamma = 1.0;
  double noise_dn = 0.0;
  int jpeg_quality = 0;
};

inline Degradation clean_profile() {
  return {};
}
inline Degradation webcam_profile() {
  Degradation d;
  d.name = "webcam";
  d.defocus_sigma_px = 0.7;
  d.motion_px = 1.5;
  d.gamma = 2.2;
  d.noise_dn = 2.0;
  d.jpeg_quality = 80;
  return d;
}
inline Degradation harsh_profile() {
  Degradation d = webcam_profile();
  d.name = "harsh";
  d.defocus_sigma_px = 1.2;
  d.motion_px = 4.0;
  d.noise_dn = 4.0;
  d.jpeg_quality = 60;
  return d;
}

// Each term of the webcam profile alone (on the clean chain).
inline std::vector<Degradation> single_terms() {
  const Degradation w = webcam_profile();
  std::vector<Degradation> out(5);
  out[0].name = "defocus0.7";
  out[0].defocus_sigma_px = w.defocus_sigma_px;
  out[1].name = "motion1.5";
  out[1].motion_px = w.motion_px;
  out[2].name = "noise2";
  out[2].noise_dn = w.noise_dn;
  out[3].name = "jpeg80";
  out[3].jpeg_quality = w.jpeg_quality;
  out[4].name = "tone2.2";
  out[4].gamma = w.gamma;
  return out;
}

// Line kernel of length len_px along angle (unit area): the segment is
// sampled finely and each sample splatted bilinearly.
inline cv::Mat motion_kernel(double len_px, double angle_rad) {
  const int half = static_cast<int>(std::ceil(0.5 * len_px)) + 1;
  cv::Mat k = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
  const int n = std::max(2, static_cast<int>(len_px * 50));
  for (int i = 0; i < n; ++i) {
    const double s = len_px * ((i + 0.5) / n - 0.5);
    const double x = half + s * std::cos(angle_rad);
    const double y = half + s * std::sin(angle_rad);
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = x - x0, fy = y - y0;
    k.at<float>(y0, x0) += static_cast<float>((1 - fx) * (1 - fy));
    k.at<float>(y0, x0 + 1) += static_cast<float>(fx * (1 - fy));
    k.at<float>(y0 + 1, x0) += static_cast<float>((1 - fx) * fy);
    k.at<float>(y0 + 1, x0 + 1) += static_cast<float>(fx * fy);
  }
  return k / cv::sum(k)[0];
}

inline cv::Mat degrade(const cv::Mat& linear8, const Degradation& d, std::mt19937_64& rng) {
  cv::Mat f;
  linear8.convertTo(f, CV_32F);
  if (d.defocus_sigma_px > 0.0) {
    cv::GaussianBlur(f, f, cv::Size(0, 0), d.defocus_sigma_px, d.defocus_sigma_px,
                     cv::BORDER_REPLICATE);
  }
  // The direction is drawn even without motion, so every profile sees the
  // same noise and scene draws for a given seed.
  const double angle = std::uniform_real_distribution<double>(0.0, M_PI)(rng);
  if (d.motion_px > 0.0) {
    cv::filter2D(f, f, -1,
                 motion_kernel(d.motion_px, d.motion_random_direction ? angle : d.motion_angle_rad),
                 cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
  }
  if (d.gamma != 1.0) {
    cv::max(f, 0.0, f);
    f = f / 255.0;
    cv::pow(f, 1.0 / d.gamma, f);
    f = f * 255.0;
  }
  cv::Mat noise(f.size(), CV_32F);
  cv::RNG cv_rng(rng());
  cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  if (d.noise_dn > 0.0) f += noise * d.noise_dn;
  cv::Mat out;
  f.convertTo(out, CV_8U);  // rounds and saturates
  if (d.jpeg_quality > 0) {
    std::vector<uchar> buf;
    cv::imencode(".jpg", out, buf, {cv::IMWRITE_JPEG_QUALITY, d.jpeg_quality});
    out = cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
  }
  return out;
}

// The renderer's imaging terms off (the chain above adds them).
inline render::Imaging linear_sharp_imaging() {
  render::Imaging im;
  im.defocus_sigma_px = 0.0;
  im.motion_blur_px = 0.0;
  im.noise_sigma_dn = 0.0;
  return im;
}

}  // namespace perch::testing
