// SPDX-License-Identifier: BSD-3-Clause
// Closed loop: PrecLand steering a point-mass multirotor onto a pad from a
// 3 m offset at 8 m. The vehicle's velocity loop is first order (0.3 s) with
// the acceleration feed-forward, its attitude the one its acceleration needs,
// and its camera sees the pad through the same noise and latency as the
// estimator tests (20..150 ms, 30 Hz, 2 % of distance).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>

#include "perch/fw/precland.hpp"
#include "synthetic.hpp"

namespace perch::fw {
namespace {

struct V3 {
  double x = 0, y = 0, z = 0;
};

double d(float f) {
  return static_cast<double>(f);
}

V3 body_from_ned(const Quatf& q, V3 v) {
  const Quatf qi{q.w, -q.x, -q.y, -q.z};
  const Vec3f r =
      rotate(qi, Vec3f{static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)});
  return {r.x, r.y, r.z};
}

TEST(FwClosedLoop, ConvergesOnThePadAndDescendsOnlyInsideTheCone) {
  const test::SyntheticConfig sim;  // lever arm
  PrecLand<> pl;
  const ParamSet p = test::synthetic_params(sim);
  for (size_t i = 0; i < kParamCount; ++i) {
    ASSERT_EQ(pl.set_param_at(i, p.get(static_cast<ParamId>(i))), ParamError::kOk);
  }
  const DescentConfig cone = descent_config(p);
  std::mt19937 rng(4);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> latency(0.020, 0.150);

  const double pad_yaw = 0.3, dt = 0.0025, tau = 0.3;
  V3 pos{-3.0, 2.0, -8.0}, vel;
  double yaw = -0.5;
  std::deque<std::pair<double, Observation>> in_flight;
  double next_frame = 0.0, last_arrival = 0.0;
  double t = 0.0;
  int descending_ticks = 0, outside_cone_descending = 0;
  double max_offset_descending = 0.0, height_when_cone_reached = -1.0;
  bool landed = false;
  V3 acc;
  for (int k = 0; k < 60 * 400 && !landed; ++k, t += dt) {
    const Quatf q = test::attitude_for(acc.x, acc.y, acc.z, yaw);
    NavSample nav;
    nav.time_us = static_cast<uint64_t>(std::llround((1.0 + t) * 1e6));
    nav.q_body_to_ned = q;
    nav.vel_ned_mps = {static_cast<float>(vel.x), static_cast<float>(vel.y),
                       static_cast<float>(vel.z)};
    nav.pos_ned_m = {static_cast<float>(pos.x), static_cast<float>(pos.y),
                     static_cast<float>(pos.z)};
    if (t >= next_frame) {  // camera frame
      next_frame += 1.0 / 30.0;
      V3 b = body_from_ned(q, V3{-pos.x, -pos.y, -pos.z});
      b = {b.x - d(sim.cam_pos_body_m.x), b.y - d(sim.cam_pos_body_m.y),
           b.z - d(sim.cam_pos_body_m.z)};
      const double sigma = std::max(0.02, 0.02 * std::sqrt(b.x * b.x + b.y * b.y + b.z * b.z));
      Observation o;
      o.has_capture = true;
      o.capture_us = nav.time_us;
      o.pos_body_m = {static_cast<float>(b.x + sigma * gauss(rng)),
                      static_cast<float>(b.y + sigma * gauss(rng)),
                      static_cast<float>(b.z + sigma * gauss(rng))};
      o.has_orientation = true;
      const Quatf q_pad{std::cos(static_cast<float>(pad_yaw / 2)), 0, 0,
                        std::sin(static_cast<float>(pad_yaw / 2))};
      o.q_pad_to_body = multiply(Quatf{q.w, -q.x, -q.y, -q.z}, q_pad);
      last_arrival = std::max(t + latency(rng), last_arrival);
      in_flight.emplace_back(last_arrival, o);
    }
    Observation arrived[4];
    size_t n = 0;
    while (!in_flight.empty() && in_flight.front().first <= t && n < 4) {
      arrived[n] = in_flight.front().second;
      arrived[n].arrival_us = nav.time_us;
      ++n;
      in_flight.pop_front();
    }
    const Setpoints& sp = pl.step(nav, arrived, n).setpoints;
    ASSERT_TRUE(sp.state == TargetState::kSearching || sp.state == TargetState::kTracking)
        << to_string(sp.state) << " at " << t;

    // Truth check of the cone: descending only while inside it.
    const double offset = std::sqrt(pos.x * pos.x + pos.y * pos.y);
    const double height = -pos.z;
    if (sp.vel_d_mps > 0.0f) {
      ++descending_ticks;
      max_offset_descending = std::max(max_offset_descending, offset);
      const double radius = d(cone.cone_min_m) + height * d(cone.cone_tan);
      if (offset > radius + 0.05) ++outside_cone_descending;  // 5 cm: estimate error
      if (height_when_cone_reached < 0) height_when_cone_reached = height;
    }

    // Point mass with a first-order velocity loop.
    V3 vsp{d(sp.vel_ne_mps.x), d(sp.vel_ne_mps.y), d(sp.vel_d_mps)};
    if (!sp.active) vsp = V3{};
    acc = {d(sp.accel_ne_mps2.x) + (vsp.x - vel.x) / tau,
           d(sp.accel_ne_mps2.y) + (vsp.y - vel.y) / tau, (vsp.z - vel.z) / tau};
    vel = {vel.x + acc.x * dt, vel.y + acc.y * dt, vel.z + acc.z * dt};
    pos = {pos.x + vel.x * dt, pos.y + vel.y * dt, pos.z + vel.z * dt};
    if (sp.yaw_valid) yaw += d(wrap_pi(static_cast<float>(d(sp.yaw_rad) - yaw))) * dt / 0.5;
    landed = pos.z >= 0.0;
  }
  const double final_offset = std::sqrt(pos.x * pos.x + pos.y * pos.y);
  std::printf(
      "[ figures  ] touchdown after %.1f s, offset %.3f m, yaw error %.2f deg, descent began at "
      "%.2f m height\n",
      t, final_offset, std::fabs(yaw - pad_yaw) * 180.0 / M_PI, height_when_cone_reached);
  ASSERT_TRUE(landed);
  EXPECT_LT(final_offset, 0.05);
  EXPECT_LT(std::fabs(yaw - pad_yaw), 2.0 * M_PI / 180.0);
  EXPECT_GT(descending_ticks, 1000);
  EXPECT_EQ(outside_cone_descending, 0);
  // It held 8 m until the offset (3.6 m) was inside the cone (3.06 m radius at 8 m).
  EXPECT_NEAR(height_when_cone_reached, 8.0, 0.05);
  EXPECT_LT(max_offset_descending, d(cone.cone_min_m) + 8.0 * d(cone.cone_tan) + 0.05);
  EXPECT_EQ(pl.health().resets, 1u);
}

}  // namespace
}  // namespace perch::fw
