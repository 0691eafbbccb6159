// SPDX-License-Identifier: BSD-3-Clause
// A kinematic stand-in for an ArduCopter flight controller and the vision
// pipeline, for driving the pure mission core in unit tests. It obeys the
// mission's intents the way ArduCopter does (GUIDED position targets, takeoff,
// LAND descends and disarms on touchdown; home is where it armed, take-off
// climbs above it, RTL climbs, flies there and lands),
// answers COMMAND_ACK, and "sees" a pad when it is inside the camera cone.
// Faults are switches: refuse or ignore commands, occlude a pad, drop the
// heartbeat, drain the battery. Time advances only through step().
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "perch/mission/inputs.hpp"
#include "perch/mission/intents.hpp"
#include "perch/mission/mission.hpp"

namespace perch::mission::testing {

struct FakePad {
  std::vector<int> tag_ids;
  Vec3f pos_ned_m;
  float yaw_rad = 0.0F;
  bool visible = true;  // false: occluded / missing
};

class FakeCopter {
 public:
  static constexpr std::uint64_t kSimTimeLimitUs = 3'600'000'000ULL;

  // Behaviour switches.
  std::map<std::uint16_t, AckResult> refuse;  // command -> result sent instead of ACCEPTED
  std::map<std::uint16_t, bool> ignore;       // command -> no ack and no effect
  std::vector<CopterMode> refuse_modes;       // SET_MODE to these -> DENIED
  bool heartbeat = true;
  bool time_synced = true;
  bool camera = true;
  bool ready = true;
  Autopilot autopilot = Autopilot::kUnknown;  // as the companion identified it
  float battery_drain_pct_per_s = 0.05F;
  float max_speed_mps = 2.0F;
  float noise_m = 0.0F;  // pad position noise (uniform +-)
  // Vertical navigation bias: a take-off stops this far short of its p7.
  float takeoff_shortfall_m = 0.0F;

  std::vector<FakePad> pads;
  Vec3f pos_ned_m{0, 0, 0};
  float yaw_rad = 0.0F;
  bool armed = false;
  bool on_ground = true;
  CopterMode mode = CopterMode::kStabilize;
  float battery_pct = 100.0F;
  std::uint64_t now_us = 1'000'000;
  // ArduCopter's home: set where the vehicle arms; take-off altitude and RTL
  // are relative to it.
  Vec3f home_ned_m{0, 0, 0};
  std::vector<float> takeoff_altitudes_m;  // every p7 obeyed

  std::vector<Intent> all_intents;  // everything the mission ever asked
  std::vector<Transition> transitions;

  // Build the input for the next mission step.
  StepInput input() {
    StepInput in;
    if (heartbeat) last_heartbeat_us_ = now_us;
    in.link.last_heartbeat_us = last_heartbeat_us_;
    in.link.last_frame_us = camera ? now_us : 0;
    in.link.time_synced = time_synced;
    in.link.autopilot = autopilot;
    in.vehicle.armed = armed;
    in.vehicle.custom_mode = static_cast<std::uint32_t>(mode);
    in.vehicle.ready = ready;
    in.vehicle.on_ground = on_ground;
    in.vehicle.pos_ned_m = pos_ned_m;
    in.vehicle.yaw_rad = yaw_rad;
    in.vehicle.battery_remaining_pct = battery_pct;
    in.acks = std::move(pending_acks_);
    pending_acks_.clear();
    for (const FakePad& pad : pads) {
      if (!pad.visible || !camera) continue;
      const float h = pad.pos_ned_m[2] - pos_ned_m[2];
      const float d = std::hypot(pad.pos_ned_m[0] - pos_ned_m[0], pad.pos_ned_m[1] - pos_ned_m[1]);
      if (h < 0.15F || d > 0.35F * h) continue;  // ~40 deg cone, blind when too close
      PadObservation obs;
      obs.capture_time_us = now_us;
      obs.tag_ids = pad.tag_ids;
      obs.pad_pos_ned_m = pad.pos_ned_m;
      if (noise_m > 0.0F) {
        std::uniform_real_distribution<float> u(-noise_m, noise_m);
        for (float& c : obs.pad_pos_ned_m)
          c += u(rng_);
      }
      obs.pad_yaw_rad = pad.yaw_rad;
      in.pads.push_back(obs);
    }
    return in;
  }

  // Run one mission step and the vehicle for dt_s.
  StepOutput step(Mission& mission, float dt_s, StepInput in) {
    // A test that waits for a state that never comes fails instead of hanging.
    if (now_us > kSimTimeLimitUs) {
      throw std::runtime_error(std::string("simulated time limit reached in state ") +
                               to_string(mission.state()));
    }
    StepOutput out = mission.step(now_us, in);
    for (const Intent& intent : out.intents)
      apply(intent);
    all_intents.insert(all_intents.end(), out.intents.begin(), out.intents.end());
    transitions.insert(transitions.end(), out.transitions.begin(), out.transitions.end());
    advance(dt_s);
    now_us += static_cast<std::uint64_t>(std::llround(dt_s * 1e6F));
    return out;
  }
  StepOutput step(Mission& mission, float dt_s = 0.05F) { return step(mission, dt_s, input()); }

  // For driving the vehicle through another boundary (the MAVLink adapter):
  // obey one intent, take the acks it produced, move for dt_s.
  void obey(const Intent& intent) { apply(intent); }
  std::vector<CommandAck> take_acks() {
    std::vector<CommandAck> a = std::move(pending_acks_);
    pending_acks_.clear();
    return a;
  }
  void move(float dt_s) {
    advance(dt_s);
    now_us += static_cast<std::uint64_t>(std::llround(dt_s * 1e6F));
  }

  // Step until the mission finishes or `limit_s` of simulated time passes.
  bool run(Mission& mission, float limit_s, float dt_s = 0.05F) {
    const std::uint64_t end = now_us + static_cast<std::uint64_t>(limit_s * 1e6F);
    while (!mission.finished() && now_us < end)
      step(mission, dt_s);
    return mission.finished();
  }

  bool visited(State s) const {
    for (const Transition& t : transitions) {
      if (t.to == s) return true;
    }
    return false;
  }

  template <typename T>
  int count() const {
    int n = 0;
    for (const Intent& i : all_intents)
      n += std::holds_alternative<T>(i) ? 1 : 0;
    return n;
  }

 private:
  void ack(std::uint16_t command, AckResult result) { pending_acks_.push_back({command, result}); }

  void apply(const Intent& intent) {
    const std::uint16_t cmd = ack_command_of(intent);
    if (cmd != 0) {
      if (ignore.count(cmd) != 0 && ignore[cmd]) return;
      if (refuse.count(cmd) != 0) return ack(cmd, refuse[cmd]);
    }
    if (const auto* m = std::get_if<SetModeIntent>(&intent)) {
      if (std::find(refuse_modes.begin(), refuse_modes.end(), m->mode) != refuse_modes.end()) {
        return ack(cmd, AckResult::kDenied);
      }
      mode = m->mode;
      if (mode == CopterMode::kGuided) target_ = pos_ned_m;
      ack(cmd, AckResult::kAccepted);
    } else if (const auto* a = std::get_if<ArmDisarmIntent>(&intent)) {
      if (a->arm && !ready) return ack(cmd, AckResult::kFailed);
      if (a->arm && !armed) home_ned_m = pos_ned_m;
      armed = a->arm;
      ack(cmd, AckResult::kAccepted);
    } else if (const auto* t = std::get_if<TakeoffIntent>(&intent)) {
      if (!armed || mode != CopterMode::kGuided || !on_ground) return ack(cmd, AckResult::kFailed);
      target_ = {pos_ned_m[0], pos_ned_m[1], home_ned_m[2] - t->altitude_m + takeoff_shortfall_m};
      takeoff_altitudes_m.push_back(t->altitude_m);
      on_ground = false;
      ack(cmd, AckResult::kAccepted);
    } else if (const auto* p = std::get_if<PositionTargetIntent>(&intent)) {
      if (mode == CopterMode::kGuided && !on_ground) {
        target_ = p->pos_ned_m;
        target_yaw_ = p->yaw_rad;
      }
    }
  }

  float ground_z(const Vec3f& p) const {
    for (const FakePad& pad : pads) {
      if (std::hypot(pad.pos_ned_m[0] - p[0], pad.pos_ned_m[1] - p[1]) < 0.3F) {
        return pad.pos_ned_m[2];
      }
    }
    return 0.0F;
  }

  void move_toward(const Vec3f& target, float dt_s) {
    const float d = distance_m(target, pos_ned_m);
    const float step = max_speed_mps * dt_s;
    if (d <= step) {
      pos_ned_m = target;
      return;
    }
    for (int k = 0; k < 3; ++k)
      pos_ned_m[k] += (target[k] - pos_ned_m[k]) / d * step;
  }

  void descend(float dt_s) {
    pos_ned_m[2] += 0.5F * dt_s;
    const float g = ground_z(pos_ned_m);
    if (pos_ned_m[2] >= g) {
      pos_ned_m[2] = g;
      on_ground = true;
      armed = false;  // ArduCopter disarms after landing
    }
  }

  void advance(float dt_s) {
    if (armed && !on_ground) battery_pct -= battery_drain_pct_per_s * dt_s;
    if (!armed || on_ground) return;
    switch (mode) {
      case CopterMode::kGuided:
        move_toward(target_, dt_s);
        yaw_rad += std::clamp(wrap_pi(target_yaw_ - yaw_rad), -1.0F * dt_s, 1.0F * dt_s);
        break;
      case CopterMode::kLand:
        descend(dt_s);
        break;
      case CopterMode::kRtl:
        if (std::hypot(pos_ned_m[0] - home_ned_m[0], pos_ned_m[1] - home_ned_m[1]) > 0.05F) {
          move_toward({home_ned_m[0], home_ned_m[1], std::min(pos_ned_m[2], home_ned_m[2] - 3.0F)},
                      dt_s);
        } else {
          descend(dt_s);
        }
        break;
      default:
        break;
    }
  }

  std::vector<CommandAck> pending_acks_;
  std::uint64_t last_heartbeat_us_ = 0;
  Vec3f target_{0, 0, 0};
  float target_yaw_ = 0.0F;
  std::mt19937 rng_{7};
};

}  // namespace perch::mission::testing
