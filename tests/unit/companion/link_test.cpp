// SPDX-License-Identifier: BSD-3-Clause
// LANDING_TARGET, TIMESYNC, heartbeat and the serial adapter, with the real
// codec, a real pty and (when built) the real perch-mav.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "pad_views.hpp"
#include "perch/companion/link_core.hpp"
#include "perch/companion/pad_measurement.hpp"
#include "perch/companion/serial_port.hpp"

namespace perch::companion {
namespace {

testing::DefaultPad& fx() {
  return testing::default_pad();
}

std::vector<mav::Frame> parse_all(const std::vector<uint8_t>& bytes) {
  mav::Parser parser;
  std::vector<mav::Frame> frames;
  parser.feed(bytes.data(), bytes.size(), [&](const mav::Frame& f) { frames.push_back(f); });
  EXPECT_EQ(parser.stats().rejected(), 0u);
  return frames;
}

// LinkCore behind its process's one Endpoint, bytes in and out.
struct LinkOverBytes {
  explicit LinkOverBytes(LinkConfig cfg = {}) : link(cfg) {}
  Endpoint endpoint;
  LinkCore link;

  std::vector<FrameVerdict> on_bytes(const uint8_t* data, std::size_t n, int64_t now_us) {
    std::vector<FrameVerdict> v;
    endpoint.on_bytes(
        data, n, [&](const mav::Frame& f) { v.push_back(link.on_frame(f, now_us, endpoint)); });
    return v;
  }
  template <class M>
  FrameVerdict receive(mav::Encoder& from, const M& msg, int64_t now_us) {
    uint8_t buf[mav::kMaxFrameLength];
    const std::size_t n = from.encode(msg, buf, sizeof buf);
    const auto v = on_bytes(buf, n, now_us);
    EXPECT_EQ(v.size(), 1u);
    return v.empty() ? FrameVerdict{} : v.front();
  }
  std::vector<uint8_t> poll(int64_t now_us) {
    link.poll(now_us, endpoint);
    return endpoint.take_output();
  }
  std::vector<uint8_t> landing_target(const FrameResult& r, const PadLayout& pad, int64_t now_us) {
    link.landing_target(pad_measurement(r, pad), now_us, endpoint);
    return endpoint.take_output();
  }
  const TimesyncEstimator& timesync() const { return link.timesync(); }
  const LinkCounters& counters() const { return link.counters(); }
  bool fc_alive(int64_t now_us) const { return link.fc_alive(now_us); }
};

FrameResult observe(testing::PadView& view, uint64_t seed) {
  std::mt19937_64 rng(seed);
  view = testing::make_view(fx().pad, fx().calib, fx().mount, 2.5, 0.3, rng);
  const cv::Mat frame = fx().renderer.render(testing::pad_scene(fx().pad), view.world_from_camera,
                                             render::Imaging{}, seed);
  auto p = Pipeline::create(fx().calib, fx().pad, fx().mount, {});
  FrameResult r = p->process(frame, 5000000, std::nullopt);
  EXPECT_TRUE(r.ok()) << to_string(r.status);
  return r;
}

TEST(LandingTarget, FieldsAreConsistentAndDecode) {
  testing::PadView view;
  const FrameResult r = observe(view, 21);
  LinkConfig cfg;
  cfg.fc_system_id = 1;
  cfg.fc_component_id = 1;
  LinkOverBytes link(cfg);
  // Sync the clock: FC = companion + 1 000 000 us.
  auto req = link.poll(0);
  mav::Parser p;
  int64_t ts1 = 0;
  p.feed(req.data(), req.size(), [&](const mav::Frame& f) {
    if (f.msgid == mav::Timesync::kId) ts1 = mav::Timesync::unpack(f.payload).ts1;
  });
  mav::Encoder fc(1, 1);
  mav::Timesync reply;
  reply.tc1 = (2000 + 1000000) * 1000;
  reply.ts1 = ts1;
  uint8_t buf[mav::kMaxFrameLength];
  const std::size_t n = fc.encode(reply, buf, sizeof buf);
  link.on_bytes(buf, n, 4000);  // rtt 4 ms, midpoint 2 ms
  ASSERT_EQ(link.timesync().estimate(4000).source, ClockSource::kTimesync);
  ASSERT_EQ(link.timesync().estimate(4000).offset_us, 1000000);

  const auto bytes = link.landing_target(r, fx().pad, 4000);
  const auto frames = parse_all(bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].component_id, 191);
  const auto m = mav::LandingTarget::unpack(frames[0].payload);
  EXPECT_EQ(m.time_usec, 5000000u + 1000000u);
  EXPECT_EQ(m.frame, 12);  // MAV_FRAME_BODY_FRD
  EXPECT_EQ(m.position_valid, 1);
  EXPECT_EQ(m.type, 2);  // LANDING_TARGET_TYPE_VISION_FIDUCIAL
  const double x = m.x, y = m.y, z = m.z;
  EXPECT_EQ(m.distance, static_cast<float>(std::sqrt(x * x + y * y + z * z)));
  // Body axes against the truth (camera-relative, mount rotation only).
  const Eigen::Vector3d truth_body =
      fx().mount.rotation_body_from_camera * view.landing_point_camera_m;
  EXPECT_NEAR(x, truth_body.x(), 0.01 * truth_body.norm());
  EXPECT_NEAR(y, truth_body.y(), 0.01 * truth_body.norm());
  EXPECT_NEAR(z, truth_body.z(), 0.01 * truth_body.norm());
  // ArduPilot's line of sight from the angles, for a down camera with image
  // top to the nose: (-tan angle_y, tan angle_x, 1) is parallel to (x, y, z).
  const Eigen::Vector3d los(-std::tan(m.angle_y), std::tan(m.angle_x), 1.0);
  EXPECT_LT((los.normalized() - Eigen::Vector3d(x, y, z).normalized()).norm(), 1e-5);
  EXPECT_GT(m.size_x, 0.0f);
  EXPECT_GT(m.size_y, 0.0f);
  // q = body_from_pad.
  const Eigen::Quaterniond q(m.q[0], m.q[1], m.q[2], m.q[3]);
  const Eigen::Matrix3d truth = view.world_from_body.linear().transpose();  // pad = world
  EXPECT_LT(Eigen::AngleAxisd(q.toRotationMatrix().transpose() * truth).angle(), 0.03);
}

// perch-mav dump (mavlink_defs) decodes the companion's bytes.
TEST(LandingTarget, DecodedByPerchMavDump) {
  // ctest runs in the source dir; PERCH_BIN_DIR overrides build/bin.
  const char* bin = std::getenv("PERCH_BIN_DIR");
  const std::string tool = std::string(bin ? bin : "build/bin") + "/perch-mav";
  if (access(tool.c_str(), X_OK) != 0) GTEST_SKIP() << tool << " not built";
  testing::PadView view;
  const FrameResult r = observe(view, 23);
  LinkOverBytes link;
  const auto bytes = link.landing_target(r, fx().pad, 0);  // unsynced: time_usec 0
  ASSERT_FALSE(bytes.empty());
  const std::string file = std::string(::testing::TempDir()) + "/landing_target.bin";
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  FILE* pipe = popen((tool + " dump " + file).c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char line[4096];
  while (fgets(line, sizeof line, pipe))
    out += line;
  EXPECT_EQ(pclose(pipe), 0) << out;
  EXPECT_NE(out.find("LANDING_TARGET"), std::string::npos) << out;
  EXPECT_NE(out.find("position_valid"), std::string::npos) << out;
}

TEST(LandingTarget, NotBuiltForFailuresOrNegativeTimes) {
  FrameResult bad;
  bad.status = FrameStatus::kNoPadTags;
  EXPECT_FALSE(pad_measurement(bad, fx().pad).has_value());
  Endpoint endpoint;
  LinkCore link;
  EXPECT_FALSE(link.landing_target(std::nullopt, 100, endpoint));
  EXPECT_TRUE(endpoint.take_output().empty());
  testing::PadView view;
  const auto m = pad_measurement(observe(view, 22), fx().pad);
  ASSERT_TRUE(m.has_value());
  EXPECT_FALSE(build_landing_target(*m, -1).has_value());
  EXPECT_TRUE(build_landing_target(*m, 0).has_value());
}

// A simulated FC whose clock is the companion's plus an offset, with
// jittered, asymmetric link delays and some very late replies.
TEST(Timesync, RecoversInjectedOffsetDespiteJitterAndDelayedReplies) {
  const int64_t offset_us = 987654321;
  std::mt19937_64 rng(7);
  std::exponential_distribution<double> jitter(1.0 / 4000.0);  // mean 4 ms
  TimesyncEstimator est;
  int64_t now = 1000;
  for (int i = 0; i < 40; ++i, now += 250000) {
    auto req = est.poll(now);
    if (!req) continue;
    const int64_t up = 1500 + static_cast<int64_t>(jitter(rng));
    int64_t down = 500 + static_cast<int64_t>(3 * jitter(rng));  // asymmetric
    if (i % 5 == 3) down += 60000;                               // a late reply
    mav::Timesync reply;
    reply.ts1 = req->ts1;
    reply.tc1 = (now + up + offset_us) * 1000;
    est.on_timesync(reply, now + up + down);
  }
  const ClockEstimate e = est.estimate(now);
  ASSERT_EQ(e.source, ClockSource::kTimesync);
  EXPECT_NEAR(static_cast<double>(e.offset_us), static_cast<double>(offset_us), 1500.0);
  EXPECT_GT(est.counters().replies, 5);

  // A reply to nothing we asked is rejected and counted.
  mav::Timesync stray;
  stray.tc1 = 5;
  stray.ts1 = 123;
  est.on_timesync(stray, now);
  EXPECT_EQ(est.counters().rejected_unknown, 1);
  // A request from the FC is answered with our time.
  mav::Timesync fc_req;
  fc_req.tc1 = 0;
  fc_req.ts1 = 777;
  const auto answer = est.on_timesync(fc_req, now);
  ASSERT_TRUE(answer.has_value());
  EXPECT_EQ(answer->ts1, 777);
  EXPECT_EQ(answer->tc1, now * 1000);
}

TEST(Timesync, RejectsSlowRepliesAndFallsBackToLag) {
  TimesyncConfig cfg;
  cfg.max_rtt_us = 50000;
  cfg.stale_after_us = 2000000;
  cfg.fallback_lag_us = 20000;
  TimesyncEstimator est(cfg);
  EXPECT_EQ(est.estimate(0).source, ClockSource::kNone);
  EXPECT_FALSE(est.to_fc_us(0, 0).has_value());
  auto req = est.poll(0);
  mav::Timesync reply;
  reply.ts1 = req->ts1;
  reply.tc1 = 1;
  est.on_timesync(reply, 80000);  // rtt 80 ms > 50 ms
  EXPECT_EQ(est.counters().rejected_rtt, 1);
  // ATTITUDE stamped at FC 10 s arrives at companion 3 s: FC = companion + 7.02 s.
  est.on_fc_timestamp(10000000, 3000000);
  const ClockEstimate e = est.estimate(3000000);
  EXPECT_EQ(e.source, ClockSource::kFallback);
  EXPECT_EQ(e.offset_us, 7020000);
  EXPECT_EQ(*est.to_fc_us(2900000, 3000000), 9920000);
}

TEST(LinkCore, HeartbeatAtOneHertzAsOnboardController) {
  LinkOverBytes link;
  int heartbeats = 0;
  for (int64_t t = 0; t <= 3000000; t += 100000) {
    for (const auto& f : parse_all(link.poll(t))) {
      if (f.msgid != mav::Heartbeat::kId) continue;
      ++heartbeats;
      const auto hb = mav::Heartbeat::unpack(f.payload);
      EXPECT_EQ(f.component_id, 191);
      EXPECT_EQ(hb.type, 18);      // MAV_TYPE_ONBOARD_CONTROLLER
      EXPECT_EQ(hb.autopilot, 8);  // MAV_AUTOPILOT_INVALID
    }
  }
  EXPECT_EQ(heartbeats, 4);  // t = 0, 1, 2, 3 s
  EXPECT_EQ(link.counters().heartbeats_out, 4);
  EXPECT_FALSE(link.fc_alive(3000000));
}

mav::Heartbeat autopilot_heartbeat() {
  mav::Heartbeat hb;
  hb.type = 2;       // quadrotor
  hb.autopilot = 3;  // ArduPilot
  return hb;
}

// The TIMESYNC requests in `bytes` (ts1 and targets).
std::vector<mav::Timesync> requests_in(const std::vector<uint8_t>& bytes) {
  std::vector<mav::Timesync> out;
  for (const auto& f : parse_all(bytes))
    if (auto t = mav::decode<mav::Timesync>(f); t && t->tc1 == 0) out.push_back(*t);
  return out;
}

mav::Timesync reply_to(const mav::Timesync& req, int64_t fc_time_us) {
  mav::Timesync r;
  r.ts1 = req.ts1;
  r.tc1 = fc_time_us * 1000;
  return r;
}

// A second system on the same link (another vehicle's FC, a GCS, a spoofer)
// answers our TIMESYNC 5 s ahead and sends ATTITUDE: neither is taken.
TEST(LinkCore, ClockAndAttitudeOnlyFromTheFlightController) {
  LinkOverBytes link;  // FC not configured: learned from the first autopilot heartbeat
  mav::Encoder fc(1, 1), other(2, 1), gcs(255, 190);
  EXPECT_TRUE(requests_in(link.poll(0)).empty());  // nobody to address a TIMESYNC to
  mav::Heartbeat gcs_hb;
  gcs_hb.type = 6;
  gcs_hb.autopilot = 8;  // MAV_AUTOPILOT_INVALID
  EXPECT_FALSE(link.receive(gcs, gcs_hb, 100).from_fc);
  EXPECT_FALSE(link.link.fc().has_value());
  EXPECT_TRUE(link.receive(fc, autopilot_heartbeat(), 200).from_fc);
  ASSERT_TRUE(link.link.fc().has_value());
  EXPECT_EQ(link.link.fc()->system_id, 1);
  EXPECT_EQ(link.link.fc()->component_id, 1);
  EXPECT_TRUE(link.link.fc()->learned);

  const auto req = requests_in(link.poll(1000));
  ASSERT_EQ(req.size(), 1u);
  EXPECT_EQ(req[0].target_system, 1);  // addressed to the FC
  EXPECT_EQ(req[0].target_component, 1);
  // The other system answers first, 5 s ahead, with the right ts1.
  EXPECT_FALSE(link.receive(other, reply_to(req[0], 1000 + 5'000'000), 3000).from_fc);
  EXPECT_EQ(link.counters().foreign_timesync, 1);
  EXPECT_EQ(link.timesync().estimate(3000).source, ClockSource::kNone);
  // The FC's own reply, addressed to another component: not ours.
  mav::Timesync elsewhere = reply_to(req[0], 3000 + 1'000'000);
  elsewhere.target_system = 1;
  elsewhere.target_component = 190;
  link.receive(fc, elsewhere, 5000);
  EXPECT_EQ(link.counters().foreign_timesync, 2);
  // The FC's reply to us: FC = companion + 1 s.
  mav::Timesync good = reply_to(req[0], 3000 + 1'000'000);
  good.target_system = 1;
  good.target_component = 191;
  link.receive(fc, good, 5000);
  ASSERT_EQ(link.timesync().estimate(5000).source, ClockSource::kTimesync);
  EXPECT_EQ(link.timesync().estimate(5000).offset_us, 1'000'000);
  // Their ATTITUDE is not the FC's: no clock, no attitude, counted.
  mav::Attitude a;
  a.time_boot_ms = 900'000;
  const FrameVerdict v = link.receive(other, a, 6000);
  EXPECT_FALSE(v.from_fc);
  EXPECT_EQ(link.counters().foreign_nav, 1);
  EXPECT_EQ(link.counters().attitudes_in, 0);
  EXPECT_EQ(link.timesync().estimate(6000).offset_us, 1'000'000);
  EXPECT_EQ(link.counters().clock_resets, 0);
  // A request from them is not answered; one from the FC is, addressed to it.
  mav::Timesync ask;
  ask.ts1 = 42;
  link.receive(other, ask, 7000);
  EXPECT_TRUE(link.endpoint.take_output().empty());
  link.receive(fc, ask, 7000);
  const auto answer = parse_all(link.endpoint.take_output());
  ASSERT_EQ(answer.size(), 1u);
  const auto t = mav::Timesync::unpack(answer[0].payload);
  EXPECT_EQ(t.ts1, 42);
  EXPECT_EQ(t.target_system, 1);
  EXPECT_EQ(t.target_component, 1);
}

TEST(LinkCore, AConfiguredFlightControllerIsNotReplacedByAnotherAutopilot) {
  LinkConfig cfg;
  cfg.fc_system_id = 1;
  cfg.fc_component_id = 1;
  LinkOverBytes link(cfg);
  mav::Encoder other(7, 1);
  const auto req = requests_in(link.poll(0));  // known from the start: asked at once
  ASSERT_EQ(req.size(), 1u);
  EXPECT_EQ(req[0].target_system, 1);
  EXPECT_FALSE(link.receive(other, autopilot_heartbeat(), 100).from_fc);
  EXPECT_EQ(link.link.fc()->system_id, 1);
  EXPECT_FALSE(link.link.fc()->learned);
  EXPECT_FALSE(link.fc_alive(100));
  link.receive(other, reply_to(req[0], 9'000'000), 2000);
  EXPECT_EQ(link.timesync().estimate(2000).source, ClockSource::kNone);
}

// FC clock = companion + 163 s; the FC reboots (its clock restarts near 0).
// The estimate must follow the new clock from the first sample after the
// reboot, not keep the old window's fastest sample.
TEST(LinkCore, FlightControllerRebootResetsTheClock) {
  LinkOverBytes link;
  mav::Encoder fc(1, 1);
  link.receive(fc, autopilot_heartbeat(), 0);
  constexpr int64_t kOld = 163'000'000;
  int64_t now = 0;
  for (int i = 0; i < 5; ++i, now += 1'000'000) {  // fast replies: rtt 1 ms
    const auto req = requests_in(link.poll(now));
    ASSERT_EQ(req.size(), 1u);
    link.receive(fc, reply_to(req[0], now + 500 + kOld), now + 1000);
    mav::Attitude a;
    a.time_boot_ms = static_cast<uint32_t>((now + 1000 + kOld) / 1000);
    link.receive(fc, a, now + 1000 + 20'000);
    link.endpoint.take_output();
  }
  ASSERT_EQ(link.timesync().estimate(now).offset_us, kOld);
  // Reboot: 2 s of FC time at companion time `now`.
  mav::Attitude after;
  after.time_boot_ms = 2000;
  const FrameVerdict v = link.receive(fc, after, now);
  EXPECT_TRUE(v.clock_reset);
  EXPECT_EQ(link.counters().clock_resets, 1);
  EXPECT_EQ(link.timesync().counters().reboots, 1);
  const auto texts = parse_all(link.endpoint.take_output());
  ASSERT_EQ(texts.size(), 1u);
  const auto st = mav::Statustext::unpack(texts[0].payload);
  const std::string text(st.text.data(), strnlen(st.text.data(), st.text.size()));
  EXPECT_NE(text.find("reboot"), std::string::npos) << text;
  EXPECT_EQ(st.severity, 4);  // MAV_SEVERITY_WARNING
  // At once: the new clock from the FC's timestamps (fallback), not 163 s off.
  const int64_t new_offset = 2'000'000 - now;
  ClockEstimate e = link.timesync().estimate(now);
  EXPECT_EQ(e.source, ClockSource::kFallback);
  EXPECT_NEAR(static_cast<double>(e.offset_us), static_cast<double>(new_offset), 25'000.0);
  // The first TIMESYNC after it, though slower than every old sample, rules.
  now += 1'000'000;
  const auto req = requests_in(link.poll(now));
  ASSERT_EQ(req.size(), 1u);
  link.receive(fc, reply_to(req[0], now + 4000 + new_offset), now + 8000);  // rtt 8 ms
  e = link.timesync().estimate(now + 8000);
  EXPECT_EQ(e.source, ClockSource::kTimesync);
  EXPECT_EQ(e.offset_us, new_offset);
}

TEST(LinkCore, AClockJumpOfTheFlightControllerResetsTheClock) {
  LinkOverBytes link;
  mav::Encoder fc(1, 1);
  link.receive(fc, autopilot_heartbeat(), 0);
  int64_t now = 0;
  for (int i = 0; i < 3; ++i, now += 1'000'000) {
    const auto req = requests_in(link.poll(now));
    link.receive(fc, reply_to(req[0], now + 500 + 1'000'000), now + 1000);
  }
  link.endpoint.take_output();
  ASSERT_EQ(link.timesync().estimate(now).offset_us, 1'000'000);
  // The FC's clock steps 5 s ahead (a time source switch): its next reply.
  const auto req = requests_in(link.poll(now));
  const FrameVerdict v = link.receive(fc, reply_to(req[0], now + 1000 + 6'000'000), now + 2000);
  EXPECT_TRUE(v.clock_reset);
  EXPECT_EQ(link.timesync().counters().jumps, 1);
  EXPECT_EQ(link.timesync().estimate(now + 2000).offset_us, 6'000'000);
  // Small moves (link delays) are not jumps.
  mav::Attitude a;
  a.time_boot_ms = static_cast<uint32_t>((now + 2000 + 6'000'000 - 80'000) / 1000);
  EXPECT_FALSE(link.receive(fc, a, now + 2000).clock_reset);
  EXPECT_EQ(link.counters().clock_resets, 1);
}

TEST(LinkCore, AttitudeMessagesGiveTheFcClockBeforeTimesync) {
  LinkOverBytes link;
  mav::Encoder fc(1, 1);
  uint8_t buf[mav::kMaxFrameLength];
  mav::Heartbeat hb;
  hb.type = 2;
  hb.autopilot = 3;
  std::size_t n = fc.encode(hb, buf, sizeof buf);
  link.on_bytes(buf, n, 1000);
  EXPECT_TRUE(link.fc_alive(1000));
  for (int i = 0; i < 5; ++i) {
    mav::Attitude a;
    a.time_boot_ms = 100 + 10 * i;
    a.roll = 0.01f * i;
    n = fc.encode(a, buf, sizeof buf);
    link.on_bytes(buf, n, 20000 + 10000 * i);  // fallback clock from these
  }
  // No TIMESYNC yet: the FC's boot time 100 ms arrived at 20 ms here, each
  // stamped fallback_lag_us before it arrived.
  const auto fc_us = link.timesync().to_fc_us(50000, 70000);
  ASSERT_TRUE(fc_us.has_value());
  EXPECT_EQ(link.timesync().estimate(70000).source, ClockSource::kFallback);
  EXPECT_EQ(*fc_us, 50000 + 80000 + TimesyncConfig{}.fallback_lag_us);
  EXPECT_EQ(link.counters().attitudes_in, 5);
}

TEST(SerialPort, RoundTripOverARealPty) {
  const int master = posix_openpt(O_RDWR | O_NOCTTY);
  ASSERT_GE(master, 0);
  ASSERT_EQ(grantpt(master), 0);
  ASSERT_EQ(unlockpt(master), 0);
  const std::string slave = ptsname(master);
  auto port = SerialPort::open(slave, 921600);
  ASSERT_TRUE(port.ok()) << port.error();
  const std::vector<uint8_t> hello{0xFD, 1, 2, 3, 4};
  ASSERT_EQ(::write(master, hello.data(), hello.size()), 5);
  std::vector<uint8_t> got;
  for (int i = 0; i < 20 && got.size() < hello.size(); ++i) {
    auto chunk = port->read_some(50);
    ASSERT_TRUE(chunk.ok()) << chunk.error();
    got.insert(got.end(), chunk->begin(), chunk->end());
  }
  EXPECT_EQ(got, hello);
  ASSERT_TRUE(port->write({9, 8, 7}).ok());
  uint8_t back[3] = {};
  ASSERT_EQ(::read(master, back, 3), 3);
  EXPECT_EQ(back[0], 9);
  auto empty = port->read_some(10);
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->empty());
  port = make_error("closed");  // close the port before its pty master
  ::close(master);

  EXPECT_NE(SerialPort::open(slave, 12345).error().find("unsupported baud rate 12345"),
            std::string::npos);
}

// Opening something that is not a tty is an error value naming the path and
// what is there; libserial used to throw from its destructor on a regular
// file or /dev/null, which terminated the program (and with it this test).
class SerialPortBadPath : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/perch-serial-test-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  static void expect_error(const std::string& path, const std::string& problem) {
    const auto port = SerialPort::open(path, 921600);
    ASSERT_FALSE(port.ok()) << path << " opened";
    EXPECT_NE(port.error().find("serial " + path + ": "), std::string::npos) << port.error();
    EXPECT_NE(port.error().find(problem), std::string::npos) << port.error();
  }
  std::string dir_;
};

TEST_F(SerialPortBadPath, MissingPath) {
  expect_error(dir_ + "/ttyNOPE", "no such device");
  // A dangling symlink (a udev name whose adapter is unplugged) is missing too.
  std::filesystem::create_symlink(dir_ + "/gone", dir_ + "/ttyFC");
  expect_error(dir_ + "/ttyFC", "no such device");
}

TEST_F(SerialPortBadPath, RegularFile) {
  const std::string path = dir_ + "/not-a-port.bin";
  std::ofstream(path) << "MAVLink log, not a port";
  expect_error(path, "is a regular file, not a serial device");
  EXPECT_EQ(std::filesystem::file_size(path), 23u);  // untouched
}

TEST_F(SerialPortBadPath, Directory) {
  expect_error(dir_, "is a directory, not a serial device");
}

TEST_F(SerialPortBadPath, CharacterDeviceThatIsNotATerminal) {
  expect_error("/dev/null", "is a character device but not a terminal (tty)");
}

TEST_F(SerialPortBadPath, Fifo) {
  const std::string path = dir_ + "/fifo";
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  expect_error(path, "is a FIFO, not a serial device");
}

}  // namespace
}  // namespace perch::companion
