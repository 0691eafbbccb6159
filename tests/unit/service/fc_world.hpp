// SPDX-License-Identifier: BSD-3-Clause
// A flight controller and a world for driving MissionCompanion in unit tests
// without mocking any companion part: the kinematic ArduCopter stand-in of
// the mission tests (tests/unit/mission/fake_copter.hpp) behind a MAVLink
// endpoint made of the real codec (telemetry, COMMAND_ACK, TIMESYNC replies,
// its own clock), and the real renderer (perch::render) drawing the pads,
// tags and ground the camera sees from the vehicle's pose. Time advances
// only through step().
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fake_copter.hpp"
#include "perch/companion/mission_companion.hpp"
#include "perch/mavlink/messages.hpp"
#include "perch/render/renderer.hpp"

namespace perch::companion::testing {

class FcWorld {
 public:
  // fc clock = companion clock + fc_offset_us (TIMESYNC must find it).
  static constexpr int64_t kFcOffsetUs = -400'000;

  FcWorld(const Calibration& calib, CameraMount mount, render::Scene scene)
      : renderer_(calib, render::RendererOptions{1}),
        mount_(std::move(mount)),
        scene_(std::move(scene)) {
    copter.now_us = 1'000'000;
    copter.max_speed_mps = 1.0F;
  }

  mission::testing::FakeCopter copter;
  std::vector<mav::LandingTarget> landing_targets;
  std::vector<int64_t> landing_target_age_us;  // FC time at arrival - time_usec
  std::vector<std::string> status_texts;
  long companion_frames = 0;
  // Frames whose sequence number did not follow the previous one of the
  // same system and component (what a receiver counts as lost).
  long companion_sequence_gaps = 0;
  long frames_rendered = 0;
  long frames_to_companion = 0;  // what the FC handed to the companion so far
  uint64_t bytes_to_companion = 0;
  bool send_telemetry = true;
  double frame_period_s = 0.1;

  // MAVLink 2 signing on the FC side, as ArduPilot with a stored key: its
  // frames signed, the companion's verified (unsigned ones refused).
  void enable_signing(const mav::SigningKey& key, uint64_t timestamp) {
    mav::SigningConfig config;
    config.key = key;
    signing_ = std::make_unique<mav::Signing>(config, timestamp);
    encoder_.set_signing(signing_.get());
    parser_.set_signing(signing_.get());
  }
  const mav::ParserStats& fc_parser_stats() const { return parser_.stats(); }

  int64_t now_us() const { return static_cast<int64_t>(copter.now_us); }
  int64_t fc_time_us() const { return now_us() + kFcOffsetUs; }

  // What the camera sees now.
  cv::Mat render() {
    ++frames_rendered;
    const auto& p = copter.pos_ned_m;
    const Eigen::Isometry3d body = render::body_pose(Eigen::Vector3d(p[0], p[1], p[2]), 0.0, 0.0,
                                                     static_cast<double>(copter.yaw_rad));
    return renderer_.render(scene_, render::camera_pose(body, mount_), render::Imaging{},
                            static_cast<uint64_t>(frames_rendered));
  }

  // One step of dt_s: telemetry to the companion, a frame when one is due
  // and wanted, the companion's tick, commands obeyed, the vehicle moved.
  void step(MissionCompanion& c, double dt_s = 0.02) {
    const int64_t now = now_us();
    if (send_telemetry) telemetry(now);
    feed(c, now);
    if (c.wants_frame(now) && now >= next_frame_us_) {
      next_frame_us_ = now + static_cast<int64_t>(frame_period_s * 1e6);
      receive(c.on_frame(render(), now, now));
    }
    receive(c.tick(now));
    for (const mission::CommandAck& a : copter.take_acks()) {
      mav::CommandAck k;
      k.command = a.command;
      k.result = static_cast<uint8_t>(a.result);
      k.target_system = 1;
      k.target_component = 191;
      send(k);
    }
    // Replies reach the companion on the next step: a real round trip.
    copter.move(static_cast<float>(dt_s));
  }

  // Steps until the mission finishes or limit_s passes; true when finished.
  bool run(MissionCompanion& c, double limit_s, double dt_s = 0.02) {
    const int64_t end = now_us() + static_cast<int64_t>(limit_s * 1e6);
    while (!c.finished() && now_us() < end)
      step(c, dt_s);
    return c.finished();
  }

 private:
  template <class M>
  void send(const M& msg) {
    uint8_t frame[mav::kMaxFrameLength];
    const std::size_t n = encoder_.encode(msg, frame, sizeof frame);
    to_companion_.insert(to_companion_.end(), frame, frame + n);
    ++frames_queued_;
  }

  void feed(MissionCompanion& c, int64_t now) {
    if (to_companion_.empty()) return;
    c.on_fc_bytes(to_companion_.data(), to_companion_.size(), now);
    bytes_to_companion += to_companion_.size();
    frames_to_companion += frames_queued_;
    frames_queued_ = 0;
    to_companion_.clear();
  }

  void telemetry(int64_t now) {
    const auto boot_ms = static_cast<uint32_t>(fc_time_us() / 1000);
    if (now >= next_heartbeat_us_) {
      next_heartbeat_us_ = now + 1'000'000;
      mav::Heartbeat hb;
      hb.type = 2;       // quadrotor
      hb.autopilot = 3;  // ArduPilot
      hb.base_mode = static_cast<uint8_t>(1 | (copter.armed ? 128 : 0));
      hb.custom_mode = static_cast<uint32_t>(copter.mode);
      hb.system_status = copter.armed ? 4 : 3;
      send(hb);
      mav::SysStatus s;
      s.battery_remaining = static_cast<int8_t>(std::lround(copter.battery_pct));
      send(s);
    }
    if (now >= next_nav_us_) {
      next_nav_us_ = now + 50'000;
      mav::LocalPositionNed p;
      p.time_boot_ms = boot_ms;
      p.x = copter.pos_ned_m[0];
      p.y = copter.pos_ned_m[1];
      p.z = copter.pos_ned_m[2];
      send(p);
      mav::Attitude a;
      a.time_boot_ms = boot_ms;
      a.yaw = copter.yaw_rad;
      send(a);
      mav::ExtendedSysState e;
      e.landed_state = copter.on_ground ? 1 : 2;
      send(e);
    }
  }

  // Companion -> FC: commands become the fake copter's intents.
  void receive(const std::vector<uint8_t>& bytes) {
    parser_.feed(bytes.data(), bytes.size(), [&](const mav::Frame& f) {
      const uint16_t sender = static_cast<uint16_t>(f.system_id << 8 | f.component_id);
      auto last = last_sequence_.find(sender);
      if (last != last_sequence_.end() && f.sequence != static_cast<uint8_t>(last->second + 1))
        ++companion_sequence_gaps;
      last_sequence_[sender] = f.sequence;
      ++companion_frames;
      if (auto m = mav::decode<mav::CommandLong>(f)) {
        if (m->command == mission::kMavCmdDoSetMode) {
          copter.obey(mission::SetModeIntent{
              static_cast<mission::CopterMode>(static_cast<uint32_t>(m->param2))});
        } else if (m->command == mission::kMavCmdComponentArmDisarm) {
          copter.obey(mission::ArmDisarmIntent{m->param1 > 0.5F});
        } else if (m->command == mission::kMavCmdNavTakeoff) {
          copter.obey(mission::TakeoffIntent{m->param7});
        }
      } else if (auto sp = mav::decode<mav::SetPositionTargetLocalNed>(f)) {
        copter.obey(mission::PositionTargetIntent{
            {sp->x, sp->y, sp->z}, {sp->vx, sp->vy, sp->vz}, sp->yaw});
      } else if (auto t = mav::decode<mav::Timesync>(f)) {
        if (t->tc1 == 0) {
          mav::Timesync reply;
          reply.tc1 = fc_time_us() * 1000;
          reply.ts1 = t->ts1;
          send(reply);
        }
      } else if (auto lt = mav::decode<mav::LandingTarget>(f)) {
        landing_targets.push_back(*lt);
        landing_target_age_us.push_back(fc_time_us() - static_cast<int64_t>(lt->time_usec));
      } else if (auto st = mav::decode<mav::Statustext>(f)) {
        status_texts.emplace_back(st->text.data(), strnlen(st->text.data(), st->text.size()));
      }
    });
  }

  render::Renderer renderer_;
  CameraMount mount_;
  render::Scene scene_;
  mav::Encoder encoder_{1, 1};
  mav::Parser parser_;
  std::unique_ptr<mav::Signing> signing_;
  std::map<uint16_t, uint8_t> last_sequence_;  // per system << 8 | component
  std::vector<uint8_t> to_companion_;
  long frames_queued_ = 0;
  int64_t next_heartbeat_us_ = 0;
  int64_t next_nav_us_ = 0;
  int64_t next_frame_us_ = 0;
};

}  // namespace perch::companion::testing
