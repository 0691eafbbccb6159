// SPDX-License-Identifier: BSD-3-Clause
// The renderer's shading passes (Renderer::render, renderer.cpp): the pixel
// centres, then the supersampled edges.
#include <algorithm>
#include <vector>

#include "render_frame.hpp"

namespace perch::render {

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

}  // namespace perch::render
