// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/plnd_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "perch/companion/link_core.hpp"

namespace perch::companion {

namespace {

std::string name_of(const std::array<char, 16>& id) {
  std::size_t n = 0;
  while (n < id.size() && id[n] != '\0')
    ++n;
  return std::string(id.data(), n);
}

std::string with_unit(double v, const std::string& unit) {
  return param_value_text(v) + (unit.empty() ? "" : " " + unit);
}

}  // namespace

std::string param_value_text(double v) {
  char buf[32];
  for (int decimals = 0; decimals <= 9; ++decimals) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    if (std::fabs(std::strtod(buf, nullptr) - v) <= 1e-9 * std::max(1.0, std::fabs(v))) break;
  }
  return buf;
}

std::vector<PlndRule> plnd_rules(const PlndExpectation& e) {
  std::vector<PlndRule> r;
  r.push_back({"PLND_ENABLED", 1, 0, "", "precision landing must be on", false});
  r.push_back({"PLND_TYPE", 1, 0, "", "1 is MAVLink: LANDING_TARGET from the companion", true});
  r.push_back({"PLND_EST_TYPE", 1, 0, "",
               "1 is the Kalman filter; 0 (raw sensor) follows every measurement's jitter", false});
  if (e.lag_s) {
    char why[120];
    std::snprintf(why, sizeof why,
                  "the companion holds each LANDING_TARGET to %lld ms after capture, plus the "
                  "serial transit",
                  static_cast<long long>(e.hold_latency_us / 1000));
    // ArduCopter keeps round(PLND_LAG * 400) inertial slots: a 2.5 ms grain.
    r.push_back({"PLND_LAG", *e.lag_s, 0.0025, "s", why, true});
  }
  const char* axes[3] = {"X", "Y", "Z"};
  const char* dirs[3] = {"forward of", "right of", "below"};
  for (int i = 0; i < 3; ++i) {
    r.push_back({std::string("PLND_CAM_POS_") + axes[i], e.cam_pos_body_m[i], 0.005, "m",
                 std::string("the mount file's camera lever arm: the camera is ") + dirs[i] +
                     " the centre of gravity by this much",
                 false});
  }
  for (int i = 0; i < 2; ++i) {
    const double cm = std::clamp(std::round(e.cam_pos_body_m[i] * 100.0), -20.0, 20.0);
    r.push_back({std::string("PLND_LAND_OFS_") + axes[i], cm, 0.5, "cm",
                 "ArduCopter lands the camera, not the centre of gravity, on the pad; the "
                 "camera's lever arm puts the centre of gravity there (range -20..20 cm)",
                 false});
  }
  r.push_back({"PLND_YAW_ALIGN", 0, 0.5, "cdeg",
               "perch sends the target in body axes, the mount's rotation already applied", false});
  r.push_back({"PLND_ORIENT", 25, 0, "",
               "25 is down-facing: perch's x, y, z are body axes, not to be rotated again", true});
  return r;
}

std::string PlndFinding::text() const {
  std::string s = rule.name + " is ";
  s += fc_value ? with_unit(*fc_value, rule.unit) + " on the flight controller"
                : "not answered by the flight controller";
  s += ", should be " + with_unit(rule.expected, rule.unit) + " (" + rule.why + ")";
  if (rule.reboot) s += "; reboot the flight controller after setting it";
  return s;
}

std::string PlndFinding::short_text() const {
  std::string s = "perch: " + rule.name + " " + (fc_value ? param_value_text(*fc_value) : "?") +
                  ", set " + param_value_text(rule.expected);
  if (s.size() > 50) s.resize(50);
  return s;
}

std::vector<PlndFinding> check_plnd(const std::vector<PlndRule>& rules,
                                    const std::map<std::string, double>& fc_values) {
  std::vector<PlndFinding> out;
  for (const PlndRule& r : rules) {
    const auto it = fc_values.find(r.name);
    if (it == fc_values.end()) {
      out.push_back({r, std::nullopt});
    } else if (!std::isfinite(it->second) || std::fabs(it->second - r.expected) > r.tolerance) {
      out.push_back({r, it->second});
    }
  }
  return out;
}

PlndCheckConfig plnd_check_config(const Eigen::Vector3d& lever_arm_body_m, const LinkConfig& link,
                                  int baud) {
  PlndCheckConfig c;
  c.expect.cam_pos_body_m = lever_arm_body_m;
  if (link.hold_mode != HoldMode::kOff && link.hold.total_latency_us > 0) {
    // To the millisecond: ArduCopter's own grain is 2.5 ms (400 Hz slots).
    c.expect.lag_s = std::round(plnd_lag_s(link.hold.total_latency_us, baud) * 1000.0) / 1000.0;
    c.expect.hold_latency_us = link.hold.total_latency_us;
  }
  return c;
}

PlndCheck::PlndCheck(PlndCheckConfig config)
    : config_(std::move(config)), rules_(plnd_rules(config_.expect)) {}

void PlndCheck::on_frame(const mav::Frame& frame) {
  const auto v = mav::decode<mav::ParamValue>(frame);
  if (!v) return;
  const std::string name = name_of(v->param_id);
  for (const PlndRule& r : rules_) {
    if (r.name == name) {
      values_[name] = static_cast<double>(v->param_value);
      ++counters_.values;
    }
  }
}

void PlndCheck::restart() {
  values_.clear();
  fc_known_at_us_.reset();
  attempts_ = 0;
  done_ = false;
  findings_.clear();
}

void PlndCheck::poll(int64_t now_us, const LinkCore& link, Endpoint& out) {
  if (done_ || !link.fc()) return;
  if (!fc_known_at_us_) fc_known_at_us_ = now_us;
  if (now_us - *fc_known_at_us_ < config_.start_after_us) return;
  if (link.streams().profile() != AutopilotProfile::kArduPilot) return;  // not its parameters
  const bool all_in = std::all_of(rules_.begin(), rules_.end(),
                                  [&](const PlndRule& r) { return values_.count(r.name) != 0; });
  if (all_in || (attempts_ >= config_.attempts && now_us >= next_request_us_)) {
    finish(out);
    return;
  }
  if (now_us < next_request_us_) return;
  for (const PlndRule& r : rules_) {
    if (values_.count(r.name)) continue;
    mav::ParamRequestRead req;
    req.target_system = link.fc()->system_id;
    req.target_component = link.fc()->component_id;
    std::memcpy(req.param_id.data(), r.name.data(), std::min(r.name.size(), req.param_id.size()));
    req.param_index = -1;
    out.send(req);
    ++counters_.requests;
  }
  ++attempts_;
  next_request_us_ = now_us + config_.retry_us;
}

void PlndCheck::finish(Endpoint& out) {
  done_ = true;
  ++counters_.checks;
  findings_ = check_plnd(rules_, values_);
  if (findings_.empty()) {
    reports_.push_back("PLND_* parameters: all " + std::to_string(rules_.size()) +
                       " as perch needs them");
    return;
  }
  for (const PlndFinding& f : findings_) {
    reports_.push_back(f.text());
    mav::Statustext t;
    t.severity = static_cast<uint8_t>(mav::MavSeverity::kWarning);
    const std::string s = f.short_text();
    std::memcpy(t.text.data(), s.data(), std::min(s.size(), t.text.size()));
    out.send(t);
  }
}

std::vector<std::string> PlndCheck::take_reports() {
  std::vector<std::string> r;
  r.swap(reports_);
  return r;
}

}  // namespace perch::companion
