// SPDX-License-Identifier: BSD-3-Clause
// The MAVLink adapter against a flight-controller endpoint built from the
// real codec (perch::mavlink), over an in-memory byte pipe.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <sstream>
#include <string>

#include "fake_copter.hpp"
#include "perch/mavlink/messages.hpp"
#include "perch/mission/mavlink_adapter.hpp"
#include "perch/mission/mission.hpp"
#include "perch/mission/mission_session.hpp"

namespace perch::mission {
namespace {

// The flight controller's side of the pipe: sends telemetry and acks as
// system 1 / component 1, decodes what the companion sends.
class FcEndpoint {
 public:
  std::vector<mav::Frame> received;

  template <class M>
  void send(const M& msg) {
    std::uint8_t frame[mav::kMaxFrameLength];
    const std::size_t n = encoder_.encode(msg, frame, sizeof frame);
    bytes_.insert(bytes_.end(), frame, frame + n);
  }
  std::vector<std::uint8_t> take_bytes() {
    std::vector<std::uint8_t> b = std::move(bytes_);
    bytes_.clear();
    return b;
  }
  void receive(const std::vector<std::uint8_t>& bytes) {
    parser_.feed(bytes.data(), bytes.size(), [&](const mav::Frame& f) { received.push_back(f); });
  }
  template <class M>
  std::vector<M> all() const {
    std::vector<M> out;
    for (const mav::Frame& f : received) {
      if (auto m = mav::decode<M>(f)) out.push_back(*m);
    }
    return out;
  }

  void send_heartbeat(bool armed, std::uint32_t mode, std::uint8_t state = 3) {
    mav::Heartbeat hb;
    hb.type = 2;
    hb.autopilot = 3;  // ArduPilot
    hb.base_mode = static_cast<std::uint8_t>(1 | (armed ? 128 : 0));
    hb.custom_mode = mode;
    hb.system_status = state;
    send(hb);
  }

 private:
  mav::Encoder encoder_{1, 1};
  mav::Parser parser_;
  std::vector<std::uint8_t> bytes_;
};

// The adapter behind one parser and one encoder, as the companion's
// Endpoint (companion/link) gives it frames and encodes for it.
struct AdapterOverBytes {
  MavlinkAdapter adapter;
  mav::Parser parser;
  mav::Encoder encoder{1, 191};

  void receive(const std::uint8_t* data, std::size_t n, std::uint64_t now_us) {
    parser.feed(data, n, [&](const mav::Frame& f) { adapter.on_frame(f, now_us); });
  }
  std::vector<std::uint8_t> encode(const Intents& intents, std::uint64_t now_us) {
    return adapter.encode(intents, now_us, encoder);
  }
  StepInput take_input(std::uint64_t now_us) { return adapter.take_input(now_us); }
  const MavlinkAdapterStats& stats() const { return adapter.stats(); }
  mav::ParserStats parser_stats() const { return parser.stats(); }
};

std::vector<mav::Frame> frames_of(const std::vector<std::uint8_t>& bytes) {
  std::vector<mav::Frame> frames;
  mav::Parser parser;
  parser.feed(bytes.data(), bytes.size(), [&](const mav::Frame& f) { frames.push_back(f); });
  return frames;
}

TEST(MavlinkAdapter, TelemetryBecomesTheStepInput) {
  AdapterOverBytes a;
  FcEndpoint fc;
  fc.send_heartbeat(true, 4, 4);
  mav::SysStatus s;
  s.battery_remaining = 77;
  fc.send(s);
  mav::LocalPositionNed p;
  p.x = 1.5F;
  p.y = -2.0F;
  p.z = -3.0F;
  fc.send(p);
  mav::Attitude att;
  att.yaw = 0.7F;
  fc.send(att);
  mav::ExtendedSysState e;
  e.landed_state = 2;  // in air
  fc.send(e);
  const auto bytes = fc.take_bytes();
  a.receive(bytes.data(), bytes.size(), 5'000'000);
  const StepInput in = a.take_input(5'100'000);
  EXPECT_EQ(in.link.last_heartbeat_us, 5'000'000U);
  EXPECT_TRUE(in.vehicle.armed);
  EXPECT_EQ(in.vehicle.custom_mode, 4U);
  EXPECT_TRUE(in.vehicle.ready);
  EXPECT_FALSE(in.vehicle.on_ground);
  ASSERT_TRUE(in.vehicle.pos_ned_m);
  EXPECT_FLOAT_EQ((*in.vehicle.pos_ned_m)[0], 1.5F);
  EXPECT_FLOAT_EQ((*in.vehicle.pos_ned_m)[2], -3.0F);
  EXPECT_FLOAT_EQ(in.vehicle.yaw_rad, 0.7F);
  ASSERT_TRUE(in.vehicle.battery_remaining_pct);
  EXPECT_FLOAT_EQ(*in.vehicle.battery_remaining_pct, 77.0F);
  // Stale position is dropped; unknown battery stays unknown.
  s.battery_remaining = -1;
  fc.send(s);
  const auto more = fc.take_bytes();
  a.receive(more.data(), more.size(), 5'200'000);
  const StepInput later = a.take_input(6'500'000);
  EXPECT_FALSE(later.vehicle.pos_ned_m);
  EXPECT_FALSE(later.vehicle.battery_remaining_pct);
}

TEST(MavlinkAdapter, OnlyTheFlightControllersHeartbeatCounts) {
  AdapterOverBytes a;
  mav::Encoder gcs(255, 190);
  mav::Heartbeat hb;
  hb.autopilot = 8;  // MAV_AUTOPILOT_INVALID: a GCS
  hb.base_mode = 128;
  std::uint8_t frame[mav::kMaxFrameLength];
  const std::size_t n = gcs.encode(hb, frame, sizeof frame);
  a.receive(frame, n, 1'000'000);
  const StepInput in = a.take_input(1'000'000);
  EXPECT_EQ(in.link.last_heartbeat_us, 0U);
  EXPECT_FALSE(in.vehicle.armed);
  EXPECT_FALSE(in.vehicle.ready);
  EXPECT_EQ(a.stats().foreign_heartbeats, 1U);
}

TEST(MavlinkAdapter, PrearmCheckAndLandedStateFallback) {
  AdapterOverBytes a;
  FcEndpoint fc;
  fc.send_heartbeat(false, 0);
  mav::SysStatus s;
  s.onboard_control_sensors_present = 0x10000000U;  // pre-arm reported, not healthy
  s.battery_remaining = 90;
  fc.send(s);
  auto b = fc.take_bytes();
  a.receive(b.data(), b.size(), 1'000'000);
  StepInput in = a.take_input(1'000'000);
  EXPECT_FALSE(in.vehicle.ready);
  EXPECT_TRUE(in.vehicle.on_ground);  // no EXTENDED_SYS_STATE: disarmed = on the ground
  s.onboard_control_sensors_health = 0x10000000U;
  fc.send(s);
  b = fc.take_bytes();
  a.receive(b.data(), b.size(), 1'100'000);
  in = a.take_input(1'100'000);
  EXPECT_TRUE(in.vehicle.ready);
}

TEST(MavlinkAdapter, TheFcsPrecLandGivingUpIsReportedOnce) {
  AdapterOverBytes a;
  FcEndpoint fc;
  auto text = [](const char* t) {
    mav::Statustext st;
    std::memcpy(st.text.data(), t, std::strlen(t));
    return st;
  };
  fc.send(text("PrecLand: Target Acquired"));
  auto b = fc.take_bytes();
  a.receive(b.data(), b.size(), 1'000'000);
  EXPECT_FALSE(a.take_input(1'000'000).fc_precland_lost);
  fc.send(text("PrecLand: Init Failed, landing normally"));
  b = fc.take_bytes();
  a.receive(b.data(), b.size(), 1'100'000);
  const StepInput in = a.take_input(1'100'000);
  ASSERT_TRUE(in.fc_precland_lost);
  EXPECT_EQ(*in.fc_precland_lost, "PrecLand: Init Failed, landing normally");
  EXPECT_FALSE(a.take_input(1'200'000).fc_precland_lost);  // taken once
  // The same words from another component (a GCS relaying) do not count.
  mav::Encoder gcs(255, 190);
  std::uint8_t frame[mav::kMaxFrameLength];
  const std::size_t n = gcs.encode(text("PrecLand: Target Lost"), frame, sizeof frame);
  a.receive(frame, n, 1'300'000);
  EXPECT_FALSE(a.take_input(1'300'000).fc_precland_lost);
  EXPECT_EQ(a.stats().precland_lost, 1U);
}

TEST(MavlinkAdapter, AcksAreDrainedAndFiltered) {
  AdapterOverBytes a;
  FcEndpoint fc;
  mav::CommandAck k;
  k.command = 400;
  k.result = 2;  // denied
  k.target_system = 1;
  k.target_component = 191;
  fc.send(k);
  k.target_component = 190;  // for the GCS
  fc.send(k);
  k.target_system = 0;  // broadcast (old firmware)
  k.target_component = 0;
  k.command = 22;
  k.result = 9;  // a result the core does not know
  fc.send(k);
  const auto b = fc.take_bytes();
  a.receive(b.data(), b.size(), 1'000'000);
  StepInput in = a.take_input(1'000'000);
  ASSERT_EQ(in.acks.size(), 2U);
  EXPECT_EQ(in.acks[0].command, 400);
  EXPECT_EQ(in.acks[0].result, AckResult::kDenied);
  EXPECT_EQ(in.acks[1].command, 22);
  EXPECT_EQ(in.acks[1].result, AckResult::kFailed);
  EXPECT_EQ(a.stats().foreign_acks, 1U);
  EXPECT_EQ(a.stats().unmapped_results, 1U);
  EXPECT_TRUE(a.take_input(1'000'000).acks.empty());
}

TEST(MavlinkAdapter, IntentsBecomeArduCopterMessages) {
  AdapterOverBytes a;
  FcEndpoint fc;
  const Intents intents = {SetModeIntent{CopterMode::kGuided},
                           ArmDisarmIntent{true},
                           TakeoffIntent{2.5F},
                           PositionTargetIntent{{1.0F, 2.0F, -3.0F}, {0.1F, 0.2F, 0.0F}, 0.5F},
                           LandingTargetStreamIntent{true, 0},
                           StatusTextIntent{Severity::kWarning, std::string(60, 'x')}};
  fc.receive(a.encode(intents, 2'000'000));
  const auto hb = fc.all<mav::Heartbeat>();
  ASSERT_EQ(hb.size(), 1U);
  EXPECT_EQ(hb[0].type, 18);      // onboard controller
  EXPECT_EQ(hb[0].autopilot, 8);  // invalid: not a flight controller
  const auto cmds = fc.all<mav::CommandLong>();
  ASSERT_EQ(cmds.size(), 3U);
  EXPECT_EQ(cmds[0].command, 176);
  EXPECT_FLOAT_EQ(cmds[0].param1, 1.0F);
  EXPECT_FLOAT_EQ(cmds[0].param2, 4.0F);
  EXPECT_EQ(cmds[0].target_system, 1);
  EXPECT_EQ(cmds[0].target_component, 1);
  EXPECT_EQ(cmds[1].command, 400);
  EXPECT_FLOAT_EQ(cmds[1].param1, 1.0F);
  EXPECT_EQ(cmds[2].command, 22);
  EXPECT_FLOAT_EQ(cmds[2].param7, 2.5F);
  const auto sp = fc.all<mav::SetPositionTargetLocalNed>();
  ASSERT_EQ(sp.size(), 1U);
  EXPECT_EQ(sp[0].coordinate_frame, 1);
  EXPECT_EQ(sp[0].type_mask, 64 | 128 | 256 | 2048);
  EXPECT_FLOAT_EQ(sp[0].x, 1.0F);
  EXPECT_FLOAT_EQ(sp[0].z, -3.0F);
  EXPECT_FLOAT_EQ(sp[0].vy, 0.2F);
  EXPECT_FLOAT_EQ(sp[0].yaw, 0.5F);
  EXPECT_EQ(sp[0].time_boot_ms, 2000U);
  // 60 characters: two MAVLink 2 chunks with one id, nothing cut.
  const auto text = fc.all<mav::Statustext>();
  ASSERT_EQ(text.size(), 2U);
  EXPECT_EQ(text[0].severity, 4);
  EXPECT_NE(text[0].id, 0);
  EXPECT_EQ(text[1].id, text[0].id);
  EXPECT_EQ(text[0].chunk_seq, 0);
  EXPECT_EQ(text[1].chunk_seq, 1);
  EXPECT_EQ(std::string(text[0].text.data(), 50) +
                std::string(text[1].text.data(), strnlen(text[1].text.data(), 50)),
            std::string(60, 'x'));
  EXPECT_EQ(a.stats().status_texts_chunked, 1U);
  for (const mav::Frame& f : fc.received) {
    EXPECT_EQ(f.system_id, 1);
    EXPECT_EQ(f.component_id, 191);
  }
}

TEST(MavlinkAdapter, ResendsCountInConfirmationUntilAcked) {
  AdapterOverBytes a;
  FcEndpoint fc;
  fc.receive(a.encode({ArmDisarmIntent{true}}, 0));
  fc.receive(a.encode({ArmDisarmIntent{true}}, 1'500'000));
  mav::CommandAck k;
  k.command = 400;
  fc.send(k);
  const auto b = fc.take_bytes();
  a.receive(b.data(), b.size(), 1'600'000);
  fc.receive(a.encode({ArmDisarmIntent{false}}, 5'000'000));
  const auto cmds = fc.all<mav::CommandLong>();
  ASSERT_EQ(cmds.size(), 3U);
  EXPECT_EQ(cmds[0].confirmation, 0);
  EXPECT_EQ(cmds[1].confirmation, 1);
  EXPECT_EQ(cmds[2].confirmation, 0);  // a new command after the ack
  EXPECT_EQ(a.stats().resends, 1U);
}

TEST(MavlinkAdapter, OwnHeartbeatOnceASecond) {
  AdapterOverBytes a;
  FcEndpoint fc;
  for (std::uint64_t t = 0; t < 10'000'000; t += 50'000)
    fc.receive(a.encode({}, t));
  EXPECT_EQ(fc.all<mav::Heartbeat>().size(), 10U);
}

// ---- the whole chain: mission core <-> adapter <-> bytes <-> FC -----------------

// Carries the fake vehicle's state and acks as MAVLink, and its commands back.
void fc_telemetry(const testing::FakeCopter& v, const std::vector<CommandAck>& acks,
                  FcEndpoint& fc) {
  fc.send_heartbeat(v.armed, static_cast<std::uint32_t>(v.mode), v.armed ? 4 : 3);
  mav::SysStatus s;
  s.battery_remaining = static_cast<std::int8_t>(v.battery_pct);
  fc.send(s);
  mav::LocalPositionNed p;
  p.x = v.pos_ned_m[0];
  p.y = v.pos_ned_m[1];
  p.z = v.pos_ned_m[2];
  fc.send(p);
  mav::Attitude att;
  att.yaw = v.yaw_rad;
  fc.send(att);
  mav::ExtendedSysState e;
  e.landed_state = v.on_ground ? 1 : 2;
  fc.send(e);
  for (const CommandAck& k : acks) {
    mav::CommandAck m;
    m.command = k.command;
    m.result = static_cast<std::uint8_t>(k.result);
    m.target_system = 1;
    m.target_component = 191;
    fc.send(m);
  }
}

std::vector<Intent> fc_commands(const std::vector<mav::Frame>& frames) {
  std::vector<Intent> out;
  for (const mav::Frame& f : frames) {
    if (auto c = mav::decode<mav::CommandLong>(f)) {
      if (c->command == 176) out.push_back(SetModeIntent{static_cast<CopterMode>(c->param2)});
      if (c->command == 400) out.push_back(ArmDisarmIntent{c->param1 > 0.5F});
      if (c->command == 22) out.push_back(TakeoffIntent{c->param7});
    } else if (auto s = mav::decode<mav::SetPositionTargetLocalNed>(f)) {
      out.push_back(PositionTargetIntent{{s->x, s->y, s->z}, {s->vx, s->vy, s->vz}, s->yaw});
    }
  }
  return out;
}

void corrupt(std::vector<std::uint8_t>& bytes, std::mt19937& rng, double p) {
  std::bernoulli_distribution flip(p);
  for (std::uint8_t& b : bytes) {
    if (flip(rng)) b = static_cast<std::uint8_t>(b ^ 0x5A);
  }
}

void fly_through_bytes(Mission& m, AdapterOverBytes& a, double corruption, std::uint64_t limit_s) {
  testing::FakeCopter v;
  for (const Location& l : m.config().locations)
    v.pads.push_back({l.tag_ids, l.approx_pos_ned_m, 0.0F, true});
  FcEndpoint fc;
  std::mt19937 rng(3);
  bool first = true;
  const std::uint64_t end = v.now_us + limit_s * 1'000'000ULL;
  while (!m.finished() && v.now_us < end) {
    fc_telemetry(v, v.take_acks(), fc);
    std::vector<std::uint8_t> up = fc.take_bytes();
    corrupt(up, rng, corruption);
    a.receive(up.data(), up.size(), v.now_us);
    StepInput in = a.take_input(v.now_us);
    const StepInput seen = v.input();  // camera and time sync from the fake
    in.pads = seen.pads;
    in.link.last_frame_us = seen.link.last_frame_us;
    in.link.time_synced = true;
    in.start_requested = first;
    first = false;
    const StepOutput out = m.step(v.now_us, in);
    std::vector<std::uint8_t> down = a.encode(out.intents, v.now_us);
    corrupt(down, rng, corruption);
    fc.received.clear();
    fc.receive(down);
    for (const Intent& i : fc_commands(fc.received))
      v.obey(i);
    v.move(0.05F);
  }
}

MissionConfig one_pad() {
  MissionConfig c;
  c.name = "bytes";
  c.search_height_m = 3.0F;
  c.approach_height_m = 1.2F;
  Location l;
  l.name = "L1";
  l.tag_ids = {7};
  l.approx_pos_ned_m = {3.0F, 0.5F, -0.5F};
  l.dwell_s = 5.0F;
  c.locations.push_back(l);
  return c;
}

TEST(MissionOverMavlink, CleanLinkCompletesTheMission) {
  Mission m(one_pad());
  AdapterOverBytes a;
  fly_through_bytes(m, a, 0.0, 600);
  EXPECT_EQ(m.state(), State::kDone) << m.abort_reason();
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
  // GUIDED, ARM, TAKEOFF, LAND, then GUIDED, ARM, TAKEOFF, RTL from the pad.
  EXPECT_EQ(a.stats().commands_sent, 8U);
  EXPECT_EQ(a.stats().resends, 0U);
  EXPECT_GT(a.stats().position_targets_sent, 50U);
  EXPECT_EQ(a.parser_stats().crc_errors, 0U);
}

TEST(MissionOverMavlink, CorruptedLinkStillCompletesWithoutHanging) {
  Mission m(one_pad());
  AdapterOverBytes a;
  fly_through_bytes(m, a, 0.002, 900);  // ~1 in 500 bytes flipped, both ways
  ASSERT_TRUE(m.finished()) << to_string(m.state());
  EXPECT_GT(a.parser_stats().crc_errors, 0U);
  EXPECT_EQ(m.state(), State::kDone) << m.abort_reason();
}

}  // namespace
}  // namespace perch::mission

namespace perch::mission {
namespace {

TEST(MissionSession, RunsTheMissionFromBytesToBytesAndLogs) {
  std::stringstream jsonl;
  MissionSession session(one_pad(), MavlinkAdapterConfig{}, jsonl, nullptr);
  mav::Encoder encoder(1, 191);
  testing::FakeCopter v;
  v.pads.push_back({{7}, {3.0F, 0.5F, -0.5F}, 0.0F, true});
  FcEndpoint fc;
  int stream_on = 0;
  bool first = true;
  std::vector<std::string> events;
  while (!session.mission().finished() && v.now_us < 600'000'000ULL) {
    fc_telemetry(v, v.take_acks(), fc);
    CompanionState cs;
    const StepInput seen = v.input();
    cs.pads = seen.pads;
    cs.last_frame_us = v.now_us;
    cs.time_synced = true;
    cs.start_requested = first;
    first = false;
    const TickResult r = session.tick(v.now_us, frames_of(fc.take_bytes()), cs, encoder);
    for (const auto& s : r.landing_target_stream)
      stream_on += s.enable ? 1 : 0;
    events.insert(events.end(), r.events.begin(), r.events.end());
    fc.received.clear();
    fc.receive(r.bytes);
    for (const Intent& i : fc_commands(fc.received))
      v.obey(i);
    v.move(0.05F);
  }
  const MissionSummary s = session.finish(v.now_us);
  EXPECT_EQ(s.final_state, "DONE");
  EXPECT_EQ(s.landed, 1);
  EXPECT_GE(stream_on, 1);
  EXPECT_EQ(events, (std::vector<std::string>{"landed L1", "left L1", "done"}));
  EXPECT_NE(jsonl.str().find("\"type\":\"summary\""), std::string::npos);
}

}  // namespace
}  // namespace perch::mission
