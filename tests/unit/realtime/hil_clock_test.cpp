// SPDX-License-Identifier: BSD-3-Clause
// The real-time HIL's clock helpers (perch/hil/clock.hpp) against the real
// CLOCK_MONOTONIC and getrusage.
#include <cstdint>

#include <gtest/gtest.h>

#include "perch/companion/frame_source.hpp"
#include "perch/hil/clock.hpp"

namespace perch::hil {
namespace {

TEST(HilClock, SleepsUntilTheAbsoluteMonotonicTime) {
  const int64_t target_us = companion::monotonic_us() + 3000;
  sleep_until_mono_us(target_us);
  EXPECT_GE(companion::monotonic_us(), target_us);
}

TEST(HilClock, ReturnsAtOnceForAPastOrNegativeTime) {
  // Each must return rather than block or spin (a negative tv_nsec used to
  // make clock_nanosleep fail with EINVAL forever).
  sleep_until_mono_us(companion::monotonic_us() - 1000000);
  sleep_until_mono_us(0);
  sleep_until_mono_us(-1500);
  sleep_until_mono_us(INT64_MIN / 2);
  SUCCEED();
}

TEST(HilClock, CpuTimeGrowsWithWorkAndNotWithSleep) {
  const double before_s = cpu_self_s();
  EXPECT_GT(before_s, 0.0);
  volatile double sink = 0;
  const int64_t end_us = companion::monotonic_us() + 30000;
  while (companion::monotonic_us() < end_us)
    for (int i = 0; i < 1000; ++i)
      sink = sink + i * 1e-9;
  const double after_work_s = cpu_self_s();
  EXPECT_GT(after_work_s - before_s, 0.01);  // 30 ms of spinning, at least 10 ms on the CPU
  sleep_until_mono_us(companion::monotonic_us() + 50000);
  EXPECT_LT(cpu_self_s() - after_work_s, 0.02);  // 50 ms asleep costs next to none
}

}  // namespace
}  // namespace perch::hil
