// SPDX-License-Identifier: BSD-3-Clause
// What the renderer's passes share (renderer.cpp: geometry and imaging
// chain; render_shading.cpp: the shading passes): the surfaces in the
// camera frame, the ray-plane hits, the tag textures, the ground's value
// noise, and one frame's Renderer::Frame. Internal to perch::render's
// sources (not installed, not included by its users).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "perch/render/renderer.hpp"

namespace perch::render {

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
inline void set_plane(Surface& s, const Eigen::Isometry3d& camera_from_surface) {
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
inline void hit_span(const Surface& s, const cv::Point2f* rays, int n, float* t, float* qx,
                     float* qy) {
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

}  // namespace perch::render
