// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/mission_log.hpp"

#include <cmath>
#include <cstdio>

namespace perch::mission {

namespace {

std::string location_name(const MissionConfig& c, int index) {
  if (index < 0 || index >= static_cast<int>(c.locations.size())) return "";
  return c.locations[static_cast<std::size_t>(index)].name;
}

void add_vehicle(nlohmann::json& j, const VehicleStatus& v) {
  if (v.pos_ned_m) {
    j["pos_ned_m"] = {(*v.pos_ned_m)[0], (*v.pos_ned_m)[1], (*v.pos_ned_m)[2]};
  } else {
    j["pos_ned_m"] = nullptr;
  }
  j["yaw_rad"] = v.yaw_rad;
  j["battery_pct"] = v.battery_remaining_pct ? nlohmann::json(*v.battery_remaining_pct) : nullptr;
  j["armed"] = v.armed;
  j["custom_mode"] = v.custom_mode;
}

double seconds(std::uint64_t from_us, std::uint64_t to_us) {
  return to_us >= from_us ? static_cast<double>(to_us - from_us) * 1e-6 : 0.0;
}

}  // namespace

nlohmann::json transition_record(const Transition& t, const MissionConfig& config,
                                 const VehicleStatus& vehicle) {
  nlohmann::json j;
  j["type"] = "transition";
  j["time_us"] = t.time_us;
  j["from"] = to_string(t.from);
  j["to"] = to_string(t.to);
  j["location"] = location_name(config, t.location_index);
  j["event"] = t.event;
  add_vehicle(j, vehicle);
  return j;
}

std::string console_line(const Transition& t, const MissionConfig& config,
                         const VehicleStatus& vehicle, std::uint64_t start_us) {
  char head[96];
  std::snprintf(head, sizeof head, "[%8.2f s] %s -> %s", seconds(start_us, t.time_us),
                to_string(t.from), to_string(t.to));
  std::string line = head;
  const std::string loc = location_name(config, t.location_index);
  if (!loc.empty()) line += "  " + loc;
  line += "  " + t.event;
  if (vehicle.pos_ned_m) {
    char pos[64];
    std::snprintf(
        pos, sizeof pos, "  (%.2f, %.2f, %.2f) m", static_cast<double>((*vehicle.pos_ned_m)[0]),
        static_cast<double>((*vehicle.pos_ned_m)[1]), static_cast<double>((*vehicle.pos_ned_m)[2]));
    line += pos;
  }
  if (vehicle.battery_remaining_pct) {
    char b[16];
    std::snprintf(b, sizeof b, "  %.0f%%", static_cast<double>(*vehicle.battery_remaining_pct));
    line += b;
  }
  return line;
}

MissionSummary summarize(const Mission& mission, std::uint64_t start_us, std::uint64_t end_us,
                         const std::vector<std::optional<float>>& landing_error_m) {
  const MissionConfig& c = mission.config();
  MissionSummary s;
  s.mission = c.name;
  s.final_state = to_string(mission.state());
  s.abort_reason = mission.abort_reason();
  s.duration_s = seconds(start_us, end_us);
  s.ignored_observations = mission.ignored_observations();
  for (std::size_t i = 0; i < mission.outcomes().size(); ++i) {
    const LocationOutcome& o = mission.outcomes()[i];
    LocationSummary l;
    l.name = c.locations[i].name;
    l.action = to_string(c.locations[i].action);
    l.result = to_string(o.result);
    l.reason = o.reason;
    l.landing_attempts = o.landing_attempts;
    if (o.landed_time_us != 0) {
      l.time_to_land_s = seconds(o.start_time_us, o.landed_time_us);
      if (o.leave_time_us != 0) l.time_on_location_s = seconds(o.landed_time_us, o.leave_time_us);
    }
    if (o.battery_start_pct && o.battery_landed_pct) {
      l.battery_used_pct = static_cast<double>(*o.battery_start_pct - *o.battery_landed_pct);
    }
    if (o.touchdown_ned_m && o.pad_estimate_ned_m) {
      l.vision_offset_m =
          static_cast<double>(horizontal_distance_m(*o.touchdown_ned_m, *o.pad_estimate_ned_m));
    }
    l.pad_estimate_ned_m = o.pad_estimate_ned_m;
    if (i < landing_error_m.size() && landing_error_m[i]) {
      l.landing_error_m = static_cast<double>(*landing_error_m[i]);
    }
    s.landed += o.result == LocationOutcome::Result::kLanded ? 1 : 0;
    s.locations.push_back(l);
  }
  return s;
}

namespace {
template <typename T>
nlohmann::json or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string cell(const std::optional<double>& v, int decimals) {
  if (!v) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, *v);
  return b;
}
}  // namespace

nlohmann::json to_json(const MissionSummary& s) {
  nlohmann::json j;
  j["type"] = "summary";
  j["mission"] = s.mission;
  j["final_state"] = s.final_state;
  j["abort_reason"] = s.abort_reason;
  j["duration_s"] = s.duration_s;
  j["landed"] = s.landed;
  j["ignored_observations"] = s.ignored_observations;
  j["locations"] = nlohmann::json::array();
  for (const LocationSummary& l : s.locations) {
    nlohmann::json k;
    k["name"] = l.name;
    k["action"] = l.action;
    k["result"] = l.result;
    k["reason"] = l.reason;
    k["landing_attempts"] = l.landing_attempts;
    k["time_to_land_s"] = or_null(l.time_to_land_s);
    k["time_on_location_s"] = or_null(l.time_on_location_s);
    k["battery_used_pct"] = or_null(l.battery_used_pct);
    k["vision_offset_m"] = or_null(l.vision_offset_m);
    k["landing_error_m"] = or_null(l.landing_error_m);
    if (l.pad_estimate_ned_m) {
      const Vec3f& p = *l.pad_estimate_ned_m;
      k["pad_estimate_ned_m"] = {p[0], p[1], p[2]};
    } else {
      k["pad_estimate_ned_m"] = nullptr;
    }
    k["registration"] = l.registration ? to_json(*l.registration) : nlohmann::json(nullptr);
    j["locations"].push_back(k);
  }
  j["layout"] = nlohmann::json::array();
  for (const LayoutSummary& l : s.layout) {
    j["layout"].push_back({{"time_s", l.time_s},
                           {"location", l.location},
                           {"setup", l.setup},
                           {"action", l.action},
                           {"outcome", l.outcome},
                           {"reason", l.reason}});
  }
  return j;
}

std::string summary_table(const MissionSummary& s) {
  std::string out = "mission " + s.mission + ": " + s.final_state;
  if (!s.abort_reason.empty()) out += " (" + s.abort_reason + ")";
  char buf[200];
  std::snprintf(buf, sizeof buf, ", %.1f s, %d landed\n", s.duration_s, s.landed);
  out += buf;
  out += "location  result      time_s  on_loc_s  battery_%  vision_m  error_m  reason\n";
  for (const LocationSummary& l : s.locations) {
    std::snprintf(buf, sizeof buf, "%-9s %-10s %7s %9s %10s %9s %8s  %s\n", l.name.c_str(),
                  l.result.c_str(), cell(l.time_to_land_s, 1).c_str(),
                  cell(l.time_on_location_s, 1).c_str(), cell(l.battery_used_pct, 1).c_str(),
                  cell(l.vision_offset_m, 3).c_str(), cell(l.landing_error_m, 3).c_str(),
                  l.reason.c_str());
    out += buf;
  }
  for (const LayoutSummary& l : s.layout) {
    std::snprintf(buf, sizeof buf, "layout [%7.1f s] setup %d: %s  (%s)\n", l.time_s, l.setup,
                  l.outcome.c_str(), l.action.c_str());
    out += buf;
    out += "    why: " + l.reason + "\n";
  }
  return out;
}

MissionLog::MissionLog(std::ostream& jsonl, std::ostream* console, std::uint64_t sample_period_us)
    : jsonl_(jsonl), console_(console), sample_period_us_(sample_period_us) {}

void MissionLog::record(std::uint64_t now_us, const Mission& mission, const StepInput& input,
                        const StepOutput& output) {
  if (!started_) {
    start_us_ = now_us;
    started_ = true;
  }
  for (const Transition& t : output.transitions) {
    jsonl_ << transition_record(t, mission.config(), input.vehicle).dump() << '\n';
    if (console_ != nullptr) {
      *console_ << console_line(t, mission.config(), input.vehicle, start_us_) << '\n';
    }
  }
  for (const std::string& e : output.events) {
    jsonl_ << nlohmann::json{{"type", "event"}, {"time_us", now_us}, {"event", e}}.dump() << '\n';
  }
  for (const StepOutput::LayoutStep& l : output.layout) {
    nlohmann::json j;
    j["type"] = "layout";
    j["time_us"] = now_us;
    j["location"] = l.location;
    j["setup"] = l.order.setup;
    j["action"] = to_string(l.order.action);
    j["to"] = l.order.location;
    j["outcome"] = l.outcome;
    j["reason"] = l.order.reason;
    nlohmann::json plan = nullptr;
    if (!l.order.plan_json.empty()) {
      plan = nlohmann::json::parse(l.order.plan_json, nullptr, false);
      if (plan.is_discarded()) plan = l.order.plan_json;  // kept as text, still one line
    }
    j["plan"] = plan;
    jsonl_ << j.dump() << '\n';
    if (console_ != nullptr) *console_ << "layout: " << l.outcome << ": " << l.order.reason << '\n';
    layout_.push_back({static_cast<double>(now_us - start_us_) * 1e-6, l.location, l.order.setup,
                       to_string(l.order.action), l.outcome, l.order.reason});
  }
  // A state change is on disk before the caller acts on it (durable_log.hpp).
  if (!output.transitions.empty() || !output.events.empty() || !output.layout.empty())
    jsonl_.flush();
  if (last_sample_us_ == 0 || now_us - last_sample_us_ >= sample_period_us_) {
    nlohmann::json j;
    j["type"] = "sample";
    j["time_us"] = now_us;
    j["state"] = to_string(mission.state());
    j["location"] =
        mission.location_index() >= 0 &&
                mission.location_index() < static_cast<int>(mission.config().locations.size())
            ? mission.config().locations[static_cast<std::size_t>(mission.location_index())].name
            : "";
    add_vehicle(j, input.vehicle);
    jsonl_ << j.dump() << '\n';
    last_sample_us_ = now_us;
  }
}

nlohmann::json to_json(const RegistrationRecord& r) {
  const Eigen::Vector3d& p = r.registration.sensor_structure_m;
  nlohmann::json j;
  j["location"] = r.location;
  j["target"] = r.target;
  j["sensor_structure_m"] = {p.x(), p.y(), p.z()};
  j["references_used"] = r.registration.references_used;
  j["spread_m"] = r.registration.spread_m;
  j["frames"] = r.frames;
  j["pad"] = r.pad;
  if (r.sensor_pad_m) {
    j["sensor_pad_m"] = {r.sensor_pad_m->x(), r.sensor_pad_m->y(), r.sensor_pad_m->z()};
  } else {
    j["sensor_pad_m"] = nullptr;
  }
  j["along_axis_m"] = or_null(r.along_axis_m);
  return j;
}

void MissionLog::record_registration(std::uint64_t now_us, const RegistrationRecord& record) {
  nlohmann::json j = to_json(record);
  j["type"] = "registration";
  j["time_us"] = now_us;
  jsonl_ << j.dump() << '\n';
  jsonl_.flush();
  registrations_.push_back(record);
  if (console_ != nullptr) {
    const Eigen::Vector3d& p = record.registration.sensor_structure_m;
    char line[200];
    std::snprintf(line, sizeof line,
                  "registered %s at %s: (%.4f, %.4f, %.4f) m, %d frames, %d refs, spread %.4f m",
                  record.target.c_str(), record.location.c_str(), p.x(), p.y(), p.z(),
                  record.frames, record.registration.references_used, record.registration.spread_m);
    *console_ << line;
    if (record.sensor_pad_m) {
      std::snprintf(line, sizeof line, ", on %s (%.4f, %.4f) m", record.pad.c_str(),
                    record.sensor_pad_m->x(), record.sensor_pad_m->y());
      *console_ << line;
    }
    if (record.along_axis_m) {
      std::snprintf(line, sizeof line, ", %.4f m along the axis", *record.along_axis_m);
      *console_ << line;
    }
    *console_ << '\n';
  }
}

MissionSummary MissionLog::finish(std::uint64_t now_us, const Mission& mission,
                                  const std::vector<std::optional<float>>& landing_error_m) {
  MissionSummary s = summarize(mission, start_us_, now_us, landing_error_m);
  s.layout = layout_;
  for (LocationSummary& l : s.locations) {
    for (const RegistrationRecord& r : registrations_) {
      if (r.location == l.name) l.registration = r;
    }
  }
  jsonl_ << to_json(s).dump() << '\n';
  jsonl_.flush();
  if (console_ != nullptr) *console_ << summary_table(s);
  return s;
}

}  // namespace perch::mission
