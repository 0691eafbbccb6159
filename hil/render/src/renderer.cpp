// SPDX-License-Identifier: BSD-3-Clause
#include "perch/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perch/companion/camera_geometry.hpp"
#include "perch/render/tag_bitmap.hpp"
#include "render_frame.hpp"

namespace perch::render {

Renderer::Renderer(companion::Calibration calib, RendererOptions options)
    : calib_(std::move(calib)), camera_(companion::intrinsics_of(calib_)), options_(options) {
  options_.supersample = std::max(1, options_.supersample);
  const int s = options_.supersample;
  sample_w_ = calib_.width_px * s;
  sample_h_ = calib_.height_px * s;
  std::vector<cv::Point2f> pixels;
  pixels.reserve(static_cast<std::size_t>(sample_w_) * sample_h_);
  for (int sy = 0; sy < sample_h_; ++sy) {
    for (int sx = 0; sx < sample_w_; ++sx) {
      // Sample centres; OpenCV pixel (0, 0) is the first pixel's centre.
      pixels.emplace_back((sx + 0.5f) / s - 0.5f, (sy + 0.5f) / s - 0.5f);
    }
  }
  const cv::Mat k(calib_.camera_matrix());
  const cv::TermCriteria iterate(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-9);
  cv::undistortPoints(pixels, rays_, k, calib_.distortion_mat(), cv::noArray(), cv::noArray(),
                      iterate);
  const std::size_t pixel_count = static_cast<std::size_t>(calib_.width_px) * calib_.height_px;
  if (s == 1) {
    centre_rays_ = rays_;  // the samples are the pixel centres
  } else {
    std::vector<cv::Point2f> centres;
    centres.reserve(pixel_count);
    for (int y = 0; y < calib_.height_px; ++y) {
      for (int x = 0; x < calib_.width_px; ++x)
        centres.emplace_back(x, y);
    }
    cv::undistortPoints(centres, centre_rays_, k, calib_.distortion_mat(), cv::noArray(),
                        cv::noArray(), iterate);
  }
  // Ground nodes: every other pixel centre, one beyond the last pixel.
  std::vector<cv::Point2f> nodes;
  for (int j = 0; j <= calib_.height_px / 2; ++j) {
    for (int i = 0; i <= calib_.width_px / 2; ++i)
      nodes.emplace_back(2 * i, 2 * j);
  }
  cv::undistortPoints(nodes, ground_rays_, k, calib_.distortion_mat(), cv::noArray(), cv::noArray(),
                      iterate);
  // Motion-map grid: every kGrid-th pixel centre, one node at or beyond the
  // last pixel (render_motion.cpp).
  constexpr int kGrid = 8;
  grid_w_ = (calib_.width_px - 1 + kGrid - 1) / kGrid + 1;
  grid_h_ = (calib_.height_px - 1 + kGrid - 1) / kGrid + 1;
  grid_rays_.reserve(static_cast<std::size_t>(grid_w_) * grid_h_);
  for (int j = 0; j < grid_h_; ++j) {
    for (int i = 0; i < grid_w_; ++i) {
      const Eigen::Vector2d xy = geometry::undistort_pixel(
          camera_.intrinsics(), {static_cast<double>(i * kGrid), static_cast<double>(j * kGrid)});
      grid_rays_.emplace_back(xy.x(), xy.y(), 1.0);
    }
  }
  // At least two frames' worth of draws, a power of two.
  std::size_t n = 1;
  while (n < 2 * pixel_count)
    n <<= 1;
  gaussian_.resize(n);
  cv::RNG rng(0x5eed);
  cv::Mat draws(1, static_cast<int>(n), CV_32FC1, gaussian_.data());
  rng.fill(draws, cv::RNG::NORMAL, 0.0, 1.0);
}

cv::Mat Renderer::cached_bitmap(const std::string& family, int id) const {
  const std::lock_guard<std::mutex> lock(bitmaps_mutex_);
  const auto key = std::make_pair(family, id);
  auto it = bitmaps_.find(key);
  if (it == bitmaps_.end()) {
    auto bitmap = tag_bitmap(family, id);
    it = bitmaps_.emplace(key, bitmap ? *bitmap : cv::Mat()).first;
  }
  return it->second;
}

std::optional<Eigen::Vector2d> Renderer::project(const Eigen::Isometry3d& world_from_camera,
                                                 const Eigen::Vector3d& point_world_m) const {
  const Eigen::Vector3d pc = world_from_camera.inverse() * point_world_m;
  if (pc.z() <= 1e-6) return std::nullopt;
  return camera_.project_unchecked(pc);
}

cv::Mat Renderer::render(const Scene& scene, const Eigen::Isometry3d& world_from_camera,
                         const std::optional<CameraMotion>& motion, const Imaging& imaging,
                         uint64_t noise_seed) const {
  const Frame frame = frame_geometry(scene, world_from_camera, imaging);
  cv::Mat radiance(calib_.height_px, calib_.width_px, CV_32FC1);
  cv::Mat classes(calib_.height_px, calib_.width_px, CV_8UC1);
  shade_centres(frame, radiance, classes);
  if (options_.supersample > 1 && !frame.boards.empty())
    supersample_edges(frame, classes, radiance);
  const cv::Rect boards_px =
      frame.bx1 >= frame.bx0 && frame.by1 >= frame.by0
          ? cv::Rect(frame.bx0, frame.by0, frame.bx1 - frame.bx0 + 1, frame.by1 - frame.by0 + 1)
          : cv::Rect();
  return develop(radiance, scene, world_from_camera, motion, imaging, noise_seed, boards_px);
}

// Geometry and visibility: the ground plane and every board in the camera
// frame, each board with its box in sample space (where it can be seen).
Renderer::Frame Renderer::frame_geometry(const Scene& scene,
                                         const Eigen::Isometry3d& world_from_camera,
                                         const Imaging& imaging) const {
  Frame frame(scene, imaging, calib_.width_px, calib_.height_px);
  const Eigen::Isometry3d camera_from_world = world_from_camera.inverse();
  Eigen::Isometry3d world_from_ground = Eigen::Isometry3d::Identity();
  world_from_ground.translation().z() = scene.ground.ground_z_m;
  set_plane(frame.ground, camera_from_world * world_from_ground);
  // Pads and lone tags become boards with tag textures.
  for (const auto& p : scene.pads)
    add_board(frame, p.pad, world_from_camera, camera_from_world, p.world_from_pad, p.margin_m);
  for (const auto& t : scene.tags) {
    companion::PadLayout one;
    one.family = companion::tag_family_info(t.family);
    if (one.family.name.empty()) continue;
    companion::PadTag tag;
    tag.id = t.id;
    tag.side_m = t.side_m;
    one.tags.push_back(tag);
    add_board(frame, one, world_from_camera, camera_from_world, t.world_from_tag, 0.0);
  }
  const int s = options_.supersample;
  frame.bx0 = calib_.width_px;
  frame.by0 = calib_.height_px;
  for (const Surface& b : frame.boards) {
    frame.bx0 = std::min(frame.bx0, b.sx0 / s);
    frame.by0 = std::min(frame.by0, b.sy0 / s);
    frame.bx1 = std::max(frame.bx1, b.sx1 / s);
    frame.by1 = std::max(frame.by1, b.sy1 / s);
  }
  return frame;
}

// One pad as a board: its tags' textures, its extent with the margin, and
// its box in sample space from points along its outline (the whole image
// when any of them is behind the camera); none when the box is empty.
void Renderer::add_board(Frame& frame, const companion::PadLayout& pad,
                         const Eigen::Isometry3d& world_from_camera,
                         const Eigen::Isometry3d& camera_from_world,
                         const Eigen::Isometry3d& world_from_pad, double margin_m) const {
  const int s = options_.supersample;
  std::vector<Surface>& boards = frame.boards;
  Surface b;
  set_plane(b, camera_from_world * world_from_pad);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& tag : pad.tags) {
    const cv::Mat bitmap = cached_bitmap(pad.family.name, tag.id);
    if (bitmap.empty()) continue;  // validated pads only carry valid ids
    TagTexture tt;
    tt.cx = static_cast<float>(tag.centre_pad_m.x());
    tt.cy = static_cast<float>(tag.centre_pad_m.y());
    tt.cos_yaw = static_cast<float>(std::cos(tag.yaw_rad));
    tt.sin_yaw = static_cast<float>(std::sin(tag.yaw_rad));
    const double module = tag.side_m / pad.family.width_at_border;
    tt.total = pad.family.total_width;
    tt.half_outer = static_cast<float>(module * tt.total / 2.0);
    tt.inv_module = static_cast<float>(1.0 / module);
    tt.fine_depth = static_cast<float>(calib_.fx_px * module / 2.0);
    tt.bitmap = bitmap;
    double tx0 = 1e9, tx1 = -1e9, ty0 = 1e9, ty1 = -1e9;
    for (const auto& c : companion::tag_corners_pad_m(tag, pad.outer_side_m(tag))) {
      tx0 = std::min(tx0, c.x());
      tx1 = std::max(tx1, c.x());
      ty0 = std::min(ty0, c.y());
      ty1 = std::max(ty1, c.y());
    }
    // A hair wider than the square: the precise test is the module grid's.
    const double pad_m = 1e-3 * module;
    tt.x0 = static_cast<float>(tx0 - pad_m);
    tt.x1 = static_cast<float>(tx1 + pad_m);
    tt.y0 = static_cast<float>(ty0 - pad_m);
    tt.y1 = static_cast<float>(ty1 + pad_m);
    b.tags.push_back(tt);
    xmin = std::min(xmin, tx0);
    xmax = std::max(xmax, tx1);
    ymin = std::min(ymin, ty0);
    ymax = std::max(ymax, ty1);
  }
  xmin -= margin_m;
  xmax += margin_m;
  ymin -= margin_m;
  ymax += margin_m;
  b.xmin = static_cast<float>(xmin);
  b.xmax = static_cast<float>(xmax);
  b.ymin = static_cast<float>(ymin);
  b.ymax = static_cast<float>(ymax);
  // Bounding box in sample space from points along the board's outline;
  // the whole image when any of them is behind the camera.
  b.sx0 = sample_w_;
  b.sy0 = sample_h_;
  b.sx1 = -1;
  b.sy1 = -1;
  bool all_in_front = true;
  constexpr int kSteps = 12;
  for (int i = 0; i <= kSteps && all_in_front; ++i) {
    const double a = static_cast<double>(i) / kSteps;
    for (const auto& p : {Eigen::Vector2d(xmin + a * (xmax - xmin), ymin),
                          Eigen::Vector2d(xmin + a * (xmax - xmin), ymax),
                          Eigen::Vector2d(xmin, ymin + a * (ymax - ymin)),
                          Eigen::Vector2d(xmax, ymin + a * (ymax - ymin))}) {
      auto px = project(world_from_camera, world_from_pad * Eigen::Vector3d(p.x(), p.y(), 0));
      if (!px) {
        all_in_front = false;
        break;
      }
      b.sx0 = std::min(b.sx0, static_cast<int>(std::floor((px->x() - 2) * s)));
      b.sy0 = std::min(b.sy0, static_cast<int>(std::floor((px->y() - 2) * s)));
      b.sx1 = std::max(b.sx1, static_cast<int>(std::ceil((px->x() + 2) * s)));
      b.sy1 = std::max(b.sy1, static_cast<int>(std::ceil((px->y() + 2) * s)));
    }
  }
  if (!all_in_front) {
    b.sx0 = 0;
    b.sy0 = 0;
    b.sx1 = sample_w_ - 1;
    b.sy1 = sample_h_ - 1;
  }
  b.sx0 = std::max(b.sx0, 0);
  b.sy0 = std::max(b.sy0, 0);
  b.sx1 = std::min(b.sx1, sample_w_ - 1);
  b.sy1 = std::min(b.sy1, sample_h_ - 1);
  if (b.sx0 <= b.sx1 && b.sy0 <= b.sy1) boards.push_back(std::move(b));
}

cv::Mat Renderer::develop(cv::Mat& radiance, const Scene& scene,
                          const Eigen::Isometry3d& world_from_camera,
                          const std::optional<CameraMotion>& motion, const Imaging& imaging,
                          uint64_t noise_seed, const cv::Rect& boards_px) const {
  if (imaging.defocus_sigma_px > 0.0) {
    cv::GaussianBlur(radiance, radiance, cv::Size(0, 0), imaging.defocus_sigma_px);
  }
  apply_motion(radiance, scene, world_from_camera, motion, imaging, boards_px);
  add_noise(radiance, imaging, noise_seed);
  cv::Mat frame = tone_and_quantise(radiance, imaging);
  if (imaging.jpeg_quality > 0) frame = jpeg_round_trip(frame, imaging.jpeg_quality);
  return frame;
}

void Renderer::add_noise(cv::Mat& radiance, const Imaging& imaging, uint64_t noise_seed) const {
  // Sensor noise from the renderer's table of N(0, 1) draws, read from an
  // offset given by the seed (a frame's pixels get distinct draws, in row
  // order, wrapping at the table's end; frames with different seeds,
  // different windows). Read noise alone: OpenCV's vectorised scaleAdd.
  // With shot noise each draw is scaled by sqrt(read^2 + shot x signal).
  uint64_t state = noise_seed;
  const std::size_t mask = gaussian_.size() - 1;
  const std::size_t k = static_cast<std::size_t>(splitmix64(state)) & mask;
  const double sigma = imaging.noise_sigma_dn;
  const int n = radiance.rows * radiance.cols;
  cv::Mat flat = radiance.reshape(1, 1);  // continuous: made by render()
  const int first =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(n), gaussian_.size() - k));
  const cv::Mat table(1, static_cast<int>(gaussian_.size()), CV_32FC1,
                      const_cast<float*>(gaussian_.data()));
  if (imaging.shot_noise <= 0.0) {
    cv::Mat head = flat.colRange(0, first);
    cv::scaleAdd(table.colRange(static_cast<int>(k), static_cast<int>(k) + first), sigma, head,
                 head);
    if (first < n) {
      cv::Mat tail = flat.colRange(first, n);
      cv::scaleAdd(table.colRange(0, n - first), sigma, tail, tail);
    }
    return;
  }
  const float read2 = static_cast<float>(sigma * sigma);
  const float shot = static_cast<float>(imaging.shot_noise);
  float* v = flat.ptr<float>();
  const float* g = gaussian_.data();
  for (int i = 0; i < n; ++i) {
    const std::size_t j = (k + static_cast<std::size_t>(i)) & mask;
    v[i] += g[j] * std::sqrt(read2 + shot * std::max(v[i], 0.0f));
  }
}

cv::Mat Renderer::tone_and_quantise(const cv::Mat& radiance, const Imaging& imaging) const {
  cv::Mat frame;
  if (imaging.tone == ToneCurve::kLinear) {
    radiance.convertTo(frame, CV_8UC1);  // rounds and saturates
    return frame;
  }
  // The sensor's 12-bit linear code, then the curve to 8 bits by a table.
  constexpr int kCodes = 4096;
  std::array<uint8_t, kCodes> lut{};
  for (int c = 0; c < kCodes; ++c) {
    const double l = static_cast<double>(c) / (kCodes - 1);
    double v = l;
    if (imaging.tone == ToneCurve::kGamma) {
      v = std::pow(l, 1.0 / std::max(imaging.gamma, 1e-3));
    } else {  // sRGB, IEC 61966-2-1
      v = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
    }
    lut[c] = static_cast<uint8_t>(std::clamp(std::lround(v * 255.0), 0L, 255L));
  }
  frame.create(radiance.size(), CV_8UC1);
  const float scale = static_cast<float>(kCodes - 1) / 255.0f;
  for (int y = 0; y < radiance.rows; ++y) {
    const float* in = radiance.ptr<float>(y);
    uint8_t* out = frame.ptr<uint8_t>(y);
    for (int x = 0; x < radiance.cols; ++x) {
      const int c = static_cast<int>(in[x] * scale + 0.5f);
      out[x] = lut[static_cast<std::size_t>(std::clamp(c, 0, kCodes - 1))];
    }
  }
  return frame;
}

cv::Mat jpeg_round_trip(const cv::Mat& gray, int quality) {
  std::vector<uint8_t> bytes;
  cv::imencode(".jpg", gray, bytes, {cv::IMWRITE_JPEG_QUALITY, std::clamp(quality, 1, 100)});
  return cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
}

}  // namespace perch::render
