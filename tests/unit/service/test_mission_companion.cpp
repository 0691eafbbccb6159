// SPDX-License-Identifier: BSD-3-Clause
// MissionCompanion flying a whole mission: real vision (renderer ->
// libapriltag -> multi-tag PnP), real MAVLink bytes both ways, a kinematic
// flight controller. Nothing of the companion is mocked.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "fc_world.hpp"
#include "perch/companion/mission_companion.hpp"
#include "perch/mission/durable_log.hpp"
#include "world_setup.hpp"

namespace perch::companion::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct OneLanding {
  PadLayout pad = beam_pad(1);
  // The pad lies off its approximate position and rotated: the search must
  // find it and the vehicle align with it.
  Eigen::Vector3d pad_ned_m{1.62, 0.18, 0.0};
  double pad_yaw_rad = 25.0 * kPi / 180.0;

  MissionCompanionConfig config() const {
    mission::MissionConfig m = ground_mission();
    m.locations.push_back(land_at("L1", {1.5F, 0.3F, 0.0F}, pad, 2.0F));
    return companion_config("uav1", m, {pad});
  }
  render::Scene scene() const {
    render::Scene s;
    s.pads.push_back({pad, placed(pad_ned_m, pad_yaw_rad), 0.02});
    return s;
  }
};

std::vector<nlohmann::json> records(const std::string& jsonl, const std::string& type) {
  std::vector<nlohmann::json> out;
  std::istringstream in(jsonl);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.at("type") == type) out.push_back(j);
  }
  return out;
}

TEST(MissionCompanion, FliesALandingMissionWithRealVision) {
  const OneLanding setup;
  std::ostringstream jsonl;
  auto c = MissionCompanion::create(setup.config(), jsonl, nullptr);
  ASSERT_TRUE(c.ok()) << c.error();
  MissionCompanion& mc = c.value();
  std::ostringstream frame_log;
  mc.set_frame_log(&frame_log);
  FcWorld world(setup.config().calib, setup.config().mount, setup.scene());

  // Until touchdown.
  while (mc.mission().state() != mission::State::kLanded && world.now_us() < 200'000'000)
    world.step(mc);
  ASSERT_EQ(mc.mission().state(), mission::State::kLanded);
  const auto& p = world.copter.pos_ned_m;
  const double miss_m =
      std::hypot(double{p[0]} - setup.pad_ned_m.x(), double{p[1]} - setup.pad_ned_m.y());
  std::cout << "touchdown " << miss_m * 100 << " cm from the pad, vision estimate ("
            << c.value().mission().pad_estimate()->pad_pos_ned_m[0] << ", "
            << c.value().mission().pad_estimate()->pad_pos_ned_m[1] << ") m\n";
  EXPECT_LT(miss_m, 0.08) << "touchdown " << p[0] << ", " << p[1];
  const double yaw_error =
      std::remainder(double{world.copter.yaw_rad} - setup.pad_yaw_rad, 2 * kPi);
  EXPECT_LT(std::abs(yaw_error), 6.0 * kPi / 180.0);

  // The pose went to NED with the vehicle's attitude and position.
  const auto& estimate = mc.mission().pad_estimate();
  ASSERT_TRUE(estimate.has_value());
  EXPECT_NEAR(estimate->pad_pos_ned_m[0], setup.pad_ned_m.x(), 0.03);
  EXPECT_NEAR(estimate->pad_pos_ned_m[1], setup.pad_ned_m.y(), 0.03);
  EXPECT_NEAR(std::remainder(double{estimate->pad_yaw_rad} - setup.pad_yaw_rad, 2 * kPi), 0.0,
              0.03);

  // LANDING_TARGET was streamed during the descent, stamped with the
  // capture time in the FC clock (TIMESYNC over a 20 ms round trip: the
  // offset is found to within half of it).
  ASSERT_GT(world.landing_targets.size(), 5U);
  for (const mav::LandingTarget& lt : world.landing_targets) {
    EXPECT_EQ(lt.position_valid, 1);
    EXPECT_GT(lt.z, 0.0F);  // below the vehicle
  }
  for (const int64_t age_us : world.landing_target_age_us)
    EXPECT_LE(std::llabs(age_us), 15'000);  // captured and sent in the same step
  const MissionCompanionHealth h = mc.health(world.now_us());
  EXPECT_EQ(h.landing_targets, static_cast<long>(world.landing_targets.size()));
  EXPECT_EQ(h.clock.source, ClockSource::kTimesync);
  EXPECT_NEAR(static_cast<double>(h.clock.offset_us), FcWorld::kFcOffsetUs, 15'000.0);
  EXPECT_EQ(h.poses_without_nav, 0);
  EXPECT_GT(h.poses, 10);
  // The link core and the mission write as one component, with one sequence.
  EXPECT_GT(world.companion_frames, 100);
  EXPECT_EQ(world.companion_sequence_gaps, 0);
  // One parser in the companion: every byte from the FC parsed once, every
  // frame decoded once and handed to the link core (frames_in), NavHistory
  // and the mission adapter.
  EXPECT_EQ(mc.endpoint().parser_stats().bytes_in, world.bytes_to_companion);
  EXPECT_EQ(mc.endpoint().counters().frames_in, world.frames_to_companion);
  EXPECT_EQ(h.link.frames_in, world.frames_to_companion);

  // Vision is idle on the pad: frames are counted, not processed.
  EXPECT_FALSE(mc.wants_frame(world.now_us()));
  const long processed = h.frames_processed;
  EXPECT_TRUE(mc.on_frame(world.render(), world.now_us(), world.now_us()).empty());
  EXPECT_EQ(mc.health(world.now_us()).frames_idle, h.frames_idle + 1);
  EXPECT_EQ(mc.health(world.now_us()).frames_processed, processed);

  // The frame log: one JSON line per processed frame; the solved ones carry
  // the pad in NED (the pose the mission got) and the ids that made it.
  std::istringstream lines(frame_log.str());
  std::string line;
  long logged = 0, solved = 0;
  nlohmann::json last_solved;
  while (std::getline(lines, line)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << line;
    ++logged;
    ASSERT_TRUE(j.contains("status") && j.contains("state") && j.contains("t_us")) << line;
    if (j.contains("pad_ned_m")) {
      ++solved;
      EXPECT_EQ(j.at("status"), "ok") << line;
      EXPECT_FALSE(j.at("tags").empty()) << line;
      last_solved = j;
    }
  }
  EXPECT_EQ(logged, processed);
  EXPECT_EQ(solved, h.poses);
  ASSERT_FALSE(last_solved.is_null());
  EXPECT_NEAR(last_solved.at("pad_ned_m")[0].get<double>(), setup.pad_ned_m.x(), 0.03);
  EXPECT_NEAR(last_solved.at("pad_ned_m")[1].get<double>(), setup.pad_ned_m.y(), 0.03);
  mc.set_frame_log(nullptr);

  ASSERT_TRUE(world.run(mc, 120.0));
  EXPECT_EQ(mc.mission().state(), mission::State::kDone);
  const std::vector<std::string> events = mc.take_events();
  EXPECT_NE(std::find(events.begin(), events.end(), "uav1 landed L1"), events.end());
  EXPECT_NE(std::find(events.begin(), events.end(), "uav1 left L1"), events.end());
  EXPECT_EQ(events.back(), "uav1 done");
  EXPECT_TRUE(mc.take_events().empty());

  // Every transition reached the FC as STATUSTEXT and the log.
  EXPECT_NE(std::find_if(world.status_texts.begin(), world.status_texts.end(),
                         [](const std::string& s) { return s.rfind("LANDED L1", 0) == 0; }),
            world.status_texts.end());
  const mission::MissionSummary s = mc.finish(world.now_us());
  ASSERT_EQ(s.locations.size(), 1U);
  EXPECT_EQ(s.locations[0].result, "landed");
  ASSERT_TRUE(s.locations[0].vision_offset_m.has_value());
  EXPECT_LT(*s.locations[0].vision_offset_m, 0.1);
  const auto transitions = records(jsonl.str(), "transition");
  EXPECT_GE(transitions.size(), 10U);
  EXPECT_EQ(records(jsonl.str(), "summary").size(), 1U);
}

// A second system on the FC link: its TIMESYNC reply (5 s ahead) and
// ATTITUDE reach neither the clock nor the attitude history; the FC's do.
// MAVLink 2 signing with the same key on both sides: the mission adapter's
// commands, the link core's TIMESYNC and LANDING_TARGETs (one encoder) are
// all signed, and the FC's frames all verified.
mav::SigningKey test_key(uint8_t seed) {
  mav::SigningKey k;
  for (std::size_t i = 0; i < mav::kSigningKeyLength; ++i)
    k.bytes[i] = static_cast<uint8_t>(seed * 17 + i);
  return k;
}
constexpr uint64_t kSigningStart = 37'000'000'000'000;  // late 2026 [10 us since 2015]

// The one-landing companion, signing with test_key(1).
MissionCompanionConfig signed_config(const OneLanding& setup) {
  MissionCompanionConfig config = setup.config();
  EndpointSigning signing;
  signing.config.key = test_key(1);
  signing.start_timestamp = kSigningStart;
  config.signing = signing;
  return config;
}

TEST(MissionCompanion, FliesSignedWithTheFlightControllersKey) {
  const OneLanding setup;
  std::ostringstream jsonl;
  auto c = MissionCompanion::create(signed_config(setup), jsonl, nullptr);
  ASSERT_TRUE(c.ok()) << c.error();
  MissionCompanion& mc = c.value();
  FcWorld world(setup.config().calib, setup.config().mount, setup.scene());
  world.enable_signing(test_key(1), kSigningStart);
  while (mc.mission().state() != mission::State::kLanded && world.now_us() < 200'000'000)
    world.step(mc);
  {
    const MissionCompanionHealth h = mc.health(world.now_us());
    const mav::ParserStats& fc = world.fc_parser_stats();
    ASSERT_EQ(mc.mission().state(), mission::State::kLanded)
        << mission::to_string(mc.mission().state()) << signing_status(h.signing) << " fc refused "
        << fc.signing_refused() << " bad " << fc.bad_signatures << " replayed "
        << fc.replayed_timestamps << " unsigned " << fc.unsigned_refused << " old "
        << fc.old_timestamps << " t " << world.now_us() << "\n"
        << jsonl.str().substr(0, 3000);
  }
  EXPECT_GT(world.landing_targets.size(), 5U);
  // Every companion frame reached the FC through its signing check.
  const mav::ParserStats& fc = world.fc_parser_stats();
  EXPECT_GT(fc.signed_frames, 100U);
  EXPECT_EQ(fc.signed_frames, fc.frames_v2);
  EXPECT_EQ(fc.signing_refused(), 0U);
  const MissionCompanionHealth h = mc.health(world.now_us());
  EXPECT_EQ(h.signing.authenticated, world.frames_to_companion);
  EXPECT_EQ(h.signing.refused(), 0);
}

TEST(MissionCompanion, AnotherKeyOnTheFlightControllerNeverArms) {
  const OneLanding setup;
  std::ostringstream jsonl;
  auto c = MissionCompanion::create(signed_config(setup), jsonl, nullptr);
  ASSERT_TRUE(c.ok()) << c.error();
  MissionCompanion& mc = c.value();
  FcWorld world(setup.config().calib, setup.config().mount, setup.scene());
  world.enable_signing(test_key(2), kSigningStart);
  for (int i = 0; i < 1500; ++i)  // 30 s
    world.step(mc);
  EXPECT_FALSE(world.copter.armed);
  EXPECT_TRUE(world.landing_targets.empty());
  EXPECT_EQ(world.companion_frames, 0);  // the FC took none of them
  EXPECT_GT(world.fc_parser_stats().bad_signatures, 10U);
  const MissionCompanionHealth h = mc.health(world.now_us());
  EXPECT_GT(h.signing.bad_signatures, 100);
  EXPECT_EQ(h.signing.authenticated, 0);
  EXPECT_FALSE(h.fc_alive);
}

TEST(MissionCompanion, AnotherSenderOnTheLinkMovesNeitherClockNorAttitude) {
  const OneLanding setup;
  std::ostringstream jsonl;
  auto c = MissionCompanion::create(setup.config(), jsonl, nullptr);
  ASSERT_TRUE(c.ok()) << c.error();
  MissionCompanion& mc = c.value();
  mav::Parser parser;
  std::vector<mav::Timesync> requests;
  auto take = [&](const std::vector<uint8_t>& out) {
    parser.feed(out.data(), out.size(), [&](const mav::Frame& f) {
      if (auto t = mav::decode<mav::Timesync>(f); t && t->tc1 == 0) requests.push_back(*t);
    });
  };
  take(mc.tick(1'000'000));
  ASSERT_EQ(requests.size(), 1U);  // the FC is configured (1/1): asked at once
  EXPECT_EQ(requests[0].target_system, 1);
  EXPECT_EQ(requests[0].target_component, 1);
  mav::Encoder fc(1, 1), other(2, 1);
  std::vector<uint8_t> bytes;
  auto put = [&](mav::Encoder& e, const auto& msg) {
    uint8_t frame[mav::kMaxFrameLength];
    const std::size_t n = e.encode(msg, frame, sizeof frame);
    bytes.insert(bytes.end(), frame, frame + n);
  };
  mav::Timesync forged;
  forged.ts1 = requests[0].ts1;
  forged.tc1 = (1'001'000LL + 5'000'000LL) * 1000;  // 5 s ahead
  put(other, forged);
  mav::Attitude att;
  att.time_boot_ms = 9'000'000;
  att.yaw = 2.0F;
  put(other, att);
  mc.on_fc_bytes(bytes.data(), bytes.size(), 1'002'000);
  MissionCompanionHealth h = mc.health(1'002'000);
  EXPECT_EQ(h.clock.source, ClockSource::kNone);
  EXPECT_EQ(h.link.foreign_timesync, 1);
  EXPECT_EQ(h.link.foreign_nav, 1);
  EXPECT_EQ(mc.nav().attitudes_in(), 0);
  // The FC's own reply and attitude are taken.
  bytes.clear();
  mav::Timesync reply;
  reply.ts1 = requests[0].ts1;
  reply.tc1 = (1'001'000LL + 400'000LL) * 1000;
  put(fc, reply);
  att.time_boot_ms = 1401;
  put(fc, att);
  mc.on_fc_bytes(bytes.data(), bytes.size(), 1'002'000);
  h = mc.health(1'002'000);
  EXPECT_EQ(h.clock.source, ClockSource::kTimesync);
  EXPECT_EQ(h.clock.offset_us, 400'000);
  EXPECT_EQ(mc.nav().attitudes_in(), 1);
  EXPECT_EQ(h.link.clock_resets, 0);
}

TEST(MissionCompanion, WaitsForAnotherVehiclesEvent) {
  const OneLanding setup;
  MissionCompanionConfig cfg = setup.config();
  cfg.vehicle.config.locations[0].wait_for = "uav2 landed L2";
  std::ostringstream jsonl;
  auto c = MissionCompanion::create(cfg, jsonl, nullptr);
  ASSERT_TRUE(c.ok()) << c.error();
  MissionCompanion& mc = c.value();
  FcWorld world(cfg.calib, cfg.mount, setup.scene());
  for (int i = 0; i < 500; ++i)  // 10 s
    world.step(mc);
  EXPECT_FALSE(world.copter.armed);  // still waiting at home
  mc.on_event("uav2 landed L2");
  while (mc.mission().state() != mission::State::kLanded && world.now_us() < 200'000'000)
    world.step(mc);
  EXPECT_EQ(mc.mission().state(), mission::State::kLanded);
}

TEST(MissionCompanion, ResumesAtTheFirstUnfinishedLocation) {
  const OneLanding setup;
  MissionCompanionConfig cfg = setup.config();
  // A first location that was finished before the restart (far away: flying
  // there would fail the test's time limit).
  mission::Location done = cfg.vehicle.config.locations[0];
  done.name = "L0";
  done.approx_pos_ned_m = {30.0F, 0.0F, 0.0F};
  cfg.vehicle.config.locations.insert(cfg.vehicle.config.locations.begin(), done);
  cfg.location_pads.insert(cfg.location_pads.begin(), setup.pad);
  const auto plan =
      mission::plan_resume(R"({"type":"event","time_us":5,"event":"left L0"})", cfg.vehicle.config);
  const int first = std::get<mission::ResumePlan>(plan).first_location;
  ASSERT_EQ(first, 1);
  std::ostringstream jsonl;
  auto c = MissionCompanion::create(cfg, jsonl, nullptr, first);
  ASSERT_TRUE(c.ok()) << c.error();
  MissionCompanion& mc = c.value();
  FcWorld world(cfg.calib, cfg.mount, setup.scene());
  while (mc.mission().state() != mission::State::kLanded && world.now_us() < 100'000'000)
    world.step(mc);
  EXPECT_EQ(mc.mission().location_index(), 1);
  EXPECT_EQ(mc.mission().outcomes()[0].result, mission::LocationOutcome::Result::kSkipped);
}

TEST(MissionCompanion, RejectsAConfigWithoutOnePadPerLocation) {
  const OneLanding setup;
  MissionCompanionConfig cfg = setup.config();
  cfg.location_pads.clear();
  std::ostringstream jsonl;
  const auto c = MissionCompanion::create(cfg, jsonl, nullptr);
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error(), "mission companion: 0 pads for 1 locations");
  EXPECT_FALSE(MissionCompanion::create(setup.config(), jsonl, nullptr, 2).ok());
}

}  // namespace
}  // namespace perch::companion::testing
