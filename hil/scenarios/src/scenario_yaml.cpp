// SPDX-License-Identifier: BSD-3-Clause
// YAML -> Scenario with validation, through the one YAML reader
// (perch/util/yaml_reader.hpp): the file's size, nesting and duplicate keys
// are checked before any value is read; every mapping's keys are checked
// against the ones it may have (with "did you mean"); each value is read
// typed and located, and every problem is reported with its file, line and
// dotted key, in one pass.
//
// A key given with no value (`wind:`, `rate_hz: ~`) is as if absent: its
// default stands (scenario files have always been read so).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "perch/hil/scenario.hpp"
#include "perch/util/yaml_reader.hpp"

namespace perch::hil {
namespace {

using util::YamlReader;

// map[key] when it is there with a value (not null).
bool given(const YAML::Node& map, const char* key) {
  if (!map.IsMap()) return false;
  const YAML::Node n = map[key];
  return n && !n.IsNull();
}

// map[key] is there, with a value or not.
bool named(const YAML::Node& map, const char* key) {
  return map.IsMap() && map[key];
}

// lo <= v <= hi, in the scenario files' words.
util::Check<double> in(double lo, double hi) {
  return [lo, hi](double v) -> std::string {
    if (v >= lo && v <= hi) return "";
    std::ostringstream s;
    s << "must be in [" << lo << ", " << hi << "], got " << v;
    return s.str();
  };
}

// The mapping map[key] (its keys checked against `allowed`), or an
// undefined node, on which every read below reads nothing: absent, null,
// or not a mapping (an error).
YAML::Node section(YamlReader& rd, const YAML::Node& map, const std::string& path, const char* key,
                   std::initializer_list<const char*> allowed) {
  YAML::Node out;
  if (!given(map, key) || !rd.section(map, path, key, out, false)) return YAML::Node();
  rd.check_keys(out, YamlReader::join(path, key), allowed);
  return out;
}

void number(YamlReader& rd, const YAML::Node& map, const std::string& path, const char* key,
            double& out, double lo, double hi) {
  if (given(map, key)) rd.real(map, path, key, out, false, in(lo, hi));
}

template <class Int>
void integer(YamlReader& rd, const YAML::Node& map, const std::string& path, const char* key,
             Int& out, double lo, double hi) {
  if (!given(map, key)) return;
  double v = 0.0;
  if (!rd.real(map, path, key, v, false)) return;
  if (v != std::floor(v) || v < lo || v > hi) {
    std::ostringstream s;
    s << "must be an integer in [" << lo << ", " << hi << "], got " << map[key].Scalar();
    rd.error(map[key], YamlReader::join(path, key), s.str());
    return;
  }
  out = static_cast<Int>(v);
}

void boolean(YamlReader& rd, const YAML::Node& map, const std::string& path, const char* key,
             bool& out) {
  if (given(map, key)) rd.boolean(map, path, key, out);
}

// Any scalar, the empty string included.
void string(YamlReader& rd, const YAML::Node& map, const std::string& path, const char* key,
            std::string& out) {
  if (!given(map, key)) return;
  const YAML::Node n = map[key];
  if (!n.IsScalar()) {
    rd.error(n, YamlReader::join(path, key), "expected a string");
    return;
  }
  out = n.Scalar();
}

void ned(YamlReader& rd, const YAML::Node& map, const std::string& path, const char* key,
         std::array<double, 3>& out, double lo, double hi) {
  if (!given(map, key)) return;
  if (!map[key].IsSequence() || map[key].size() != 3) {
    rd.error(map[key], YamlReader::join(path, key),
             "expected a list of 3 numbers [north, east, down]");
    return;
  }
  rd.vector(map, path, key, out, false, in(lo, hi));
}

// params: a mapping of NAME: number, in file order.
void params(YamlReader& rd, const YAML::Node& map, std::vector<ParamOverride>& out) {
  if (!given(map, "params")) return;
  const YAML::Node n = map["params"];
  if (!n.IsMap()) {
    rd.error(n, "params", "expected a mapping of NAME: value");
    return;
  }
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) {
      rd.error(kv.first, "params", "a parameter name must be a plain name");
      continue;
    }
    const std::string name = kv.first.Scalar();
    if (name.empty() || name.size() > 16) {
      rd.error(kv.first, "params." + name, "a parameter name has 1 to 16 characters");
      continue;
    }
    double v = 0.0;
    if (rd.real(n, "params", name.c_str(), v, false))
      out.push_back({name, v, kv.first.Mark().line + 1});
  }
}

void read_camera(YamlReader& rd, const YAML::Node& root, Scenario& s) {
  const YAML::Node c = section(rd, root, "", "camera",
                               {"rate_hz", "latency_ms", "drop_rate", "blackout", "lighting",
                                "profile", "imaging", "illumination"});
  const std::string cp = "camera";
  number(rd, c, cp, "rate_hz", s.camera.rate_hz, 1, 240);
  const YAML::Node l = section(rd, c, cp, "latency_ms", {"mean", "std"});
  number(rd, l, "camera.latency_ms", "mean", s.camera.latency_mean_ms, 0, 2000);
  number(rd, l, "camera.latency_ms", "std", s.camera.latency_std_ms, 0, 1000);
  number(rd, c, cp, "drop_rate", s.camera.drop_rate, 0, 1);
  const YAML::Node b = section(rd, c, cp, "blackout", {"rate_hz", "duration_s", "after_land_s"});
  number(rd, b, "camera.blackout", "rate_hz", s.camera.blackout_rate_hz, 0, 10);
  number(rd, b, "camera.blackout", "duration_s", s.camera.blackout_s, 0, 60);
  number(rd, b, "camera.blackout", "after_land_s", s.camera.blackout_after_land_s, 0, 600);
  number(rd, c, cp, "lighting", s.camera.lighting, 0.05, 4);
  string(rd, c, cp, "profile", s.camera.profile);
  if (auto p = render::camera_profile(s.camera.profile)) {
    s.camera.imaging = *p;
  } else {
    std::string names;
    for (const std::string& n : render::camera_profile_names())
      names += (names.empty() ? "" : ", ") + n;
    rd.error(c["profile"], "camera.profile",
             "unknown camera profile '" + s.camera.profile + "' (known: " + names + ")");
  }
  if (named(c, "imaging")) {
    // Overrides of the profile; every term off at 0 (tone: linear).
    const YAML::Node im = section(
        rd, c, cp, "imaging",
        {"gain", "vignetting", "defocus_px", "exposure_ms", "readout_ms", "motion_px",
         "motion_angle_deg", "read_noise_dn", "shot_noise", "tone", "gamma", "jpeg_quality"});
    const std::string ip = "camera.imaging";
    render::Imaging& m = s.camera.imaging;
    double exposure_ms = m.exposure_s * 1e3, readout_ms = m.readout_s * 1e3;
    double angle_deg = m.motion_blur_angle_rad * 180 / M_PI;
    number(rd, im, ip, "gain", m.exposure, 0.05, 4);
    number(rd, im, ip, "vignetting", m.vignetting, 0, 0.9);
    number(rd, im, ip, "defocus_px", m.defocus_sigma_px, 0, 10);
    number(rd, im, ip, "exposure_ms", exposure_ms, 0, 200);
    number(rd, im, ip, "readout_ms", readout_ms, 0, 100);
    number(rd, im, ip, "motion_px", m.motion_blur_px, 0, 50);
    number(rd, im, ip, "motion_angle_deg", angle_deg, -360, 360);
    number(rd, im, ip, "read_noise_dn", m.noise_sigma_dn, 0, 50);
    number(rd, im, ip, "shot_noise", m.shot_noise, 0, 10);
    std::string tone = render::to_string(m.tone);
    string(rd, im, ip, "tone", tone);
    if (auto t = render::tone_curve_of(tone)) {
      m.tone = *t;
    } else {
      rd.error(im["tone"], "camera.imaging.tone",
               "unknown tone curve '" + tone + "' (known: linear, gamma, srgb)");
    }
    number(rd, im, ip, "gamma", m.gamma, 1, 4);
    integer(rd, im, ip, "jpeg_quality", m.jpeg_quality, 0, 100);
    m.exposure_s = exposure_ms * 1e-3;
    m.readout_s = readout_ms * 1e-3;
    m.motion_blur_angle_rad = angle_deg * M_PI / 180;
  }
  if (named(c, "illumination")) {
    const YAML::Node il = section(rd, c, cp, "illumination", {"gradient_per_m", "direction_deg"});
    number(rd, il, "camera.illumination", "gradient_per_m", s.camera.illumination_gradient_per_m,
           -2, 2);
    number(rd, il, "camera.illumination", "direction_deg", s.camera.illumination_direction_deg,
           -360, 360);
  }
}

void read(YamlReader& rd, const YAML::Node& root, Scenario& s) {
  rd.check_keys(root, "",
                {"name", "description", "vehicle", "runs", "seed", "timeout_s", "estimator", "wind",
                 "camera", "pad", "start", "sensors", "link", "params"});
  string(rd, root, "", "name", s.name);
  string(rd, root, "", "description", s.description);
  if (named(root, "vehicle")) {
    std::string v;
    string(rd, root, "", "vehicle", v);
    if (v == "x8") {
      s.vehicle = VehicleKind::x8;
    } else if (v == "qav210") {
      s.vehicle = VehicleKind::qav210;
    } else if (!v.empty()) {
      rd.error(root["vehicle"], "vehicle", "must be x8 or qav210, got '" + v + "'");
    }
  } else {
    rd.error(root, "vehicle", "missing (x8 or qav210)");
  }
  integer(rd, root, "", "runs", s.runs, 1, 100000);
  integer(rd, root, "", "seed", s.seed, 0, 9.0e15);
  number(rd, root, "", "timeout_s", s.timeout_s, 1, 3600);
  if (named(root, "estimator")) {
    std::string e;
    string(rd, root, "", "estimator", e);
    if (const auto est = estimator_from_string(e)) {
      s.estimator = *est;
    } else {
      rd.error(root["estimator"], "estimator",
               "must be full, fixed-lag or on-arrival, got '" + e + "'");
    }
  }
  {
    const YAML::Node w = section(rd, root, "", "wind",
                                 {"mean_mps", "gust_mps", "direction_deg", "shear_roughness_m"});
    number(rd, w, "wind", "mean_mps", s.wind.mean_mps, 0, 30);
    s.wind.gust_mps = s.wind.mean_mps;
    number(rd, w, "wind", "gust_mps", s.wind.gust_mps, 0, 40);
    number(rd, w, "wind", "direction_deg", s.wind.direction_deg, -360, 360);
    number(rd, w, "wind", "shear_roughness_m", s.wind.shear_roughness_m, 0, 2);
    if (s.wind.gust_mps < s.wind.mean_mps && named(w, "gust_mps")) {
      std::ostringstream m;
      m << "must be at least wind.mean_mps (" << s.wind.mean_mps << "), got " << s.wind.gust_mps;
      rd.error(w["gust_mps"], "wind.gust_mps", m.str());
    }
  }
  read_camera(rd, root, s);
  {
    const YAML::Node p =
        section(rd, root, "", "pad", {"pos_ned_m", "yaw_deg", "layout", "decoy", "structure"});
    ned(rd, p, "pad", "pos_ned_m", s.pad.pos_ned_m, -10000, 10000);
    number(rd, p, "pad", "yaw_deg", s.pad.yaw_deg, -360, 360);
    string(rd, p, "pad", "layout", s.pad.layout);
    boolean(rd, p, "pad", "decoy", s.pad.decoy);
    if (named(p, "structure")) {
      const YAML::Node st =
          section(rd, p, "pad", "structure", {"width_m", "length_m", "top_height_m", "yaw_deg"});
      Structure str;
      number(rd, st, "pad.structure", "width_m", str.width_m, 0.05, 100);
      number(rd, st, "pad.structure", "length_m", str.length_m, 0.05, 1000);
      number(rd, st, "pad.structure", "top_height_m", str.top_height_m, 0, 500);
      number(rd, st, "pad.structure", "yaw_deg", str.yaw_deg, -360, 360);
      s.pad.structure = str;
    }
  }
  {
    const YAML::Node st = section(rd, root, "", "start", {"pos_ned_m", "yaw_deg", "scatter_m"});
    ned(rd, st, "start", "pos_ned_m", s.start.pos_ned_m, -10000, 10000);
    number(rd, st, "start", "yaw_deg", s.start.yaw_deg, -360, 360);
    number(rd, st, "start", "scatter_m", s.start.scatter_m, 0, 100);
  }
  {
    const YAML::Node se =
        section(rd, root, "", "sensors",
                {"imu_noise_scale", "nav_vel_sigma_mps", "nav_pos_sigma_m", "rangefinder"});
    number(rd, se, "sensors", "imu_noise_scale", s.sensors.imu_noise_scale, 0, 100);
    number(rd, se, "sensors", "nav_vel_sigma_mps", s.sensors.nav_vel_sigma_mps, 0, 5);
    number(rd, se, "sensors", "nav_pos_sigma_m", s.sensors.nav_pos_sigma_m, 0, 100);
    boolean(rd, se, "sensors", "rangefinder", s.sensors.rangefinder);
  }
  {
    const YAML::Node l = section(rd, root, "", "link", {"byte_corrupt_rate", "byte_drop_rate"});
    number(rd, l, "link", "byte_corrupt_rate", s.link.byte_corrupt_rate, 0, 1);
    number(rd, l, "link", "byte_drop_rate", s.link.byte_drop_rate, 0, 1);
  }
  params(rd, root, s.params);
  // The start must be above the pad surface (NED: smaller down).
  const double surface = s.pad.pos_ned_m[2];
  if (s.start.pos_ned_m[2] > surface - 0.5) {
    std::ostringstream m;
    m << "start must be at least 0.5 m above the pad (down < " << surface - 0.5 << "), got "
      << s.start.pos_ned_m[2];
    rd.error(root["start"] ? root["start"] : root, "start.pos_ned_m", m.str());
  }
}

}  // namespace

ScenarioLoad load_scenario_string(const std::string& yaml, const std::string& origin) {
  ScenarioLoad out;
  YamlReader rd(origin);
  if (const std::optional<YAML::Node> doc = rd.load_text(yaml)) {
    Scenario s;
    s.source = origin;
    read(rd, *doc, s);
    if (rd.ok()) out.scenario = s;
  }
  out.errors = rd.errors();
  return out;
}

ScenarioLoad load_scenario_file(const std::string& path) {
  // A scenario is a page of YAML: the cap of every other YAML file.
  constexpr std::uintmax_t kMaxScenarioBytes = util::kMaxYamlBytes;
  std::error_code size_ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, size_ec);
  if (!size_ec && bytes > kMaxScenarioBytes) {
    ScenarioLoad out;
    out.errors.push_back(
        {path, 0, "", std::to_string(bytes) + " bytes, more than the 4 MiB a scenario may have"});
    return out;
  }
  std::ifstream f(path);
  if (!f) {
    ScenarioLoad out;
    out.errors.push_back({path, 0, "", "cannot open the file"});
    return out;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  ScenarioLoad out = load_scenario_string(ss.str(), path);
  if (out.scenario && !out.scenario->pad.layout.empty() && out.scenario->pad.layout[0] != '/') {
    // A pad file is named relative to the scenario's folder.
    const size_t slash = path.find_last_of('/');
    if (slash != std::string::npos)
      out.scenario->pad.layout = path.substr(0, slash + 1) + out.scenario->pad.layout;
  }
  if (out.scenario && out.scenario->name.empty()) {
    // Default name: the file's stem.
    const size_t slash = path.find_last_of('/');
    std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
    const size_t dot = stem.rfind('.');
    out.scenario->name = dot == std::string::npos ? stem : stem.substr(0, dot);
  }
  return out;
}

}  // namespace perch::hil
