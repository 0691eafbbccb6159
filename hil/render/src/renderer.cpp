#include "perch/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perch/companion/camera_geometry.hpp"
#include "perch/render/tag_bitmap.hpp"

namespace perch::render {
namespace {

constexpr float kInkAlbedo = 0.06f;
constexpr float kPaperAlbedo = 0.88f;
constexpr int kNoiseSize = 256;  // value-noise lattice, wraps

struct TagTexture {
  float cx, cy;          // centre, surface coordinates
  float x0, x1, y0, y1;  // bounding box of the outer square, surface coordinates
  float cos_yaw, sin_yaw;
  float half_outer;  // half of total_width modules
  float inv_module;  // modules per metre
  float fine_depth;  // beyond this depth a module is under 2 px
  int total;
  cv::Mat bitmap;
};

// What a pixel centre sees, to find where supersampling is needed: only
// where neighbouring centres see different classes (an edge between them),
// or on tags too small for their modules to be resolved by centres alone.
enum SampleClass : uint8_t { kSky, kGround, kPaper, kInk, kFine };

struct Surface {
  Eigen::Matrix3f rt;   // surface_from_camera rotation (R^T)
  Eigen::Vector3f rto;  // R^T o
  Eigen::Vector3f n;    // surface z in camera frame
  float n_dot_o = 0.0f;
  float xmin = 0, xmax = 0, ymin = 0, ymax = 0;  // board extent
  std::vector<TagTexture> tags;
  int sx0 = 0, sy0 = 0, sx1 = 0, sy1 = 0;  // sample-space bounding box
};

// Surface z = 0 expressed in the camera frame.
void set_plane(Surface& s, const Eigen::Isometry3d& camera_from_surface) {
  const Eigen::Matrix3d r = camera_from_surface.linear();
  const Eigen::Vector3d o = camera_from_surface.translation();
  s.rt = r.transpose().cast<float>();
  s.rto = (r.transpose() * o).cast<float>();
  s.n = r.col(2).cast<float>();
  s.n_dot_o = static_cast<float>(r.col(2).dot(o));
}

// Depth along r and surface coordinates of the hit; false when the plane is
// not in front of the camera along r.
inline bool hit(const Surface& s, const Eigen::Vector3f& r, float& t, float& qx, float& qy) {
  const float nr = s.n.dot(r);
  if (std::abs(nr) < 1e-9f) return false;
  t = s.n_dot_o / nr;
  if (!(t > 0.0f)) return false;
  qx = t * s.rt.row(0).dot(r) - s.rto.x();
  qy = t * s.rt.row(1).dot(r) - s.rto.y();
  return true;
}

// hit() for a row of n rays (x, y, 1), in a loop without branches that
// the compiler vectorises: depth t (-1: no hit in front) and surface
// coordinates. The sums are in hit()'s order (Eigen's unrolled dot product
// of 3: a0 + (a1 + a2)), so both give the same bits.
void hit_span(const Surface& s, const cv::Point2f* rays, int n, float* t, float* qx, float* qy) {
  const float n0 = s.n.x(), n1 = s.n.y(), n2 = s.n.z();
  const float a0 = s.rt(0, 0), a1 = s.rt(0, 1), a2 = s.rt(0, 2);
  const float b0 = s.rt(1, 0), b1 = s.rt(1, 1), b2 = s.rt(1, 2);
  const float ox = s.rto.x(), oy = s.rto.y(), d = s.n_dot_o;
  for (int i = 0; i < n; ++i) {
    const float rx = rays[i].x, ry = rays[i].y;
    const float nr = n0 * rx + (n1 * ry + n2);
    const float ti = d / nr;
    t[i] = std::abs(nr) >= 1e-9f && ti > 0.0f ? ti : -1.0f;
    qx[i] = ti * (a0 * rx + (a1 * ry + a2)) - ox;
    qy[i] = ti * (b0 * rx + (b1 * ry + b2)) - oy;
  }
}

inline float tag_albedo(const std::vector<TagTexture>& tags, float x, float y, float depth,
                        uint8_t& cls) {
  for (const TagTexture& tt : tags) {
    if (x < tt.x0 || x > tt.x1 || y < tt.y0 || y > tt.y1) continue;
    const float dx = x - tt.cx;
    const float dy = y - tt.cy;
    // Inverse of p = c + Rz(yaw) (-v, u).
    const float lx = tt.cos_yaw * dx + tt.sin_yaw * dy;
    const float ly = -tt.sin_yaw * dx + tt.cos_yaw * dy;
    const float u = ly;
    const float v = -lx;
    const float col = (u + tt.half_outer) * tt.inv_module;
    const float row = (v + tt.half_outer) * tt.inv_module;
    if (col >= 0.0f && row >= 0.0f && col < tt.total && row < tt.total) {
      const bool paper = tt.bitmap.at<uint8_t>(static_cast<int>(row), static_cast<int>(col)) != 0;
      cls = depth > tt.fine_depth ? kFine : paper ? kPaper : kInk;
      return paper ? kPaperAlbedo : kInkAlbedo;
    }
  }
  cls = kPaper;
  return kPaperAlbedo;
}

// SplitMix64 (Steele, Lea, Flood 2014): a fast, well-mixed 64-bit stream.
inline uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// std::floor without the libm call the baseline x86-64 target makes of it
// (no SSE4.1 round instruction): exact for |x| < 2^31.
inline float floor_of(float x) {
  const float t = static_cast<float>(static_cast<int>(x));
  return t > x ? t - 1.0f : t;
}

class ValueNoise {
 public:
  explicit ValueNoise(uint64_t seed) : table_(kNoiseSize * kNoiseSize) {
    uint64_t state = seed;
    for (float& v : table_)
      v = static_cast<float>(splitmix64(state) >> 40) / static_cast<float>(1u << 24);
  }
  // Bilinear interpolation of the lattice at (x, y) in cells, in [0, 1).
  float at(float x, float y) const {
    const float fx = floor_of(x);
    const float fy = floor_of(y);
    const int ix = static_cast<int>(fx) & (kNoiseSize - 1);
    const int iy = static_cast<int>(fy) & (kNoiseSize - 1);
    const int jx = (ix + 1) & (kNoiseSize - 1);
    const int jy = (iy + 1) & (kNoiseSize - 1);
    const float ax = x - fx;
    const float ay = y - fy;
    const float v00 = table_[iy * kNoiseSize + ix];
    const float v01 = table_[iy * kNoiseSize + jx];
    const float v10 = table_[jy * kNoiseSize + ix];
    const float v11 = table_[jy * kNoiseSize + jx];
    return (v00 + (v01 - v00) * ax) + ((v10 + (v11 - v10) * ax) - (v00 + (v01 - v00) * ax)) * ay;
  }

 private:
  std::vector<float> table_;
};

}  // namespace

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

// One frame's scene as the camera sees it, built by the geometry pass and
// read by the shading passes: the ground plane and the boards (pads and
// lone tags, with their boxes in sample space) in the camera frame, the
// ground's texture, the shadows and light, and the exposure.
struct Renderer::Frame {
  Frame(const Scene& scene, const Imaging& imaging, int w, int h)
      : noise(scene.ground.seed),
        coarse(static_cast<float>(1.0 / scene.ground.coarse_cell_m)),
        fine(static_cast<float>(1.0 / scene.ground.fine_cell_m)),
        g_mean(static_cast<float>(scene.ground.albedo_mean)),
        g_contrast(static_cast<float>(scene.ground.albedo_contrast)),
        has_shadow(scene.shadow.has_value()) {
    const Shadow shadow = scene.shadow.value_or(Shadow{});
    sh_cx = static_cast<float>(shadow.centre_ned_m.x());
    sh_cy = static_cast<float>(shadow.centre_ned_m.y());
    sh_r = static_cast<float>(shadow.radius_m);
    sh_soft = static_cast<float>(std::max(shadow.softness_m, 1e-4));
    sh_f = static_cast<float>(shadow.factor);
    const Lighting& lit = scene.lighting;
    has_gradient = lit.gradient_per_m != 0.0;
    has_edge = lit.shadow_edge.has_value();
    gr_k = static_cast<float>(lit.gradient_per_m);
    gr_dx = static_cast<float>(std::cos(lit.direction_rad));
    gr_dy = static_cast<float>(std::sin(lit.direction_rad));
    gr_ox = static_cast<float>(lit.origin_ned_m.x());
    gr_oy = static_cast<float>(lit.origin_ned_m.y());
    const ShadowEdge edge = lit.shadow_edge.value_or(ShadowEdge{});
    ed_nx = static_cast<float>(std::cos(edge.normal_rad));
    ed_ny = static_cast<float>(std::sin(edge.normal_rad));
    ed_px = static_cast<float>(edge.point_ned_m.x());
    ed_py = static_cast<float>(edge.point_ned_m.y());
    ed_soft = static_cast<float>(std::max(edge.softness_m, 1e-4));
    ed_f = static_cast<float>(edge.factor);
    // Exposure and vignetting, 1 - k r^2 with r = 1 at the image corners.
    gain = static_cast<float>(imaging.exposure * 255.0);
    k_vig = static_cast<float>(imaging.vignetting);
    half_w = 0.5f * static_cast<float>(w);
    half_h = 0.5f * static_cast<float>(h);
    inv_r2 = 1.0f / (half_w * half_w + half_h * half_h);
  }

  // The ground's texture where a ray crosses its plane at (gx, gy).
  float ground_albedo(float gx, float gy) const {
    return g_mean + g_contrast * (1.2f * (noise.at(gx * coarse, gy * coarse) - 0.5f) +
                                  0.8f * (noise.at(gx * fine + 97.0f, gy * fine) - 0.5f));
  }
  // The shadow disc, the shadow edge and the light gradient, applied to
  // whatever is seen where the ray crosses the ground plane.
  float shadow_factor(float gx, float gy) const {
    float f = 1.0f;
    if (has_shadow) {
      const float dx = gx - sh_cx, dy = gy - sh_cy;
      const float d = std::sqrt(dx * dx + dy * dy);
      const float inside = std::clamp((sh_r - d) / sh_soft + 0.5f, 0.0f, 1.0f);
      f = 1.0f - inside * (1.0f - sh_f);
    }
    if (has_edge) {
      const float d = (gx - ed_px) * ed_nx + (gy - ed_py) * ed_ny;
      const float inside = std::clamp(d / ed_soft + 0.5f, 0.0f, 1.0f);
      f *= 1.0f - inside * (1.0f - ed_f);
    }
    if (has_gradient)
      f *= std::max(0.0f, 1.0f + gr_k * ((gx - gr_ox) * gr_dx + (gy - gr_oy) * gr_dy));
    return f;
  }
  // The nearest board nearer than best_t along r, if any: its albedo and
  // class. (sx, sy) is the ray's sample position, for the boards' boxes.
  bool board_hit(const Eigen::Vector3f& r, int sx, int sy, float best_t, float& albedo,
                 uint8_t& cls) const {
    bool found = false;
    for (const Surface& b : boards) {
      if (sx < b.sx0 || sx > b.sx1 || sy < b.sy0 || sy > b.sy1) continue;
      float t, qx, qy;
      if (!hit(b, r, t, qx, qy) || t > best_t) continue;
      if (qx < b.xmin || qx > b.xmax || qy < b.ymin || qy > b.ymax) continue;
      albedo = tag_albedo(b.tags, qx, qy, t, cls);
      best_t = t;
      found = true;
    }
    return found;
  }
  // Radiance along one ray and the class of what it hits.
  float shade(float rx, float ry, int sx, int sy, uint8_t& cls) const {
    const Eigen::Vector3f r(rx, ry, 1.0f);
    float albedo = 0.0f;  // nothing hit: sky, black
    cls = kSky;
    float best_t = 1e30f;
    float gx = 0, gy = 0, gt = 0;
    const bool on_ground = hit(ground, r, gt, gx, gy);
    if (on_ground) {
      best_t = gt * (1.0f + 1e-5f);
      albedo = ground_albedo(gx, gy);
      cls = kGround;
    }
    board_hit(r, sx, sy, best_t, albedo, cls);
    return on_ground ? albedo * shadow_factor(gx, gy) : albedo;
  }
  // Exposure and vignetting of pixel column x on a row dy from the centre.
  float light(int x, float dy2) const {
    const float dx = static_cast<float>(x) + 0.5f - half_w;
    return gain * (1.0f - k_vig * (dx * dx + dy2) * inv_r2);
  }

  Surface ground;
  std::vector<Surface> boards;
  int bx0 = 0, by0 = 0, bx1 = -1, by1 = -1;  // union of the boards' boxes, px

  ValueNoise noise;
  float coarse, fine, g_mean, g_contrast;
  bool has_shadow;
  float sh_cx = 0, sh_cy = 0, sh_r = 0, sh_soft = 0, sh_f = 0;
  bool has_gradient = false, has_edge = false;
  float gr_k = 0, gr_dx = 0, gr_dy = 0, gr_ox = 0, gr_oy = 0;
  float ed_nx = 0, ed_ny = 0, ed_px = 0, ed_py = 0, ed_soft = 0, ed_f = 0;
  float gain = 0, k_vig = 0, half_w = 0, half_h = 0, inv_r2 = 0;
};

cv::Mat Renderer::render(const Scene& scene, const Eigen::Isometry3d& world_from_camera,
                         const std::optional<CameraMotion>& motion, const Imaging& imaging,
                         uint64_t noise_seed) const {
  const Frame frame = frame_geometry(scene, world_from_camera, imaging);
  cv::Mat radiance(calib_.height_px, calib_.width_px, CV_32FC1);
  cv::Mat classes(calib_.height_px, calib_.width_px, CV_8UC1);
  shade_centres(frame, radiance, classes);
  if (options_.supersample > 1 && !frame.boards.empty())
    supersample_edges(frame, classes, radiance);
  return develop(radiance, scene, world_from_camera, motion, imaging, noise_seed);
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

// Pass 1: one sample per pixel centre, and its class. The ground (value
// noise of cells >= 4 cm, a soft shadow) is smooth at pixel scale: it is
// shaded on every other pixel centre (ground_rays_) and interpolated
// bilinearly; boards are hit exactly at every centre inside their boxes.
void Renderer::shade_centres(const Frame& frame, cv::Mat& radiance, cv::Mat& classes) const {
  const int s = options_.supersample;
  const int w = calib_.width_px;
  const int h = calib_.height_px;
  const Surface& ground = frame.ground;
  const std::vector<Surface>& boards = frame.boards;
  const int bx0 = frame.bx0, by0 = frame.by0, bx1 = frame.bx1, by1 = frame.by1;
  const float half_h = frame.half_h;
  const int gw = w / 2 + 1;
  const int gh = h / 2 + 1;
  cv::Mat ground_nodes(gh, gw, CV_32FC1);  // albedo x shadow, < 0: sky
  std::vector<float> node_t(gw), node_x(gw), node_y(gw);
  for (int j = 0; j < gh; ++j) {
    float* node = ground_nodes.ptr<float>(j);
    hit_span(ground, &ground_rays_[static_cast<std::size_t>(j) * gw], gw, node_t.data(),
             node_x.data(), node_y.data());
    for (int i = 0; i < gw; ++i) {
      node[i] = node_t[i] > 0.0f ? frame.ground_albedo(node_x[i], node_y[i]) *
                                       frame.shadow_factor(node_x[i], node_y[i])
                                 : -1.0f;
    }
  }
  // Node rows that see the sky somewhere: the horizon's pixels are shaded
  // one by one; every other row is the interpolated ground, with the
  // boards' boxes hit span by span.
  std::vector<uint8_t> sky_nodes(static_cast<std::size_t>(gh), 0);
  for (int j = 0; j < gh; ++j) {
    const float* node = ground_nodes.ptr<float>(j);
    sky_nodes[j] = std::any_of(node, node + gw, [](float v) { return v < 0.0f; });
  }
  const int span = bx1 >= bx0 ? bx1 - bx0 + 1 : 0;
  const std::size_t nb = boards.size() + 1;  // ground first
  std::vector<float> span_t(nb * span), span_x(nb * span), span_y(nb * span);
  for (int py = 0; py < h; ++py) {
    float* out = radiance.ptr<float>(py);
    uint8_t* cls = classes.ptr<uint8_t>(py);
    const cv::Point2f* ray = &centre_rays_[static_cast<std::size_t>(py) * w];
    const float dy = static_cast<float>(py) + 0.5f - half_h;
    const float* n0 = ground_nodes.ptr<float>(py / 2);
    const float* n1 = ground_nodes.ptr<float>(py / 2 + 1);
    const float fy = (py & 1) ? 0.5f : 0.0f;
    const int sy = py * s + s / 2;
    const bool board_row = py >= by0 && py <= by1;
    if (sky_nodes[py / 2] || sky_nodes[py / 2 + 1]) {
      for (int px = 0; px < w; ++px) {
        const int i = px / 2;
        const float fx = (px & 1) ? 0.5f : 0.0f;
        const float a = n0[i], b = n0[i + 1], c = n1[i], d = n1[i + 1];
        float value;
        uint8_t k = kGround;
        if (a < 0.0f || b < 0.0f || c < 0.0f || d < 0.0f) {
          value = frame.shade(ray[px].x, ray[px].y, px * s + s / 2, sy, k);  // horizon
        } else {
          value = (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
          if (board_row && px >= bx0 && px <= bx1) {
            const Eigen::Vector3f r(ray[px].x, ray[px].y, 1.0f);
            float gx = 0.0f, gy = 0.0f, gt = 0.0f;
            hit(ground, r, gt, gx, gy);  // in front: the nodes around are ground
            float albedo = 0.0f;
            if (frame.board_hit(r, px * s + s / 2, sy, gt * (1.0f + 1e-5f), albedo, k))
              value = albedo * frame.shadow_factor(gx, gy);
          }
        }
        cls[px] = k;
        out[px] = value * frame.light(px, dy * dy);
      }
      continue;
    }
    for (int px = 0; px < w; ++px) {
      const int i = px / 2;
      const float fx = (px & 1) ? 0.5f : 0.0f;
      const float a = n0[i], b = n0[i + 1], c = n1[i], d = n1[i + 1];
      const float value = (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
      out[px] = value * frame.light(px, dy * dy);
    }
    std::fill(cls, cls + w, static_cast<uint8_t>(kGround));
    if (!board_row || span == 0) continue;
    for (std::size_t bi = 0; bi < nb; ++bi) {
      hit_span(bi == 0 ? ground : boards[bi - 1], ray + bx0, span, &span_t[bi * span],
               &span_x[bi * span], &span_y[bi * span]);
    }
    for (int j = 0; j < span; ++j) {
      const int px = bx0 + j;
      const int sx = px * s + s / 2;
      // The ground's depth even when behind (hit() leaves it so): in front
      // here, the nodes around are ground.
      float best_t = span_t[j] * (1.0f + 1e-5f);
      float albedo = 0.0f;
      uint8_t k = kGround;
      bool found = false;
      for (std::size_t bi = 1; bi < nb; ++bi) {
        const Surface& b = boards[bi - 1];
        if (sx < b.sx0 || sx > b.sx1 || sy < b.sy0 || sy > b.sy1) continue;
        const float t = span_t[bi * span + j];
        if (!(t > 0.0f) || t > best_t) continue;
        const float qx = span_x[bi * span + j], qy = span_y[bi * span + j];
        if (qx < b.xmin || qx > b.xmax || qy < b.ymin || qy > b.ymax) continue;
        albedo = tag_albedo(b.tags, qx, qy, t, k);
        best_t = t;
        found = true;
      }
      if (!found) continue;
      cls[px] = k;
      out[px] = (albedo * frame.shadow_factor(span_x[j], span_y[j])) * frame.light(px, dy * dy);
    }
  }
}

// Pass 2: supersample inside the boards' boxes where the 3x3 neighbourhood
// of centres is not of one class (an edge passes) or a tag is too small.
void Renderer::supersample_edges(const Frame& frame, const cv::Mat& classes,
                                 cv::Mat& radiance) const {
  const int s = options_.supersample;
  const int w = calib_.width_px;
  const int h = calib_.height_px;
  const int bx0 = frame.bx0, by0 = frame.by0, bx1 = frame.bx1, by1 = frame.by1;
  const float half_h = frame.half_h;
  const float inv_samples = 1.0f / static_cast<float>(s * s);
  for (int py = by0; py <= by1; ++py) {
    const uint8_t* up = classes.ptr<uint8_t>(std::max(py - 1, 0));
    const uint8_t* mid = classes.ptr<uint8_t>(py);
    const uint8_t* down = classes.ptr<uint8_t>(std::min(py + 1, h - 1));
    float* out = radiance.ptr<float>(py);
    const float dy = static_cast<float>(py) + 0.5f - half_h;
    for (int px = bx0; px <= bx1; ++px) {
      const int l = std::max(px - 1, 0), r = std::min(px + 1, w - 1);
      const uint8_t c = mid[px];
      const bool uniform = c != kFine && up[l] == c && up[px] == c && up[r] == c && mid[l] == c &&
                           mid[r] == c && down[l] == c && down[px] == c && down[r] == c;
      if (uniform) continue;
      float sum = 0.0f;
      uint8_t unused = 0;
      for (int j = 0; j < s; ++j) {
        const int sy = py * s + j;
        const cv::Point2f* ray_row = &rays_[static_cast<std::size_t>(sy) * sample_w_];
        for (int i = 0; i < s; ++i) {
          const cv::Point2f& ray = ray_row[px * s + i];
          sum += frame.shade(ray.x, ray.y, px * s + i, sy, unused);
        }
      }
      out[px] = sum * inv_samples * frame.light(px, dy * dy);
    }
  }
}

// The camera's imaging chain on the scene's radiance: defocus, motion blur
// and rolling shutter, sensor noise, tone curve and quantisation, JPEG.
cv::Mat Renderer::develop(cv::Mat& radiance, const Scene& scene,
                          const Eigen::Isometry3d& world_from_camera,
                          const std::optional<CameraMotion>& motion, const Imaging& imaging,
                          uint64_t noise_seed) const {
  if (imaging.defocus_sigma_px > 0.0) {
    cv::GaussianBlur(radiance, radiance, cv::Size(0, 0), imaging.defocus_sigma_px);
  }
  apply_motion(radiance, scene, world_from_camera, motion, imaging);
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
