// SPDX-License-Identifier: BSD-3-Clause
// Search patterns and the moving setpoint ("carrot") that flies them.
//
// Patterns are horizontal polylines at one height (NED z = -height above home)
// around an approximate pad position c:
//   lawn-mower: parallel north-south legs spaced `lane_spacing_m`, from the
//     south-west corner of the square [c - h, c + h] to its far side;
//   expanding square: legs of length s, s, 2s, 2s, 3s, ... turning right
//     (N, E, S, W, ...) starting at c, until a leg would leave the square.
// The PathFollower advances a setpoint along a polyline at a given speed, and
// waits when the vehicle lags it by more than `max_lead_m`, so the flight
// controller never chases a far-away target and speed limits hold.
#pragma once

#include <array>
#include <vector>

#include "perch/mission/config.hpp"

namespace perch::mission {

using Vec3f = std::array<float, 3>;

std::vector<Vec3f> search_waypoints(const SearchConfig& config, const Vec3f& center_ned_m,
                                    float height_m);

class PathFollower {
 public:
  PathFollower() = default;
  PathFollower(std::vector<Vec3f> waypoints_ned_m, float speed_mps, float max_lead_m);

  // Advance by dt_s when the vehicle is within max_lead_m of the setpoint.
  void advance(float dt_s, const Vec3f& vehicle_ned_m);

  Vec3f setpoint_ned_m() const;
  Vec3f velocity_ned_mps() const;  // feed-forward; zero at the end or while waiting
  bool at_end() const { return segment_ + 1 >= waypoints_.size(); }
  const std::vector<Vec3f>& waypoints() const { return waypoints_; }

 private:
  std::vector<Vec3f> waypoints_;
  float speed_mps_ = 0.0F;
  float max_lead_m_ = 1.0F;
  std::size_t segment_ = 0;  // index of the segment start
  float along_m_ = 0.0F;     // distance travelled along the current segment
  bool waiting_ = false;
};

float distance_m(const Vec3f& a, const Vec3f& b);
float horizontal_distance_m(const Vec3f& a, const Vec3f& b);
// Wrap an angle to (-pi, pi].
float wrap_pi(float angle_rad);

}  // namespace perch::mission
