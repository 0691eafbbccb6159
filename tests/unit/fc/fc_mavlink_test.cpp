// SPDX-License-Identifier: BSD-3-Clause
// The flight controller's MAVLink endpoint, driven through the real encoder
// and parser by a ground-station stand-in, in closed loop with the vehicle.
#include "perch/fc/mavlink_endpoint.hpp"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "perch/companion/link_core.hpp"
#include "perch/fc/tuning.hpp"
#include "perch/hil/closed_loop.hpp"
#include "perch/sim/presets.hpp"

namespace perch::fc {
namespace {

/// The other end of the link: encodes requests, collects replies.
struct Gcs {
  mav::Encoder enc{255, 190};
  mav::Parser parser;
  std::vector<mav::Heartbeat> heartbeats;
  std::vector<mav::CommandAck> acks;
  std::vector<mav::ParamValue> params;
  std::vector<mav::Timesync> timesyncs;
  std::vector<mav::LocalPositionNed> local;
  std::vector<mav::GlobalPositionInt> global;
  std::vector<mav::ExtendedSysState> ess;
  std::vector<mav::Statustext> texts;
  std::vector<mav::SysStatus> sys;
  std::vector<mav::BatteryStatus> battery;
  std::vector<mav::Attitude> attitude;

  template <class M>
  std::vector<uint8_t> bytes(const M& m) {
    uint8_t buf[mav::kMaxFrameLength];
    const size_t n = enc.encode(m, buf, sizeof buf);
    return std::vector<uint8_t>(buf, buf + n);
  }
  void take(const std::vector<uint8_t>& b) {
    parser.feed(b.data(), b.size(),
                [&](const mav::Frame& f) { mav::visit(f, [&](const auto& m) { store(m); }); });
  }
  void store(const mav::Heartbeat& m) { heartbeats.push_back(m); }
  void store(const mav::CommandAck& m) { acks.push_back(m); }
  void store(const mav::ParamValue& m) { params.push_back(m); }
  void store(const mav::Timesync& m) { timesyncs.push_back(m); }
  void store(const mav::LocalPositionNed& m) { local.push_back(m); }
  void store(const mav::GlobalPositionInt& m) { global.push_back(m); }
  void store(const mav::ExtendedSysState& m) { ess.push_back(m); }
  void store(const mav::Statustext& m) { texts.push_back(m); }
  void store(const mav::SysStatus& m) { sys.push_back(m); }
  void store(const mav::BatteryStatus& m) { battery.push_back(m); }
  void store(const mav::Attitude& m) { attitude.push_back(m); }
  template <class M>
  void store(const M&) {}
};

mav::CommandLong command(mav::MavCmd c, float p1 = 0, float p2 = 0, float p7 = 0) {
  mav::CommandLong m;
  m.target_system = 1;
  m.target_component = 1;
  m.command = static_cast<uint16_t>(c);
  m.param1 = p1;
  m.param2 = p2;
  m.param7 = p7;
  return m;
}

EndpointConfig x8_endpoint() {
  EndpointConfig c;
  c.mav_type = 14;
  c.battery_cells = 4;
  return c;
}

class Endpoint : public ::testing::Test {
 protected:
  explicit Endpoint(EndpointConfig c = x8_endpoint()) : loop_(config(), params_x8()) {
    store_.add(loop_.fc().param_source());
    ep_ = std::make_unique<MavlinkEndpoint>(loop_.fc(), store_, c);
  }
  static sim::SimConfig config() {
    sim::SimConfig c;
    c.airframe = sim::preset_x8();
    c.seed = 11;
    c.initial = sim::Vehicle::resting(c.airframe, c.terrain, 0, 0, 0);
    return c;
  }
  template <class M>
  void send(const M& m) {
    const std::vector<uint8_t> b = gcs_.bytes(m);
    ep_->receive(b.data(), b.size(), loop_.sim().time_us());
    gcs_.take(ep_->take_output());
  }
  void run(double seconds) {
    const uint64_t end = loop_.sim().time_us() + static_cast<uint64_t>(seconds * 1e6);
    while (loop_.sim().time_us() < end) {
      loop_.step();
      const sim::BatteryState& b = loop_.sim().sensors().battery;
      ep_->tick(loop_.sim().time_us(), {b.voltage_v, b.current_a, b.consumed_mah, b.remaining});
      gcs_.take(ep_->take_output());
    }
  }
  mav::CommandAck last_ack() const {
    return gcs_.acks.empty() ? mav::CommandAck{} : gcs_.acks.back();
  }

  hil::ClosedLoop loop_;
  ParamStore store_;
  std::unique_ptr<MavlinkEndpoint> ep_;
  Gcs gcs_;
};

TEST_F(Endpoint, StreamsTelemetryAtItsRates) {
  run(2.0);
  ASSERT_GE(gcs_.heartbeats.size(), 2u);
  const mav::Heartbeat& hb = gcs_.heartbeats.back();
  EXPECT_EQ(hb.type, 14);
  EXPECT_EQ(hb.autopilot, 3);  // ARDUPILOTMEGA
  EXPECT_EQ(hb.custom_mode, 0u);
  EXPECT_EQ(hb.base_mode, base_mode(Mode::stabilize, false));
  EXPECT_NEAR(static_cast<double>(gcs_.attitude.size()), 100, 2);  // 50 Hz
  EXPECT_NEAR(static_cast<double>(gcs_.local.size()), 40, 2);      // 20 Hz
  EXPECT_NEAR(static_cast<double>(gcs_.global.size()), 20, 2);     // 10 Hz
  ASSERT_FALSE(gcs_.ess.empty());
  EXPECT_EQ(gcs_.ess.back().landed_state, 1);  // ON_GROUND
  ASSERT_FALSE(gcs_.battery.empty());
  EXPECT_NEAR(gcs_.battery.back().voltages[0], 4200, 5);
  EXPECT_EQ(gcs_.battery.back().voltages[4], UINT16_MAX);
  EXPECT_NEAR(gcs_.sys.back().voltage_battery, 16800, 20);
  // GLOBAL_POSITION_INT is the local navigation solution around home.
  EXPECT_NEAR(gcs_.global.back().lat * 1e-7, 42.2936, 1e-4);
}

TEST_F(Endpoint, CommandsAreAcknowledgedAndFlyTheVehicle) {
  run(0.1);
  send(command(mav::MavCmd::kComponentArmDisarm, 1));
  EXPECT_EQ(last_ack().result,
            static_cast<uint8_t>(mav::MavResult::kAccepted));  // STABILIZE armable
  send(command(mav::MavCmd::kComponentArmDisarm, 0));
  EXPECT_EQ(last_ack().command, static_cast<uint16_t>(mav::MavCmd::kComponentArmDisarm));
  EXPECT_EQ(last_ack().target_system, 255);
  send(command(mav::MavCmd::kDoSetMode, 1, 4));  // GUIDED
  EXPECT_EQ(last_ack().result, 0);
  send(command(mav::MavCmd::kNavTakeoff, 0, 0, 5));
  EXPECT_EQ(last_ack().result, static_cast<uint8_t>(mav::MavResult::kDenied));  // not armed
  send(command(mav::MavCmd::kComponentArmDisarm, 1));
  send(command(mav::MavCmd::kNavTakeoff, 0, 0, 5));
  EXPECT_EQ(last_ack().result, 0);
  run(10.0);
  EXPECT_EQ(gcs_.heartbeats.back().base_mode & kModeFlagSafetyArmed, kModeFlagSafetyArmed);
  EXPECT_EQ(gcs_.heartbeats.back().custom_mode, 4u);
  EXPECT_EQ(gcs_.ess.back().landed_state, 2);  // IN_AIR
  EXPECT_NEAR(gcs_.global.back().relative_alt * 1e-3, 5.0, 0.15);

  // A body-frame offset: 2 m forward (the nose points north).
  mav::SetPositionTargetLocalNed t;
  t.target_system = 1;
  t.coordinate_frame = static_cast<uint8_t>(mav::MavFrame::kBodyOffsetNed);
  t.type_mask = 0xFF8 | 0x400;  // position only, no yaw
  const float n0 = gcs_.local.back().x;
  t.x = 2.0f;
  send(t);
  run(6.0);
  EXPECT_NEAR(gcs_.local.back().x - n0, 2.0, 0.15);
  EXPECT_EQ(ep_->stats().position_targets_rejected, 0u);

  // SET_MODE LAND: acknowledged with the message id, as ArduPilot does.
  mav::SetMode sm;
  sm.target_system = 1;
  sm.base_mode = kModeFlagCustomModeEnabled;
  sm.custom_mode = 9;
  send(sm);
  EXPECT_EQ(last_ack().command, 11);
  EXPECT_EQ(last_ack().result, 0);
  bool saw_landing = false;
  for (int i = 0; i < 40 && loop_.fc().status().armed; ++i) {
    run(0.5);
    saw_landing |= gcs_.ess.back().landed_state == 4;
  }
  EXPECT_TRUE(saw_landing);
  EXPECT_FALSE(loop_.fc().status().armed);
  run(1.1);
  EXPECT_EQ(gcs_.ess.back().landed_state, 1);
  EXPECT_EQ(gcs_.heartbeats.back().base_mode & kModeFlagSafetyArmed, 0);
  bool land_complete = false;
  for (const auto& m : gcs_.texts)
    land_complete |= std::strncmp(m.text.data(), "Land complete", 13) == 0;
  EXPECT_TRUE(land_complete);
  // The battery drained by the flight.
  EXPECT_GT(gcs_.battery.back().current_consumed, 30);
}

TEST_F(Endpoint, UnknownCommandsAndModesAreRefused) {
  run(0.1);
  send(command(mav::MavCmd::kPreflightRebootShutdown));  // not simulated
  EXPECT_EQ(last_ack().result, static_cast<uint8_t>(mav::MavResult::kUnsupported));
  send(command(mav::MavCmd::kDoSetMode, 1, 3));  // AUTO
  EXPECT_EQ(last_ack().result, static_cast<uint8_t>(mav::MavResult::kFailed));
  send(command(mav::MavCmd::kDoSetMode, 0, 4));  // without the custom-mode flag
  EXPECT_EQ(last_ack().result, static_cast<uint8_t>(mav::MavResult::kDenied));
  mav::CommandLong other = command(mav::MavCmd::kComponentArmDisarm, 1);
  other.target_system = 7;
  const size_t acks = gcs_.acks.size();
  send(other);
  EXPECT_EQ(gcs_.acks.size(), acks);  // not for us: no answer
  EXPECT_EQ(ep_->stats().ignored_messages, 1u);
  EXPECT_FALSE(loop_.fc().status().armed);
}

TEST_F(Endpoint, TimesyncRepliesWithTheFlightControllerClock) {
  run(1.0);
  mav::Timesync req;
  req.tc1 = 0;
  req.ts1 = 123456789;
  send(req);
  ASSERT_EQ(gcs_.timesyncs.size(), 1u);
  EXPECT_EQ(gcs_.timesyncs[0].ts1, 123456789);
  EXPECT_EQ(gcs_.timesyncs[0].tc1, static_cast<int64_t>(loop_.sim().time_us()) * 1000);
  mav::Timesync reply_to_other;
  reply_to_other.tc1 = 5;
  send(reply_to_other);
  EXPECT_EQ(gcs_.timesyncs.size(), 1u);
}

TEST_F(Endpoint, ParametersListSetAndRangeChecks) {
  mav::ParamRequestList list;
  list.target_system = 1;
  send(list);
  ASSERT_EQ(gcs_.params.size(), store_.size());
  EXPECT_EQ(gcs_.params[0].param_count, store_.size());
  EXPECT_STREQ(std::string(gcs_.params[0].param_id.data(), 16).c_str(), "LAND_SPEED");
  EXPECT_FLOAT_EQ(gcs_.params[0].param_value, 50.0f);

  mav::ParamSet set;
  set.target_system = 1;
  std::memcpy(set.param_id.data(), "LAND_SPEED", 10);
  set.param_value = 30.0f;
  set.param_type = 9;
  send(set);
  EXPECT_FLOAT_EQ(gcs_.params.back().param_value, 30.0f);
  EXPECT_DOUBLE_EQ(loop_.fc().params().land_speed_mps, 0.3);
  set.param_value = 5000.0f;  // out of range: refused, current value echoed
  send(set);
  EXPECT_FLOAT_EQ(gcs_.params.back().param_value, 30.0f);
  EXPECT_EQ(ep_->stats().param_sets_rejected, 1u);

  mav::ParamRequestRead read;
  read.target_system = 1;
  read.param_index = -1;
  std::memcpy(read.param_id.data(), "RTL_ALT", 7);
  send(read);
  EXPECT_FLOAT_EQ(gcs_.params.back().param_value, 1500.0f);
}

TEST_F(Endpoint, LandingTargetsAreQueuedAndCorruptBytesCounted) {
  mav::LandingTarget lt;
  lt.time_usec = 42;
  lt.frame = static_cast<uint8_t>(mav::MavFrame::kBodyFrd);
  lt.position_valid = 1;
  lt.x = 0.5f;
  std::vector<uint8_t> b = gcs_.bytes(lt);
  std::vector<uint8_t> bad = b;
  bad[12] ^= 0x55;  // corrupt a payload byte: CRC fails
  ep_->receive(bad.data(), bad.size(), 1000);
  ep_->receive(b.data(), b.size(), 2000);
  const auto got = ep_->take_landing_targets();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].arrival_us, 2000u);
  EXPECT_EQ(got[0].msg.time_usec, 42u);
  EXPECT_FLOAT_EQ(got[0].msg.x, 0.5f);
  EXPECT_EQ(ep_->parser_stats().crc_errors, 1u);
  EXPECT_TRUE(ep_->take_landing_targets().empty());
}

// The flight controller started as a stock ArduCopter's companion port
// (every stream rate 0), against perch's real companion link (Endpoint +
// LinkCore + StreamRequester), both on the simulation clock.
class StockPort : public Endpoint {
 protected:
  explicit StockPort(EndpointConfig c = x8_endpoint().stock_companion_port()) : Endpoint(c) {}

  struct Companion {
    explicit Companion(std::vector<companion::WantedStream> wanted)
        : link([&] {
            companion::LinkConfig c;
            c.streams.wanted = std::move(wanted);
            return c;
          }()) {}
    companion::Endpoint endpoint;
    companion::LinkCore link;
    std::vector<std::string> reports;
  };

  // Both ends for `seconds`: FC bytes to the companion, its bytes back.
  void fly(Companion& c, double seconds, MavlinkEndpoint& fc, hil::ClosedLoop& loop,
           int64_t companion_offset_us = 0) {
    const uint64_t end = loop.sim().time_us() + static_cast<uint64_t>(seconds * 1e6);
    while (loop.sim().time_us() < end) {
      loop.step();
      const uint64_t t = loop.sim().time_us();
      const int64_t now = static_cast<int64_t>(t) + companion_offset_us;
      const sim::BatteryState& b = loop.sim().sensors().battery;
      fc.tick(t, {b.voltage_v, b.current_a, b.consumed_mah, b.remaining});
      const std::vector<uint8_t> down = fc.take_output();
      gcs_.take(down);
      c.endpoint.on_bytes(down.data(), down.size(),
                          [&](const mav::Frame& f) { c.link.on_frame(f, now, c.endpoint); });
      c.link.poll(now, c.endpoint);
      const std::vector<uint8_t> up = c.endpoint.take_output();
      if (!up.empty()) fc.receive(up.data(), up.size(), t);
      for (std::string& r : c.link.take_stream_reports())
        c.reports.push_back(std::move(r));
    }
  }
  void fly(Companion& c, double seconds) { fly(c, seconds, *ep_, loop_); }
};

TEST_F(StockPort, SendsOnlyHeartbeatsUntilAskedThenWhatTheCompanionWants) {
  run(3.0);  // nobody asks: ArduCopter's companion-port default
  EXPECT_GE(gcs_.heartbeats.size(), 3u);
  EXPECT_TRUE(gcs_.attitude.empty());
  EXPECT_TRUE(gcs_.local.empty());
  EXPECT_TRUE(gcs_.sys.empty());
  EXPECT_TRUE(gcs_.ess.empty());

  Companion c(companion::mission_streams());
  gcs_.attitude.clear();
  fly(c, 8.0);
  const auto& streams = c.link.streams();
  EXPECT_EQ(streams.profile(), companion::AutopilotProfile::kPerch);  // AUTOPILOT_VERSION
  EXPECT_TRUE(streams.missing().empty());
  for (const companion::StreamStatus& st : streams.status()) {
    EXPECT_EQ(st.method, companion::StreamMethod::kMessageInterval) << st.wanted.name;
    EXPECT_TRUE(st.acknowledged) << st.wanted.name;
    EXPECT_NEAR(st.measured_hz, st.wanted.rate_hz, 0.1 * st.wanted.rate_hz + 0.5) << st.wanted.name;
  }
  EXPECT_EQ(*ep_->stream_interval_us(mav::Attitude::kId), 20'000u);
  EXPECT_EQ(*ep_->stream_interval_us(mav::LocalPositionNed::kId), 50'000u);
  EXPECT_EQ(*ep_->stream_interval_us(mav::GlobalPositionInt::kId), 0u);  // not asked for
  EXPECT_TRUE(gcs_.global.empty());
  EXPECT_EQ(streams.counters().refused, 0);
  EXPECT_EQ(streams.counters().timeouts, 0);
  EXPECT_NEAR(static_cast<double>(gcs_.attitude.size()), 50 * 8, 30);
  EXPECT_TRUE(c.reports.empty());  // nothing went missing
}

TEST_F(StockPort, AStreamThatNeverComesIsReportedByName) {
  std::vector<companion::WantedStream> wanted = companion::run_streams();
  wanted.push_back({mav::HighresImu::kId, "HIGHRES_IMU", 10.0, companion::DataStream::kExtra1});
  Companion c(wanted);
  fly(c, 8.0);
  // Refused by SET_MESSAGE_INTERVAL (not a message this FC streams), asked
  // again with REQUEST_DATA_STREAM, still absent: named.
  EXPECT_EQ(c.link.streams().missing(), std::vector<std::string>{"HIGHRES_IMU"});
  ASSERT_EQ(c.reports.size(), 1u);
  EXPECT_EQ(c.reports[0],
            "stream HIGHRES_IMU missing: 0.0 Hz of 10.0 Hz wanted (asked with "
            "REQUEST_DATA_STREAM)");
  EXPECT_GE(c.link.streams().counters().refused, 1);
  EXPECT_GE(c.link.streams().counters().data_stream_requests, 1);
}

class OldStockPort : public StockPort {
 protected:
  OldStockPort()
      : StockPort([] {
          EndpointConfig c = x8_endpoint().stock_companion_port();
          c.message_interval_supported = false;
          return c;
        }()) {}
};

TEST_F(OldStockPort, WithoutSetMessageIntervalTheDataStreamsAreAskedFor) {
  Companion c(companion::run_streams());
  fly(c, 8.0);
  EXPECT_TRUE(c.link.streams().missing().empty());
  for (const companion::StreamStatus& st : c.link.streams().status()) {
    EXPECT_EQ(st.method, companion::StreamMethod::kDataStream) << st.wanted.name;
    EXPECT_NEAR(st.measured_hz, st.wanted.rate_hz, 0.1 * st.wanted.rate_hz + 0.5) << st.wanted.name;
  }
  EXPECT_EQ(c.link.streams().counters().refused, 2);
  // REQUEST_DATA_STREAM POSITION also starts GLOBAL_POSITION_INT, as on ArduPilot.
  EXPECT_FALSE(gcs_.global.empty());
}

TEST_F(StockPort, AfterAnFcRebootTheStreamsAreAskedForAgain) {
  Companion c(companion::run_streams());
  fly(c, 6.0);
  ASSERT_TRUE(c.link.streams().missing().empty());
  const int64_t before_reboot_us = static_cast<int64_t>(loop_.sim().time_us());
  // The FC reboots: a new controller, clock from 0, every rate back to 0.
  hil::ClosedLoop rebooted(config(), params_x8());
  ParamStore store;
  store.add(rebooted.fc().param_source());
  MavlinkEndpoint fc2(rebooted.fc(), store, x8_endpoint().stock_companion_port());
  fly(c, 10.0, fc2, rebooted, before_reboot_us + 2'000'000);  // 2 s of boot
  EXPECT_GE(c.link.counters().clock_resets, 1);
  EXPECT_GE(c.link.streams().counters().restarts, 1);
  EXPECT_EQ(*fc2.stream_interval_us(mav::Attitude::kId), 20'000u);
  EXPECT_TRUE(c.link.streams().missing().empty());
  const auto& att = c.link.streams().status()[0];
  EXPECT_NEAR(att.measured_hz, 50.0, 5.0);
}

}  // namespace
}  // namespace perch::fc
