// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/path.hpp"

#include <cmath>
#include <utility>

namespace perch::mission {

namespace {
constexpr float kPi = 3.14159265358979F;
}

float distance_m(const Vec3f& a, const Vec3f& b) {
  const float dx = a[0] - b[0];
  const float dy = a[1] - b[1];
  const float dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

float horizontal_distance_m(const Vec3f& a, const Vec3f& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

float wrap_pi(float angle_rad) {
  float a = std::fmod(angle_rad + kPi, 2.0F * kPi);
  if (a <= 0.0F) a += 2.0F * kPi;
  return a - kPi;
}

std::vector<Vec3f> search_waypoints(const SearchConfig& config, const Vec3f& center_ned_m,
                                    float height_m) {
  const float z = -height_m;
  const float h = config.half_width_m;
  const float s = config.lane_spacing_m;
  std::vector<Vec3f> points;
  if (config.pattern == SearchPattern::kLawnMower) {
    // Legs run north-south; lanes step east. The last lane is placed on the
    // far edge so the whole square is covered whatever the spacing.
    const int lanes = static_cast<int>(std::ceil(2.0F * h / s)) + 1;
    for (int i = 0; i < lanes; ++i) {
      const float east = std::fmin(-h + static_cast<float>(i) * s, h);
      const float north_a = (i % 2 == 0) ? -h : h;
      points.push_back({center_ned_m[0] + north_a, center_ned_m[1] + east, z});
      points.push_back({center_ned_m[0] - north_a, center_ned_m[1] + east, z});
    }
    return points;
  }
  // Expanding square: N, E, S, W with lengths s, s, 2s, 2s, ..., each leg
  // clamped to the square, until a leg has run along each of its four
  // edges: the outermost ring is the square's boundary whatever h / s is
  // (without the clamp, h = 2.5, s = 1 stopped at +-2).
  static constexpr float kDir[4][2] = {{1.0F, 0.0F}, {0.0F, 1.0F}, {-1.0F, 0.0F}, {0.0F, -1.0F}};
  constexpr float kEps = 1e-4F;
  float north = 0.0F;
  float east = 0.0F;
  bool edge_run[4] = {false, false, false, false};  // along north = +h, east = +h, -h, -h
  points.push_back({center_ned_m[0], center_ned_m[1], z});
  for (int leg = 0; leg < 4096 && !(edge_run[0] && edge_run[1] && edge_run[2] && edge_run[3]);
       ++leg) {
    const float length = s * static_cast<float>(leg / 2 + 1);
    const float* d = kDir[leg % 4];
    const float n = std::fmax(-h, std::fmin(h, north + d[0] * length));
    const float e = std::fmax(-h, std::fmin(h, east + d[1] * length));
    if (d[0] != 0.0F && std::fabs(std::fabs(east) - h) < kEps) edge_run[east > 0.0F ? 1 : 3] = true;
    if (d[1] != 0.0F && std::fabs(std::fabs(north) - h) < kEps) {
      edge_run[north > 0.0F ? 0 : 2] = true;
    }
    if (n == north && e == east) continue;
    north = n;
    east = e;
    points.push_back({center_ned_m[0] + north, center_ned_m[1] + east, z});
  }
  return points;
}

PathFollower::PathFollower(std::vector<Vec3f> waypoints_ned_m, float speed_mps, float max_lead_m)
    : waypoints_(std::move(waypoints_ned_m)), speed_mps_(speed_mps), max_lead_m_(max_lead_m) {}

void PathFollower::advance(float dt_s, const Vec3f& vehicle_ned_m) {
  waiting_ = distance_m(vehicle_ned_m, setpoint_ned_m()) > max_lead_m_;
  if (waiting_) return;
  float step_m = speed_mps_ * dt_s;
  while (step_m > 0.0F && !at_end()) {
    const float length = distance_m(waypoints_[segment_], waypoints_[segment_ + 1]);
    const float left = length - along_m_;
    if (step_m < left) {
      along_m_ += step_m;
      return;
    }
    step_m -= left;
    ++segment_;
    along_m_ = 0.0F;
  }
}

Vec3f PathFollower::setpoint_ned_m() const {
  if (waypoints_.empty()) return {0.0F, 0.0F, 0.0F};
  if (at_end()) return waypoints_.back();
  const Vec3f& a = waypoints_[segment_];
  const Vec3f& b = waypoints_[segment_ + 1];
  const float length = distance_m(a, b);
  const float f = length > 0.0F ? along_m_ / length : 1.0F;
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
}

Vec3f PathFollower::velocity_ned_mps() const {
  if (waiting_ || at_end()) return {0.0F, 0.0F, 0.0F};
  const Vec3f& a = waypoints_[segment_];
  const Vec3f& b = waypoints_[segment_ + 1];
  const float length = distance_m(a, b);
  if (length <= 0.0F) return {0.0F, 0.0F, 0.0F};
  const float k = speed_mps_ / length;
  return {k * (b[0] - a[0]), k * (b[1] - a[1]), k * (b[2] - a[2])};
}

}  // namespace perch::mission
