// SPDX-License-Identifier: BSD-3-Clause
// Parser robustness: garbage, corruption, v1, signatures, unknown ids,
// payloads of every length, and the counters of every outcome.
#include <gtest/gtest.h>

#include <numeric>

#include "support.hpp"

namespace perch::mav {
namespace {

using test::Bytes;

// A v2 frame built field by field, for frames the encoder never writes
// (signed, odd flags, wrong lengths, unknown ids).
Bytes raw_v2(uint32_t msgid, uint8_t crc_extra, const Bytes& payload, uint8_t incompat = 0,
             bool with_signature = false, uint8_t length_override = 0, bool use_override = false) {
  Bytes f = {kStxV2,
             static_cast<uint8_t>(use_override ? length_override : payload.size()),
             incompat,
             0,
             9,
             1,
             1,
             static_cast<uint8_t>(msgid),
             static_cast<uint8_t>(msgid >> 8),
             static_cast<uint8_t>(msgid >> 16)};
  f.insert(f.end(), payload.begin(), payload.end());
  uint16_t crc = crc_accumulate(f.data() + 1, f.size() - 1, kCrcInit);
  crc = crc_accumulate(crc_extra, crc);
  f.push_back(static_cast<uint8_t>(crc));
  f.push_back(static_cast<uint8_t>(crc >> 8));
  if (with_signature) {
    for (uint8_t i = 0; i < kSignatureLength; ++i)
      f.push_back(static_cast<uint8_t>(0xA0 + i));
  }
  return f;
}

Bytes raw_v1(uint8_t msgid, uint8_t crc_extra, const Bytes& payload) {
  Bytes f = {kStxV1, static_cast<uint8_t>(payload.size()), 3, 255, 190, msgid};
  f.insert(f.end(), payload.begin(), payload.end());
  uint16_t crc = crc_accumulate(f.data() + 1, f.size() - 1, kCrcInit);
  crc = crc_accumulate(crc_extra, crc);
  f.push_back(static_cast<uint8_t>(crc));
  f.push_back(static_cast<uint8_t>(crc >> 8));
  return f;
}

Bytes heartbeat_frame(uint8_t custom_mode) {
  Heartbeat hb;
  hb.custom_mode = custom_mode;
  hb.type = 2;
  Encoder encoder(1, 1);
  return test::frame_of(hb, encoder);
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts)
    out.insert(out.end(), p.begin(), p.end());
  return out;
}

TEST(MavlinkParser, RandomGarbageMixedWithValidFramesLosesNoFrame) {
  std::mt19937 rng(20220);
  std::uniform_int_distribution<int> byte(0, 255);
  Encoder encoder(1, 191);
  Bytes stream;
  std::vector<Bytes> sent;  // payloads of the valid frames, in order
  std::vector<uint32_t> ids;
  size_t valid_bytes = 0;
  int k = 0;
  for (int i = 0; i < 2000; ++i) {
    // Garbage: random bytes, often with STX bytes, sometimes a valid
    // frame's first bytes (a cut-off frame) or a frame with one bit flipped.
    const int kind = byte(rng) % 4;
    if (kind == 0 || kind == 1) {
      const int n = byte(rng) % 40;
      for (int j = 0; j < n; ++j) {
        const int r = byte(rng);
        stream.push_back(r < 20 ? kStxV2 : r < 30 ? kStxV1 : static_cast<uint8_t>(byte(rng)));
      }
    } else {
      Bytes bad = heartbeat_frame(static_cast<uint8_t>(i));
      if (kind == 2) {
        bad.resize(1 + static_cast<size_t>(byte(rng)) % (bad.size() - 1));
      } else {
        bad[static_cast<size_t>(byte(rng)) % bad.size()] ^= static_cast<uint8_t>(1 << (i % 8));
      }
      stream.insert(stream.end(), bad.begin(), bad.end());
    }
    // A valid frame of a message chosen in turn.
    int which = 0;
    for_each_message_type([&](auto tag) {
      using M = decltype(tag);
      if (which++ != k % static_cast<int>(kMessageTable.count)) return;
      const M msg = test::random_message<M>(rng);
      const Bytes f = test::frame_of(msg, encoder);
      stream.insert(stream.end(), f.begin(), f.end());
      sent.push_back(test::packed(msg));
      ids.push_back(M::kId);
      valid_bytes += f.size();
    });
    ++k;
  }
  Parser parser;
  const auto got = test::parse_all(parser, stream);
  // Every valid frame comes out, in order; with this seed no false frame
  // (each false candidate passes the checksum with probability 2^-16).
  ASSERT_EQ(got.size(), sent.size());
  for (size_t i = 0; i < sent.size(); ++i) {
    ASSERT_EQ(got[i].frame.msgid, ids[i]) << "frame " << i;
    ASSERT_EQ(got[i].payload, sent[i]) << "frame " << i;
  }
  const ParserStats s = parser.stats();
  EXPECT_EQ(s.frames_v2, sent.size());
  EXPECT_GT(s.crc_errors, 100U);
  EXPECT_GT(s.unknown_ids, 0U);
  // Every byte is accounted for: in a good frame or discarded.
  EXPECT_EQ(s.bytes_in, stream.size());
  EXPECT_EQ(s.bytes_in, valid_bytes + s.bytes_discarded);

  // Byte at a time (push + poll) gives exactly what feed() gives.
  Parser single;
  size_t n = 0;
  for (uint8_t b : stream) {
    for (const Frame* f = single.push(b); f != nullptr; f = single.poll()) {
      ASSERT_LT(n, got.size());
      EXPECT_EQ(f->msgid, got[n].frame.msgid);
      EXPECT_EQ(Bytes(f->payload, f->payload + f->info->max_length), got[n].payload);
      ++n;
    }
  }
  EXPECT_EQ(n, got.size());
  const ParserStats t = single.stats();
  EXPECT_EQ(t.crc_errors, s.crc_errors);
  EXPECT_EQ(t.unknown_ids, s.unknown_ids);
  EXPECT_EQ(t.long_payloads, s.long_payloads);
  EXPECT_EQ(t.rescan_rejects, s.rescan_rejects);
  EXPECT_EQ(t.bytes_discarded, s.bytes_discarded);
}

TEST(MavlinkParser, FalseStartSwallowingSeveralFramesRecoversAllOfThem) {
  // A header that claims a 60-byte LANDING_TARGET, followed by three
  // complete heartbeats: the checksum fails once 72 bytes are in, and the
  // rescan must deliver all three.
  const Bytes false_start = {kStxV2, 60, 0, 0, 0, 1, 1, LandingTarget::kId, 0, 0};
  const Bytes stream =
      cat({false_start, heartbeat_frame(1), heartbeat_frame(2), heartbeat_frame(3)});
  Parser parser;
  const auto got = test::parse_all(parser, stream);
  ASSERT_EQ(got.size(), 3U);
  for (uint32_t i = 0; i < 3; ++i)
    EXPECT_EQ(decode<Heartbeat>(got[i].frame)->custom_mode, i + 1);
  EXPECT_EQ(parser.stats().crc_errors, 1U);
  EXPECT_EQ(parser.stats().bytes_discarded, false_start.size());
}

TEST(MavlinkParser, PushReturnsFrameOnItsLastByte) {
  const Bytes f = heartbeat_frame(9);
  Parser parser;
  for (size_t i = 0; i + 1 < f.size(); ++i)
    EXPECT_EQ(parser.push(f[i]), nullptr);
  const Frame* frame = parser.push(f.back());
  ASSERT_NE(frame, nullptr);
  EXPECT_EQ(frame->msgid, Heartbeat::kId);
  EXPECT_EQ(parser.poll(), nullptr);
}

TEST(MavlinkParser, V1FramesOfEveryLengthAreParsed) {
  // Every payload length 0..255 of a v1 HEARTBEAT: the known bytes sent
  // are read, the rest zero-filled, bytes past the nine known ignored.
  Heartbeat hb;
  hb.custom_mode = 77;
  hb.type = 2;
  hb.system_status = 4;
  const Bytes full = test::packed(hb);
  Bytes stream;
  for (size_t n = 0; n <= 255; ++n) {
    Bytes payload(n);
    for (size_t i = 0; i < n; ++i)
      payload[i] = i < full.size() ? full[i] : static_cast<uint8_t>(0xA5 ^ i);
    const Bytes f = raw_v1(Heartbeat::kId, Heartbeat::kCrcExtra, payload);
    stream.insert(stream.end(), f.begin(), f.end());
  }
  Parser parser;
  const auto got = test::parse_all(parser, stream);
  ASSERT_EQ(got.size(), 256U);
  for (size_t n = 0; n <= 255; ++n) {
    Bytes want(full.size(), 0);
    for (size_t i = 0; i < n && i < full.size(); ++i)
      want[i] = full[i];
    EXPECT_EQ(got[n].frame.payload_length, n);
    EXPECT_EQ(got[n].payload, want) << "length " << n;
    EXPECT_EQ(got[n].frame.version, 1);
  }
  EXPECT_EQ(parser.stats().frames_v1, 256U);
  EXPECT_EQ(parser.stats().long_payloads, 255U - 9U);
  EXPECT_EQ(parser.stats().bytes_discarded, 0U);
}

TEST(MavlinkParser, V2PayloadLongerThanTheMaximumKeepsKnownFields) {
  // A HEARTBEAT from a newer dialect with 246 bytes of unknown extensions
  // (the longest payload there is), then a normal frame.
  Heartbeat hb;
  hb.custom_mode = 0xA1B2C3D4;
  Bytes payload = test::packed(hb);
  while (payload.size() < 255)
    payload.push_back(static_cast<uint8_t>(payload.size()));
  const Bytes longest = raw_v2(Heartbeat::kId, Heartbeat::kCrcExtra, payload);
  Parser parser;
  const auto got = test::parse_all(parser, cat({longest, heartbeat_frame(3)}));
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].frame.payload_length, 255);
  EXPECT_EQ(got[0].payload, test::packed(hb));
  EXPECT_EQ(decode<Heartbeat>(got[1].frame)->custom_mode, 3U);
  EXPECT_EQ(parser.stats().long_payloads, 1U);
  EXPECT_EQ(parser.stats().bytes_discarded, 0U);
}

TEST(MavlinkParser, SignedFrameAcceptedSignatureSkippedAndFlagged) {
  Timesync ts;
  ts.tc1 = -5;
  ts.ts1 = 99;
  const Bytes signed_frame = raw_v2(Timesync::kId, Timesync::kCrcExtra, test::packed(ts),
                                    kIncompatSigned, /*with_signature=*/true);
  Parser parser;
  const auto got = test::parse_all(parser, cat({signed_frame, heartbeat_frame(4)}));
  ASSERT_EQ(got.size(), 2U);
  EXPECT_TRUE(got[0].frame.is_signed);
  EXPECT_EQ(decode<Timesync>(got[0].frame)->tc1, -5);
  EXPECT_FALSE(got[1].frame.is_signed);
  EXPECT_EQ(parser.stats().signed_frames, 1U);
  EXPECT_EQ(parser.stats().bytes_discarded, 0U);
}

TEST(MavlinkParser, UnknownIdSkippedAndCountedOnce) {
  // An unknown message whose payload contains STX bytes: the false starts
  // inside it are not counted as further unknown frames.
  const Bytes unknown = raw_v2(12345, 0, {kStxV2, 1, 2, 3, kStxV1, 5, 6, 7, 8, 9, 10, 11, 12, 13});
  Parser parser;
  const auto got = test::parse_all(parser, cat({unknown, heartbeat_frame(5)}));
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(decode<Heartbeat>(got[0].frame)->custom_mode, 5U);
  EXPECT_EQ(parser.stats().unknown_ids, 1U);
  EXPECT_EQ(parser.stats().bytes_discarded, unknown.size());
}

TEST(MavlinkParser, UnknownIncompatFlagsRejected) {
  Heartbeat hb;
  const Bytes flagged =
      raw_v2(Heartbeat::kId, Heartbeat::kCrcExtra, test::packed(hb), /*incompat=*/0x02);
  Parser parser;
  const auto got = test::parse_all(parser, cat({flagged, heartbeat_frame(6)}));
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(decode<Heartbeat>(got[0].frame)->custom_mode, 6U);
  EXPECT_EQ(parser.stats().bad_incompat_flags, 1U);
}

TEST(MavlinkParser, CorruptedFrameCountedAndNextFrameKept) {
  Bytes bad = heartbeat_frame(7);
  bad[12] ^= 0x10;
  Parser parser;
  const auto got = test::parse_all(parser, cat({bad, heartbeat_frame(8)}));
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(decode<Heartbeat>(got[0].frame)->custom_mode, 8U);
  EXPECT_EQ(parser.stats().crc_errors, 1U);
}

TEST(MavlinkParser, TruncatedPayloadIsZeroFilledNotLeftOverFromThePreviousFrame) {
  std::mt19937 rng(3);
  LandingTarget full = test::random_message<LandingTarget>(rng);
  full.position_valid = 1;  // no truncation
  LandingTarget sparse;
  sparse.time_usec = 5;  // only the first byte is non-zero: 1-byte payload
  Encoder encoder(1, 1);
  Parser parser;
  const auto got = test::parse_all(
      parser, cat({test::frame_of(full, encoder), test::frame_of(sparse, encoder)}));
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[1].frame.payload_length, 1);
  EXPECT_EQ(test::packed(*decode<LandingTarget>(got[1].frame)), test::packed(sparse));
}

TEST(MavlinkParser, ResetDropsPartialFrame) {
  const Bytes f = heartbeat_frame(1);
  Parser parser;
  for (size_t i = 0; i < 5; ++i)
    parser.push(f[i]);
  parser.reset();
  EXPECT_EQ(parser.stats().bytes_discarded, 5U);
  EXPECT_EQ(test::parse_all(parser, f).size(), 1U);
}

}  // namespace
}  // namespace perch::mav
