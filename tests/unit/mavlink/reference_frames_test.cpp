// SPDX-License-Identifier: BSD-3-Clause
// Byte-exact frames derived from the MAVLink specification by hand: see
// derive_reference_frames.py beside this file, which builds them with
// struct.pack and a bitwise CRC-16/MCRF4XX, sharing no code with perch.
#include <gtest/gtest.h>

#include "support.hpp"

namespace perch::mav {
namespace {

using test::Bytes;

constexpr uint8_t kHeartbeatV2[] = {0xFD, 0x09, 0x00, 0x00, 0x00, 0x01, 0x01,
                                    0x00, 0x00, 0x00, 0x04, 0x00, 0x00, 0x00,
                                    0x02, 0x03, 0x51, 0x04, 0x03, 0x7B, 0xAE};
constexpr uint8_t kCommandLongV2[] = {
    0xFD, 0x20, 0x00, 0x00, 0x05, 0xFF, 0xBE, 0x4C, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3F, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x90, 0x01, 0x01, 0x01, 0xD9, 0x27};
constexpr uint8_t kLandingTargetV2[] = {
    0xFD, 0x3C, 0x00, 0x00, 0x2A, 0x01, 0xBF, 0x95, 0x00, 0x00, 0x40, 0x42, 0x0F, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3E, 0x00, 0x00, 0x00, 0xBF, 0x00, 0x00, 0x00, 0x40,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x00, 0x00, 0x00, 0x3F, 0x00,
    0x00, 0x80, 0xBE, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x01, 0xC1, 0x2C};
constexpr uint8_t kHeartbeatV1[] = {0xFE, 0x09, 0x07, 0xFF, 0xBE, 0x00, 0x04, 0x00, 0x00,
                                    0x00, 0x02, 0x03, 0x51, 0x04, 0x03, 0xBF, 0x7F};

// Frames of another length than the known one, which pymavlink and the
// MAVLink C library accept (see derive_reference_frames.py).
constexpr uint8_t kHeartbeatV2Long[] = {0xFD, 0x0C, 0x00, 0x00, 0x01, 0x01, 0x01, 0x00,
                                        0x00, 0x00, 0x04, 0x00, 0x00, 0x00, 0x02, 0x03,
                                        0x51, 0x04, 0x03, 0x11, 0x22, 0x33, 0x95, 0x81};
constexpr uint8_t kHeartbeatV1Short[] = {0xFE, 0x06, 0x08, 0xFF, 0xBE, 0x00, 0x04,
                                         0x00, 0x00, 0x00, 0x02, 0x03, 0x68, 0xF1};
constexpr uint8_t kHeartbeatV1Long[] = {0xFE, 0x0B, 0x09, 0xFF, 0xBE, 0x00, 0x04, 0x00, 0x00, 0x00,
                                        0x02, 0x03, 0x51, 0x04, 0x03, 0x44, 0x55, 0x80, 0x97};
constexpr uint8_t kLandingTargetV1WithExtensions[] = {
    0xFE, 0x3C, 0x0A, 0x01, 0xBF, 0x95, 0x40, 0x42, 0x0F, 0x00, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x80, 0x3E, 0x00, 0x00, 0x00, 0xBF, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00,
    0x80, 0xBE, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x00,
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x01, 0xA2, 0xA6};

template <size_t N>
Bytes bytes(const uint8_t (&a)[N]) {
  return Bytes(a, a + N);
}

Heartbeat reference_heartbeat() {
  Heartbeat hb;
  hb.type = enum_value(MavType::kQuadrotor);
  hb.autopilot = enum_value(MavAutopilot::kArdupilotmega);
  hb.base_mode = 0x51;
  hb.custom_mode = 4;
  hb.system_status = enum_value(MavState::kActive);
  return hb;  // mavlink_version defaults to 3
}

TEST(MavlinkReferenceFrames, HeartbeatEncodesByteExact) {
  Encoder encoder(1, 1);
  EXPECT_EQ(test::frame_of(reference_heartbeat(), encoder), bytes(kHeartbeatV2));
}

TEST(MavlinkReferenceFrames, CommandLongEncodesByteExactWithTruncation) {
  CommandLong cmd;
  cmd.target_system = 1;
  cmd.target_component = 1;
  cmd.command = enum_value(MavCmd::kComponentArmDisarm);
  cmd.param1 = 1.0F;
  Encoder encoder(255, 190);
  encoder.set_sequence(5);
  EXPECT_EQ(test::frame_of(cmd, encoder), bytes(kCommandLongV2));
}

TEST(MavlinkReferenceFrames, LandingTargetEncodesByteExactWithExtensions) {
  LandingTarget lt;
  lt.time_usec = 1000000;
  lt.angle_x = 0.25F;
  lt.angle_y = -0.5F;
  lt.distance = 2.0F;
  lt.frame = enum_value(MavFrame::kBodyFrd);
  lt.x = 0.5F;
  lt.y = -0.25F;
  lt.z = 2.0F;
  lt.q = {1.0F, 0.0F, 0.0F, 0.0F};
  lt.type = enum_value(LandingTargetType::kVisionFiducial);
  lt.position_valid = 1;
  Encoder encoder(1, 191);
  encoder.set_sequence(42);
  EXPECT_EQ(test::frame_of(lt, encoder), bytes(kLandingTargetV2));
}

TEST(MavlinkReferenceFrames, AllDecodeToTheirFields) {
  Bytes stream;
  for (const Bytes& b :
       {bytes(kHeartbeatV2), bytes(kCommandLongV2), bytes(kLandingTargetV2), bytes(kHeartbeatV1)}) {
    stream.insert(stream.end(), b.begin(), b.end());
  }
  Parser parser;
  const auto got = test::parse_all(parser, stream);
  ASSERT_EQ(got.size(), 4U);
  EXPECT_EQ(test::packed(*decode<Heartbeat>(got[0].frame)), test::packed(reference_heartbeat()));
  const CommandLong cmd = *decode<CommandLong>(got[1].frame);
  EXPECT_EQ(cmd.command, 400);
  EXPECT_EQ(cmd.param1, 1.0F);
  EXPECT_EQ(cmd.confirmation, 0);  // truncated on the wire, zero-filled
  EXPECT_EQ(got[1].frame.sequence, 5);
  EXPECT_EQ(got[1].frame.system_id, 255);
  EXPECT_EQ(got[1].frame.component_id, 190);
  const LandingTarget lt = *decode<LandingTarget>(got[2].frame);
  EXPECT_EQ(lt.time_usec, 1000000U);
  EXPECT_EQ(lt.frame, 12);
  EXPECT_EQ(lt.y, -0.25F);
  EXPECT_EQ(lt.position_valid, 1);
  EXPECT_EQ(got[3].frame.version, 1);
  EXPECT_EQ(got[3].frame.sequence, 7);
  EXPECT_EQ(test::packed(*decode<Heartbeat>(got[3].frame)), test::packed(reference_heartbeat()));
  EXPECT_EQ(parser.stats().frames_v2, 3U);
  EXPECT_EQ(parser.stats().frames_v1, 1U);
  EXPECT_EQ(parser.stats().rejected(), 0U);
  EXPECT_EQ(parser.stats().bytes_discarded, 0U);
}

TEST(MavlinkReferenceFrames, LongerV2PayloadReadsKnownFieldsAndIgnoresTheRest) {
  Parser parser;
  const auto got = test::parse_all(parser, bytes(kHeartbeatV2Long));
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].frame.payload_length, 12);
  EXPECT_EQ(got[0].payload, test::packed(reference_heartbeat()));  // 9 known bytes
  EXPECT_EQ(parser.stats().long_payloads, 1U);
  EXPECT_EQ(parser.stats().rejected(), 0U);
  EXPECT_EQ(parser.stats().bytes_discarded, 0U);
}

TEST(MavlinkReferenceFrames, V1FramesOfAnyLengthAreReadAsTheReferencesDo) {
  const Bytes stream = [] {
    Bytes s;
    for (const Bytes& b : {bytes(kHeartbeatV1Short), bytes(kHeartbeatV1Long),
                           bytes(kLandingTargetV1WithExtensions)}) {
      s.insert(s.end(), b.begin(), b.end());
    }
    return s;
  }();
  Parser parser;
  const auto got = test::parse_all(parser, stream);
  ASSERT_EQ(got.size(), 3U);
  // Shorter: the six bytes sent, the rest zero-filled.
  const Heartbeat short_hb = *decode<Heartbeat>(got[0].frame);
  EXPECT_EQ(got[0].frame.version, 1);
  EXPECT_EQ(got[0].frame.payload_length, 6);
  EXPECT_EQ(short_hb.custom_mode, 4U);
  EXPECT_EQ(short_hb.type, 2);
  EXPECT_EQ(short_hb.autopilot, 3);
  EXPECT_EQ(short_hb.base_mode, 0);
  EXPECT_EQ(short_hb.system_status, 0);
  EXPECT_EQ(short_hb.mavlink_version, 0);
  // Longer: the known fields, the two extra bytes ignored.
  EXPECT_EQ(got[1].frame.sequence, 9);
  EXPECT_EQ(got[1].payload, test::packed(reference_heartbeat()));
  // A v1 frame that carries extension fields: they are read (pymavlink
  // unpacks the whole payload it is given, the C library copies it).
  const LandingTarget lt = *decode<LandingTarget>(got[2].frame);
  EXPECT_EQ(got[2].frame.version, 1);
  EXPECT_EQ(lt.time_usec, 1000000U);
  EXPECT_EQ(lt.x, 0.5F);
  EXPECT_EQ(lt.z, 2.0F);
  EXPECT_EQ(lt.position_valid, 1);
  EXPECT_EQ(parser.stats().frames_v1, 3U);
  EXPECT_EQ(parser.stats().long_payloads, 1U);
  EXPECT_EQ(parser.stats().rejected(), 0U);
  EXPECT_EQ(parser.stats().bytes_discarded, 0U);
}

TEST(MavlinkReferenceFrames, ChecksumCoversTheWholeReceivedPayload) {
  // Changing an ignored extension byte must still fail the checksum.
  for (const size_t at : {size_t{19}, size_t{21}}) {
    Bytes bad = bytes(kHeartbeatV2Long);
    bad[at] ^= 0x01;
    Parser parser;
    EXPECT_TRUE(test::parse_all(parser, bad).empty()) << at;
    EXPECT_EQ(parser.stats().crc_errors, 1U) << at;
  }
}

TEST(MavlinkReferenceFrames, DefaultHeartbeatCarriesTheProtocolVersionOfTheXml) {
  Heartbeat hb;
  EXPECT_EQ(hb.mavlink_version, 3);
  EXPECT_EQ(kMavlinkVersion, 3);
  EXPECT_EQ(Heartbeat{}.mavlink_version, 3);
}

}  // namespace
}  // namespace perch::mav
