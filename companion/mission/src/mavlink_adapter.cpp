// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/mavlink_adapter.hpp"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace perch::mission {

namespace {

constexpr std::uint32_t kPrearmCheckBit = 0x10000000U;  // MAV_SYS_STATUS_PREARM_CHECK

// The FC's precision landing giving up on the target: ArduCopter's "PrecLand:
// Init Failed" (LAND without an acquired target: it lands where it is), and
// "PrecLand: Target Lost" (hil/fc ac_precland.hpp prints both).
bool precland_lost_text(const std::string& t) {
  return t.rfind("PrecLand: Init Failed", 0) == 0 || t.rfind("PrecLand: Target Lost", 0) == 0;
}

template <typename E>
constexpr auto raw(E e) {
  return static_cast<std::underlying_type_t<E>>(e);
}

}  // namespace

MavlinkAdapter::MavlinkAdapter(MavlinkAdapterConfig config) : config_(config) {}

void MavlinkAdapter::on_frame(const mav::Frame& f, std::uint64_t now_us) {
  const bool from_fc =
      f.system_id == config_.target_system && f.component_id == config_.target_component;
  if (auto hb = mav::decode<mav::Heartbeat>(f)) {
    if (!from_fc || hb->autopilot == raw(mav::MavAutopilot::kInvalid)) {
      ++stats_.foreign_heartbeats;
      return;
    }
    ++stats_.heartbeats;
    last_heartbeat_us_ = now_us;
    armed_ = (hb->base_mode & raw(mav::MavModeFlag::kSafetyArmed)) != 0;
    custom_mode_ = hb->custom_mode;
    system_status_ = hb->system_status;
    return;
  }
  if (!from_fc) return;
  if (auto s = mav::decode<mav::SysStatus>(f)) {
    battery_pct_ =
        s->battery_remaining >= 0 ? std::optional<float>(s->battery_remaining) : std::nullopt;
    prearm_reported_ = (s->onboard_control_sensors_present & kPrearmCheckBit) != 0;
    prearm_healthy_ = (s->onboard_control_sensors_health & kPrearmCheckBit) != 0;
  } else if (auto p = mav::decode<mav::LocalPositionNed>(f)) {
    pos_ned_m_ = std::array<float, 3>{p->x, p->y, p->z};
    pos_time_us_ = now_us;
  } else if (auto a = mav::decode<mav::Attitude>(f)) {
    yaw_rad_ = a->yaw;
  } else if (auto st = mav::decode<mav::Statustext>(f)) {
    const auto end = std::find(st->text.begin(), st->text.end(), '\0');
    const std::string text(st->text.begin(), end);
    if (precland_lost_text(text)) {
      ++stats_.precland_lost;
      precland_lost_ = text;
    }
  } else if (auto e = mav::decode<mav::ExtendedSysState>(f)) {
    on_ground_ = e->landed_state == raw(mav::MavLandedState::kOnGround);
  } else if (auto k = mav::decode<mav::CommandAck>(f)) {
    // Old autopilots leave the target fields 0 (broadcast): accept those too.
    const bool for_us = (k->target_system == 0 || k->target_system == config_.own_system) &&
                        (k->target_component == 0 || k->target_component == config_.own_component);
    if (!for_us) {
      ++stats_.foreign_acks;
      return;
    }
    ++stats_.acks;
    AckResult result = AckResult::kFailed;
    if (k->result <= raw(mav::MavResult::kCancelled)) {
      result = static_cast<AckResult>(k->result);
    } else {
      ++stats_.unmapped_results;
    }
    acks_.push_back(CommandAck{k->command, result});
    if (result != AckResult::kInProgress) confirmation_.erase(k->command);
  }
}

StepInput MavlinkAdapter::take_input(std::uint64_t now_us) {
  StepInput in;
  in.link.last_heartbeat_us = last_heartbeat_us_;
  VehicleStatus& v = in.vehicle;
  v.armed = armed_;
  v.custom_mode = custom_mode_;
  const bool state_ok = system_status_ == raw(mav::MavState::kStandby) ||
                        system_status_ == raw(mav::MavState::kActive);
  v.ready = last_heartbeat_us_ != 0 && state_ok && (!prearm_reported_ || prearm_healthy_);
  v.on_ground = on_ground_.value_or(!armed_);
  if (pos_ned_m_ && now_us >= pos_time_us_ &&
      now_us - pos_time_us_ <= config_.position_timeout_us) {
    v.pos_ned_m = pos_ned_m_;
  }
  v.yaw_rad = yaw_rad_;
  v.battery_remaining_pct = battery_pct_;
  in.acks = std::move(acks_);
  acks_.clear();
  in.fc_precland_lost = std::move(precland_lost_);
  precland_lost_.reset();
  return in;
}

template <class M>
void MavlinkAdapter::put(const M& msg, mav::Encoder& encoder, std::vector<std::uint8_t>& out) {
  std::uint8_t frame[mav::kMaxFrameLength];
  const std::size_t n = encoder.encode(msg, frame, sizeof frame);
  out.insert(out.end(), frame, frame + n);
}

void MavlinkAdapter::command(std::uint16_t cmd, float p1, float p2, float p7, mav::Encoder& encoder,
                             std::vector<std::uint8_t>& out) {
  mav::CommandLong c;
  c.target_system = config_.target_system;
  c.target_component = config_.target_component;
  c.command = cmd;
  // MAVLink: confirmation is 0 on the first transmission and counts re-sends.
  auto it = confirmation_.find(cmd);
  if (it == confirmation_.end()) {
    confirmation_[cmd] = 0;
    c.confirmation = 0;
  } else {
    it->second = std::min(255, it->second + 1);
    c.confirmation = static_cast<std::uint8_t>(it->second);
    ++stats_.resends;
  }
  c.param1 = p1;
  c.param2 = p2;
  c.param7 = p7;
  ++stats_.commands_sent;
  put(c, encoder, out);
}

std::vector<std::uint8_t> MavlinkAdapter::encode(const Intents& intents, std::uint64_t now_us,
                                                 mav::Encoder& encoder) {
  std::vector<std::uint8_t> out;
  if (!sent_own_heartbeat_ || now_us - last_own_heartbeat_us_ >= config_.heartbeat_period_us) {
    mav::Heartbeat hb;
    hb.type = raw(mav::MavType::kOnboardController);
    hb.autopilot = raw(mav::MavAutopilot::kInvalid);
    hb.system_status = raw(mav::MavState::kActive);
    put(hb, encoder, out);
    last_own_heartbeat_us_ = now_us;
    sent_own_heartbeat_ = true;
  }
  for (const Intent& intent : intents) {
    if (const auto* m = std::get_if<SetModeIntent>(&intent)) {
      command(raw(mav::MavCmd::kDoSetMode),
              static_cast<float>(raw(mav::MavModeFlag::kCustomModeEnabled)),
              static_cast<float>(static_cast<std::uint32_t>(m->mode)), 0.0F, encoder, out);
    } else if (const auto* a = std::get_if<ArmDisarmIntent>(&intent)) {
      command(raw(mav::MavCmd::kComponentArmDisarm), a->arm ? 1.0F : 0.0F, 0.0F, 0.0F, encoder,
              out);
    } else if (const auto* t = std::get_if<TakeoffIntent>(&intent)) {
      command(raw(mav::MavCmd::kNavTakeoff), 0.0F, 0.0F, t->altitude_m, encoder, out);
    } else if (const auto* p = std::get_if<PositionTargetIntent>(&intent)) {
      mav::SetPositionTargetLocalNed s;
      s.time_boot_ms = static_cast<std::uint32_t>(now_us / 1000U);
      s.target_system = config_.target_system;
      s.target_component = config_.target_component;
      s.coordinate_frame = raw(mav::MavFrame::kLocalNed);
      // Position, velocity feed-forward and yaw; no acceleration, no yaw rate.
      s.type_mask = raw(mav::PositionTargetTypemask::kAxIgnore) |
                    raw(mav::PositionTargetTypemask::kAyIgnore) |
                    raw(mav::PositionTargetTypemask::kAzIgnore) |
                    raw(mav::PositionTargetTypemask::kYawRateIgnore);
      s.x = p->pos_ned_m[0];
      s.y = p->pos_ned_m[1];
      s.z = p->pos_ned_m[2];
      s.vx = p->vel_ned_mps[0];
      s.vy = p->vel_ned_mps[1];
      s.vz = p->vel_ned_mps[2];
      s.yaw = p->yaw_rad;
      ++stats_.position_targets_sent;
      put(s, encoder, out);
    } else if (const auto* st = std::get_if<StatusTextIntent>(&intent)) {
      // MAVLink 2: a text longer than one message goes in chunks of 50
      // characters with one non-zero id and chunk_seq 0, 1, ...; the last
      // chunk is the one shorter than 50 (zero-filled, so NUL-terminated).
      const std::size_t chunk = mav::Statustext{}.text.size();
      const bool chunked = st->text.size() > chunk;
      std::uint16_t id = 0;
      if (chunked) {
        ++stats_.status_texts_chunked;
        if (++text_id_ == 0) ++text_id_;
        id = text_id_;
      }
      for (std::size_t off = 0, seq = 0; off == 0 || off < st->text.size(); off += chunk, ++seq) {
        mav::Statustext text;
        text.severity = static_cast<std::uint8_t>(st->severity);
        const std::size_t n = std::min(chunk, st->text.size() - off);
        std::memcpy(text.text.data(), st->text.data() + off, n);
        text.id = id;
        text.chunk_seq = static_cast<std::uint8_t>(seq);
        put(text, encoder, out);
        if (!chunked) break;
      }
    }
  }
  return out;
}

}  // namespace perch::mission
