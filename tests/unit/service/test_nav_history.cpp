// SPDX-License-Identifier: BSD-3-Clause
// NavHistory: FC position and attitude at a capture time, from real bytes.
#include <gtest/gtest.h>

#include <cmath>

#include "perch/companion/nav_history.hpp"

namespace perch::companion {
namespace {

class NavHistoryTest : public ::testing::Test {
 protected:
  template <class M>
  void send(const M& msg) {
    uint8_t frame[mav::kMaxFrameLength];
    const std::size_t n = encoder_.encode(msg, frame, sizeof frame);
    parser_.feed(frame, n, [&](const mav::Frame& f) { nav_.on_frame(f); });
  }
  void sample(uint32_t ms, float north_m, float yaw_rad) {
    mav::LocalPositionNed p;
    p.time_boot_ms = ms;
    p.x = north_m;
    p.z = -2.0F;
    send(p);
    mav::Attitude a;
    a.time_boot_ms = ms;
    a.yaw = yaw_rad;
    send(a);
  }
  mav::Encoder encoder_{1, 1};
  mav::Parser parser_;
  NavHistory nav_{4};
};

TEST_F(NavHistoryTest, InterpolatesBetweenTheSamplesAroundTheCaptureTime) {
  sample(1000, 1.0F, 0.0F);
  sample(1100, 2.0F, 0.2F);
  const auto s = nav_.at(1'025'000, 60'000);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->pos_ned_m.x(), 1.25, 1e-6);
  EXPECT_NEAR(s->pos_ned_m.z(), -2.0, 1e-6);
  const Eigen::Matrix3d r = s->world_from_body.toRotationMatrix();
  EXPECT_NEAR(std::atan2(r(1, 0), r(0, 0)), 0.05, 1e-6);
  EXPECT_EQ(nav_.positions_in(), 2);
  EXPECT_EQ(nav_.attitudes_in(), 2);
}

TEST_F(NavHistoryTest, NothingFarFromEverySampleAndOldSamplesAreDropped) {
  EXPECT_FALSE(nav_.newest().has_value());
  for (uint32_t ms = 1000; ms <= 1500; ms += 100)
    sample(ms, static_cast<float>(ms) * 1e-3F, 0.0F);
  EXPECT_FALSE(nav_.at(1'700'000, 60'000).has_value());  // after the newest
  EXPECT_FALSE(nav_.at(1'000'000, 60'000).has_value());  // dropped (capacity 4)
  const auto end = nav_.at(1'540'000, 60'000);           // newest, within the gap
  ASSERT_TRUE(end.has_value());
  EXPECT_NEAR(end->pos_ned_m.x(), 1.5, 1e-6);
  EXPECT_EQ(nav_.newest()->fc_time_us, 1'500'000);
}

// A landing without a mission uses the attitude alone: no position needed.
TEST_F(NavHistoryTest, AttitudeAloneBetweenItsSamples) {
  for (uint32_t i = 0; i < 3; ++i) {
    mav::Attitude a;
    a.time_boot_ms = 100 + 20 * i;
    a.yaw = 0.1F * static_cast<float>(i);
    send(a);
  }
  EXPECT_FALSE(nav_.at(110'000, 50'000).has_value());  // no position
  const auto q = nav_.attitude_at(110'000, 50'000);
  ASSERT_TRUE(q.has_value());
  const Eigen::Vector3d x = *q * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(x.y(), x.x()), 0.05, 1e-4);  // halfway from 0 to 0.1 rad
  EXPECT_FALSE(nav_.attitude_at(300'000, 50'000).has_value());
}

TEST_F(NavHistoryTest, AnFcRebootStartsAFreshHistory) {
  sample(90'000, 5.0F, 0.0F);
  sample(200, 0.5F, 0.0F);  // time went backwards
  const auto s = nav_.at(200'000, 10'000);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->pos_ned_m.x(), 0.5, 1e-6);
  EXPECT_FALSE(nav_.at(90'000'000, 10'000).has_value());
}

}  // namespace
}  // namespace perch::companion
