// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/mavlink_endpoint.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace perch::fc {
namespace {

constexpr double kEarthRadius_m = 6378137.0;
constexpr uint16_t kSetModeMsgId = 11;
constexpr float kForceDisarmMagic = 21196.0f;

std::string param_name(const std::array<char, 16>& id) {
  size_t n = 0;
  while (n < id.size() && id[n] != '\0')
    ++n;
  return std::string(id.data(), n);
}

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

// 0: not sent.
uint64_t period_us(double hz) {
  return hz > 0 ? static_cast<uint64_t>(1e6 / hz) : 0;
}

constexpr uint16_t kCmdGetMessageInterval = 510;                // not in enums.xml
constexpr uint32_t kRadioStatusMsgId = 109, kRadioMsgId = 166;  // not in messages.xml
// MAV_DATA_STREAM groups (ArduCopter's assignment of these messages).
constexpr uint8_t kStreamAll = 0, kStreamExtendedStatus = 2, kStreamPosition = 6,
                  kStreamExtra1 = 10, kStreamExtra3 = 12;

}  // namespace

MavlinkEndpoint::MavlinkEndpoint(FlightController& fc, ParamStore& params,
                                 const EndpointConfig& cfg)
    : fc_(fc), params_(params), cfg_(cfg), encoder_(cfg.system_id, cfg.component_id) {
  auto init = [](uint32_t id, double hz) { return Stream{id, period_us(hz), period_us(hz), 0}; };
  streams_[kSysStatus] = init(mav::SysStatus::kId, cfg.sys_status_hz);
  streams_[kBattery] = init(mav::BatteryStatus::kId, cfg.battery_status_hz);
  streams_[kExtSysState] = init(mav::ExtendedSysState::kId, cfg.extended_sys_state_hz);
  streams_[kAttitude] = init(mav::Attitude::kId, cfg.attitude_hz);
  streams_[kLocal] = init(mav::LocalPositionNed::kId, cfg.local_position_hz);
  streams_[kGlobal] = init(mav::GlobalPositionInt::kId, cfg.global_position_hz);
  if (cfg.signing) {
    mav::SigningConfig sc;
    sc.key = cfg.signing->key;
    sc.link_id = cfg.signing->link_id;
    // ArduPilot's accept list on a channel other than 0.
    sc.accept_unsigned(kRadioStatusMsgId);
    sc.accept_unsigned(kRadioMsgId);
    signing_ = std::make_unique<mav::Signing>(sc, cfg.signing->start_timestamp);
    parser_.set_signing(signing_.get());
    encoder_.set_signing(signing_.get());
  }
}

MavlinkEndpoint::Stream* MavlinkEndpoint::stream(uint32_t msgid) {
  for (Stream& s : streams_)
    if (s.msgid == msgid) return &s;
  return nullptr;
}

std::optional<uint64_t> MavlinkEndpoint::stream_interval_us(uint32_t msgid) const {
  for (const Stream& s : streams_)
    if (s.msgid == msgid) return s.period_us;
  return std::nullopt;
}

bool MavlinkEndpoint::due(Stream& s, uint64_t now_us) {
  if (s.period_us == 0 || now_us < s.next_us) return false;
  s.next_us = now_us + s.period_us;
  return true;
}

CommandResult MavlinkEndpoint::set_message_interval(uint32_t msgid, float interval_us) {
  Stream* s = stream(msgid);
  if (!s || !std::isfinite(interval_us)) return CommandResult::denied;
  ++stats_.stream_requests_in;
  uint64_t period = 0;  // -1: stop
  if (interval_us == 0) {
    period = s->default_period_us;
  } else if (interval_us > 0) {
    // No faster than the 400 Hz loop.
    period = std::max<uint64_t>(2500, static_cast<uint64_t>(interval_us));
  }
  if (period != s->period_us) {
    s->period_us = period;
    s->next_us = 0;  // a changed rate starts at the next tick
  }
  return CommandResult::accepted;
}

void MavlinkEndpoint::handle_data_stream(const mav::RequestDataStream& r) {
  ++stats_.stream_requests_in;
  const uint64_t period =
      r.start_stop != 0 && r.req_message_rate > 0 ? period_us(r.req_message_rate) : 0;
  auto set = [&](size_t i) {
    if (streams_[i].period_us == period) return;
    streams_[i].period_us = period;
    streams_[i].next_us = 0;
  };
  const uint8_t g = r.req_stream_id;
  if (g == kStreamAll || g == kStreamExtendedStatus) set(kSysStatus);
  if (g == kStreamAll || g == kStreamPosition) {
    set(kLocal);
    set(kGlobal);
  }
  if (g == kStreamAll || g == kStreamExtra1) set(kAttitude);
  if (g == kStreamAll || g == kStreamExtra3) {
    set(kBattery);
    set(kExtSysState);
  }
}

void MavlinkEndpoint::send_autopilot_version() {
  mav::AutopilotVersion v;
  // MAV_PROTOCOL_CAPABILITY: MISSION_FLOAT 1, PARAM_FLOAT 2, COMMAND_INT 8,
  // SET_POSITION_TARGET_LOCAL_NED 128, MAVLINK2 8192.
  v.capabilities = 1 | 2 | 8 | 128 | 8192;
  v.flight_sw_version = (4u << 24) | (6u << 16) | (0u << 8) | 255u;  // "4.6.0 official"
  const char custom[8] = {'p', 'e', 'r', 'c', 'h', 'h', 'i', 'l'};
  if (cfg_.perch_version) std::memcpy(v.flight_custom_version.data(), custom, sizeof custom);
  send(v);
}

template <class M>
void MavlinkEndpoint::send(const M& m) {
  uint8_t buf[mav::kMaxFrameLength];
  const size_t n = encoder_.encode(m, buf, sizeof buf);
  out_.insert(out_.end(), buf, buf + n);
  stats_.bytes_out += n;
}

std::vector<uint8_t> MavlinkEndpoint::take_output() {
  std::vector<uint8_t> o;
  o.swap(out_);
  return o;
}

std::vector<ReceivedLandingTarget> MavlinkEndpoint::take_landing_targets() {
  std::vector<ReceivedLandingTarget> t;
  t.swap(targets_);
  return t;
}

void MavlinkEndpoint::receive(const uint8_t* data, size_t n, uint64_t now_us) {
  parser_.feed(data, n, [&](const mav::Frame& f) { handle(f, now_us); });
}

void MavlinkEndpoint::send_ack(uint16_t command, CommandResult r, const mav::Frame& f) {
  mav::CommandAck a;
  a.command = command;
  a.result = static_cast<uint8_t>(r);
  a.progress = 255;
  a.target_system = f.system_id;
  a.target_component = f.component_id;
  send(a);
}

void MavlinkEndpoint::send_param(size_t i) {
  mav::ParamValue v;
  const std::string& name = params_.info(i).name;
  std::memcpy(v.param_id.data(), name.data(), std::min(name.size(), v.param_id.size()));
  v.param_value = static_cast<float>(params_.get(i));
  v.param_type = static_cast<uint8_t>(mav::MavParamType::kReal32);
  v.param_count = static_cast<uint16_t>(params_.size());
  v.param_index = static_cast<uint16_t>(i);
  send(v);
}

void MavlinkEndpoint::handle(const mav::Frame& f, uint64_t now_us) {
  auto for_us = [&](uint8_t target_system) {
    return target_system == 0 || target_system == cfg_.system_id;
  };
  if (auto hb = mav::decode<mav::Heartbeat>(f)) {
    ++stats_.heartbeats_in;
    last_heartbeat_us_ = now_us;
  } else if (auto c = mav::decode<mav::CommandLong>(f)) {
    if (!for_us(c->target_system)) {
      ++stats_.ignored_messages;
      return;
    }
    ++stats_.commands_in;
    handle_command(*c, f);
  } else if (auto m = mav::decode<mav::SetMode>(f)) {
    if (!for_us(m->target_system)) {
      ++stats_.ignored_messages;
      return;
    }
    ++stats_.set_mode_in;
    CommandResult r = CommandResult::denied;
    if (m->base_mode & kModeFlagCustomModeEnabled) {
      const auto mode = mode_from_custom(m->custom_mode);
      r = mode ? fc_.set_mode(*mode) : CommandResult::failed;
    }
    send_ack(kSetModeMsgId, r, f);
  } else if (auto t = mav::decode<mav::SetPositionTargetLocalNed>(f)) {
    if (!for_us(t->target_system)) {
      ++stats_.ignored_messages;
      return;
    }
    ++stats_.position_targets_in;
    handle_position_target(*t);
  } else if (auto pl = mav::decode<mav::ParamRequestList>(f)) {
    if (!for_us(pl->target_system)) return;
    for (size_t i = 0; i < params_.size(); ++i)
      send_param(i);
  } else if (auto pr = mav::decode<mav::ParamRequestRead>(f)) {
    if (!for_us(pr->target_system)) return;
    ++stats_.param_reads_in;
    std::optional<size_t> i;
    if (pr->param_index >= 0 && static_cast<size_t>(pr->param_index) < params_.size())
      i = static_cast<size_t>(pr->param_index);
    else if (pr->param_index < 0)
      i = params_.find(param_name(pr->param_id));
    if (i) send_param(*i);
  } else if (auto ps = mav::decode<mav::ParamSet>(f)) {
    if (!for_us(ps->target_system)) return;
    ++stats_.param_sets_in;
    const std::string name = param_name(ps->param_id);
    const ParamSetResult r = params_.set(name, ps->param_value);
    if (r != ParamSetResult::ok) ++stats_.param_sets_rejected;
    // ArduPilot answers a set with the (possibly unchanged) value; an
    // unknown name gets no answer.
    if (const auto i = params_.find(name)) send_param(*i);
  } else if (auto ts = mav::decode<mav::Timesync>(f)) {
    if (ts->tc1 != 0) return;  // a reply to someone else's request
    mav::Timesync r;
    r.tc1 = static_cast<int64_t>(now_us) * 1000;
    r.ts1 = ts->ts1;
    r.target_system = f.system_id;
    r.target_component = f.component_id;
    send(r);
    ++stats_.timesync_replies;
  } else if (auto ds = mav::decode<mav::RequestDataStream>(f)) {
    if (!for_us(ds->target_system)) {
      ++stats_.ignored_messages;
      return;
    }
    handle_data_stream(*ds);
  } else if (auto lt = mav::decode<mav::LandingTarget>(f)) {
    ++stats_.landing_targets_in;
    targets_.push_back({now_us, *lt, f.system_id, f.component_id});
  } else {
    ++stats_.ignored_messages;
  }
}

void MavlinkEndpoint::handle_command(const mav::CommandLong& c, const mav::Frame& f) {
  CommandResult r = CommandResult::unsupported;
  switch (static_cast<mav::MavCmd>(c.command)) {
    case mav::MavCmd::kNavTakeoff:
      r = fc_.takeoff(c.param7);
      break;
    case mav::MavCmd::kNavLand:
      r = fc_.set_mode(Mode::land);
      break;
    case mav::MavCmd::kDoSetMode: {
      const uint32_t base = static_cast<uint32_t>(c.param1);
      if (!(base & kModeFlagCustomModeEnabled)) {
        r = CommandResult::denied;
      } else {
        const auto mode = mode_from_custom(static_cast<uint32_t>(c.param2));
        r = mode ? fc_.set_mode(*mode) : CommandResult::failed;
      }
      break;
    }
    case mav::MavCmd::kSetMessageInterval:
      if (!cfg_.message_interval_supported) {
        ++stats_.commands_unsupported;
        break;
      }
      r = set_message_interval(static_cast<uint32_t>(c.param1), c.param2);
      break;
    case mav::MavCmd::kRequestMessage:
      ++stats_.message_requests_in;
      if (static_cast<uint32_t>(c.param1) == mav::AutopilotVersion::kId) {
        send_ack(c.command, CommandResult::accepted, f);
        send_autopilot_version();
        return;
      }
      ++stats_.commands_unsupported;
      break;
    case mav::MavCmd::kComponentArmDisarm:
      if (c.param1 == 1.0f) {
        r = fc_.arm();
      } else if (c.param1 == 0.0f) {
        r = fc_.disarm(c.param2 == kForceDisarmMagic);
      } else {
        r = CommandResult::denied;
      }
      break;
    default:
      if (c.command == kCmdGetMessageInterval && cfg_.message_interval_supported) {
        const uint32_t id = static_cast<uint32_t>(c.param1);
        if (const auto p = stream_interval_us(id)) {
          send_ack(c.command, CommandResult::accepted, f);
          mav::MessageInterval mi;
          mi.message_id = static_cast<uint16_t>(id);
          mi.interval_us = *p == 0 ? -1 : static_cast<int32_t>(*p);
          send(mi);
          return;
        }
        r = CommandResult::denied;
        break;
      }
      ++stats_.commands_unsupported;
      break;
  }
  send_ack(c.command, r, f);
}

void MavlinkEndpoint::handle_position_target(const mav::SetPositionTargetLocalNed& t) {
  using Mask = mav::PositionTargetTypemask;
  auto ignored = [&](Mask m) { return (t.type_mask & static_cast<uint16_t>(m)) != 0; };
  const bool use_pos =
      !ignored(Mask::kXIgnore) && !ignored(Mask::kYIgnore) && !ignored(Mask::kZIgnore);
  const bool use_vel =
      !ignored(Mask::kVxIgnore) && !ignored(Mask::kVyIgnore) && !ignored(Mask::kVzIgnore);
  std::optional<double> yaw;
  if (!ignored(Mask::kYawIgnore)) yaw = t.yaw;
  const FcInput& nav = fc_.last_input();
  Eigen::Vector3d p(t.x, t.y, t.z), v(t.vx, t.vy, t.vz);
  const auto frame = static_cast<mav::MavFrame>(t.coordinate_frame);
  const double psi = yaw_of(nav.q_ned_body);
  const Eigen::Matrix3d r_yaw = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  switch (frame) {
    case mav::MavFrame::kLocalNed:
      break;
    case mav::MavFrame::kLocalOffsetNed:
    case mav::MavFrame::kBodyNed:
      p += nav.pos_ned_m;
      break;
    case mav::MavFrame::kBodyOffsetNed:
      p = nav.pos_ned_m + r_yaw * p;
      v = r_yaw * v;
      if (yaw) *yaw += psi;
      break;
    default:
      ++stats_.position_targets_rejected;
      return;
  }
  CommandResult r = CommandResult::denied;
  if (use_pos) {
    r = fc_.set_guided_position(p, yaw);
  } else if (use_vel) {
    r = fc_.set_guided_velocity(v, yaw);
  }
  if (r != CommandResult::accepted) ++stats_.position_targets_rejected;
}

void MavlinkEndpoint::tick(uint64_t now_us, const PowerInput& power) {
  const FcStatus& s = fc_.status();
  const FcInput& nav = fc_.last_input();
  const uint32_t t_ms = static_cast<uint32_t>(now_us / 1000);

  for (const StatusText& st : fc_.take_status_texts()) {
    mav::Statustext m;
    m.severity = st.severity;
    std::memcpy(m.text.data(), st.text.data(), std::min(st.text.size(), m.text.size()));
    send(m);
  }
  const uint8_t landed = static_cast<uint8_t>(s.landed_state);
  const bool landed_changed = landed != last_landed_state_;
  if (now_us >= next_heartbeat_us_) {
    next_heartbeat_us_ = now_us + 1000000;
    mav::Heartbeat hb;
    hb.type = cfg_.mav_type;
    hb.autopilot = static_cast<uint8_t>(mav::MavAutopilot::kArdupilotmega);
    hb.base_mode = base_mode(s.mode, s.armed);
    hb.custom_mode = static_cast<uint32_t>(s.mode);
    hb.system_status =
        static_cast<uint8_t>(s.armed ? mav::MavState::kActive : mav::MavState::kStandby);
    send(hb);
  }
  if (due(streams_[kSysStatus], now_us)) {
    mav::SysStatus ss;
    // Gyro, accel, absolute pressure, GPS, angular-rate control, attitude
    // stabilisation, yaw position, z/altitude control, xy position control,
    // motor outputs (MAV_SYS_STATUS_SENSOR bits).
    const uint32_t sensors =
        0x1 | 0x2 | 0x8 | 0x20 | 0x400 | 0x800 | 0x1000 | 0x2000 | 0x4000 | 0x8000;
    ss.onboard_control_sensors_present = sensors;
    ss.onboard_control_sensors_enabled = sensors;
    ss.onboard_control_sensors_health = nav.nav_healthy ? sensors : (sensors & ~0x20u);
    ss.load = 250;
    ss.voltage_battery = static_cast<uint16_t>(std::lround(power.voltage_v * 1000));
    ss.current_battery =
        static_cast<int16_t>(power.current_a < 0 ? -1 : std::lround(power.current_a * 100));
    ss.battery_remaining =
        static_cast<int8_t>(power.remaining < 0 ? -1 : std::lround(power.remaining * 100));
    ss.errors_comm = static_cast<uint16_t>(std::min<uint32_t>(parser_.stats().rejected(), 65535));
    send(ss);
  }
  if (due(streams_[kBattery], now_us)) {
    mav::BatteryStatus b;
    b.id = 0;
    b.battery_function = 1;  // MAV_BATTERY_FUNCTION_ALL
    b.type = 1;              // MAV_BATTERY_TYPE_LIPO
    b.temperature = INT16_MAX;
    b.voltages.fill(UINT16_MAX);
    const double cell_v = power.voltage_v / std::max(1, cfg_.battery_cells);
    for (int i = 0; i < cfg_.battery_cells && i < 10; ++i)
      b.voltages[static_cast<size_t>(i)] = static_cast<uint16_t>(std::lround(cell_v * 1000));
    b.current_battery =
        static_cast<int16_t>(power.current_a < 0 ? -1 : std::lround(power.current_a * 100));
    b.current_consumed =
        power.consumed_mah < 0 ? -1 : static_cast<int32_t>(std::lround(power.consumed_mah));
    b.energy_consumed = -1;
    b.battery_remaining =
        static_cast<int8_t>(power.remaining < 0 ? -1 : std::lround(power.remaining * 100));
    send(b);
  }
  Stream& ess = streams_[kExtSysState];
  if (due(ess, now_us) || (ess.period_us != 0 && landed_changed)) {
    // EXTENDED_SYS_STATE at its rate and at once on every landed-state change.
    ess.next_us = now_us + ess.period_us;
    mav::ExtendedSysState e;
    e.landed_state = landed;
    send(e);
    last_landed_state_ = landed;
  }
  if (due(streams_[kAttitude], now_us)) {
    const Eigen::Quaterniond& q = nav.q_ned_body;
    mav::Attitude a;
    a.time_boot_ms = t_ms;
    a.roll = static_cast<float>(
        std::atan2(2 * (q.w() * q.x() + q.y() * q.z()), 1 - 2 * (q.x() * q.x() + q.y() * q.y())));
    a.pitch =
        static_cast<float>(std::asin(std::clamp(2 * (q.w() * q.y() - q.z() * q.x()), -1.0, 1.0)));
    a.yaw = static_cast<float>(yaw_of(q));
    a.rollspeed = static_cast<float>(nav.gyro_body_radps.x());
    a.pitchspeed = static_cast<float>(nav.gyro_body_radps.y());
    a.yawspeed = static_cast<float>(nav.gyro_body_radps.z());
    send(a);
  }
  if (due(streams_[kLocal], now_us)) {
    mav::LocalPositionNed l;
    l.time_boot_ms = t_ms;
    l.x = static_cast<float>(nav.pos_ned_m.x());
    l.y = static_cast<float>(nav.pos_ned_m.y());
    l.z = static_cast<float>(nav.pos_ned_m.z());
    l.vx = static_cast<float>(nav.vel_ned_mps.x());
    l.vy = static_cast<float>(nav.vel_ned_mps.y());
    l.vz = static_cast<float>(nav.vel_ned_mps.z());
    send(l);
  }
  if (due(streams_[kGlobal], now_us)) {
    const double lat0 = cfg_.home_lat_deg * M_PI / 180;
    const double lat = cfg_.home_lat_deg + nav.pos_ned_m.x() / kEarthRadius_m * 180 / M_PI;
    const double lon =
        cfg_.home_lon_deg + nav.pos_ned_m.y() / (kEarthRadius_m * std::cos(lat0)) * 180 / M_PI;
    mav::GlobalPositionInt g;
    g.time_boot_ms = t_ms;
    g.lat = static_cast<int32_t>(std::lround(lat * 1e7));
    g.lon = static_cast<int32_t>(std::lround(lon * 1e7));
    g.alt = static_cast<int32_t>(std::lround((cfg_.home_alt_amsl_m - nav.pos_ned_m.z()) * 1000));
    g.relative_alt =
        static_cast<int32_t>(std::lround((s.home_ned_m.z() - nav.pos_ned_m.z()) * 1000));
    g.vx = static_cast<int16_t>(std::lround(nav.vel_ned_mps.x() * 100));
    g.vy = static_cast<int16_t>(std::lround(nav.vel_ned_mps.y() * 100));
    g.vz = static_cast<int16_t>(std::lround(nav.vel_ned_mps.z() * 100));
    double hdg = yaw_of(nav.q_ned_body) * 180 / M_PI;
    if (hdg < 0) hdg += 360;
    g.hdg = static_cast<uint16_t>(std::lround(hdg * 100) % 36000);
    send(g);
  }
}

}  // namespace perch::fc
