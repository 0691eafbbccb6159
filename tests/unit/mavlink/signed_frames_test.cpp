// SPDX-License-Identifier: BSD-3-Clause
// MAVLink 2 signing: frames derived from the specification independently
// of perch (derive_signed_frames.py: hashlib SHA-256, bitwise CRC; the same
// bytes come out of node-mavlink, see interop/node_mavlink_signed.cjs), the
// encoder writing them byte for byte, the parser verifying them, and every
// refusal: tampered bytes, a forged payload with a fixed checksum, a wrong
// key, replays, old timestamps, unsigned frames, a full stream table.
#include <gtest/gtest.h>

#include <string>

#include "signed_reference_frames.hpp"
#include "support.hpp"

namespace perch::mav {
namespace {

using test::Bytes;
using test::kForgedHeartbeat;
using test::kKey;
using test::kSignedCommandLong;
using test::kSignedHeartbeat;
using test::kSignedLandingTarget;
using test::kT0;

template <size_t N>
Bytes bytes(const uint8_t (&a)[N]) {
  return Bytes(a, a + N);
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts)
    out.insert(out.end(), p.begin(), p.end());
  return out;
}

SigningConfig config(uint8_t link_id = 0) {
  SigningConfig c;
  std::memcpy(c.key.bytes, kKey, sizeof kKey);
  c.link_id = link_id;
  return c;
}

template <class M>
Bytes signed_frame(const M& msg, Encoder& encoder) {
  Bytes out(kMaxFrameLength);
  out.resize(encoder.encode(msg, out.data(), out.size()));
  return out;
}

Heartbeat reference_heartbeat() {
  Heartbeat hb;
  hb.type = 2;
  hb.autopilot = 3;
  hb.base_mode = 0x51;
  hb.custom_mode = 4;
  hb.system_status = 4;
  return hb;
}

Bytes unsigned_heartbeat() {
  Encoder encoder(1, 1);
  return test::frame_of(reference_heartbeat(), encoder);
}

TEST(MavlinkSigning, KeyIsSha256OfThePassphraseAsMavproxyDerivesIt) {
  const std::string passphrase = "perch signing test";
  uint8_t key[kSha256DigestLength];
  sha256(reinterpret_cast<const uint8_t*>(passphrase.data()), passphrase.size(), key);
  EXPECT_EQ(Bytes(key, key + 32), Bytes(kKey, kKey + 32));
}

TEST(MavlinkSigning, TimestampOfUnixTime) {
  EXPECT_EQ(signing_timestamp_from_unix_us(1420070400ULL * 1000000), 0U);
  EXPECT_EQ(signing_timestamp_from_unix_us(0), 0U);
  EXPECT_EQ(signing_timestamp_from_unix_us(1797703200ULL * 1000000), kT0);  // 2026-12-19 18:00
  EXPECT_EQ(signing_timestamp_from_unix_us(1797703200ULL * 1000000 + 25), kT0 + 2);
}

TEST(MavlinkSigning, EncoderWritesTheSpecificationsBytes) {
  Signing link0(config(0), kT0);
  Encoder hb_encoder(1, 1);
  hb_encoder.set_signing(&link0);
  EXPECT_EQ(signed_frame(reference_heartbeat(), hb_encoder), bytes(kSignedHeartbeat));
  EXPECT_EQ(link0.timestamp(), kT0 + 1);  // advanced by one per frame

  Signing link2(config(2), kT0);
  link2.observe_timestamp(kT0 + 100);  // wall time moved on
  Encoder lt_encoder(1, 191);
  lt_encoder.set_signing(&link2);
  lt_encoder.set_sequence(42);
  LandingTarget lt;
  lt.time_usec = 1000000;
  lt.angle_x = 0.25F;
  lt.angle_y = -0.5F;
  lt.distance = 2.0F;
  lt.frame = 12;
  lt.x = 0.5F;
  lt.y = -0.25F;
  lt.z = 2.0F;
  lt.q = {1.0F, 0.0F, 0.0F, 0.0F};
  lt.type = 2;
  lt.position_valid = 1;
  EXPECT_EQ(signed_frame(lt, lt_encoder), bytes(kSignedLandingTarget));

  Signing link1(config(1), kT0 + 200);
  Encoder cmd_encoder(255, 190);
  cmd_encoder.set_signing(&link1);
  cmd_encoder.set_sequence(5);
  CommandLong cmd;
  cmd.target_system = 1;
  cmd.target_component = 1;
  cmd.command = 400;
  cmd.param1 = 1.0F;
  EXPECT_EQ(signed_frame(cmd, cmd_encoder), bytes(kSignedCommandLong));
}

TEST(MavlinkSigning, ParserVerifiesTheSpecificationsFrames) {
  Signing rx(config(), kT0);
  Parser parser;
  parser.set_signing(&rx);
  const auto got = test::parse_all(
      parser,
      cat({bytes(kSignedHeartbeat), bytes(kSignedLandingTarget), bytes(kSignedCommandLong)}));
  ASSERT_EQ(got.size(), 3U);
  const uint8_t links[] = {0, 2, 1};
  const uint64_t times[] = {kT0, kT0 + 100, kT0 + 200};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(got[i].frame.is_signed) << i;
    EXPECT_TRUE(got[i].frame.authenticated) << i;
    EXPECT_EQ(got[i].frame.link_id, links[i]) << i;
    EXPECT_EQ(got[i].frame.signature_timestamp, times[i]) << i;
  }
  EXPECT_EQ(decode<Heartbeat>(got[0].frame)->custom_mode, 4U);
  EXPECT_EQ(decode<LandingTarget>(got[1].frame)->z, 2.0F);
  EXPECT_EQ(decode<CommandLong>(got[2].frame)->command, 400);
  EXPECT_EQ(parser.stats().signed_frames, 3U);
  EXPECT_EQ(parser.stats().rejected(), 0U);
  EXPECT_EQ(parser.stats().bytes_discarded, 0U);
  EXPECT_EQ(rx.stream_count(), 3U);
  EXPECT_EQ(rx.timestamp(), kT0 + 200);  // brought up to the newest accepted
}

TEST(MavlinkSigning, EveryTamperedBitIsRefused) {
  const Bytes good = bytes(kSignedHeartbeat);
  for (size_t i = 0; i < good.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      Bytes bad = good;
      bad[i] ^= static_cast<uint8_t>(1U << bit);
      Signing rx(config(), kT0);
      Parser parser;
      parser.set_signing(&rx);
      ASSERT_TRUE(test::parse_all(parser, bad).empty()) << "byte " << i << " bit " << bit;
      EXPECT_EQ(rx.stream_count(), 0U);
      // In the signature block the checksum still matches: the signature
      // check is what refuses it.
      if (i >= good.size() - kSignatureLength) {
        EXPECT_EQ(parser.stats().bad_signatures, 1U) << i;
        EXPECT_EQ(parser.stats().bytes_discarded, good.size()) << i;
      }
    }
  }
}

TEST(MavlinkSigning, ForgedPayloadWithAMatchingChecksumIsRefused) {
  Signing rx(config(), kT0);
  Parser parser;
  parser.set_signing(&rx);
  EXPECT_TRUE(test::parse_all(parser, bytes(kForgedHeartbeat)).empty());
  EXPECT_EQ(parser.stats().crc_errors, 0U);
  EXPECT_EQ(parser.stats().bad_signatures, 1U);
  // Without verification the forgery passes: the checksum is no defence.
  Parser open;
  EXPECT_EQ(test::parse_all(open, bytes(kForgedHeartbeat)).size(), 1U);
}

TEST(MavlinkSigning, WrongKeyIsRefused) {
  SigningConfig other = config();
  other.key.bytes[31] ^= 0x80;
  Signing rx(other, kT0);
  Parser parser;
  parser.set_signing(&rx);
  EXPECT_TRUE(test::parse_all(parser, bytes(kSignedCommandLong)).empty());
  EXPECT_EQ(parser.stats().bad_signatures, 1U);
}

TEST(MavlinkSigning, ReplayedTimestampIsRefusedPerStream) {
  Signing rx(config(), kT0);
  Parser parser;
  parser.set_signing(&rx);
  const Bytes hb = bytes(kSignedHeartbeat);
  // The same frame again, then a later one of the same stream, then an
  // older timestamp of the same stream.
  Signing tx(config(0), kT0 + 50);
  Encoder encoder(1, 1);
  encoder.set_signing(&tx);
  const Bytes later = signed_frame(reference_heartbeat(), encoder);
  const auto got = test::parse_all(parser, cat({hb, hb, later, hb}));
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[1].frame.signature_timestamp, kT0 + 50);
  EXPECT_EQ(parser.stats().replayed_timestamps, 2U);
  EXPECT_EQ(parser.stats().bytes_discarded, 2 * hb.size());
  // Another stream (link 2) with an older timestamp is a new stream: fine.
  EXPECT_EQ(test::parse_all(parser, bytes(kSignedLandingTarget)).size(), 1U);
}

TEST(MavlinkSigning, NewStreamMoreThanOneMinuteBehindIsRefused) {
  {
    Signing rx(config(), kT0 + kSigningNewStreamWindow);  // exactly one minute
    Parser parser;
    parser.set_signing(&rx);
    EXPECT_EQ(test::parse_all(parser, bytes(kSignedHeartbeat)).size(), 1U);
  }
  Signing rx(config(), kT0 + kSigningNewStreamWindow + 1);
  Parser parser;
  parser.set_signing(&rx);
  EXPECT_TRUE(test::parse_all(parser, bytes(kSignedHeartbeat)).empty());
  EXPECT_EQ(parser.stats().old_timestamps, 1U);
  EXPECT_EQ(rx.stream_count(), 0U);
  // A receiver without a wall clock (local timestamp 0) accepts it and
  // takes its time.
  Signing fc(config(), 0);
  Parser fc_parser;
  fc_parser.set_signing(&fc);
  EXPECT_EQ(test::parse_all(fc_parser, bytes(kSignedHeartbeat)).size(), 1U);
  EXPECT_EQ(fc.timestamp(), kT0);
}

TEST(MavlinkSigning, UnsignedPolicyRefusesOrAcceptsListedMessages) {
  LandingTarget lt;
  lt.z = 1.0F;
  Encoder encoder(1, 191);
  const Bytes unsigned_lt = test::frame_of(lt, encoder);
  {
    Signing rx(config(), kT0);
    Parser parser;
    parser.set_signing(&rx);
    EXPECT_TRUE(test::parse_all(parser, cat({unsigned_heartbeat(), unsigned_lt})).empty());
    EXPECT_EQ(parser.stats().unsigned_refused, 2U);
    EXPECT_EQ(parser.stats().bytes_discarded, unsigned_heartbeat().size() + unsigned_lt.size());
  }
  SigningConfig c = config();
  ASSERT_TRUE(c.accept_unsigned(Heartbeat::kId));
  EXPECT_EQ(c.unsigned_policy, UnsignedPolicy::kAcceptListed);
  Signing rx(c, kT0);
  Parser parser;
  parser.set_signing(&rx);
  const auto got =
      test::parse_all(parser, cat({unsigned_heartbeat(), unsigned_lt, bytes(kForgedHeartbeat)}));
  // The unsigned heartbeat and, as in the references, the heartbeat whose
  // signature fails: both delivered unauthenticated.
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].frame.msgid, Heartbeat::kId);
  EXPECT_FALSE(got[0].frame.authenticated);
  EXPECT_FALSE(got[1].frame.authenticated);
  EXPECT_TRUE(got[1].frame.is_signed);
  EXPECT_EQ(parser.stats().unsigned_accepted, 2U);
  EXPECT_EQ(parser.stats().unsigned_refused, 1U);
}

TEST(MavlinkSigning, UnsignedListHasAFixedCapacity) {
  SigningConfig c;
  for (uint32_t id = 0; id < SigningConfig::kMaxUnsignedIds; ++id)
    EXPECT_TRUE(c.accept_unsigned(id));
  EXPECT_TRUE(c.accept_unsigned(3));  // already there
  EXPECT_FALSE(c.accept_unsigned(1000));
}

TEST(MavlinkSigning, WithoutSigningSignedFramesAreDeliveredUnverified) {
  Parser parser;
  const auto got = test::parse_all(parser, bytes(kSignedHeartbeat));
  ASSERT_EQ(got.size(), 1U);
  EXPECT_TRUE(got[0].frame.is_signed);
  EXPECT_FALSE(got[0].frame.authenticated);
  EXPECT_EQ(got[0].frame.signature_timestamp, kT0);
}

TEST(MavlinkSigning, StreamTableIsBoundedAndKeepsItsStreams) {
  Signing tx(config(0), kT0);
  Signing rx(config(), kT0);
  Parser parser;
  parser.set_signing(&rx);
  Bytes stream;
  for (size_t i = 0; i <= Signing::kMaxStreams; ++i) {
    Encoder encoder(static_cast<uint8_t>(10 + i), 1);
    encoder.set_signing(&tx);
    const Bytes f = signed_frame(reference_heartbeat(), encoder);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  EXPECT_EQ(test::parse_all(parser, stream).size(), Signing::kMaxStreams);
  EXPECT_EQ(parser.stats().signing_streams_full, 1U);
  EXPECT_EQ(rx.stream_count(), Signing::kMaxStreams);
}

TEST(MavlinkSigning, SentTimestampsNeverRepeatAndFollowReceivedOnes) {
  Signing s(config(), kT0);
  Encoder encoder(1, 1);
  encoder.set_signing(&s);
  Parser self;  // reads our own frames back, unverified
  uint64_t last = 0;
  for (int i = 0; i < 500; ++i) {
    if (i == 100) s.observe_timestamp(kT0 - 1000);  // a clock going back: ignored
    if (i == 200) s.observe_timestamp(kT0 + 100000);
    const auto got = test::parse_all(self, signed_frame(reference_heartbeat(), encoder));
    ASSERT_EQ(got.size(), 1U);
    const uint64_t t = got[0].frame.signature_timestamp;
    if (i > 0) {
      EXPECT_GT(t, last) << i;
    }
    if (i == 200) {
      EXPECT_EQ(t, kT0 + 100000);
    }
    last = t;
  }
  // A peer's newer accepted timestamp moves ours on.
  Signing peer(config(3), kT0 + 900000);
  Encoder peer_encoder(2, 1);
  peer_encoder.set_signing(&peer);
  Parser parser;
  parser.set_signing(&s);
  ASSERT_EQ(test::parse_all(parser, signed_frame(reference_heartbeat(), peer_encoder)).size(), 1U);
  EXPECT_EQ(s.timestamp(), kT0 + 900000);
}

TEST(MavlinkSigning, EveryMessageRoundTripsSignedAndVerified) {
  std::mt19937 rng(16);
  Signing tx(config(4), kT0);
  Signing rx(config(), kT0);
  Encoder encoder(7, 42);
  encoder.set_signing(&tx);
  Parser parser;
  parser.set_signing(&rx);
  size_t sent = 0;
  for_each_message_type([&](auto tag) {
    using M = decltype(tag);
    for (int trial = 0; trial < 20; ++trial) {
      const M msg = test::random_message<M>(rng);
      const auto got = test::parse_all(parser, signed_frame(msg, encoder));
      ASSERT_EQ(got.size(), 1U) << M::kName;
      EXPECT_TRUE(got[0].frame.authenticated);
      EXPECT_EQ(test::packed(*decode<M>(got[0].frame)), test::packed(msg)) << M::kName;
      ++sent;
    }
  });
  EXPECT_EQ(parser.stats().frames_v2, sent);
  EXPECT_EQ(parser.stats().rejected(), 0U);
}

TEST(MavlinkSigning, TooSmallBufferWritesNothingAndKeepsTheTimestamp) {
  Signing s(config(), kT0);
  Encoder encoder(1, 1);
  encoder.set_signing(&s);
  uint8_t buf[kMaxFrameLength];
  EXPECT_EQ(encoder.encode(reference_heartbeat(), buf, sizeof kSignedHeartbeat - 1), 0U);
  EXPECT_EQ(s.timestamp(), kT0);
  EXPECT_EQ(encoder.sequence(), 0);
  EXPECT_EQ(encoder.encode(reference_heartbeat(), buf, sizeof kSignedHeartbeat),
            sizeof kSignedHeartbeat);
}

TEST(MavlinkSigning, VerifyOnlyConfigurationSendsUnsigned) {
  SigningConfig c = config();
  c.sign_outgoing = false;
  Signing s(c, kT0);
  Encoder encoder(1, 1);
  encoder.set_signing(&s);
  EXPECT_EQ(signed_frame(reference_heartbeat(), encoder), unsigned_heartbeat());
}

}  // namespace
}  // namespace perch::mav
