// SPDX-License-Identifier: BSD-3-Clause
#include "replay_json.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace perch::fw::replay {
namespace {

using nlohmann::json;

bool get_u64(const json& j, const char* key, uint64_t* out, std::string* error) {
  const auto it = j.find(key);
  if (it == j.end()) {
    *error = std::string("key '") + key + "' missing";
    return false;
  }
  if (!it->is_number_unsigned()) {
    *error = std::string("key '") + key + "' must be a non-negative integer (microseconds)";
    return false;
  }
  *out = it->get<uint64_t>();
  return true;
}

bool get_floats(const json& j, const char* key, size_t n, float* out, std::string* error) {
  const auto it = j.find(key);
  if (it == j.end()) {
    *error = std::string("key '") + key + "' missing";
    return false;
  }
  if (!it->is_array() || it->size() != n) {
    *error = std::string("key '") + key + "' must be an array of " + std::to_string(n) + " numbers";
    return false;
  }
  for (size_t i = 0; i < n; ++i) {
    if (!(*it)[i].is_number()) {
      *error = std::string("key '") + key + "' element " + std::to_string(i) + " is not a number";
      return false;
    }
    out[i] = static_cast<float>((*it)[i].get<double>());
  }
  return true;
}

bool get_float(const json& j, const char* key, float* out, std::string* error) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) {
    *error = std::string("key '") + key + "' missing or not a number";
    return false;
  }
  *out = static_cast<float>(it->get<double>());
  return true;
}

std::string num(float f) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", static_cast<double>(f));
  return b;
}

std::string arr(std::initializer_list<float> v) {
  std::string s = "[";
  for (float f : v)
    s += (s.size() > 1 ? "," : "") + num(f);
  return s + "]";
}

}  // namespace

bool parse_record(const std::string& line, Record* out, std::string* error) {
  const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    *error = "not valid JSON";
    return false;
  }
  if (!j.is_object()) {
    *error = "expected a JSON object";
    return false;
  }
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string()) {
    *error = "key 'type' missing or not a string";
    return false;
  }
  Record r;
  if (*type == "nav") {
    r.kind = Record::Kind::kNav;
    float q[4], v[3], p[3];
    if (!get_u64(j, "t_us", &r.nav.time_us, error) || !get_floats(j, "q", 4, q, error) ||
        !get_floats(j, "vel_ned_mps", 3, v, error) || !get_floats(j, "pos_ned_m", 3, p, error)) {
      return false;
    }
    r.nav.q_body_to_ned = {q[0], q[1], q[2], q[3]};
    r.nav.vel_ned_mps = {v[0], v[1], v[2]};
    r.nav.pos_ned_m = {p[0], p[1], p[2]};
    if (j.contains("gyro_radps")) {
      float g[3];
      if (!get_floats(j, "gyro_radps", 3, g, error)) return false;
      r.nav.has_gyro = true;
      r.nav.gyro_body_radps = {g[0], g[1], g[2]};
    }
  } else if (*type == "target") {
    r.kind = Record::Kind::kTarget;
    if (!get_u64(j, "t_us", &r.obs.arrival_us, error)) return false;
    if (j.contains("capture_us")) {
      if (!get_u64(j, "capture_us", &r.obs.capture_us, error)) return false;
      r.obs.has_capture = true;
    }
    if (j.contains("pos_body_m")) {
      float p[3];
      if (!get_floats(j, "pos_body_m", 3, p, error)) return false;
      r.obs.pos_body_m = {p[0], p[1], p[2]};
    } else {
      r.obs.has_position = false;
      if (!get_float(j, "angle_x_rad", &r.obs.angle_x_rad, error) ||
          !get_float(j, "angle_y_rad", &r.obs.angle_y_rad, error) ||
          !get_float(j, "distance_m", &r.obs.distance_m, error)) {
        *error += " (a target needs pos_body_m, or angle_x_rad, angle_y_rad and distance_m)";
        return false;
      }
    }
    if (j.contains("q_pad_body")) {
      float q[4];
      if (!get_floats(j, "q_pad_body", 4, q, error)) return false;
      r.obs.has_orientation = true;
      r.obs.q_pad_to_body = {q[0], q[1], q[2], q[3]};
    }
  } else {
    *error = "unknown type '" + type->get<std::string>() + "' (expected nav or target)";
    return false;
  }
  *out = r;
  return true;
}

std::string record_to_json(const Record& r) {
  if (r.kind == Record::Kind::kNav) {
    const NavSample& n = r.nav;
    std::string s =
        "{\"type\":\"nav\",\"t_us\":" + std::to_string(n.time_us) + ",\"q\":" +
        arr({n.q_body_to_ned.w, n.q_body_to_ned.x, n.q_body_to_ned.y, n.q_body_to_ned.z}) +
        ",\"vel_ned_mps\":" + arr({n.vel_ned_mps.x, n.vel_ned_mps.y, n.vel_ned_mps.z}) +
        ",\"pos_ned_m\":" + arr({n.pos_ned_m.x, n.pos_ned_m.y, n.pos_ned_m.z});
    if (n.has_gyro) {
      s +=
          ",\"gyro_radps\":" + arr({n.gyro_body_radps.x, n.gyro_body_radps.y, n.gyro_body_radps.z});
    }
    return s + "}";
  }
  const Observation& o = r.obs;
  std::string s = "{\"type\":\"target\",\"t_us\":" + std::to_string(o.arrival_us);
  if (o.has_capture) s += ",\"capture_us\":" + std::to_string(o.capture_us);
  if (o.has_position) {
    s += ",\"pos_body_m\":" + arr({o.pos_body_m.x, o.pos_body_m.y, o.pos_body_m.z});
  } else {
    s += ",\"angle_x_rad\":" + num(o.angle_x_rad) + ",\"angle_y_rad\":" + num(o.angle_y_rad) +
         ",\"distance_m\":" + num(o.distance_m);
  }
  if (o.has_orientation) {
    s += ",\"q_pad_body\":" +
         arr({o.q_pad_to_body.w, o.q_pad_to_body.x, o.q_pad_to_body.y, o.q_pad_to_body.z});
  }
  return s + "}";
}

}  // namespace perch::fw::replay
