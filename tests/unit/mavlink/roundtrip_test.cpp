// SPDX-License-Identifier: BSD-3-Clause
// Every message survives pack -> frame -> parse -> unpack, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "support.hpp"

namespace perch::mav {
namespace {

using test::Bytes;

TEST(MavlinkRoundTrip, EveryMessageWithRandomFields) {
  std::mt19937 rng(2942);
  Encoder encoder(7, 42);
  for_each_message_type([&](auto tag) {
    using M = decltype(tag);
    for (int trial = 0; trial < 50; ++trial) {
      const M sent = test::random_message<M>(rng);
      const Bytes frame = test::frame_of(sent, encoder);
      ASSERT_FALSE(frame.empty()) << M::kName;
      const auto got = test::parse_all(frame);
      ASSERT_EQ(got.size(), 1U) << M::kName;
      const Frame& f = got[0].frame;
      EXPECT_EQ(f.msgid, M::kId);
      EXPECT_EQ(f.version, 2);
      EXPECT_EQ(f.system_id, 7);
      EXPECT_EQ(f.component_id, 42);
      const auto decoded = decode<M>(f);
      ASSERT_TRUE(decoded.has_value()) << M::kName;
      // Compare the packed bytes: NaN != NaN, but its bits must survive.
      EXPECT_EQ(test::packed(*decoded), test::packed(sent)) << M::kName;
    }
  });
}

TEST(MavlinkRoundTrip, UnpackThenPackIsIdentityOnEveryByte) {
  std::mt19937 rng(7);
  for_each_message_type([&](auto tag) {
    using M = decltype(tag);
    Bytes payload(M::kMaxLength);
    for (uint8_t& b : payload)
      b = static_cast<uint8_t>(rng());
    EXPECT_EQ(test::packed(M::unpack(payload.data())), payload) << M::kName;
  });
}

TEST(MavlinkRoundTrip, AllZeroPayloadKeepsOneByteAndDecodesToZero) {
  Encoder encoder(1, 1);
  for_each_message_type([&](auto tag) {
    using M = decltype(tag);
    M zero{};
    if constexpr (std::is_same_v<M, Heartbeat>) zero.mavlink_version = 0;
    const Bytes frame = test::frame_of(zero, encoder);
    ASSERT_EQ(frame.size(), kV2HeaderLength + 1 + kChecksumLength) << M::kName;
    EXPECT_EQ(frame[1], 1) << M::kName;  // v2 never truncates the first byte
    const auto got = test::parse_all(frame);
    ASSERT_EQ(got.size(), 1U) << M::kName;
    EXPECT_EQ(got[0].frame.payload_length, 1);
    EXPECT_EQ(got[0].payload, Bytes(M::kMaxLength, 0)) << M::kName;
  });
}

TEST(MavlinkRoundTrip, NanAndInfinityFloatsSurvive) {
  LandingTarget lt;
  lt.angle_x = std::numeric_limits<float>::quiet_NaN();
  lt.angle_y = std::numeric_limits<float>::infinity();
  lt.distance = -std::numeric_limits<float>::infinity();
  lt.q = {std::numeric_limits<float>::quiet_NaN(), 0.0F, -0.0F, 1.0F};
  Encoder encoder(1, 1);
  const auto got = test::parse_all(test::frame_of(lt, encoder));
  ASSERT_EQ(got.size(), 1U);
  const LandingTarget out = *decode<LandingTarget>(got[0].frame);
  EXPECT_TRUE(std::isnan(out.angle_x));
  EXPECT_EQ(out.angle_y, std::numeric_limits<float>::infinity());
  EXPECT_EQ(out.distance, -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(out.q[0]));
  EXPECT_TRUE(std::signbit(out.q[2]));
  EXPECT_EQ(out.q[3], 1.0F);
}

TEST(MavlinkRoundTrip, MaximumLengthStatustext) {
  Statustext st;
  st.severity = enum_value(MavSeverity::kWarning);
  const std::string text(50, 'x');  // fills the field: no NUL terminator on the wire
  std::memcpy(st.text.data(), text.data(), text.size());
  st.id = 0xBEEF;
  st.chunk_seq = 255;
  Encoder encoder(1, 1);
  const Bytes frame = test::frame_of(st, encoder);
  EXPECT_EQ(frame.size(), kV2HeaderLength + Statustext::kMaxLength + kChecksumLength);
  const auto got = test::parse_all(frame);
  ASSERT_EQ(got.size(), 1U);
  const Statustext out = *decode<Statustext>(got[0].frame);
  EXPECT_EQ(std::string(out.text.data(), out.text.size()), text);
  EXPECT_EQ(out.id, 0xBEEF);
  EXPECT_EQ(out.chunk_seq, 255);
}

TEST(MavlinkRoundTrip, ExtensionsTruncatedWhenZeroAndRestoredAsZero) {
  CommandAck ack;
  ack.command = enum_value(MavCmd::kComponentArmDisarm);
  ack.result = enum_value(MavResult::kDenied);
  Encoder encoder(1, 1);
  const Bytes frame = test::frame_of(ack, encoder);
  EXPECT_EQ(frame[1], CommandAck::kMinLength);  // extensions all zero: dropped
  const CommandAck out = *decode<CommandAck>(test::parse_all(frame).at(0).frame);
  EXPECT_EQ(out.command, 400);
  EXPECT_EQ(out.result, 2);
  EXPECT_EQ(out.progress, 0);
  EXPECT_EQ(out.result_param2, 0);
}

TEST(MavlinkEncoder, SequenceAdvancesAndWrapsAndIdsAreStamped) {
  Encoder encoder(3, 191);
  encoder.set_sequence(254);
  Timesync ts;
  ts.ts1 = 123456789;
  Bytes stream;
  for (int i = 0; i < 3; ++i) {
    const Bytes f = test::frame_of(ts, encoder);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  const auto got = test::parse_all(stream);
  ASSERT_EQ(got.size(), 3U);
  EXPECT_EQ(got[0].frame.sequence, 254);
  EXPECT_EQ(got[1].frame.sequence, 255);
  EXPECT_EQ(got[2].frame.sequence, 0);
  for (const auto& r : got) {
    EXPECT_EQ(r.frame.system_id, 3);
    EXPECT_EQ(r.frame.component_id, 191);
  }
}

TEST(MavlinkEncoder, TooSmallBufferWritesNothingAndKeepsSequence) {
  Encoder encoder(1, 1);
  Heartbeat hb;
  uint8_t out[kV2HeaderLength + Heartbeat::kMaxLength + kChecksumLength - 1];
  EXPECT_EQ(encoder.encode(hb, out, sizeof(out)), 0U);
  EXPECT_EQ(encoder.sequence(), 0);
  uint8_t fits[kV2HeaderLength + Heartbeat::kMaxLength + kChecksumLength];
  EXPECT_EQ(encoder.encode(hb, fits, sizeof(fits)), sizeof(fits));
  EXPECT_EQ(encoder.sequence(), 1);
}

TEST(MavlinkVisit, DispatchesToTheRightStruct) {
  Encoder encoder(1, 1);
  Attitude att;
  att.yaw = 1.5F;
  const auto got = test::parse_all(test::frame_of(att, encoder));
  ASSERT_EQ(got.size(), 1U);
  float yaw = 0.0F;
  int calls = 0;
  EXPECT_TRUE(visit(got[0].frame, [&](const auto& m) {
    ++calls;
    if constexpr (std::is_same_v<std::decay_t<decltype(m)>, Attitude>) yaw = m.yaw;
  }));
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(yaw, 1.5F);
  EXPECT_FALSE(decode<Heartbeat>(got[0].frame).has_value());
}

}  // namespace
}  // namespace perch::mav
