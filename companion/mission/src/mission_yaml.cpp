// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/mission_yaml.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

#include "perch/companion/pad.hpp"
#include "perch/util/paths.hpp"
#include "yaml_reader.hpp"

namespace perch::mission {

namespace {

using detail::show;
using detail::YamlReader;
using util::Check;

// The top-level map of a mission or fleet text; false (errors recorded)
// on a syntax error, duplicate keys, over the size cap, or not a map.
bool parse_root(YamlReader& r, const std::string& yaml_text, YAML::Node& root) {
  const auto loaded = r.load_text(yaml_text);
  if (!loaded) return false;
  root = *loaded;
  return true;
}

// Physical ranges of the mission file: a site is at most 10 km across, a
// multirotor under 120 m and 20 m/s, a limit under a day.
const util::Check<double> kSiteCoordinate = util::within(-1e4, 1e4, "m");
const util::Check<double> kTime = util::above(0.0, 86400.0, "s");
const util::Check<double> kDuration = util::within(0.0, 86400.0, "s");
const util::Check<double> kHeight = util::above(0.0, 120.0, "m");
const util::Check<double> kSpeed = util::above(0.0, 20.0, "m/s");
const util::Check<double> kTolerance = util::above(0.0, 100.0, "m");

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
  r.check_keys(map, "", std::vector<std::string>(keys.begin(), keys.end()));
}

void read_limits(YamlReader& r, const YAML::Node& n, TimeLimits& l) {
  const std::string p = "time_limits_s";
  r.check_keys(n, p,
               {"preflight", "arm", "takeoff", "transit", "search", "approach", "align_yaw", "land",
                "return_home", "link_hold", "wait_event", "replan"});
  r.number(n, p, "preflight", l.preflight_s, false, kTime);
  r.number(n, p, "arm", l.arm_s, false, kTime);
  r.number(n, p, "takeoff", l.takeoff_s, false, kTime);
  r.number(n, p, "transit", l.transit_s, false, kTime);
  r.number(n, p, "search", l.search_s, false, kTime);
  r.number(n, p, "approach", l.approach_s, false, kTime);
  r.number(n, p, "align_yaw", l.align_yaw_s, false, kTime);
  r.number(n, p, "land", l.land_s, false, kTime);
  r.number(n, p, "return_home", l.return_home_s, false, kTime);
  r.number(n, p, "link_hold", l.link_hold_s, false, kTime);
  r.number(n, p, "wait_event", l.wait_event_s, false, kTime);
  r.number(n, p, "replan", l.replan_s, false, kTime);
}

void read_tolerances(YamlReader& r, const YAML::Node& n, Tolerances& t) {
  const std::string p = "tolerances";
  r.check_keys(n, p, {"waypoint_m", "altitude_m", "hover_m", "yaw_deg", "settle_s"});
  r.number(n, p, "waypoint_m", t.waypoint_m, false, kTolerance);
  r.number(n, p, "altitude_m", t.altitude_m, false, kTolerance);
  r.number(n, p, "hover_m", t.hover_m, false, kTolerance);
  float yaw_deg = t.yaw_rad * 57.2957795F;
  if (r.number(n, p, "yaw_deg", yaw_deg, false, [](float v) {
        return v > 0.0F && v <= 180.0F ? "" : "must be in (0, 180], got " + show(v);
      })) {
    t.yaw_rad = yaw_deg / 57.2957795F;
  }
  r.number(n, p, "settle_s", t.settle_s, false, kDuration);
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
  r.integer(n, p, "land_retries", f.land_retries, false, util::within(0, 100));
  r.number(n, p, "target_lost_s", f.target_lost_s, false, kTime);
  r.number(n, p, "min_visible_height_m", f.min_visible_height_m, false,
           util::within(0.0, 120.0, "m"));
  r.number(n, p, "heartbeat_timeout_s", f.heartbeat_timeout_s, false, kTime);
  r.number(n, p, "camera_timeout_s", f.camera_timeout_s, false, kTime);
  r.number(n, p, "battery_reserve_pct", f.battery_reserve_pct, false, [](float v) {
    return v >= 0.0F && v < 100.0F ? "" : "must be in [0, 100), got " + show(v);
  });
  r.number(n, p, "ack_timeout_s", f.ack_timeout_s, false, kTime);
  r.integer(n, p, "command_retries", f.command_retries, false, util::within(1, 100));
  r.number(n, p, "disarm_wait_s", f.disarm_wait_s, false, kDuration);
}

void read_acquisition(YamlReader& r, const YAML::Node& n, AcquisitionGate& g) {
  const std::string p = "acquisition";
  r.check_keys(n, p, {"mode", "tracked_s", "max_gap_s"});
  choice(r, n, p, "mode", g.mode,
         {{"auto", GateMode::kAuto}, {"on", GateMode::kOn}, {"off", GateMode::kOff}});
  // ArduCopter acquires after 2 s of updates at most 0.5 s apart: a shorter
  // track or a longer gap would let LAND start blind.
  r.number(n, p, "tracked_s", g.tracked_s, false, util::within(2.0, 60.0, "s"));
  r.number(n, p, "max_gap_s", g.max_gap_s, false, [](float v) {
    return v > 0.0F && v <= 0.5F ? "" : "must be in (0, 0.5] s, got " + show(v);
  });
}

// Pad files already read: a mission may name one file for many locations.
struct PadIds {
  std::vector<int> ids;
  std::string error;
};
using PadCache = std::map<std::string, PadIds>;

void read_location(YamlReader& r, const YAML::Node& n, const std::string& p,
                   const std::string& base_dir, PadCache& pads, Location& l) {
  r.check_keys(n, p,
               {"name", "pad", "tag_ids", "action", "approx_ned_m", "yaw_deg", "dwell_s",
                "wait_for_measurement_done", "wait_for"});
  r.text(n, p, "name", l.name, true);
  choice(r, n, p, "action", l.action,
         {{"land", LocationAction::kLand}, {"register", LocationAction::kRegister}});
  r.vector(n, p, "approx_ned_m", l.approx_pos_ned_m, true, Check<float>(kSiteCoordinate));
  r.number(n, p, "yaw_deg", l.yaw_deg, false, [](float v) {
    return v >= -360.0F && v <= 360.0F ? "" : "must be in [-360, 360], got " + show(v);
  });
  r.number(n, p, "dwell_s", l.dwell_s, true, kDuration);
  r.boolean(n, p, "wait_for_measurement_done", l.wait_for_measurement_done);
  r.text(n, p, "wait_for", l.wait_for, false);
  const bool has_pad = r.text(n, p, "pad", l.pad_file, false);
  const bool has_ids = r.int_list(n, p, "tag_ids", l.tag_ids, false);
  if (has_pad && has_ids) {
    r.error(n, p, "give either pad or tag_ids, not both");
  } else if (!has_pad && !has_ids && !n["pad"] && !n["tag_ids"]) {
    r.error(n, p, "required key missing: pad (a pad file) or tag_ids");
  } else if (has_pad) {
    const std::string file = util::resolve_path(base_dir, l.pad_file);
    auto cached = pads.find(file);
    if (cached == pads.end()) {
      // The pad format and its validation belong to companion/config.
      const companion::Expected<companion::PadLayout> pad = companion::load_pad(file);
      PadIds ids;
      if (pad) {
        for (const companion::PadTag& t : pad->tags)
          ids.ids.push_back(t.id);
      } else {
        ids.error = pad.error();
      }
      cached = pads.emplace(file, std::move(ids)).first;
    }
    if (!cached->second.error.empty()) {
      r.error(n["pad"], p + ".pad", cached->second.error);
    } else {
      l.tag_ids = cached->second.ids;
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
                                   "acquisition",
                                   "adaptive_layout",
                                   "locations"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  check_keys_list(r, root, keys);
  r.text(root, "", "name", c.name, true);
  r.vector(root, "", "home_ned_m", c.home_ned_m, false, Check<float>(kSiteCoordinate));
  r.number(root, "", "search_height_m", c.search_height_m, true, kHeight);
  r.number(root, "", "approach_height_m", c.approach_height_m, false, kHeight);
  r.number(root, "", "setpoint_period_s", c.setpoint_period_s, false, [](float v) {
    return v > 0.0F && v <= 1.0F ? "" : "must be in (0, 1], got " + show(v);
  });
  r.integer(root, "", "detections_to_confirm", c.detections_to_confirm, false,
            util::within(1, 1000));
  r.boolean(root, "", "adaptive_layout", c.adaptive_layout);
  if (const YAML::Node s = root["speeds"]) {
    r.check_keys(s, "speeds", {"transit_mps", "search_mps", "approach_mps"});
    r.number(s, "speeds", "transit_mps", c.transit_speed_mps, false, kSpeed);
    r.number(s, "speeds", "search_mps", c.search_speed_mps, false, kSpeed);
    r.number(s, "speeds", "approach_mps", c.approach_speed_mps, false, kSpeed);
  }
  if (const YAML::Node s = root["search"]) {
    r.check_keys(s, "search", {"pattern", "half_width_m", "lane_spacing_m"});
    choice(r, s, "search", "pattern", c.search.pattern,
           {{"lawn_mower", SearchPattern::kLawnMower},
            {"expanding_square", SearchPattern::kExpandingSquare}});
    r.number(s, "search", "half_width_m", c.search.half_width_m, false,
             util::above(0.0, 500.0, "m"));
    // Lanes under 5 cm apart are no search (1e-9 m gave 1e9 waypoints).
    if (r.number(s, "search", "lane_spacing_m", c.search.lane_spacing_m, false,
                 util::within(0.05, 1000.0, "m")) &&
        c.search.lane_spacing_m > 2.0F * c.search.half_width_m) {
      r.error(s["lane_spacing_m"], "search.lane_spacing_m",
              "must not exceed the search width 2 * half_width_m = " +
                  show(2.0F * c.search.half_width_m));
    }
  }
  if (const YAML::Node n = root["time_limits_s"]) read_limits(r, n, c.limits);
  if (const YAML::Node n = root["tolerances"]) read_tolerances(r, n, c.tolerance);
  if (const YAML::Node n = root["failsafe"]) read_failsafe(r, n, c.failsafe);
  if (const YAML::Node n = root["acquisition"]) read_acquisition(r, n, c.acquisition);

  const YAML::Node locs = root["locations"];
  if (!locs) {
    r.error(root, "locations", "required key missing");
  } else if (!locs.IsSequence() || locs.size() == 0) {
    r.error(locs, "locations", "expected a non-empty list of locations");
  } else {
    PadCache pads;
    std::map<std::string, std::size_t> names;  // location name -> index
    std::map<int, std::size_t> land_tags;      // tag id -> first land location using it
    for (std::size_t i = 0; i < locs.size(); ++i) {
      const std::string p = "locations[" + std::to_string(i) + "]";
      if (!locs[i].IsMap()) {
        r.error(locs[i], p, "expected a map");
        continue;
      }
      Location l;
      read_location(r, locs[i], p, base_dir, pads, l);
      for (int k = 0; k < 3; ++k)
        l.approx_pos_ned_m[k] -= c.home_ned_m[k];
      // Cross-checks against what is already read: one lookup per name and
      // id, one error per location (was one per pair: quadratic).
      if (!l.name.empty() && !names.emplace(l.name, i).second) {
        r.error(locs[i]["name"], p + ".name", "duplicate location name '" + l.name + "'");
      }
      if (l.action == LocationAction::kLand) {
        std::string shared, owner;
        for (int id : l.tag_ids) {
          const auto [it, fresh] = land_tags.emplace(id, i);
          if (fresh || it->second == i) continue;
          shared += (shared.empty() ? "" : ", ") + std::to_string(id);
          if (owner.empty()) owner = c.locations[it->second].name;
        }
        if (!shared.empty()) {
          const bool one = shared.find(',') == std::string::npos;
          r.error(locs[i], p,
                  (one ? "tag id " : "tag ids ") + shared + (one ? " is" : " are") +
                      " also used by location '" + owner + "': each pad needs its own ids");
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

namespace {

// wait_for: "<vehicle> <landed|left|registered|skipped> <location>", the
// milestone text another vehicle's companion relays. In a fleet file every
// wait must name another vehicle of the fleet and one of its locations, and
// the waits must not form a cycle (each vehicle flies its locations in
// order, so "A at L2 waits for B at L1" and "B at L1 waits for A at L2"
// never start). `node_of(v, k)` locates vehicle v's location k for errors.
struct WaitRef {
  std::size_t vehicle = 0, location = 0;
};

void check_waits(YamlReader& r, const std::vector<VehicleMission>& fleet, bool whole_fleet,
                 const std::function<YAML::Node(std::size_t, std::size_t)>& node_of,
                 const std::function<std::string(std::size_t, std::size_t)>& key_of) {
  std::vector<std::size_t> first(fleet.size() + 1, 0);  // node index of (v, 0)
  for (std::size_t v = 0; v < fleet.size(); ++v)
    first[v + 1] = first[v] + fleet[v].config.locations.size();
  std::vector<std::optional<std::size_t>> waits_on(first.back());
  std::vector<std::string> names;
  for (const VehicleMission& v : fleet)
    names.push_back(v.name);
  for (std::size_t v = 0; v < fleet.size(); ++v) {
    const auto& locs = fleet[v].config.locations;
    for (std::size_t k = 0; k < locs.size(); ++k) {
      const std::string& w = locs[k].wait_for;
      if (w.empty()) continue;
      const YAML::Node at = node_of(v, k);
      const std::string key = key_of(v, k);
      std::istringstream words(w);
      std::string who, verb, where, extra;
      words >> who >> verb >> where >> extra;
      if (where.empty() || !extra.empty() ||
          (verb != "landed" && verb != "left" && verb != "registered" && verb != "skipped")) {
        r.error(at, key,
                "expected '<vehicle> landed|left|registered|skipped <location>', got '" + w + "'");
        continue;
      }
      if (who == fleet[v].name) {
        r.error(at, key, "'" + w + "' names this vehicle itself: it would wait for itself");
        continue;
      }
      if (!whole_fleet) continue;  // another vehicle's file: not known here
      const auto other = std::find(names.begin(), names.end(), who);
      if (other == names.end()) {
        const std::string near = util::closest_key(who, names);
        r.error(at, key,
                "'" + w + "' names vehicle '" + who + "', which is not in this fleet" +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)"));
        continue;
      }
      const auto o = static_cast<std::size_t>(other - names.begin());
      const auto& olocs = fleet[o].config.locations;
      std::size_t j = 0;
      while (j < olocs.size() && olocs[j].name != where)
        ++j;
      if (j == olocs.size()) {
        r.error(at, key, "'" + w + "': vehicle '" + who + "' has no location '" + where + "'");
        continue;
      }
      waits_on[first[v] + k] = first[o] + j;
    }
  }
  // Cycle search over "starting (v, k) needs (v, k-1) and what (v, k)
  // waits for" (iterative DFS; 0 new, 1 on the path, 2 done).
  std::vector<char> state(first.back(), 0);
  auto vehicle_of = [&](std::size_t n) {
    return static_cast<std::size_t>(std::upper_bound(first.begin(), first.end(), n) -
                                    first.begin() - 1);
  };
  for (std::size_t start = 0; start < state.size(); ++start) {
    if (state[start] != 0) continue;
    std::vector<std::pair<std::size_t, int>> stack{{start, 0}};
    state[start] = 1;
    while (!stack.empty()) {
      auto& [n, edge] = stack.back();
      std::optional<std::size_t> next;
      if (edge == 0 && n > first[vehicle_of(n)]) next = n - 1;
      if (edge == 1) next = waits_on[n];
      if (edge >= 2) {
        state[n] = 2;
        stack.pop_back();
        continue;
      }
      ++edge;
      if (!next || state[*next] == 2) continue;
      if (state[*next] == 1) {
        const std::size_t v = vehicle_of(n), k = n - first[v];
        r.error(node_of(v, k), key_of(v, k),
                "'" + fleet[v].config.locations[k].wait_for +
                    "' closes a cycle of waits: these vehicles would wait for each other forever");
        return;
      }
      state[*next] = 1;
      stack.push_back({*next, 0});
    }
  }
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
    vr.number(node, "", "top_tag_side_m", v.top_tag_side_m, false, util::above(0.0, 2.0, "m"));
    vr.number(node, "", "top_tag_height_m", v.top_tag_height_m, false, util::within(0.0, 2.0, "m"));
    MissionLoad m =
        read_mission(vr, node, base_dir, {"top_tag_id", "top_tag_side_m", "top_tag_height_m"});
    r.absorb(vr, prefix);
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
    const YAML::Node locs = root["locations"];
    auto node_of = [&](std::size_t, std::size_t k) {
      return locs && locs.IsSequence() && k < locs.size() ? locs[k] : root;
    };
    auto key_of = [](std::size_t, std::size_t k) {
      return "locations[" + std::to_string(k) + "].wait_for";
    };
    check_waits(r, fleet, false, node_of, key_of);
  } else {
    r.check_keys(root, "", {"name", "defaults", "vehicles"});
    YAML::Node defaults(YAML::NodeType::Map);
    if (root["defaults"]) {
      if (root["defaults"].IsMap()) {
        defaults = root["defaults"];
      } else {
        r.error(root["defaults"], "defaults", "expected a map of keys every vehicle shares");
      }
    }
    if (!vehicles.IsSequence() || vehicles.size() == 0) {
      r.error(vehicles, "vehicles", "expected a non-empty list of vehicles");
    } else {
      for (std::size_t i = 0; i < vehicles.size(); ++i) {
        const std::string prefix = "vehicles[" + std::to_string(i) + "]";
        if (!vehicles[i].IsMap()) {
          r.error(vehicles[i], prefix, "expected a map (name, home_ned_m, locations, ...)");
          continue;
        }
        add(merged(defaults, vehicles[i]), prefix + ".");
      }
    }
    if (fleet.size() == vehicles.size()) {
      auto node_of = [&](std::size_t v, std::size_t k) {
        const YAML::Node locs = vehicles[v]["locations"];
        return locs && locs.IsSequence() && k < locs.size() ? locs[k] : vehicles[v];
      };
      auto key_of = [](std::size_t v, std::size_t k) {
        return "vehicles[" + std::to_string(v) + "].locations[" + std::to_string(k) + "].wait_for";
      };
      check_waits(r, fleet, true, node_of, key_of);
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
  auto text = util::read_text_file(path, util::kMaxYamlBytes);
  if (!text) return std::vector<ConfigError>{text.error_detail()};
  return parse_fleet(*text, path, util::directory_of(path));
}

MissionLoad load_mission_file(const std::string& path) {
  auto text = util::read_text_file(path, util::kMaxYamlBytes);
  if (!text) return std::vector<ConfigError>{text.error_detail()};
  return parse_mission(*text, path, util::directory_of(path));
}

}  // namespace perch::mission
