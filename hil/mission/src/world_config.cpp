// SPDX-License-Identifier: BSD-3-Clause
// World file (YAML) -> WorldConfig. Keys are checked like the scenario and
// mission files: unknown keys, missing keys, wrong types and bad values are
// all reported, with the line they are on.
#include <cmath>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "perch/util/yaml_reader.hpp"

#include "perch/hil/mission_world_config.hpp"

namespace perch::hil {
namespace {

constexpr double kDeg = M_PI / 180.0;

std::string join_path(const std::string& base, const std::string& p) {
  if (p.empty() || p.front() == '/' || base.empty()) return p;
  return base + "/" + p;
}

// The world file's reads, on the project's one YAML reader (companion/util:
// duplicate keys, unknown keys with "did you mean", finite numbers, the
// size cap, file:line: key in every message). `path` ends with a dot.
class Reader {
 public:
  explicit Reader(const std::string& file) : r_(file) {}

  util::YamlReader& yaml() { return r_; }

  void error(const YAML::Node& at, const std::string& key, const std::string& problem) {
    r_.error(at, key, problem);
  }

  // Reports keys of `map` not in `known`.
  void only(const YAML::Node& map, const std::string& path, const std::set<std::string>& known) {
    if (!map || !map.IsMap()) return;
    const std::string base =
        !path.empty() && path.back() == '.' ? path.substr(0, path.size() - 1) : path;
    r_.check_keys(map, base, std::vector<std::string>(known.begin(), known.end()));
  }

  // parent[k], or no node when parent is not a map (yaml-cpp throws on a
  // scalar's operator[]; the caller reports a missing key, and the section's
  // own check that it is a map reports the rest).
  static YAML::Node child(const YAML::Node& parent, const std::string& k) {
    return parent.IsMap() ? parent[k] : YAML::Node();
  }

  bool require_map(const YAML::Node& n, const YAML::Node& parent, const std::string& key) {
    if (!n) {
      error(parent, key, "missing");
      return false;
    }
    if (!n.IsMap()) {
      error(n, key, "expected a mapping");
      return false;
    }
    return true;
  }

  std::string text(const YAML::Node& parent, const std::string& k, const std::string& path,
                   bool required, const std::string& fallback = {}) {
    const YAML::Node n = child(parent, k);
    if (!n) {
      if (required) error(parent, path + k, "missing");
      return fallback;
    }
    if (!n.IsScalar()) {
      error(n, path + k, "expected a string");
      return fallback;
    }
    return n.as<std::string>();
  }

  double number(const YAML::Node& parent, const std::string& k, const std::string& path,
                bool required, double fallback, double lo, double hi) {
    const YAML::Node n = child(parent, k);
    if (!n) {
      if (required) error(parent, path + k, "missing");
      return fallback;
    }
    double v = 0;
    try {
      v = n.IsScalar() ? n.as<double>() : throw YAML::Exception(n.Mark(), "not a scalar");
    } catch (const YAML::Exception&) {
      error(n, path + k, "expected a number");
      return fallback;
    }
    if (!(v >= lo && v <= hi)) {
      std::ostringstream s;
      s << v << " is outside [" << lo << ", " << hi << "]";
      error(n, path + k, s.str());
      return fallback;
    }
    return v;
  }

  Eigen::Vector3d vec3(const YAML::Node& parent, const std::string& k, const std::string& path,
                       bool required, const Eigen::Vector3d& fallback) {
    const YAML::Node n = child(parent, k);
    if (!n) {
      if (required) error(parent, path + k, "missing");
      return fallback;
    }
    if (!n.IsSequence() || n.size() != 3) {
      error(n, path + k, "expected [north, east, down]");
      return fallback;
    }
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      try {
        v[i] = n[i].IsScalar() ? n[i].as<double>() : throw YAML::Exception(n.Mark(), "list");
      } catch (const YAML::Exception&) {
        error(n[i], path + k, "expected a number");
        return fallback;
      }
      if (!std::isfinite(v[i]) || std::abs(v[i]) > 1e4) {
        error(n[i], path + k, "not a plausible coordinate");
        return fallback;
      }
    }
    return v;
  }

 private:
  util::YamlReader r_;
};

}  // namespace

Eigen::Isometry3d WorldStructure::site_from_structure() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = origin_site_ned_m;
  return t;
}

Eigen::Isometry3d WorldPad::site_from_pad() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = pos_site_ned_m;
  return t;
}

const WorldPad* WorldConfig::find_pad(const std::string& pad_name) const {
  for (const WorldPad& p : pads)
    if (p.name == pad_name) return &p;
  return nullptr;
}

companion::Expected<WorldConfig> parse_world(const std::string& yaml_text, const std::string& file,
                                             const std::string& base_dir) {
  Reader rd(file);
  const auto loaded = rd.yaml().load_text(yaml_text);
  if (!loaded) return companion::make_error(rd.yaml().message());
  const YAML::Node root = *loaded;
  rd.only(root, "",
          {"name", "conditions", "structure", "pads", "occlusions", "navigation", "camera_error"});

  WorldConfig w;
  w.file = file;
  w.name = rd.text(root, "name", "", true);

  const std::string cond = rd.text(root, "conditions", "", true);
  if (!cond.empty()) {
    w.conditions_file = join_path(base_dir, cond);
    const ScenarioLoad s = load_scenario_file(w.conditions_file);
    if (!s.ok()) {
      for (const util::Error& e : s.errors)
        rd.error(root["conditions"], "conditions", e.to_string());
    } else {
      w.conditions = *s.scenario;
    }
  }

  const YAML::Node st = root["structure"];
  if (rd.require_map(st, root, "structure")) {
    rd.only(st, "structure.", {"name", "origin_ned_m", "yaw_deg", "length_m", "width_m"});
    w.structure.name = rd.text(st, "name", "structure.", false, "beam");
    w.structure.origin_site_ned_m =
        rd.vec3(st, "origin_ned_m", "structure.", true, Eigen::Vector3d::Zero());
    if (w.structure.origin_site_ned_m.z() > 0)
      rd.error(st["origin_ned_m"], "structure.origin_ned_m",
               "down must be <= 0 (above the ground)");
    w.structure.yaw_rad = rd.number(st, "yaw_deg", "structure.", false, 0, -360, 360) * kDeg;
    w.structure.length_m = rd.number(st, "length_m", "structure.", true, 1, 0.05, 100);
    w.structure.width_m = rd.number(st, "width_m", "structure.", true, 0.3, 0.05, 100);
  }

  const YAML::Node pads = root["pads"];
  if (!pads || !pads.IsSequence() || pads.size() == 0) {
    rd.error(pads ? pads : root, "pads", "expected a list of pads");
  } else {
    std::set<std::string> names;
    std::set<int> ids;
    for (std::size_t i = 0; i < pads.size(); ++i) {
      const YAML::Node p = pads[i];
      const std::string path = "pads[" + std::to_string(i) + "].";
      if (!p.IsMap()) {
        rd.error(p, "pads[" + std::to_string(i) + "]", "expected a mapping");
        continue;
      }
      rd.only(p, path, {"name", "pad", "pos_ned_m", "yaw_deg"});
      WorldPad wp;
      wp.name = rd.text(p, "name", path, true);
      if (!wp.name.empty() && !names.insert(wp.name).second)
        rd.error(p["name"], path + "name", "'" + wp.name + "' is used twice");
      const std::string pad_file = rd.text(p, "pad", path, true);
      wp.pos_site_ned_m = rd.vec3(p, "pos_ned_m", path, true, Eigen::Vector3d::Zero());
      wp.yaw_rad = rd.number(p, "yaw_deg", path, false, 0, -360, 360) * kDeg;
      if (!pad_file.empty()) {
        wp.pad_file = join_path(base_dir, pad_file);
        auto layout = companion::load_pad(wp.pad_file);
        if (!layout) {
          rd.error(p["pad"], path + "pad", layout.error());
        } else {
          wp.layout = *layout;
          for (const companion::PadTag& t : wp.layout.tags)
            if (!ids.insert(t.id).second)
              rd.error(p["pad"], path + "pad",
                       "tag id " + std::to_string(t.id) + " is on two pads");
        }
      }
      w.pads.push_back(std::move(wp));
    }
  }

  if (const YAML::Node occ = root["occlusions"]) {
    if (!occ.IsSequence()) {
      rd.error(occ, "occlusions", "expected a list");
    } else {
      for (std::size_t i = 0; i < occ.size(); ++i) {
        const std::string path = "occlusions[" + std::to_string(i) + "].";
        if (!occ[i].IsMap()) {
          rd.error(occ[i], "occlusions[" + std::to_string(i) + "]", "expected a mapping");
          continue;
        }
        rd.only(occ[i], path, {"pad", "below_height_m"});
        Occlusion o;
        o.pad = rd.text(occ[i], "pad", path, true);
        o.below_height_m = rd.number(occ[i], "below_height_m", path, true, 0, 0, 100);
        if (!o.pad.empty() && !w.find_pad(o.pad))
          rd.error(occ[i]["pad"], path + "pad", "no pad named '" + o.pad + "'");
        w.occlusions.push_back(o);
      }
    }
  }

  if (const YAML::Node nav = root["navigation"]) {
    if (rd.require_map(nav, root, "navigation")) {
      rd.only(nav, "navigation.", {"pos_h_sigma_m", "pos_v_sigma_m"});
      if (nav["pos_h_sigma_m"])
        w.navigation.pos_h_sigma_m = rd.number(nav, "pos_h_sigma_m", "navigation.", true, 1, 0, 10);
      if (nav["pos_v_sigma_m"])
        w.navigation.pos_v_sigma_m =
            rd.number(nav, "pos_v_sigma_m", "navigation.", true, 0.3, 0, 10);
    }
  }

  if (const YAML::Node cam = root["camera_error"]) {
    if (rd.require_map(cam, root, "camera_error")) {
      rd.only(cam, "camera_error.", {"focal_sigma_pct", "centre_sigma_px"});
      if (cam["focal_sigma_pct"])
        w.camera_error.focal_sigma_pct =
            rd.number(cam, "focal_sigma_pct", "camera_error.", true, 0, 0, 5);
      if (cam["centre_sigma_px"])
        w.camera_error.centre_sigma_px =
            rd.number(cam, "centre_sigma_px", "camera_error.", true, 0, 0, 20);
    }
  }

  if (!rd.yaml().ok()) return companion::make_error(rd.yaml().message());
  return w;
}

companion::Expected<WorldConfig> load_world_file(const std::string& path) {
  auto text = util::read_text_file(path, util::kMaxYamlBytes);
  if (!text) return companion::make_error(text.error());
  const std::size_t slash = path.find_last_of('/');
  return parse_world(*text, path, slash == std::string::npos ? "." : path.substr(0, slash));
}

}  // namespace perch::hil
