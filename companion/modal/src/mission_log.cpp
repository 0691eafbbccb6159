// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/mission_log.hpp"

#include "input_file.hpp"

#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace perch::modal {

namespace {

using nlohmann::json;

// 2, or "L2" as the mission files name their pads; 0 when neither.
int location_id(const json& v) {
  if (v.is_number_integer()) {
    const auto id = v.get<std::int64_t>();
    return id >= 1 && id <= 1000000 ? static_cast<int>(id) : 0;
  }
  if (!v.is_string()) return 0;
  std::string s = v.get<std::string>();
  if (!s.empty() && s[0] == 'L') s.erase(0, 1);
  if (s.empty() || s.size() > 6 || s.find_first_not_of("0123456789") != std::string::npos) {
    return 0;
  }
  const int id = std::stoi(s);
  return id >= 1 ? id : 0;
}

// One key that must be a number; the error names the key.
Result<double> number(const json& j, const char* key) {
  if (!j.contains(key)) return make_error(std::string("missing key \"") + key + "\"");
  if (!j[key].is_number()) return make_error(std::string("key \"") + key + "\" is not a number");
  return j[key].get<double>();
}

// A registration record (line or summary entry) into out->registered_offset_m: the sensor in
// the frame of its pad, x along the beam; no sensor_pad_m (null): skipped.
Result<bool> add_registration(const json& r, MissionPositions* out) {
  if (!r.contains("sensor_pad_m") || r["sensor_pad_m"].is_null()) return false;
  const int id = r.contains("pad") ? location_id(r["pad"]) : 0;
  if (id == 0) return make_error("registration without a \"pad\" (\"L<n>\" or an integer >= 1)");
  const json& p = r["sensor_pad_m"];
  if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
      !p[2].is_number()) {
    return make_error("key \"sensor_pad_m\" must be [x, y, z] (m) or null");
  }
  out->registered_offset_m[id] = p[0].get<double>();
  out->registered.erase(id);
  return true;
}

Result<bool> add_summary(const json& j, MissionPositions* out) {
  if (!j["locations"].is_array()) return make_error("key \"locations\" must be an array");
  for (size_t i = 0; i < j["locations"].size(); ++i) {
    const json& l = j["locations"][i];
    const std::string where = "locations[" + std::to_string(i) + "]";
    if (!l.is_object()) return make_error(where + ": not an object");
    if (!l.contains("registration") || l["registration"].is_null()) continue;
    if (!l["registration"].is_object())
      return make_error(where + ": \"registration\" not an object");
    const Result<bool> r = add_registration(l["registration"], out);
    if (!r.ok()) return make_error(where + ".registration: " + r.error());
  }
  return true;
}

// One JSON-lines record; false when it carries no position (ignored).
Result<bool> add_record(const json& j, MissionPositions* out) {
  if (j.contains("type") && j["type"] == "registration") return add_registration(j, out);
  if (j.contains("type") && j["type"] == "summary" && j.contains("locations")) {
    return add_summary(j, out);
  }
  if (!j.contains("event") || !j["event"].is_string()) return false;
  const std::string event = j["event"].get<std::string>();
  if (event != "landed" && event != "registered") return false;
  const int id = j.contains("location") ? location_id(j["location"]) : 0;
  if (id == 0) {
    return make_error(
        "\"" + event +
        "\" without a \"location\" (an integer >= 1, or \"L<n>\" as in the mission files)");
  }
  const bool landed = event == "landed";
  const Result<double> x = number(j, landed ? "true_pos_along_beam_m" : "pos_along_beam_m");
  if (!x.ok()) return x.error_detail();
  (landed ? out->landed : out->registered)[id] = x.value();
  if (!landed) out->registered_offset_m.erase(id);
  return true;
}

}  // namespace

Result<MissionPositions> parse_mission_log(std::istream& in, const std::string& source) {
  std::string text, line;
  while (std::getline(in, line))
    text += line + '\n';
  MissionPositions out;
  // A single document: a summary or a positions file (a one-line log parses here too).
  const json doc = json::parse(text, nullptr, false);
  if (!doc.is_discarded() && doc.is_object()) {
    if (doc.contains("format")) {
      std::istringstream again(text);
      Result<PositionMap> p = parse_positions(again, source);
      if (!p.ok()) return p.error_detail();
      out.registered = p.value();
      return out;
    }
    if (doc.contains("locations") && !doc.contains("event")) {
      const Result<bool> r = add_summary(doc, &out);
      if (!r.ok()) return make_error(source + ": " + r.error());
      return out;
    }
  }
  std::istringstream lines(text);
  int line_no = 0;
  while (std::getline(lines, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = source + ":" + std::to_string(line_no) + ": ";
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return make_error(where + "not a JSON object");
    const Result<bool> r = add_record(j, &out);
    if (!r.ok()) return make_error(where + r.error());
  }
  return out;
}

Result<MissionPositions> load_mission_logs(const std::vector<std::string>& paths) {
  MissionPositions all;
  for (const std::string& path : paths) {
    std::ifstream in;
    if (auto e = open_input(path, kMaxSmallInputBytes, in)) return *e;
    Result<MissionPositions> one = parse_mission_log(in, path);
    if (!one.ok()) return one.error_detail();
    for (const auto& [id, x] : one.value().registered) {
      all.registered[id] = x;
      all.registered_offset_m.erase(id);
    }
    for (const auto& [id, x] : one.value().registered_offset_m) {
      all.registered_offset_m[id] = x;
      all.registered.erase(id);
    }
    for (const auto& [id, x] : one.value().landed)
      all.landed[id] = x;
  }
  return all;
}

Result<PositionMap> registered_positions(const MissionPositions& m, const PositionMap& pad_pos_m) {
  PositionMap out = m.registered;
  for (const auto& [id, x] : m.registered_offset_m) {
    const auto it = pad_pos_m.find(id);
    if (it == pad_pos_m.end()) {
      return make_error("registration on pad L" + std::to_string(id) + ": location " +
                        std::to_string(id) + " has no known pad position");
    }
    out[id] = it->second + x;
  }
  return out;
}

}  // namespace perch::modal
