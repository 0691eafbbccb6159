// SPDX-License-Identifier: BSD-3-Clause
// Acquisition: the expanding square alone, and PrecLand flying a point-mass
// multirotor that starts LAND with the pad out of its camera's view (found
// during the search, each fallback on a timeout, lost after the search, the
// limits; PLND_ACQ_TIME_S 0 keeps the old inactive SEARCHING).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "perch/fw/acquisition.hpp"
#include "perch/fw/precland.hpp"
#include "synthetic.hpp"

namespace perch::fw {
namespace {

double d(float f) {
  return static_cast<double>(f);
}

TEST(FwAcquisitionSquare, CornersFollowTheExpandingSquare) {
  // Legs 1, 1, 2, 2, 3, 3 steps heading N, E, S, W, N, E.
  const float s = 2.0f, r = 100.0f;
  const std::vector<std::pair<float, Vec2f>> corners = {
      {0.0f, {0, 0}},    {2.0f, {2, 0}},   {4.0f, {2, 2}},  {8.0f, {-2, 2}},
      {12.0f, {-2, -2}}, {18.0f, {4, -2}}, {24.0f, {4, 4}}, {5.0f, {1, 2}}};
  for (const auto& [path, expected] : corners) {
    const Vec2f p = expanding_square_ne_m(path, s, r);
    EXPECT_NEAR(p.x, expected.x, 1e-4f) << "path " << path;
    EXPECT_NEAR(p.y, expected.y, 1e-4f) << "path " << path;
  }
}

TEST(FwAcquisitionSquare, StaysInTheDiscIsContinuousCoversItAndRepeats) {
  const float s = 1.0f, r = 3.0f;
  const float period = expanding_square_length_m(s, r);
  EXPECT_FLOAT_EQ(period, 7.0f * 8.0f);  // N = ceil(2 r / s) + 1 = 7 pairs
  // Coverage: every point of a 0.25 m grid of the disc is within one step of
  // the path (the footprint of a camera whose width is the step).
  std::vector<Vec2f> path;
  Vec2f prev{};
  double max_jump = 0.0, max_r = 0.0;
  for (float u = 0.0f; u <= period; u += 0.01f) {
    const Vec2f p = expanding_square_ne_m(u, s, r);
    max_r = std::max(max_r, d(norm(p)));
    if (u > 0.0f && u < period - 0.02f) max_jump = std::max(max_jump, d(norm(p - prev)));
    prev = p;
    path.push_back(p);
  }
  EXPECT_LE(max_r, d(r) + 1e-4);
  EXPECT_LT(max_jump, 0.0101 + 1e-4);  // moves no faster than the path length
  double worst = 0.0;
  for (float x = -r; x <= r; x += 0.25f) {
    for (float y = -r; y <= r; y += 0.25f) {
      if (x * x + y * y > r * r) continue;
      double best = 1e9;
      for (const Vec2f& p : path)
        best = std::min(best, d(norm(p - Vec2f{x, y})));
      worst = std::max(worst, best);
    }
  }
  EXPECT_LE(worst, 0.5 * d(s) + 0.01) << "a point of the disc is farther than half a step";
  // Periodic: the second pass is the first.
  for (float u : {0.3f, 7.7f, 41.0f}) {
    const Vec2f a = expanding_square_ne_m(u, s, r), b = expanding_square_ne_m(u + period, s, r);
    EXPECT_NEAR(a.x, b.x, 1e-3f);
    EXPECT_NEAR(a.y, b.y, 1e-3f);
  }
}

// A point mass with a first-order (0.3 s) velocity loop and the acceleration
// feed-forward, flown by PrecLand's setpoints while they are active and by a
// stand-in of the host's own LAND (vertical, 0.5 m/s) while they are not. Its
// camera (30 Hz, 50 ms latency, no noise) sees the pad while the pad is
// within `view_deg` of the body's down axis and `visible(t)` holds.
struct Sim {
  PrecLand<> pl;
  struct V3 {
    double x = 0, y = 0, z = 0;
  } pos{0.0, 0.0, -5.0}, vel, acc;
  double pad_n = 0.0, pad_e = 0.0;
  double view_deg = 20.0;
  double t = 0.0;
  std::deque<std::pair<double, Observation>> in_flight;
  double next_frame = 0.0;
  std::vector<TargetState> visited;
  double max_from_start_m = 0.0, min_pos_d_m = 0.0;
  double start_n = 0.0, start_e = 0.0, start_d = 0.0;
  bool landed = false;
  double landed_t = -1.0;

  void start(LandTarget target = LandTarget::kRequired) {
    pl.reset(target);
    start_n = pos.x;
    start_e = pos.y;
    start_d = pos.z;
    min_pos_d_m = pos.z;
  }
  bool in_view(const Quatf& q) const {
    const Quatf qi{q.w, -q.x, -q.y, -q.z};
    const Vec3f b =
        rotate(qi, Vec3f{static_cast<float>(pad_n - pos.x), static_cast<float>(pad_e - pos.y),
                         static_cast<float>(-pos.z)});
    const double off = std::atan2(std::hypot(d(b.x), d(b.y)), d(b.z)) * 180.0 / M_PI;
    return b.z > 0.0f && off <= view_deg;
  }
  template <class Visible>
  void run(double seconds, Visible visible) {
    for (int k = 0; k < static_cast<int>(seconds * 400) && !landed; ++k, t += 0.0025) {
      const Quatf q = test::attitude_for(acc.x, acc.y, acc.z, 0.0);
      NavSample nav;
      nav.time_us = static_cast<uint64_t>(std::llround((1.0 + t) * 1e6));
      nav.q_body_to_ned = q;
      nav.vel_ned_mps = {static_cast<float>(vel.x), static_cast<float>(vel.y),
                         static_cast<float>(vel.z)};
      nav.pos_ned_m = {static_cast<float>(pos.x), static_cast<float>(pos.y),
                       static_cast<float>(pos.z)};
      if (t >= next_frame) {
        next_frame += 1.0 / 30.0;
        if (visible(t) && in_view(q)) {
          const Quatf qi{q.w, -q.x, -q.y, -q.z};
          const Vec3f b =
              rotate(qi, Vec3f{static_cast<float>(pad_n - pos.x), static_cast<float>(pad_e - pos.y),
                               static_cast<float>(-pos.z)});
          Observation o;
          o.has_capture = true;
          o.capture_us = nav.time_us;
          o.pos_body_m = b;
          in_flight.emplace_back(t + 0.05, o);
        }
      }
      Observation arrived[4];
      size_t n = 0;
      while (!in_flight.empty() && in_flight.front().first <= t + 1e-9 && n < 4) {
        arrived[n] = in_flight.front().second;
        arrived[n].arrival_us = nav.time_us;
        ++n;
        in_flight.pop_front();
      }
      const Setpoints& sp = pl.step(nav, arrived, n).setpoints;
      if (visited.empty() || visited.back() != sp.state) visited.push_back(sp.state);
      V3 vsp{0.0, 0.0, 0.5};  // the host's own LAND
      V3 ff;
      if (sp.active) {
        vsp = {d(sp.vel_ne_mps.x), d(sp.vel_ne_mps.y), d(sp.vel_d_mps)};
        ff = {d(sp.accel_ne_mps2.x), d(sp.accel_ne_mps2.y), 0.0};
      }
      acc = {ff.x + (vsp.x - vel.x) / 0.3, ff.y + (vsp.y - vel.y) / 0.3, (vsp.z - vel.z) / 0.3};
      vel = {vel.x + acc.x * 0.0025, vel.y + acc.y * 0.0025, vel.z + acc.z * 0.0025};
      pos = {pos.x + vel.x * 0.0025, pos.y + vel.y * 0.0025, pos.z + vel.z * 0.0025};
      if (is_acquisition(sp.state)) {
        max_from_start_m = std::max(max_from_start_m, std::hypot(pos.x - start_n, pos.y - start_e));
      }
      min_pos_d_m = std::min(min_pos_d_m, pos.z);
      if (pos.z >= 0.0) {
        landed = true;
        landed_t = t;
      }
    }
  }
  void run(double seconds) {
    run(seconds, [](double) { return true; });
  }
  bool saw(TargetState s) const {
    return std::find(visited.begin(), visited.end(), s) != visited.end();
  }
  double error_m() const { return std::hypot(pos.x - pad_n, pos.y - pad_e); }
};

TEST(FwAcquisition, FindsAPadOutOfViewAndLandsOnIt) {
  // 2.5 m off at 5 m: 26.6 deg from straight down, outside a 20 deg view.
  Sim s;
  s.pad_n = -1.5;
  s.pad_e = 2.0;
  s.start();
  s.run(60.0);
  ASSERT_GE(s.visited.size(), 2u);
  EXPECT_EQ(s.visited[0], TargetState::kSearching);
  EXPECT_EQ(s.visited[1], TargetState::kTracking);
  // Seen at the edge of the view, it may drop out for a frame or two as the
  // vehicle tilts toward it (CONTINUING), but the search never restarts.
  EXPECT_EQ(std::count(s.visited.begin(), s.visited.end(), TargetState::kSearching), 1);
  EXPECT_FALSE(s.saw(TargetState::kRetryClimb));
  ASSERT_TRUE(s.landed);
  EXPECT_LT(s.error_m(), 0.05);
  const AcquisitionConfig a = acquisition_config(s.pl.params());
  EXPECT_LE(s.max_from_start_m, d(a.radius_m) + 0.3);  // the carrot's lag only
  EXPECT_GE(s.min_pos_d_m, s.start_d - d(a.climb_m) - 0.05);
  std::printf("[ figures  ] found and landed after %.1f s, error %.3f m, %.2f m from the start\n",
              s.landed_t, s.error_m(), s.max_from_start_m);
}

TEST(FwAcquisition, APadInViewAtTheStartLandsWithoutSearching) {
  Sim s;
  s.pad_n = 0.8;
  s.start();
  s.run(60.0);
  ASSERT_TRUE(s.landed);
  EXPECT_LT(s.error_m(), 0.05);
  // Fused within the hold of PLND_ACQ_WAIT_S: never moved off for the search.
  EXPECT_LT(s.max_from_start_m, 0.02);
  EXPECT_GE(s.min_pos_d_m, s.start_d - 0.01);
}

TEST(FwAcquisition, EachFallbackOnTheTimeLimit) {
  for (const int fallback : {0, 1, 2}) {
    Sim s;
    ASSERT_EQ(s.pl.set_param("PLND_ACQ_TIME_S", 20.0f), ParamError::kOk);
    ASSERT_EQ(s.pl.set_param("PLND_ACQ_FAIL", static_cast<float>(fallback)), ParamError::kOk);
    s.pad_n = 12.0;  // far beyond the 4 m disc: never seen
    s.start();
    s.run(19.9);
    EXPECT_EQ(s.visited.back(), TargetState::kSearching);
    s.run(0.2);
    const TargetState expected[] = {TargetState::kAcquireLand, TargetState::kAcquireHold,
                                    TargetState::kAcquireFailed};
    ASSERT_EQ(s.visited.back(), expected[fallback]) << "PLND_ACQ_FAIL " << fallback;
    const Setpoints& sp = s.pl.output().setpoints;
    if (fallback == 0) {
      EXPECT_FALSE(sp.active);  // the host lands on its own
      s.run(30.0);
      EXPECT_TRUE(s.landed);
      EXPECT_EQ(s.pl.output().setpoints.state, TargetState::kAcquireLand);
      continue;
    }
    // Hold and failed: the start point at the search height.
    s.run(10.0);
    EXPECT_TRUE(sp.active);
    EXPECT_FALSE(s.landed);
    EXPECT_LT(std::hypot(s.pos.x - s.start_n, s.pos.y - s.start_e), 0.05);
    EXPECT_NEAR(s.pos.z, s.start_d - 1.0, 0.05);
    // The pad comes into view: hold resumes the landing, failed stays failed.
    s.pad_n = s.pos.x + 0.5;
    s.run(60.0);
    if (fallback == 1) {
      EXPECT_TRUE(s.saw(TargetState::kTracking));
      EXPECT_TRUE(s.landed);
      EXPECT_LT(s.error_m(), 0.05);
    } else {
      EXPECT_FALSE(s.saw(TargetState::kTracking));
      EXPECT_FALSE(s.landed);
      EXPECT_EQ(s.pl.output().setpoints.state, TargetState::kAcquireFailed);
    }
  }
}

TEST(FwAcquisition, LostAfterBeingFoundIsTheLostPolicysNotANewSearch) {
  // Seen for a moment during the search, then the camera goes dark for good.
  Sim s;
  s.pad_n = -1.5;
  s.pad_e = 2.0;
  s.start();
  double first_seen = -1.0;
  s.run(60.0, [&](double t) {
    if (first_seen < 0.0 && s.saw(TargetState::kTracking)) first_seen = t;
    return first_seen < 0.0 || t < first_seen + 0.3;
  });
  ASSERT_GT(first_seen, 0.0);
  EXPECT_TRUE(s.saw(TargetState::kContinuing));
  EXPECT_TRUE(s.saw(TargetState::kRetryClimb));
  EXPECT_EQ(s.pl.output().setpoints.state, TargetState::kFailsafeHold);
  EXPECT_EQ(std::count(s.visited.begin(), s.visited.end(), TargetState::kSearching), 1);
  EXPECT_FALSE(s.landed);
}

TEST(FwAcquisition, LimitsHoldWithAWideRadiusAndAHighClimb) {
  Sim s;
  ASSERT_EQ(s.pl.set_param("PLND_ACQ_RAD_M", 1.5f), ParamError::kOk);
  ASSERT_EQ(s.pl.set_param("PLND_ACQ_CLIMB_M", 3.0f), ParamError::kOk);
  ASSERT_EQ(s.pl.set_param("PLND_ACQ_SPD", 1.0f), ParamError::kOk);
  ASSERT_EQ(s.pl.set_param("PLND_ACQ_STEP_M", 1.0f), ParamError::kOk);
  ASSERT_EQ(s.pl.set_param("PLND_ACQ_TIME_S", 15.0f), ParamError::kOk);
  s.pad_n = 8.0;
  s.start();
  s.run(14.0);
  EXPECT_EQ(s.visited.back(), TargetState::kSearching);
  EXPECT_LE(s.max_from_start_m, 1.5 + 0.5);  // the carrot's lag at 1 m/s with P = 1
  EXPECT_GE(s.min_pos_d_m, s.start_d - 3.0 - 0.05);
  EXPECT_LT(s.min_pos_d_m, s.start_d - 2.9);  // it did climb the whole 3 m
  s.run(2.0);
  EXPECT_EQ(s.visited.back(), TargetState::kAcquireHold);
}

TEST(FwAcquisition, AnOpportunisticLandingNeverSearches) {
  // reset() without kRequired: a LAND at home or an emergency landing.
  Sim s;
  s.pad_n = 12.0;
  s.start(LandTarget::kOpportunistic);
  s.run(90.0);
  const std::vector<TargetState> expected = {TargetState::kSearching};
  EXPECT_EQ(s.visited, expected);  // no search, no time limit, no fallback
  EXPECT_TRUE(s.landed);           // the host's own landing
  EXPECT_LT(s.max_from_start_m, 1e-6);
}

TEST(FwAcquisition, TimeZeroKeepsSearchingInactiveUntilTheFirstFusion) {
  Sim s;
  ASSERT_EQ(s.pl.set_param("PLND_ACQ_TIME_S", 0.0f), ParamError::kOk);
  s.pad_n = 12.0;
  s.start();
  s.run(60.0);
  const std::vector<TargetState> expected = {TargetState::kSearching};
  EXPECT_EQ(s.visited, expected);  // no time limit, no fallback
  EXPECT_TRUE(s.landed);           // the host's own landing: blind
  EXPECT_LT(s.max_from_start_m, 1e-6);
}

}  // namespace
}  // namespace perch::fw
