#include "perch/mission/mission_yaml.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "perch/companion/pad.hpp"
#include "yaml_reader.hpp"

namespace perch::mission {

namespace {

using detail::non_negative;
using detail::positive;
using detail::show;
using detail::YamlReader;

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

std::string resolve(const std::string& base_dir, const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  return base_dir + "/" + path;
}

// The top-level map of a mission or fleet text; false (errors recorded)
// on a syntax error or when it is not a map.
bool parse_root(YamlReader& r, const std::string& yaml_text, YAML::Node& root) {
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    r.error_at_line(e.mark.line + 1, "", "YAML syntax: " + e.msg);
    return false;
  }
  if (!root.IsMap()) {
    r.error(root, "", "expected a map at the top level");
    return false;
  }
  return true;
}

bool read_file(const std::string& path, std::string& text) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

std::vector<ConfigError> unreadable(const std::string& path) {
  return {ConfigError{path, 0, "", "cannot read the mission file"}};
}

template <typename E>
bool choice(YamlReader& r, const YAML::Node& map, const std::string& path, const char* key, E& out,
            std::initializer_list<std::pair<const char*, E>> options) {
  std::string s;
  if (!r.text(map, path, key, s, false)) return false;
  std::string names;
  for (const auto& [name, value] : options) {
    if (s == name) {
      out = value;
      return true;
    }
    names += std::string(names.empty() ? "" : ", ") + name;
  }
  r.error(map[key], YamlReader::join(path, key), "expected one of " + names + ", got '" + s + "'");
  return false;
}

void check_keys_list(YamlReader& r, const YAML::Node& map, const std::vector<const char*>& keys) {
  if (!map.IsMap()) return;
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>("");
    if (std::none_of(keys.begin(), keys.end(), [&](const char* a) { return k == a; })) {
      r.error(kv.first, k, "unknown key");
    }
  }
}

void read_limits(YamlReader& r, const YAML::Node& n, TimeLimits& l) {
  const std::string p = "time_limits_s";
  r.check_keys(n, p,
               {"preflight", "arm", "takeoff", "transit", "search", "approach", "align_yaw", "land",
                "return_home", "link_hold", "wait_event"});
  r.number(n, p, "preflight", l.preflight_s, false, positive);
  r.number(n, p, "arm", l.arm_s, false, positive);
  r.number(n, p, "takeoff", l.takeoff_s, false, positive);
  r.number(n, p, "transit", l.transit_s, false, positive);
  r.number(n, p, "search", l.search_s, false, positive);
  r.number(n, p, "approach", l.approach_s, false, positive);
  r.number(n, p, "align_yaw", l.align_yaw_s, false, positive);
  r.number(n, p, "land", l.land_s, false, positive);
  r.number(n, p, "return_home", l.return_home_s, false, positive);
  r.number(n, p, "link_hold", l.link_hold_s, false, positive);
  r.number(n, p, "wait_event", l.wait_event_s, false, positive);
}

void read_tolerances(YamlReader& r, const YAML::Node& n, Tolerances& t) {
  const std::string p = "tolerances";
  r.check_keys(n, p, {"waypoint_m", "altitude_m", "hover_m", "yaw_deg", "settle_s"});
  r.number(n, p, "waypoint_m", t.waypoint_m, false, positive);
  r.number(n, p, "altitude_m", t.altitude_m, false, positive);
  r.number(n, p, "hover_m", t.hover_m, false, positive);
  float yaw_deg = t.yaw_rad * 57.2957795F;
  if (r.number(n, p, "yaw_deg", yaw_deg, false, [](float v) {
        return v > 0.0F && v <= 180.0F ? "" : "must be in (0, 180], got " + show(v);
      })) {
    t.yaw_rad = yaw_deg / 57.2957795F;
  }
  r.number(n, p, "settle_s", t.settle_s, false, non_negative);
}

void read_failsafe(YamlReader& r, const YAML::Node& n, Failsafe& f) {
  const std::string p = "failsafe";
  r.check_keys(n, p,
               {"location_failed", "finish", "on_restart", "land_retries", "target_lost_s",
                "min_visible_height_m", "heartbeat_timeout_s", "camera_timeout_s",
                "battery_reserve_pct", "ack_timeout_s", "command_retries", "disarm_wait_s"});
  choice(r, n, p, "location_failed", f.location_failed,
         {{"next_location", LocationFailedAction::kNextLocation},
          {"return_home", LocationFailedAction::kReturnHome}});
  choice(r, n, p, "finish", f.finish,
         {{"return_home", FinishAction::kReturnHome}, {"stay_landed", FinishAction::kStayLanded}});
  choice(r, n, p, "on_restart", f.on_restart,
         {{"return_home", RestartAction::kReturnHome}, {"resume", RestartAction::kResume}});
  r.integer(n, p, "land_retries", f.land_retries, false,
            [](int v) { return v >= 0 ? "" : "must be >= 0, got " + std::to_string(v); });
  r.number(n, p, "target_lost_s", f.target_lost_s, false, positive);
  r.number(n, p, "min_visible_height_m", f.min_visible_height_m, false, non_negative);
  r.number(n, p, "heartbeat_timeout_s", f.heartbeat_timeout_s, false, positive);
  r.number(n, p, "camera_timeout_s", f.camera_timeout_s, false, positive);
  r.number(n, p, "battery_reserve_pct", f.battery_reserve_pct, false, [](float v) {
    return v >= 0.0F && v < 100.0F ? "" : "must be in [0, 100), got " + show(v);
  });
  r.number(n, p, "ack_timeout_s", f.ack_timeout_s, false, positive);
  r.integer(n, p, "command_retries", f.command_retries, false,
            [](int v) { return v >= 1 ? "" : "must be >= 1, got " + std::to_string(v); });
  r.number(n, p, "disarm_wait_s", f.disarm_wait_s, false, non_negative);
}

void read_location(YamlReader& r, const YAML::Node& n, const std::string& p,
                   const std::string& base_dir, Location& l) {
  r.check_keys(n, p,
               {"name", "pad", "tag_ids", "action", "approx_ned_m", "yaw_deg", "dwell_s",
                "wait_for_measurement_done", "wait_for"});
  r.text(n, p, "name", l.name, true);
  choice(r, n, p, "action", l.action,
         {{"land", LocationAction::kLand}, {"register", LocationAction::kRegister}});
  r.vector(n, p, "approx_ned_m", l.approx_pos_ned_m, true);
  r.number(n, p, "yaw_deg", l.yaw_deg, false, [](float v) {
    return v >= -360.0F && v <= 360.0F ? "" : "must be in [-360, 360], got " + show(v);
  });
  r.number(n, p, "dwell_s", l.dwell_s, true, non_negative);
  r.boolean(n, p, "wait_for_measurement_done", l.wait_for_measurement_done);
  r.text(n, p, "wait_for", l.wait_for, false);
  const bool has_pad = r.text(n, p, "pad", l.pad_file, false);
  const bool has_ids = r.int_list(n, p, "tag_ids", l.tag_ids, false);
  if (has_pad && has_ids) {
    r.error(n, p, "give either pad or tag_ids, not both");
  } else if (!has_pad && !has_ids && !n["pad"] && !n["tag_ids"]) {
    r.error(n, p, "required key missing: pad (a pad file) or tag_ids");
  } else if (has_pad) {
    const std::string file = resolve(base_dir, l.pad_file);
    // The pad format and its validation belong to companion/config.
    const companion::Expected<companion::PadLayout> pad = companion::load_pad(file);
    if (!pad) {
      r.error(n["pad"], p + ".pad", pad.error());
    } else {
      for (const companion::PadTag& t : pad->tags)
        l.tag_ids.push_back(t.id);
    }
  }
}

// Reads one mission map (`extra_keys` are accepted and read by the caller).
// Positions come out in the vehicle's local frame (site frame minus
// home_ned_m).
MissionLoad read_mission(YamlReader& r, const YAML::Node& root, const std::string& base_dir,
                         std::initializer_list<const char*> extra_keys) {
  MissionConfig c;
  std::vector<const char*> keys = {"name",
                                   "home_ned_m",
                                   "search_height_m",
                                   "approach_height_m",
                                   "speeds",
                                   "search",
                                   "detections_to_confirm",
                                   "setpoint_period_s",
                                   "time_limits_s",
                                   "tolerances",
                                   "failsafe",
                                   "locations"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  check_keys_list(r, root, keys);
  r.text(root, "", "name", c.name, true);
  r.vector(root, "", "home_ned_m", c.home_ned_m, false);
  r.number(root, "", "search_height_m", c.search_height_m, true, positive);
  r.number(root, "", "approach_height_m", c.approach_height_m, false, positive);
  r.number(root, "", "setpoint_period_s", c.setpoint_period_s, false, [](float v) {
    return v > 0.0F && v <= 1.0F ? "" : "must be in (0, 1], got " + show(v);
  });
  r.integer(root, "", "detections_to_confirm", c.detections_to_confirm, false,
            [](int v) { return v >= 1 ? "" : "must be >= 1, got " + std::to_string(v); });
  if (const YAML::Node s = root["speeds"]) {
    r.check_keys(s, "speeds", {"transit_mps", "search_mps", "approach_mps"});
    r.number(s, "speeds", "transit_mps", c.transit_speed_mps, false, positive);
    r.number(s, "speeds", "search_mps", c.search_speed_mps, false, positive);
    r.number(s, "speeds", "approach_mps", c.approach_speed_mps, false, positive);
  }
  if (const YAML::Node s = root["search"]) {
    r.check_keys(s, "search", {"pattern", "half_width_m", "lane_spacing_m"});
    choice(r, s, "search", "pattern", c.search.pattern,
           {{"lawn_mower", SearchPattern::kLawnMower},
            {"expanding_square", SearchPattern::kExpandingSquare}});
    r.number(s, "search", "half_width_m", c.search.half_width_m, false, positive);
    if (r.number(s, "search", "lane_spacing_m", c.search.lane_spacing_m, false, positive) &&
        c.search.lane_spacing_m > 2.0F * c.search.half_width_m) {
      r.error(s["lane_spacing_m"], "search.lane_spacing_m",
              "must not exceed the search width 2 * half_width_m = " +
                  show(2.0F * c.search.half_width_m));
    }
  }
  if (const YAML::Node n = root["time_limits_s"]) read_limits(r, n, c.limits);
  if (const YAML::Node n = root["tolerances"]) read_tolerances(r, n, c.tolerance);
  if (const YAML::Node n = root["failsafe"]) read_failsafe(r, n, c.failsafe);

  const YAML::Node locs = root["locations"];
  if (!locs) {
    r.error(root, "locations", "required key missing");
  } else if (!locs.IsSequence() || locs.size() == 0) {
    r.error(locs, "locations", "expected a non-empty list of locations");
  } else {
    for (std::size_t i = 0; i < locs.size(); ++i) {
      const std::string p = "locations[" + std::to_string(i) + "]";
      if (!locs[i].IsMap()) {
        r.error(locs[i], p, "expected a map");
        continue;
      }
      Location l;
      read_location(r, locs[i], p, base_dir, l);
      for (int k = 0; k < 3; ++k)
        l.approx_pos_ned_m[k] -= c.home_ned_m[k];
      // Cross-checks against what is already read.
      for (const Location& other : c.locations) {
        if (!l.name.empty() && other.name == l.name) {
          r.error(locs[i]["name"], p + ".name", "duplicate location name '" + l.name + "'");
        }
        if (l.action == LocationAction::kLand && other.action == LocationAction::kLand) {
          for (int id : l.tag_ids) {
            if (std::find(other.tag_ids.begin(), other.tag_ids.end(), id) != other.tag_ids.end()) {
              r.error(locs[i], p,
                      "tag id " + std::to_string(id) + " is also used by location '" + other.name +
                          "': each pad needs its own ids");
            }
          }
        }
      }
      const float pad_height_m = 0.0F - l.approx_pos_ned_m[2];  // +0, not -0, for z = 0
      if (pad_height_m + c.approach_height_m >= c.search_height_m) {
        r.error(locs[i]["approx_ned_m"], p + ".approx_ned_m",
                "pad height " + show(pad_height_m) + " m + approach_height_m " +
                    show(c.approach_height_m) + " m is not below search_height_m " +
                    show(c.search_height_m) + " m");
      }
      c.locations.push_back(l);
    }
  }
  if (!r.errors().empty()) return r.errors();
  return c;
}

}  // namespace

MissionLoad parse_mission(const std::string& yaml_text, const std::string& file,
                          const std::string& base_dir) {
  YamlReader r(file);
  YAML::Node root;
  if (!parse_root(r, yaml_text, root)) return r.errors();
  return read_mission(r, root, base_dir, {});
}

namespace {

// defaults <- vehicle, maps merged key by key (one level deep is enough for
// the schema: time_limits_s, failsafe, ...); lists replaced whole.
YAML::Node merged(const YAML::Node& defaults, const YAML::Node& vehicle) {
  YAML::Node out = YAML::Clone(defaults);
  for (const auto& kv : vehicle) {
    const std::string k = kv.first.as<std::string>("");
    if (kv.second.IsMap() && out[k] && out[k].IsMap()) {
      YAML::Node m = YAML::Clone(out[k]);
      for (const auto& inner : kv.second)
        m[inner.first.as<std::string>("")] = inner.second;
      out[k] = m;
    } else {
      out[k] = kv.second;
    }
  }
  return out;
}

}  // namespace

FleetLoad parse_fleet(const std::string& yaml_text, const std::string& file,
                      const std::string& base_dir) {
  YamlReader r(file);
  YAML::Node root;
  if (!parse_root(r, yaml_text, root)) return r.errors();
  std::vector<VehicleMission> fleet;
  auto add = [&](const YAML::Node& node, const std::string& prefix) {
    YamlReader vr(file);
    VehicleMission v;
    vr.integer(node, "", "top_tag_id", v.top_tag_id, false, [](int id) {
      return id >= 0 && id < 587 ? "" : "tag36h11 ids are 0..586, got " + std::to_string(id);
    });
    vr.number(node, "", "top_tag_side_m", v.top_tag_side_m, false, positive);
    vr.number(node, "", "top_tag_height_m", v.top_tag_height_m, false, non_negative);
    MissionLoad m =
        read_mission(vr, node, base_dir, {"top_tag_id", "top_tag_side_m", "top_tag_height_m"});
    for (ConfigError e : vr.errors()) {
      e.key = prefix + e.key;
      r.errors().push_back(e);
    }
    if (auto* c = std::get_if<MissionConfig>(&m)) {
      v.name = c->name;
      v.home_site_ned_m = c->home_ned_m;
      v.config = *c;
      fleet.push_back(v);
    }
  };
  const YAML::Node vehicles = root["vehicles"];
  if (!vehicles) {
    add(root, "");
  } else {
    r.check_keys(root, "", {"name", "defaults", "vehicles"});
    const YAML::Node defaults =
        root["defaults"] ? root["defaults"] : YAML::Node(YAML::NodeType::Map);
    if (!vehicles.IsSequence() || vehicles.size() == 0) {
      r.error(vehicles, "vehicles", "expected a non-empty list of vehicles");
    } else {
      for (std::size_t i = 0; i < vehicles.size(); ++i) {
        add(merged(defaults, vehicles[i]), "vehicles[" + std::to_string(i) + "].");
      }
    }
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (fleet[i].name == fleet[j].name) {
          r.error(vehicles[i], "vehicles[" + std::to_string(i) + "].name",
                  "duplicate vehicle name '" + fleet[i].name + "'");
        }
        if (fleet[i].top_tag_id >= 0 && fleet[i].top_tag_id == fleet[j].top_tag_id) {
          r.error(vehicles[i], "vehicles[" + std::to_string(i) + "].top_tag_id",
                  "same top tag as '" + fleet[j].name + "'");
        }
      }
    }
  }
  if (!r.errors().empty()) return r.errors();
  return fleet;
}

FleetLoad load_fleet_file(const std::string& path) {
  std::string text;
  if (!read_file(path, text)) return unreadable(path);
  return parse_fleet(text, path, directory_of(path));
}

MissionLoad load_mission_file(const std::string& path) {
  std::string text;
  if (!read_file(path, text)) return unreadable(path);
  return parse_mission(text, path, directory_of(path));
}

}  // namespace perch::mission
