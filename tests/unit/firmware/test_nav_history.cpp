// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "perch/fw/nav_history.hpp"

namespace perch::fw {
namespace {

NavSlot slot(uint64_t t_us, float v) {
  NavSlot s;
  s.time_us = t_us;
  s.vel_ne_mps = {v, -v};
  s.displacement_ne_m = {2.0f * v, 0.0f};
  s.pos_d_m = -v;
  return s;
}

TEST(FwNavHistory, WrapsKeepingTheNewestInOrder) {
  NavSlot storage[4];
  NavHistory h(storage, 4);
  for (uint64_t k = 0; k < 10; ++k)
    h.push(slot(1000 * k, static_cast<float>(k)));
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h.oldest().time_us, 6000u);
  EXPECT_EQ(h.newest().time_us, 9000u);
  for (size_t i = 0; i < 4; ++i)
    EXPECT_EQ(h.at(i).time_us, 6000u + 1000u * i);
}

TEST(FwNavHistory, InterpolatesBetweenSamplesAndRefusesOutside) {
  NavSlot storage[8];
  NavHistory h(storage, 8);
  for (uint64_t k = 0; k < 12; ++k)
    h.push(slot(2500 * k, static_cast<float>(k)));
  NavSlot out;
  ASSERT_TRUE(h.sample_at(2500 * 7 + 1000, &out));
  EXPECT_EQ(out.time_us, 2500u * 7 + 1000);
  EXPECT_NEAR(out.vel_ne_mps.x, 7.4f, 1e-5f);
  EXPECT_NEAR(out.vel_ne_mps.y, -7.4f, 1e-5f);
  EXPECT_NEAR(out.displacement_ne_m.x, 14.8f, 1e-5f);
  EXPECT_NEAR(out.pos_d_m, -7.4f, 1e-5f);
  ASSERT_TRUE(h.sample_at(2500 * 11, &out));
  EXPECT_NEAR(out.vel_ne_mps.x, 11.0f, 1e-6f);
  ASSERT_TRUE(h.sample_at(2500 * 4, &out));
  EXPECT_NEAR(out.vel_ne_mps.x, 4.0f, 1e-6f);
  EXPECT_FALSE(h.sample_at(2500 * 4 - 1, &out));
  EXPECT_FALSE(h.sample_at(2500 * 11 + 1, &out));
}

}  // namespace
}  // namespace perch::fw
