// SPDX-License-Identifier: BSD-3-Clause
#include "service_config.hpp"

#include <cmath>
#include <set>

#include "perch/util/yaml_reader.hpp"
#include "signing_key_file.hpp"

namespace perch::companion {

namespace {

// An integer in [lo, hi] (the reader's checks are per type).
util::Check<int> int_within(int lo, int hi) {
  return [lo, hi](int v) {
    return v >= lo && v <= hi ? std::string()
                              : "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                    "], got " + std::to_string(v);
  };
}

std::string fmt(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

// accept_unsigned: a list of message names or one comma-separated string,
// checked as --accept-unsigned will check it; only with signing_key.
void read_accept_unsigned(util::YamlReader& r, const YAML::Node& root, ServiceConfig& c) {
  const YAML::Node n = root["accept_unsigned"];
  if (!n) return;
  if (n.IsSequence()) {
    for (const YAML::Node& e : n) {
      if (!e.IsScalar() || e.Scalar().empty()) {
        r.error(e, "accept_unsigned", "expected message names");
        return;
      }
      c.accept_unsigned += (c.accept_unsigned.empty() ? "" : ",") + e.Scalar();
    }
  } else if (!r.text(root, "", "accept_unsigned", c.accept_unsigned, false)) {
    return;
  }
  mav::SigningConfig probe;
  const std::string problem = mav::accept_unsigned_list(c.accept_unsigned, probe);
  if (!problem.empty()) {
    r.error(n, "accept_unsigned", problem);
  } else if (c.signing_key.empty()) {
    r.error(n, "accept_unsigned", "needs signing_key (without a key every frame is accepted)");
  }
}

}  // namespace

// Read with the one YAML reader (companion/util): unknown keys (with "did you
// mean"), duplicate keys, non-finite or out-of-range numbers and missing
// required keys are errors naming file:line: key.
Expected<ServiceConfig> parse_service_config(const std::string& yaml_text,
                                             const std::string& source) {
  util::YamlReader r(source);
  const std::optional<YAML::Node> loaded = r.load_text(yaml_text);
  if (!loaded) return make_error(r.first_error().message());
  const YAML::Node& root = *loaded;
  r.check_keys(root, "",
               {"serial", "camera", "calibration", "pad", "mount", "log_dir", "fc", "mission",
                "doctor", "signing_key", "accept_unsigned"});
  ServiceConfig c;
  c.source = source;
  YAML::Node serial, camera, fc, mission, doctor;
  if (r.section(root, "", "serial", serial, true)) {
    r.check_keys(serial, "serial", {"device", "baud"});
    r.text(serial, "serial", "device", c.serial_device, true);
    r.integer(serial, "serial", "baud", c.baud, false, int_within(1200, 4000000));
  }
  if (r.section(root, "", "camera", camera, true)) {
    r.check_keys(camera, "camera", {"source", "width_px", "height_px", "rate_hz", "offset_us"});
    r.text(camera, "camera", "source", c.camera, true);
    r.integer(camera, "camera", "width_px", c.camera_width_px, false, int_within(16, 16384));
    r.integer(camera, "camera", "height_px", c.camera_height_px, false, int_within(16, 16384));
    r.real(camera, "camera", "rate_hz", c.camera_rate_hz, false, util::within(1, 1000, "Hz"));
    r.real(camera, "camera", "offset_us", c.camera_offset_us, false, util::within(-1e6, 1e6, "us"));
  }
  r.text(root, "", "calibration", c.calibration, true);
  r.text(root, "", "pad", c.pad, true);
  r.text(root, "", "mount", c.mount, false);
  r.text(root, "", "log_dir", c.log_dir, false);
  if (r.section(root, "", "fc", fc, false)) {
    r.check_keys(fc, "fc", {"system_id", "latency_hold_ms"});
    r.integer(fc, "fc", "system_id", c.fc_system_id, false, int_within(1, 255));
    r.real(fc, "fc", "latency_hold_ms", c.latency_hold_ms, false, util::within(0, 240, "ms"));
  }
  if (r.section(root, "", "mission", mission, false)) {
    r.check_keys(mission, "mission", {"fleet", "vehicle", "log", "resume"});
    r.text(mission, "mission", "fleet", c.fleet, false);
    r.text(mission, "mission", "vehicle", c.vehicle, false);
    r.text(mission, "mission", "log", c.mission_log, false);
    r.boolean(mission, "mission", "resume", c.mission_resume);
  }
  if (r.section(root, "", "doctor", doctor, false)) {
    r.check_keys(doctor, "doctor", {"min_free_mb", "min_attitude_hz", "paper"});
    r.real(doctor, "doctor", "min_free_mb", c.min_free_mb, false, util::within(0, 1e7, "MB"));
    r.real(doctor, "doctor", "min_attitude_hz", c.min_attitude_hz, false,
           util::within(0, 1000, "Hz"));
    r.text(doctor, "doctor", "paper", c.paper, false);
  }
  r.text(root, "", "signing_key", c.signing_key, false);
  read_accept_unsigned(r, root, c);
  if (!r.ok()) return make_error(r.first_error().message());
  bool paper_known = false;
  for (const char* k : {"A4", "A3", "A2", "A1", "A0", "letter", "tabloid"})
    paper_known = paper_known || c.paper == k;
  if (!paper_known) {
    return make_error(source +
                      ": doctor.paper must be A4, A3, A2, A1, A0, letter or tabloid, got '" +
                      c.paper + "'");
  }
  if (c.log_dir.empty() || c.log_dir.front() != '/') {
    return make_error(source + ": log_dir must be an absolute path, got '" + c.log_dir + "'");
  }
  return c;
}

Expected<ServiceConfig> load_service_config(const std::string& path) {
  const util::Expected<std::string> text = util::read_text_file(path, util::kMaxYamlBytes);
  if (!text) return make_error(text.error());
  return parse_service_config(*text, path);
}

Expected<std::vector<std::string>> command_line(const ServiceConfig& c,
                                                const std::string& command) {
  std::vector<std::string> a = {"--serial", c.serial_device, "--baud",  std::to_string(c.baud),
                                "--camera", c.camera,        "--calib", c.calibration};
  if (!c.mount.empty()) a.insert(a.end(), {"--mount", c.mount});
  if (c.camera_offset_us != 0.0) a.insert(a.end(), {"--camera-offset-us", fmt(c.camera_offset_us)});
  if (!c.signing_key.empty()) a.insert(a.end(), {"--signing-key", c.signing_key});
  if (!c.accept_unsigned.empty()) a.insert(a.end(), {"--accept-unsigned", c.accept_unsigned});
  if (c.latency_hold_ms >= 0) a.insert(a.end(), {"--latency-hold-ms", fmt(c.latency_hold_ms)});
  if (command == "run") {
    a.insert(a.end(), {"--pad", c.pad});
  } else if (command == "mission") {
    if (c.fleet.empty() || c.vehicle.empty()) {
      return make_error(c.source +
                        ": perch-companion mission needs mission.fleet and "
                        "mission.vehicle");
    }
    const std::string log =
        c.mission_log.front() == '/' ? c.mission_log : c.log_dir + "/" + c.mission_log;
    a.insert(a.end(), {"--fleet", c.fleet, "--vehicle", c.vehicle, "--log", log});
    if (c.mission_resume) a.push_back("--resume");
  } else if (command == "doctor") {
    a.insert(a.end(),
             {"--pad", c.pad, "--width", std::to_string(c.camera_width_px), "--height",
              std::to_string(c.camera_height_px), "--rate-hz", fmt(c.camera_rate_hz), "--log-dir",
              c.log_dir, "--system-id", std::to_string(c.fc_system_id), "--min-free-mb",
              fmt(c.min_free_mb), "--min-attitude-hz", fmt(c.min_attitude_hz), "--paper", c.paper});
  } else {
    return make_error("--config: not an option of '" + command + "'");
  }
  return a;
}

Expected<std::vector<std::string>> expand_config_option(int argc, char** argv, int first) {
  std::vector<std::string> out(argv, argv + first);
  std::vector<std::string> rest;
  std::string path;
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--config") {
      if (i + 1 >= argc) return make_error("--config needs a value");
      if (!path.empty()) return make_error("--config given twice");
      path = argv[++i];
    } else {
      rest.push_back(arg);
    }
  }
  if (path.empty()) return make_error("no --config option");
  auto config = load_service_config(path);
  if (!config) return make_error(config.error());
  auto options = command_line(*config, first >= 2 ? out[first - 1] : "");
  if (!options) return make_error(options.error());
  out.insert(out.end(), options->begin(), options->end());
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

}  // namespace perch::companion
