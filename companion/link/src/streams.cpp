// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/streams.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace perch::companion {

namespace {

constexpr uint16_t kSetMessageInterval = 511;  // MAV_CMD_SET_MESSAGE_INTERVAL
constexpr uint16_t kRequestMessage = 512;      // MAV_CMD_REQUEST_MESSAGE
constexpr char kPerchVersion[8] = {'p', 'e', 'r', 'c', 'h', 'h', 'i', 'l'};

std::string hz(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f Hz", v);
  return buf;
}

}  // namespace

const char* to_string(AutopilotProfile profile) {
  switch (profile) {
    case AutopilotProfile::kUnknown:
      return "unknown";
    case AutopilotProfile::kArduPilot:
      return "ardupilot";
    case AutopilotProfile::kPx4:
      return "px4";
    case AutopilotProfile::kPerch:
      return "perch";
  }
  return "?";
}

bool honours_time_usec(AutopilotProfile profile) {
  // PX4 maps LANDING_TARGET.time_usec through its own TIMESYNC; perch's
  // firmware fuses at it. ArduPilot (and anything unknown) fuses at arrival
  // minus PLND_LAG.
  return profile == AutopilotProfile::kPx4 || profile == AutopilotProfile::kPerch;
}

const char* to_string(StreamMethod method) {
  switch (method) {
    case StreamMethod::kNone:
      return "not asked";
    case StreamMethod::kMessageInterval:
      return "SET_MESSAGE_INTERVAL";
    case StreamMethod::kDataStream:
      return "REQUEST_DATA_STREAM";
  }
  return "?";
}

std::vector<WantedStream> run_streams() {
  return {
      {mav::Attitude::kId, "ATTITUDE", 50.0, DataStream::kExtra1},
      {mav::LocalPositionNed::kId, "LOCAL_POSITION_NED", 20.0, DataStream::kPosition},
  };
}

std::vector<WantedStream> mission_streams() {
  std::vector<WantedStream> s = run_streams();
  s.push_back({mav::SysStatus::kId, "SYS_STATUS", 1.0, DataStream::kExtendedStatus});
  s.push_back({mav::ExtendedSysState::kId, "EXTENDED_SYS_STATE", 1.0, DataStream::kExtra3});
  return s;
}

StreamRequester::StreamRequester(StreamConfig config) : config_(std::move(config)) {
  for (const WantedStream& w : config_.wanted) {
    StreamStatus s;
    s.wanted = w;
    status_.push_back(s);
  }
  counts_.assign(status_.size(), 0);
  asked_at_us_.assign(status_.size(), 0);
  asked_.assign(status_.size(), false);
  reported_missing_.assign(status_.size(), false);
}

void StreamRequester::restart() {
  ++counters_.restarts;
  std::fill(asked_.begin(), asked_.end(), false);
  std::fill(counts_.begin(), counts_.end(), 0);
  for (StreamStatus& s : status_) {
    s.acknowledged = false;
    s.method = StreamMethod::kNone;
  }
  pending_ = -1;
  ack_result_.reset();
  window_start_us_ = -1;
  version_asked_ = false;
}

void StreamRequester::on_frame(const mav::Frame& frame, int64_t /*now_us*/) {
  for (std::size_t i = 0; i < status_.size(); ++i)
    if (status_[i].wanted.msgid == frame.msgid) ++counts_[i];
  if (auto hb = mav::decode<mav::Heartbeat>(frame)) {
    fc_autopilot_ = hb->autopilot;
  } else if (auto v = mav::decode<mav::AutopilotVersion>(frame)) {
    perch_version_ = std::memcmp(v->flight_custom_version.data(), kPerchVersion, 8) == 0;
  } else if (auto a = mav::decode<mav::CommandAck>(frame)) {
    if (a->command == kSetMessageInterval && pending_ >= 0) ack_result_ = a->result;
  }
  if (perch_version_) {
    profile_ = AutopilotProfile::kPerch;
  } else if (fc_autopilot_ == static_cast<uint8_t>(mav::MavAutopilot::kArdupilotmega)) {
    profile_ = AutopilotProfile::kArduPilot;
  } else if (fc_autopilot_ == static_cast<uint8_t>(mav::MavAutopilot::kPx4)) {
    profile_ = AutopilotProfile::kPx4;
  }
}

void StreamRequester::send_interval(std::size_t i, int64_t now_us, Endpoint& out) {
  StreamStatus& s = status_[i];
  mav::CommandLong c;
  c.target_system = fc_system_;
  c.target_component = fc_component_;
  c.command = kSetMessageInterval;
  c.confirmation = static_cast<uint8_t>(pending_attempts_);
  c.param1 = static_cast<float>(s.wanted.msgid);
  c.param2 = static_cast<float>(std::lround(1e6 / s.wanted.rate_hz));
  out.send(c);
  ++s.requests;
  ++counters_.interval_requests;
  s.method = StreamMethod::kMessageInterval;
  pending_ = static_cast<int>(i);
  pending_deadline_us_ = now_us + config_.ack_timeout_us;
  asked_at_us_[i] = now_us;
  asked_[i] = true;
}

void StreamRequester::send_data_stream(std::size_t i, int64_t now_us, Endpoint& out) {
  StreamStatus& s = status_[i];
  mav::RequestDataStream r;
  r.target_system = fc_system_;
  r.target_component = fc_component_;
  r.req_stream_id = static_cast<uint8_t>(s.wanted.group);
  // The group's rate applies to all its messages: the fastest wanted one's,
  // so that falling back for one stream never slows another.
  double rate_hz = 1.0;
  for (const StreamStatus& o : status_)
    if (o.wanted.group == s.wanted.group) rate_hz = std::max(rate_hz, o.wanted.rate_hz);
  r.req_message_rate = static_cast<uint16_t>(std::lround(rate_hz));
  r.start_stop = 1;
  out.send(r);
  ++s.requests;
  ++counters_.data_stream_requests;
  s.method = StreamMethod::kDataStream;
  asked_at_us_[i] = now_us;
  asked_[i] = true;
}

void StreamRequester::poll(int64_t now_us, uint8_t fc_system, uint8_t fc_component, Endpoint& out) {
  fc_system_ = fc_system;
  fc_component_ = fc_component;
  if (!version_asked_) {
    mav::CommandLong c;
    c.target_system = fc_system;
    c.target_component = fc_component;
    c.command = kRequestMessage;
    c.param1 = static_cast<float>(mav::AutopilotVersion::kId);
    out.send(c);
    version_asked_ = true;
  }
  // The pending SET_MESSAGE_INTERVAL: answered, refused or timed out.
  if (pending_ >= 0) {
    const auto i = static_cast<std::size_t>(pending_);
    if (ack_result_) {
      const bool accepted = *ack_result_ == static_cast<int>(mav::MavResult::kAccepted);
      ack_result_.reset();
      pending_ = -1;
      if (accepted) {
        status_[i].acknowledged = true;
      } else {
        ++counters_.refused;
        send_data_stream(i, now_us, out);
      }
    } else if (now_us >= pending_deadline_us_) {
      ++counters_.timeouts;
      if (++pending_attempts_ < config_.attempts) {
        send_interval(i, now_us, out);
      } else {
        pending_ = -1;
        send_data_stream(i, now_us, out);
      }
    }
  }
  // The next stream not asked yet (one SET_MESSAGE_INTERVAL at a time).
  if (pending_ < 0) {
    for (std::size_t i = 0; i < status_.size(); ++i) {
      if (asked_[i]) continue;
      pending_attempts_ = 0;
      send_interval(i, now_us, out);
      break;
    }
  }
  measure(now_us);
  // Missing after settling: ask again, now and then.
  if (pending_ < 0) {
    for (std::size_t i = 0; i < status_.size(); ++i) {
      if (status_[i].missing && now_us - asked_at_us_[i] >= config_.rerequest_us) {
        pending_attempts_ = 0;
        send_interval(i, now_us, out);
        break;
      }
    }
  }
}

void StreamRequester::measure(int64_t now_us) {
  if (window_start_us_ < 0) {
    window_start_us_ = now_us;
    return;
  }
  const int64_t span = now_us - window_start_us_;
  if (span < config_.window_us) return;
  for (std::size_t i = 0; i < status_.size(); ++i) {
    StreamStatus& s = status_[i];
    s.measured_hz = static_cast<double>(counts_[i]) * 1e6 / static_cast<double>(span);
    counts_[i] = 0;
    const bool settled = asked_[i] && now_us - asked_at_us_[i] >= config_.settle_us;
    if (!settled) continue;
    s.missing = s.measured_hz < config_.min_fraction * s.wanted.rate_hz;
    if (s.missing != reported_missing_[i]) {
      reported_missing_[i] = s.missing;
      reports_.push_back(s.missing ? "stream " + s.wanted.name + " missing: " + hz(s.measured_hz) +
                                         " of " + hz(s.wanted.rate_hz) + " wanted (asked with " +
                                         to_string(s.method) + ")"
                                   : "stream " + s.wanted.name + ": " + hz(s.measured_hz));
    }
  }
  window_start_us_ = now_us;
}

std::vector<std::string> StreamRequester::missing() const {
  std::vector<std::string> out;
  for (const StreamStatus& s : status_)
    if (s.missing) out.push_back(s.wanted.name);
  return out;
}

std::vector<std::string> StreamRequester::take_reports() {
  std::vector<std::string> out;
  out.swap(reports_);
  return out;
}

}  // namespace perch::companion
