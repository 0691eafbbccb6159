// SPDX-License-Identifier: BSD-3-Clause
// The companion Endpoint's signing option: two real endpoints (the real
// parser, encoder and SHA-256), bytes between them, no mock.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "perch/companion/endpoint.hpp"

namespace perch::companion {
namespace {

mav::SigningKey key_of(uint8_t seed) {
  mav::SigningKey k;
  for (std::size_t i = 0; i < mav::kSigningKeyLength; ++i)
    k.bytes[i] = static_cast<uint8_t>(seed + 7 * i);
  return k;
}

// 2026-12-19 in signing units, as the wall clock would give it.
constexpr uint64_t kNow = mav::signing_timestamp_from_unix_us(1797638400ULL * 1000000ULL);

EndpointSigning signing_with(uint8_t seed, uint64_t start = kNow) {
  EndpointSigning s;
  s.config.key = key_of(seed);
  s.start_timestamp = start;
  return s;
}

mav::Heartbeat heartbeat() {
  mav::Heartbeat hb;
  hb.type = 2;
  hb.autopilot = 3;
  return hb;
}

mav::LandingTarget landing_target() {
  mav::LandingTarget lt;
  lt.time_usec = 123456789;
  lt.x = 0.25F;
  lt.y = -0.5F;
  lt.z = 3.0F;
  lt.position_valid = 1;
  return lt;
}

struct Received {
  std::vector<uint32_t> msgids;
  std::vector<bool> authenticated;
};

Received deliver(Endpoint& to, const std::vector<uint8_t>& bytes) {
  Received r;
  to.on_bytes(bytes.data(), bytes.size(), [&](const mav::Frame& f) {
    r.msgids.push_back(f.msgid);
    r.authenticated.push_back(f.authenticated);
  });
  return r;
}

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(what) != std::string::npos; });
}

TEST(EndpointSigning, SameKeyBothWaysEveryFrameSignedAndAuthenticated) {
  Endpoint fc(1, 1, signing_with(3));
  Endpoint companion(1, 191, signing_with(3));
  EXPECT_TRUE(companion.signing_enabled());
  companion.send(heartbeat());
  companion.send(landing_target());
  const std::vector<uint8_t> out = companion.take_output();
  // Both frames carry the signed flag and 13 more bytes than unsigned ones.
  Endpoint plain(1, 191);
  plain.send(heartbeat());
  plain.send(landing_target());
  EXPECT_EQ(out.size(), plain.take_output().size() + 2 * mav::kSignatureLength);
  EXPECT_EQ(out[2] & mav::kIncompatSigned, mav::kIncompatSigned);

  const Received r = deliver(fc, out);
  ASSERT_EQ(r.msgids.size(), 2u);
  EXPECT_EQ(r.msgids[1], mav::LandingTarget::kId);
  EXPECT_TRUE(r.authenticated[0] && r.authenticated[1]);
  const SigningHealth h = fc.signing_health();
  EXPECT_EQ(h.authenticated, 2);
  EXPECT_EQ(h.refused(), 0);
  EXPECT_TRUE(fc.take_signing_reports().empty());

  fc.send(heartbeat());  // and back
  EXPECT_EQ(deliver(companion, fc.take_output()).msgids.size(), 1u);
  EXPECT_EQ(companion.counters().frames_authenticated, 1);
}

TEST(EndpointSigning, AnotherKeyIsRefusedCountedAndReportedOnce) {
  Endpoint fc(1, 1, signing_with(3));
  Endpoint companion(1, 191, signing_with(4));
  for (int i = 0; i < 5; ++i)
    fc.send(heartbeat());
  const Received r = deliver(companion, fc.take_output());
  EXPECT_TRUE(r.msgids.empty());  // no handler saw any of them
  EXPECT_EQ(companion.counters().frames_in, 0);
  const SigningHealth h = companion.signing_health();
  EXPECT_EQ(h.bad_signatures, 5);
  EXPECT_EQ(h.refused(), 5);
  const auto reports = companion.take_signing_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_TRUE(mentions(reports, "refused 5 frames with a bad signature")) << reports[0];
  EXPECT_TRUE(mentions(reports, "another key")) << reports[0];
  fc.send(heartbeat());
  deliver(companion, fc.take_output());
  EXPECT_TRUE(companion.take_signing_reports().empty());  // once per reason
  EXPECT_EQ(companion.signing_health().bad_signatures, 6);
  EXPECT_NE(signing_status(companion.signing_health()).find("bad signature 6"), std::string::npos);
}

TEST(EndpointSigning, UnsignedFramesAreRefusedByDefault) {
  Endpoint fc(1, 1);  // an FC without a key
  Endpoint companion(1, 191, signing_with(3));
  fc.send(heartbeat());
  fc.send(landing_target());
  EXPECT_TRUE(deliver(companion, fc.take_output()).msgids.empty());
  EXPECT_EQ(companion.signing_health().unsigned_refused, 2);
  EXPECT_TRUE(mentions(companion.take_signing_reports(), "refused 2 unsigned frames"));
}

TEST(EndpointSigning, TheAcceptListLetsOnlyItsMessagesThroughUnauthenticated) {
  Endpoint fc(1, 1);
  EndpointSigning s = signing_with(3);
  ASSERT_TRUE(s.config.accept_unsigned(mav::Heartbeat::kId));
  Endpoint companion(1, 191, s);
  fc.send(heartbeat());
  fc.send(landing_target());
  fc.send(heartbeat());
  const Received r = deliver(companion, fc.take_output());
  ASSERT_EQ(r.msgids.size(), 2u);
  EXPECT_EQ(r.msgids[0], mav::Heartbeat::kId);
  EXPECT_EQ(r.msgids[1], mav::Heartbeat::kId);
  EXPECT_FALSE(r.authenticated[0]);
  const SigningHealth h = companion.signing_health();
  EXPECT_EQ(h.unsigned_accepted, 2);
  EXPECT_EQ(h.unsigned_refused, 1);  // the LANDING_TARGET
  EXPECT_EQ(h.authenticated, 0);
}

TEST(EndpointSigning, AReplayedFrameIsRefused) {
  Endpoint fc(1, 1, signing_with(3));
  Endpoint companion(1, 191, signing_with(3));
  fc.send(heartbeat());
  const std::vector<uint8_t> frame = fc.take_output();
  EXPECT_EQ(deliver(companion, frame).msgids.size(), 1u);
  EXPECT_TRUE(deliver(companion, frame).msgids.empty());
  EXPECT_EQ(companion.signing_health().replayed, 1);
  EXPECT_TRUE(mentions(companion.take_signing_reports(), "replayed"));
}

TEST(EndpointSigning, ANewStreamOverAMinuteBehindIsRefusedAsOld) {
  // The FC's clock two minutes behind the companion's.
  Endpoint fc(1, 1, signing_with(3, kNow - 12'000'000));
  Endpoint companion(1, 191, signing_with(3));
  fc.send(heartbeat());
  EXPECT_TRUE(deliver(companion, fc.take_output()).msgids.empty());
  EXPECT_EQ(companion.signing_health().old_timestamps, 1);
  // The companion's frames are ahead for the FC: accepted, and its clock
  // moves forward, so its next frame is accepted.
  companion.send(heartbeat());
  EXPECT_EQ(deliver(fc, companion.take_output()).msgids.size(), 1u);
  fc.send(heartbeat());
  EXPECT_EQ(deliver(companion, fc.take_output()).msgids.size(), 1u);
}

TEST(EndpointSigning, TheMissionAdaptersEncoderSignsTooAndAMovedEndpointKeepsSigning) {
  Endpoint companion(1, 191, signing_with(3));
  Endpoint fc(1, 1, signing_with(3));
  uint8_t buf[mav::kMaxFrameLength];
  const std::size_t n = companion.encoder().encode(heartbeat(), buf, sizeof buf);
  companion.append_encoded(std::vector<uint8_t>(buf, buf + n));
  Endpoint moved(std::move(companion));
  moved.send(landing_target());
  const Received r = deliver(fc, moved.take_output());
  ASSERT_EQ(r.msgids.size(), 2u);
  EXPECT_TRUE(r.authenticated[0] && r.authenticated[1]);
}

TEST(EndpointSigning, WithoutSigningNothingChanges) {
  Endpoint a(1, 191);
  EXPECT_FALSE(a.signing_enabled());
  EXPECT_FALSE(a.signing_health().enabled);
  EXPECT_EQ(signing_status(a.signing_health()), "");
  Endpoint fc(1, 1, signing_with(3));
  fc.send(heartbeat());
  // Signed frames reach an unsigned endpoint, flagged signed, not authenticated.
  bool is_signed = false, authenticated = true;
  const auto bytes = fc.take_output();
  a.on_bytes(bytes.data(), bytes.size(), [&](const mav::Frame& f) {
    is_signed = f.is_signed;
    authenticated = f.authenticated;
  });
  EXPECT_TRUE(is_signed);
  EXPECT_FALSE(authenticated);
}

}  // namespace
}  // namespace perch::companion
