// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "perch/mission/path.hpp"

namespace perch::mission {
namespace {

TEST(SearchPattern, LawnMowerCoversTheSquareCorners) {
  SearchConfig c;
  c.pattern = SearchPattern::kLawnMower;
  c.half_width_m = 2.0F;
  c.lane_spacing_m = 0.8F;
  const auto w = search_waypoints(c, {10.0F, 5.0F, -1.0F}, 3.0F);
  ASSERT_GE(w.size(), 4U);
  EXPECT_FLOAT_EQ(w.front()[0], 8.0F);
  EXPECT_FLOAT_EQ(w.front()[1], 3.0F);
  EXPECT_FLOAT_EQ(w.back()[1], 7.0F);  // last lane on the far edge
  for (const auto& p : w) {
    EXPECT_FLOAT_EQ(p[2], -3.0F);
    EXPECT_LE(std::fabs(p[0] - 10.0F), 2.0F + 1e-5F);
    EXPECT_LE(std::fabs(p[1] - 5.0F), 2.0F + 1e-5F);
  }
  // Lanes no wider apart than the spacing.
  for (std::size_t i = 2; i < w.size(); i += 2) {
    EXPECT_LE(w[i][1] - w[i - 1][1], 0.8F + 1e-5F);
  }
}

TEST(SearchPattern, ExpandingSquareGrowsFromTheCentre) {
  SearchConfig c;
  c.pattern = SearchPattern::kExpandingSquare;
  c.half_width_m = 1.0F;
  c.lane_spacing_m = 0.5F;
  const auto w = search_waypoints(c, {0.0F, 0.0F, 0.0F}, 2.0F);
  // centre, N 0.5, E 0.5, S 1, W 1, N 1.5, E 1.5, S 2, W 2, then N along the
  // west edge (clamped to the square), the last one not yet run along.
  ASSERT_EQ(w.size(), 10U);
  EXPECT_FLOAT_EQ(w[1][0], 0.5F);
  EXPECT_FLOAT_EQ(w[2][1], 0.5F);
  EXPECT_FLOAT_EQ(w[3][0], -0.5F);
  EXPECT_FLOAT_EQ(w[4][1], -0.5F);
  EXPECT_FLOAT_EQ(w[8][0], -1.0F);
  EXPECT_FLOAT_EQ(w[8][1], -1.0F);
  EXPECT_FLOAT_EQ(w[9][0], 1.0F);
  EXPECT_FLOAT_EQ(w[9][1], -1.0F);
}

// Distance from p to the polyline w (horizontal).
float distance_to_path_m(const std::vector<Vec3f>& w, float n, float e) {
  float best = 1e9F;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const float dn = w[i + 1][0] - w[i][0], de = w[i + 1][1] - w[i][1];
    const float len2 = dn * dn + de * de;
    float t = len2 > 0.0F ? ((n - w[i][0]) * dn + (e - w[i][1]) * de) / len2 : 0.0F;
    t = std::fmax(0.0F, std::fmin(1.0F, t));
    best = std::fmin(best, std::hypot(n - w[i][0] - t * dn, e - w[i][1] - t * de));
  }
  return best;
}

// Whatever the half width is in lanes, the legs reach the square's edges and
// no point of it is farther than about half a lane from the path (the camera
// footprint must cover 0.6 lanes). Before the clamp, +-2.5 m with 1 m lanes
// stopped at +-2 m and left the corners 0.7 m from the path.
TEST(SearchPattern, ExpandingSquareCoversTheWholeSquare) {
  for (const float spacing : {1.0F, 0.8F, 0.7F, 0.5F}) {
    SearchConfig c;
    c.pattern = SearchPattern::kExpandingSquare;
    c.half_width_m = 2.5F;
    c.lane_spacing_m = spacing;
    const auto w = search_waypoints(c, {1.0F, -2.0F, 0.0F}, 3.0F);
    float worst = 0.0F;
    for (int i = 0; i <= 50; ++i) {
      for (int j = 0; j <= 50; ++j) {
        const float n = 1.0F - 2.5F + 0.1F * static_cast<float>(i);
        const float e = -2.0F - 2.5F + 0.1F * static_cast<float>(j);
        worst = std::fmax(worst, distance_to_path_m(w, n, e));
      }
    }
    EXPECT_LE(worst, 0.6F * spacing) << "lanes " << spacing << " m";
    for (const Vec3f& p : w) {
      EXPECT_LE(std::fabs(p[0] - 1.0F), 2.5F + 1e-4F);
      EXPECT_LE(std::fabs(p[1] + 2.0F), 2.5F + 1e-4F);
      EXPECT_FLOAT_EQ(p[2], -3.0F);
    }
  }
}

TEST(PathFollower, MovesAtTheGivenSpeedAndWaitsForALaggingVehicle) {
  PathFollower f({{0, 0, 0}, {10, 0, 0}}, 2.0F, 1.0F);
  f.advance(1.0F, {0, 0, 0});
  EXPECT_FLOAT_EQ(f.setpoint_ned_m()[0], 2.0F);  // vehicle was at the setpoint
  EXPECT_FLOAT_EQ(f.velocity_ned_mps()[0], 2.0F);
  f.advance(1.0F, {0, 0, 0});  // vehicle 2 m behind: wait
  EXPECT_FLOAT_EQ(f.setpoint_ned_m()[0], 2.0F);
  EXPECT_FLOAT_EQ(f.velocity_ned_mps()[0], 0.0F);
  f.advance(10.0F, {2, 0, 0});
  EXPECT_TRUE(f.at_end());
  EXPECT_FLOAT_EQ(f.setpoint_ned_m()[0], 10.0F);
}

TEST(PathFollower, CornersCarryTheRemainder) {
  PathFollower f({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, 1.5F, 10.0F);
  f.advance(1.0F, {0, 0, 0});
  EXPECT_FLOAT_EQ(f.setpoint_ned_m()[0], 1.0F);
  EXPECT_FLOAT_EQ(f.setpoint_ned_m()[1], 0.5F);
}

TEST(WrapPi, Wraps) {
  EXPECT_NEAR(wrap_pi(3.5F), 3.5F - 2.0F * 3.14159265F, 1e-5F);
  EXPECT_NEAR(wrap_pi(-3.5F), -3.5F + 2.0F * 3.14159265F, 1e-5F);
  EXPECT_NEAR(wrap_pi(0.2F), 0.2F, 1e-6F);
}

}  // namespace
}  // namespace perch::mission
