// SPDX-License-Identifier: BSD-3-Clause
// Checksum and CRC_EXTRA against published values.
#include <gtest/gtest.h>

#include <cstring>

#include "perch/mavlink/messages.hpp"

namespace perch::mav {
namespace {

TEST(MavlinkCrc, CheckValueOf123456789Is0x6F91) {
  const char* check = "123456789";
  EXPECT_EQ(crc16(reinterpret_cast<const uint8_t*>(check), std::strlen(check)), 0x6F91);
}

TEST(MavlinkCrc, EmptyInputIsTheInitialValue) {
  EXPECT_EQ(crc16(nullptr, 0), 0xFFFF);
}

TEST(MavlinkCrc, AccumulatingInPiecesEqualsOneShot) {
  const uint8_t data[] = {0xFD, 0x09, 0x00, 0x13, 0x37, 0xFF, 0x00, 0x80};
  uint16_t crc = kCrcInit;
  for (uint8_t b : data)
    crc = crc_accumulate(b, crc);
  EXPECT_EQ(crc, crc16(data, sizeof(data)));
}

// CRC_EXTRA is computed by the generator from the XML; these are the values
// published in the MAVLink common set (and in every generated library).
TEST(MavlinkCrcExtra, MatchesPublishedValues) {
  EXPECT_EQ(Heartbeat::kCrcExtra, 50);
  EXPECT_EQ(LandingTarget::kCrcExtra, 200);
  EXPECT_EQ(Timesync::kCrcExtra, 34);
  EXPECT_EQ(CommandLong::kCrcExtra, 152);
  EXPECT_EQ(SysStatus::kCrcExtra, 124);
  EXPECT_EQ(SystemTime::kCrcExtra, 137);
  EXPECT_EQ(SetMode::kCrcExtra, 89);
  EXPECT_EQ(ParamRequestRead::kCrcExtra, 214);
  EXPECT_EQ(ParamRequestList::kCrcExtra, 159);
  EXPECT_EQ(ParamValue::kCrcExtra, 220);
  EXPECT_EQ(ParamSet::kCrcExtra, 168);
  EXPECT_EQ(Attitude::kCrcExtra, 39);
  EXPECT_EQ(AttitudeQuaternion::kCrcExtra, 246);
  EXPECT_EQ(LocalPositionNed::kCrcExtra, 185);
  EXPECT_EQ(GlobalPositionInt::kCrcExtra, 104);
  EXPECT_EQ(CommandAck::kCrcExtra, 143);
  EXPECT_EQ(SetPositionTargetLocalNed::kCrcExtra, 143);
  EXPECT_EQ(PositionTargetLocalNed::kCrcExtra, 140);
  EXPECT_EQ(HighresImu::kCrcExtra, 93);
  EXPECT_EQ(BatteryStatus::kCrcExtra, 154);
  EXPECT_EQ(HomePosition::kCrcExtra, 104);
  EXPECT_EQ(ExtendedSysState::kCrcExtra, 130);
  EXPECT_EQ(DebugVect::kCrcExtra, 49);
  EXPECT_EQ(NamedValueFloat::kCrcExtra, 170);
  EXPECT_EQ(Statustext::kCrcExtra, 83);
}

// Published payload lengths (base / with extensions).
TEST(MavlinkLengths, MatchPublishedValues) {
  EXPECT_EQ(Heartbeat::kMinLength, 9);
  EXPECT_EQ(Heartbeat::kMaxLength, 9);
  EXPECT_EQ(SysStatus::kMinLength, 31);
  EXPECT_EQ(SysStatus::kMaxLength, 43);
  EXPECT_EQ(CommandLong::kMaxLength, 33);
  EXPECT_EQ(CommandAck::kMinLength, 3);
  EXPECT_EQ(CommandAck::kMaxLength, 10);
  EXPECT_EQ(SetPositionTargetLocalNed::kMaxLength, 53);
  EXPECT_EQ(PositionTargetLocalNed::kMaxLength, 51);
  EXPECT_EQ(HighresImu::kMinLength, 62);
  EXPECT_EQ(HighresImu::kMaxLength, 63);
  EXPECT_EQ(Timesync::kMinLength, 16);
  EXPECT_EQ(Timesync::kMaxLength, 18);
  EXPECT_EQ(BatteryStatus::kMinLength, 36);
  EXPECT_EQ(BatteryStatus::kMaxLength, 54);
  EXPECT_EQ(LandingTarget::kMinLength, 30);
  EXPECT_EQ(LandingTarget::kMaxLength, 60);
  EXPECT_EQ(HomePosition::kMinLength, 52);
  EXPECT_EQ(HomePosition::kMaxLength, 60);
  EXPECT_EQ(Statustext::kMinLength, 51);
  EXPECT_EQ(Statustext::kMaxLength, 54);
}

TEST(MavlinkTable, SortedByIdAndConsistentWithStructs) {
  for (size_t i = 1; i < kMessageTable.count; ++i) {
    EXPECT_LT(kMessageTable.entries[i - 1].id, kMessageTable.entries[i].id);
  }
  size_t n = 0;
  for_each_message_type([&](auto msg) {
    using M = decltype(msg);
    const MessageInfo* info = kMessageTable.find(M::kId);
    ASSERT_NE(info, nullptr) << M::kName;
    EXPECT_STREQ(info->name, M::kName);
    EXPECT_EQ(info->crc_extra, M::kCrcExtra);
    EXPECT_EQ(info->min_length, M::kMinLength);
    EXPECT_EQ(info->max_length, M::kMaxLength);
    ++n;
  });
  EXPECT_EQ(n, kMessageTable.count);
  EXPECT_EQ(kMessageTable.count, 28U);
  EXPECT_EQ(kMessageTable.find(3), nullptr);
  EXPECT_EQ(kMessageTable.find(0xFFFFFF), nullptr);
}

}  // namespace
}  // namespace perch::mav
