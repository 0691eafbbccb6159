// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include "perch/mission/command_tracker.hpp"

namespace perch::mission {
namespace {

using Status = CommandTracker::Status;

TEST(CommandTracker, AcceptedAckCompletes) {
  CommandTracker t(1000, 3);
  Intents out;
  t.send(ArmDisarmIntent{true}, 0, out);
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(t.update(10, {{kMavCmdNavTakeoff, AckResult::kAccepted}}, false, out),
            Status::kWaiting);  // someone else's ack
  EXPECT_EQ(t.update(20, {{kMavCmdComponentArmDisarm, AckResult::kAccepted}}, false, out),
            Status::kAccepted);
  EXPECT_EQ(out.size(), 1U);
}

TEST(CommandTracker, TelemetryConfirmationCompletes) {
  CommandTracker t(1000, 3);
  Intents out;
  t.send(SetModeIntent{CopterMode::kGuided}, 0, out);
  EXPECT_EQ(t.update(500, {}, true, out), Status::kAccepted);
}

TEST(CommandTracker, ResendsAtEachTimeoutThenFails) {
  CommandTracker t(1000, 3);
  Intents out;
  t.send(TakeoffIntent{3.0F}, 0, out);
  EXPECT_EQ(t.update(999, {}, false, out), Status::kWaiting);
  EXPECT_EQ(out.size(), 1U);
  EXPECT_EQ(t.update(1000, {}, false, out), Status::kWaiting);
  EXPECT_EQ(out.size(), 2U);
  EXPECT_EQ(t.update(2000, {}, false, out), Status::kWaiting);
  EXPECT_EQ(out.size(), 3U);
  EXPECT_EQ(t.update(3000, {}, false, out), Status::kFailed);
  EXPECT_EQ(out.size(), 3U);
  EXPECT_EQ(t.failure_reason(), "TAKEOFF 3.00 m not acknowledged after 3 attempts");
}

TEST(CommandTracker, RefusalNamesTheResult) {
  CommandTracker t(1000, 2);
  Intents out;
  t.send(ArmDisarmIntent{true}, 0, out);
  t.update(100, {{kMavCmdComponentArmDisarm, AckResult::kFailed}}, false, out);
  t.update(1100, {}, false, out);
  t.update(1200, {{kMavCmdComponentArmDisarm, AckResult::kDenied}}, false, out);
  EXPECT_EQ(t.update(2100, {}, false, out), Status::kFailed);
  EXPECT_EQ(t.failure_reason(), "ARM refused: DENIED after 2 attempts");
}

TEST(CommandTracker, InProgressExtendsTheWait) {
  CommandTracker t(1000, 1);
  Intents out;
  t.send(TakeoffIntent{3.0F}, 0, out);
  EXPECT_EQ(t.update(900, {{kMavCmdNavTakeoff, AckResult::kInProgress}}, false, out),
            Status::kWaiting);
  EXPECT_EQ(t.update(1500, {}, false, out), Status::kWaiting);
  EXPECT_EQ(t.update(1900, {}, false, out), Status::kFailed);
}

}  // namespace
}  // namespace perch::mission
