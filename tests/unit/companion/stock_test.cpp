// SPDX-License-Identifier: BSD-3-Clause
// Stock ArduCopter from the companion's side: the latency hold
// (latency_hold.hpp) that makes arrival − capture constant for an autopilot
// that fuses on arrival, LinkCore choosing it by autopilot profile, and the
// PLND_* parameter check (plnd_check.hpp), over a real pty against the HIL
// flight controller's MAVLink endpoint with stock ArduCopter's parameters.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <thread>

#include "perch/companion/endpoint.hpp"
#include "perch/companion/latency_hold.hpp"
#include "perch/companion/link_core.hpp"
#include "perch/companion/plnd_check.hpp"
#include "perch/companion/serial_port.hpp"
#include "perch/fc/ac_precland.hpp"
#include "perch/fc/flight_controller.hpp"
#include "perch/fc/mavlink_endpoint.hpp"
#include "perch/fc/params.hpp"

namespace perch::companion {
namespace {

mav::LandingTarget target_stamped(uint64_t time_usec) {
  mav::LandingTarget m;
  m.time_usec = time_usec;
  m.frame = 12;
  m.position_valid = 1;
  return m;
}

// ---------------------------------------------------------------- the hold

TEST(LatencyHold, MakesCaptureToReleaseConstantForJitteredLatency) {
  LatencyHold hold({80'000});
  std::mt19937 rng(7);
  std::normal_distribution<double> latency_ms(49.3, 11.1);  // the paper's pipeline
  struct Frame {
    int64_t capture_us, ready_us;
  };
  std::vector<Frame> frames;
  for (int i = 0; i < 300; ++i) {
    const int64_t capture = 1'000'000 + i * 33'333;
    const double ms = std::clamp(latency_ms(rng), 5.0, 78.0);  // all below L
    frames.push_back({capture, capture + static_cast<int64_t>(ms * 1000)});
  }
  std::sort(frames.begin(), frames.end(),
            [](const Frame& a, const Frame& b) { return a.ready_us < b.ready_us; });
  // A loop that wakes every 1 ms, as `run` does at worst near a release.
  std::size_t next = 0;
  std::vector<int64_t> release_minus_capture_us;
  for (int64_t now = 1'000'000; now < 12'000'000; now += 1000) {
    while (next < frames.size() && frames[next].ready_us <= now) {
      const Frame& f = frames[next++];
      ASSERT_EQ(hold.submit(target_stamped(static_cast<uint64_t>(f.capture_us)), f.capture_us, now),
                HoldVerdict::kHeld);
    }
    for (const mav::LandingTarget& m : hold.take_due(now))
      release_minus_capture_us.push_back(now - static_cast<int64_t>(m.time_usec));
  }
  ASSERT_EQ(release_minus_capture_us.size(), frames.size());
  for (const int64_t d : release_minus_capture_us) {
    EXPECT_GE(d, 80'000);
    EXPECT_LT(d, 81'000);  // the loop's 1 ms grain, nothing else
  }
  EXPECT_EQ(hold.counters().held, 300);
  EXPECT_EQ(hold.counters().late, 0);
  EXPECT_LT(hold.counters().max_release_delay_us, 1000);
  EXPECT_EQ(hold.pending(), 0u);
}

TEST(LatencyHold, LateFramesGoAtOnceAndAreCounted) {
  LatencyHold hold({80'000});
  // 95 ms old when ready: 15 ms past the hold.
  EXPECT_EQ(hold.submit(target_stamped(1), 1'000'000, 1'095'000), HoldVerdict::kLate);
  const auto due = hold.take_due(1'095'000);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].time_usec, 1u);
  EXPECT_EQ(hold.counters().late, 1);
  EXPECT_EQ(hold.counters().max_late_excess_us, 15'000);
  EXPECT_EQ(hold.counters().held, 0);  // its release delay is not the loop's
  // Exactly L old is late too (it cannot be held for a negative time).
  EXPECT_EQ(hold.submit(target_stamped(2), 2'000'000, 2'080'000), HoldVerdict::kLate);
  EXPECT_EQ(hold.take_due(2'080'000).size(), 1u);
  // A held frame behind a late one keeps its own release time.
  EXPECT_EQ(hold.submit(target_stamped(3), 3'000'000, 3'010'000), HoldVerdict::kHeld);
  EXPECT_EQ(hold.submit(target_stamped(4), 2'900'000, 3'010'000), HoldVerdict::kLate);
  auto now = hold.take_due(3'010'000);
  ASSERT_EQ(now.size(), 1u);
  EXPECT_EQ(now[0].time_usec, 4u);
  EXPECT_TRUE(hold.take_due(3'079'999).empty());
  EXPECT_EQ(hold.take_due(3'080'000).size(), 1u);
}

TEST(LatencyHold, ClockEdgeCases) {
  LatencyHold hold({80'000});
  // A capture time in the future (a wrong camera clock offset) is refused,
  // not held for longer than L.
  EXPECT_EQ(hold.submit(target_stamped(1), 1'050'000, 1'000'000), HoldVerdict::kRejectedFuture);
  EXPECT_EQ(hold.counters().rejected_future, 1);
  EXPECT_EQ(hold.pending(), 0u);
  // Within the tolerance (capture thread and loop reading the clock apart).
  EXPECT_EQ(hold.submit(target_stamped(2), 1'001'000, 1'000'000), HoldVerdict::kHeld);
  int64_t t = 0;
  ASSERT_TRUE(hold.next_release_us(&t));
  EXPECT_EQ(t, 1'081'000);
  // Out-of-order captures come out in capture order.
  EXPECT_EQ(hold.submit(target_stamped(3), 990'000, 1'002'000), HoldVerdict::kHeld);
  auto due = hold.take_due(2'000'000);
  ASSERT_EQ(due.size(), 2u);
  EXPECT_EQ(due[0].time_usec, 3u);
  EXPECT_EQ(due[1].time_usec, 2u);
  // A negative clock (before the monotonic epoch a test injects) is just time.
  EXPECT_EQ(hold.submit(target_stamped(4), -50'000, -40'000), HoldVerdict::kHeld);
  EXPECT_TRUE(hold.take_due(29'999).empty());
  EXPECT_EQ(hold.take_due(30'000).size(), 1u);
  // Full: the oldest goes early (counted), nothing is lost.
  LatencyHold small({80'000, 2'000, 2});
  small.submit(target_stamped(10), 0, 1000);
  small.submit(target_stamped(11), 10'000, 11'000);
  small.submit(target_stamped(12), 20'000, 21'000);
  EXPECT_EQ(small.counters().overflow, 1);
  due = small.take_due(21'000);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].time_usec, 10u);
  EXPECT_EQ(small.take_due(200'000).size(), 2u);
  // Disabled: every message at once.
  LatencyHold off({0});
  EXPECT_FALSE(off.enabled());
  EXPECT_EQ(off.submit(target_stamped(5), 0, 10), HoldVerdict::kPassThrough);
  EXPECT_EQ(off.take_due(10).size(), 1u);
}

TEST(LatencyHold, PlndLagIsTheHoldPlusOneFramesTransit) {
  // 72 bytes, 10 bits each, at 921600 baud: 0.78 ms.
  EXPECT_NEAR(plnd_lag_s(80'000, 921600), 0.080 + 720.0 / 921600, 1e-12);
  EXPECT_NEAR(plnd_lag_s(80'000, 57600), 0.0925, 1e-12);
  EXPECT_DOUBLE_EQ(plnd_lag_s(80'000, 0), 0.080);
}

// ------------------------------------------------- LinkCore, by profile

struct FakeFc {
  mav::Encoder enc{1, 1};
  template <class M>
  void to(Endpoint& ep, LinkCore& link, const M& msg, int64_t now) {
    uint8_t buf[mav::kMaxFrameLength];
    const std::size_t n = enc.encode(msg, buf, sizeof buf);
    ep.on_bytes(buf, n, [&](const mav::Frame& f) { link.on_frame(f, now, ep); });
  }
  void heartbeat(Endpoint& ep, LinkCore& link, int64_t now) {
    mav::Heartbeat hb;
    hb.autopilot = static_cast<uint8_t>(mav::MavAutopilot::kArdupilotmega);
    hb.type = 2;
    to(ep, link, hb, now);
  }
};

long landing_targets_in(const std::vector<uint8_t>& bytes) {
  mav::Parser p;
  long n = 0;
  p.feed(bytes.data(), bytes.size(), [&](const mav::Frame& f) {
    if (f.msgid == mav::LandingTarget::kId) ++n;
  });
  return n;
}

geometry::PadMeasurement seen_at(int64_t capture_us) {
  geometry::PadMeasurement m;
  m.capture_time_us = capture_us;
  m.landing_point_camera_m = {0.1, 0.2, 5.0};
  m.landing_point_body_m = {-0.2, 0.1, 5.0};
  return m;
}

TEST(LinkCoreHold, AutoHoldsForArduPilotAndNotForPerchFirmware) {
  for (const bool perch : {false, true}) {
    LinkConfig cfg;
    cfg.hold_mode = HoldMode::kAuto;
    cfg.hold.total_latency_us = 80'000;
    Endpoint ep;
    LinkCore link(cfg);
    FakeFc fc;
    fc.heartbeat(ep, link, 1'000'000);
    if (perch) {
      mav::AutopilotVersion v;
      const char custom[8] = {'p', 'e', 'r', 'c', 'h', 'h', 'i', 'l'};
      std::memcpy(v.flight_custom_version.data(), custom, 8);
      fc.to(ep, link, v, 1'000'100);
    }
    EXPECT_EQ(link.holding(), !perch);
    ep.take_output();
    ASSERT_TRUE(link.landing_target(seen_at(1'950'000), 2'000'000, ep));
    EXPECT_EQ(landing_targets_in(ep.take_output()), perch ? 1 : 0);
    link.poll(2'029'000, ep);
    EXPECT_EQ(landing_targets_in(ep.take_output()), 0);
    link.poll(2'030'000, ep);  // capture + 80 ms
    EXPECT_EQ(landing_targets_in(ep.take_output()), perch ? 0 : 1);
    EXPECT_EQ(link.counters().landing_targets_out, 1);
  }
}

TEST(LinkCoreHold, OffNeverHoldsAndOnAlwaysDoes) {
  LinkConfig cfg;
  cfg.hold.total_latency_us = 80'000;
  cfg.hold_mode = HoldMode::kOff;
  EXPECT_FALSE(LinkCore(cfg).holding());
  cfg.hold_mode = HoldMode::kOn;
  EXPECT_TRUE(LinkCore(cfg).holding());
  cfg.hold.total_latency_us = 0;
  EXPECT_FALSE(LinkCore(cfg).holding());
}

// --------------------------------------------------------- PLND_* check

PlndExpectation x8_expectation() {
  PlndExpectation e;
  e.cam_pos_body_m = {0.06, -0.02, 0.10};
  e.lag_s = plnd_lag_s(80'000, 921600);
  e.hold_latency_us = 80'000;
  return e;
}

std::map<std::string, double> right_values(const std::vector<PlndRule>& rules) {
  std::map<std::string, double> v;
  for (const PlndRule& r : rules)
    v[r.name] = static_cast<float>(r.expected);  // as PARAM_VALUE carries them
  return v;
}

TEST(PlndCheck, RulesFollowTheMountAndTheHold) {
  const auto rules = plnd_rules(x8_expectation());
  std::map<std::string, double> want;
  for (const PlndRule& r : rules)
    want[r.name] = r.expected;
  EXPECT_EQ(rules.size(), 11u);
  EXPECT_EQ(want.at("PLND_ENABLED"), 1);
  EXPECT_EQ(want.at("PLND_TYPE"), 1);
  EXPECT_EQ(want.at("PLND_EST_TYPE"), 1);
  EXPECT_NEAR(want.at("PLND_LAG"), 0.08078, 1e-5);
  EXPECT_DOUBLE_EQ(want.at("PLND_CAM_POS_X"), 0.06);
  EXPECT_DOUBLE_EQ(want.at("PLND_CAM_POS_Y"), -0.02);
  EXPECT_DOUBLE_EQ(want.at("PLND_CAM_POS_Z"), 0.10);
  EXPECT_EQ(want.at("PLND_LAND_OFS_X"), 6);  // cm: the CG, not the lens, on the pad
  EXPECT_EQ(want.at("PLND_LAND_OFS_Y"), -2);
  EXPECT_EQ(want.at("PLND_YAW_ALIGN"), 0);
  EXPECT_EQ(want.at("PLND_ORIENT"), 25);
  // Without the hold PLND_LAG is not the companion's to say.
  PlndExpectation no_hold = x8_expectation();
  no_hold.lag_s.reset();
  for (const PlndRule& r : plnd_rules(no_hold))
    EXPECT_NE(r.name, "PLND_LAG");
  // A lever arm past ArduPilot's ±20 cm range asks for the bound.
  no_hold.cam_pos_body_m.x() = 0.35;
  for (const PlndRule& r : plnd_rules(no_hold))
    if (r.name == "PLND_LAND_OFS_X") {
      EXPECT_EQ(r.expected, 20);
    }
}

TEST(PlndCheck, EachWrongValueIsNamedWithWhatItShouldBe) {
  const auto rules = plnd_rules(x8_expectation());
  ASSERT_TRUE(check_plnd(rules, right_values(rules)).empty());
  const std::map<std::string, double> wrong = {
      {"PLND_ENABLED", 0},      {"PLND_TYPE", 2},       {"PLND_EST_TYPE", 0},
      {"PLND_LAG", 0.02},       {"PLND_CAM_POS_X", 0},  {"PLND_CAM_POS_Y", 0.05},
      {"PLND_CAM_POS_Z", 0},    {"PLND_LAND_OFS_X", 0}, {"PLND_LAND_OFS_Y", 3},
      {"PLND_YAW_ALIGN", 9000}, {"PLND_ORIENT", 0}};
  ASSERT_EQ(wrong.size(), rules.size());
  for (const auto& [name, value] : wrong) {
    auto fc = right_values(rules);
    fc[name] = value;
    const auto findings = check_plnd(rules, fc);
    ASSERT_EQ(findings.size(), 1u) << name;
    const PlndFinding& f = findings[0];
    EXPECT_EQ(f.rule.name, name);
    ASSERT_TRUE(f.fc_value.has_value());
    EXPECT_EQ(*f.fc_value, value);
    const std::string text = f.text();
    EXPECT_EQ(text.rfind(name + " is " + param_value_text(value), 0), 0u) << text;
    EXPECT_NE(text.find("should be " + param_value_text(f.rule.expected)), std::string::npos)
        << text;
    EXPECT_LE(f.short_text().size(), 50u);
    EXPECT_NE(f.short_text().find(name), std::string::npos) << f.short_text();
  }
  // Within the tolerance (float storage, ArduPilot's 2.5 ms lag grain) is right.
  auto fc = right_values(rules);
  fc["PLND_LAG"] = 0.081;
  fc["PLND_CAM_POS_X"] = 0.062;
  EXPECT_TRUE(check_plnd(rules, fc).empty());
  // Missing (the FC never answered) is a finding too; NaN is wrong.
  fc.erase("PLND_ORIENT");
  fc["PLND_LAG"] = std::nan("");
  const auto f = check_plnd(rules, fc);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].rule.name, "PLND_LAG");
  EXPECT_EQ(f[1].rule.name, "PLND_ORIENT");
  EXPECT_FALSE(f[1].fc_value.has_value());
  EXPECT_NE(f[1].text().find("not answered"), std::string::npos);
}

TEST(PlndCheck, ValueTextIsShortAndExact) {
  EXPECT_EQ(param_value_text(25), "25");
  EXPECT_EQ(param_value_text(0.06), "0.06");
  EXPECT_EQ(param_value_text(-2), "-2");
  EXPECT_EQ(param_value_text(0.0807812), "0.0807812");
  EXPECT_EQ(param_value_text(9000), "9000");
  EXPECT_EQ(param_value_text(-0.5), "-0.5");
}

// --------------------------------- the exchange over a real pty, HIL FC

// The HIL flight controller's endpoint in ardupilot mode (stock ArduCopter's
// PLND_* table, no "perchhil" version) on the pty master; the companion's
// Endpoint + LinkCore + PlndCheck on the slave through SerialPort. The FC is
// set up right for the mount and the hold, then `name` is set to `value`.
struct Exchange {
  bool done = false;
  AutopilotProfile profile = AutopilotProfile::kUnknown;
  std::size_t values = 0;
  std::vector<PlndFinding> findings;
  std::vector<std::string> reports;
};

Exchange exchange_over_pty(const std::string& name, double value) {
  Exchange x;
  const int master = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  EXPECT_GE(master, 0);
  EXPECT_EQ(grantpt(master), 0);
  EXPECT_EQ(unlockpt(master), 0);
  auto port = SerialPort::open(ptsname(master), 921600);
  EXPECT_TRUE(port.ok()) << port.error();
  if (!port.ok()) return x;

  fc::FlightController controller{fc::FcParams{}};
  fc::AcPrecLandParams ac_params;
  ac_params.cam_pos_body_m = {0.06, -0.02, 0.10};
  ac_params.land_ofs_body_m = {0.06, -0.02};
  ac_params.lag_s = 0.081;
  fc::AcPrecLand ac(ac_params);
  fc::ParamStore params;
  params.add(controller.param_source());
  params.add(ac.param_source());
  EXPECT_EQ(params.set(name, value), fc::ParamSetResult::ok) << name;
  fc::EndpointConfig ecfg;
  ecfg.perch_version = false;
  ecfg.stock_companion_port();
  fc::MavlinkEndpoint fc_end(controller, params, ecfg);

  LinkConfig lcfg;
  lcfg.hold_mode = HoldMode::kAuto;
  lcfg.hold.total_latency_us = 80'000;
  Endpoint ep;
  LinkCore link(lcfg);
  PlndCheckConfig pcfg = plnd_check_config({0.06, -0.02, 0.10}, lcfg, 921600);
  pcfg.start_after_us = 100'000;
  PlndCheck check(pcfg);

  const auto t0 = std::chrono::steady_clock::now();
  auto now_us = [&] {
    return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() -
                                                                 t0)
        .count();
  };
  while (!check.done() && now_us() < 5'000'000) {
    const int64_t now = now_us();
    uint8_t buf[512];  // FC side
    const ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) fc_end.receive(buf, static_cast<size_t>(n), static_cast<uint64_t>(now));
    fc_end.tick(static_cast<uint64_t>(now), {});
    const auto out = fc_end.take_output();
    if (!out.empty()) {
      EXPECT_EQ(::write(master, out.data(), out.size()), static_cast<ssize_t>(out.size()));
    }
    auto rx = port->read_some(2);  // companion side
    if (!rx.ok()) break;
    ep.on_bytes(rx->data(), rx->size(), [&](const mav::Frame& f) {
      if (link.on_frame(f, now, ep).from_fc) check.on_frame(f);
    });
    link.poll(now, ep);
    check.poll(now, link, ep);
    EXPECT_TRUE(port->write(ep.take_output()).ok());
    for (std::string& r : check.take_reports())
      x.reports.push_back(std::move(r));
  }
  x.done = check.done();
  x.profile = link.streams().profile();
  x.values = check.values().size();
  x.findings = check.findings();
  port = make_error("closed");
  ::close(master);
  return x;
}

TEST(PlndCheckPty, ReadsTheFcsParametersAndNamesTheWrongOne) {
  const Exchange x = exchange_over_pty("PLND_YAW_ALIGN", 9000);
  ASSERT_TRUE(x.done) << "no answer within 5 s";
  EXPECT_EQ(x.profile, AutopilotProfile::kArduPilot);
  EXPECT_EQ(x.values, 11u);  // every PLND_* the check asks for
  ASSERT_EQ(x.findings.size(), 1u);
  EXPECT_EQ(x.findings[0].rule.name, "PLND_YAW_ALIGN");
  EXPECT_NEAR(*x.findings[0].fc_value, 9000, 1e-3);
  ASSERT_EQ(x.reports.size(), 1u);
  EXPECT_EQ(
      x.reports[0].rfind("PLND_YAW_ALIGN is 9000 cdeg on the flight controller, should be 0", 0),
      0u)
      << x.reports[0];
}

// Each PLND_* made wrong in turn on the HIL FC, through its own units
// (cm, cdeg, s) and PARAM_VALUE's float: exactly that one is named.
TEST(PlndCheckPty, EachWrongValueOnTheFcIsCaught) {
  const std::vector<std::pair<std::string, double>> wrong = {
      {"PLND_ENABLED", 0},      {"PLND_TYPE", 2},       {"PLND_EST_TYPE", 0},
      {"PLND_LAG", 0.02},       {"PLND_CAM_POS_X", 0},  {"PLND_CAM_POS_Y", 0.05},
      {"PLND_CAM_POS_Z", 0},    {"PLND_LAND_OFS_X", 0}, {"PLND_LAND_OFS_Y", 3},
      {"PLND_YAW_ALIGN", 4500}, {"PLND_ORIENT", 0}};
  for (const auto& [name, value] : wrong) {
    const Exchange x = exchange_over_pty(name, value);
    ASSERT_TRUE(x.done) << name;
    ASSERT_EQ(x.findings.size(), 1u) << name;
    EXPECT_EQ(x.findings[0].rule.name, name);
    EXPECT_NEAR(*x.findings[0].fc_value, value, 1e-3) << name;
  }
}

}  // namespace
}  // namespace perch::companion
