// SPDX-License-Identifier: BSD-3-Clause
// perch-modal: modal identification (FDD) of the beam from relocated-sensor setups.
// See companion/modal/README.md.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "cli.hpp"
#include "perch/modal/analysis.hpp"
#include "perch/modal/mission_log.hpp"
#include "perch/modal/report.hpp"

namespace pm = perch::modal;
namespace fs = std::filesystem;

using pm::cli::fail;
using pm::cli::parse_double;
using pm::cli::parse_int;

namespace {

constexpr const char* kUsage = R"(usage: perch-modal [options] RECORD.csv [RECORD.csv ...]
       perch-modal plan [options]   (sensor layout planning: perch-modal plan --help)
  --out DIR               write DIR/modal.json and the plots (default: print the summary only)
  --positions F           sensor positions per location (perch-positions v1 JSON), e.g. the
                          registration log; default: the positions in the records' headers
  --mission-log F         positions from a mission's log (repeatable, later files win): JSON
                          lines with "registered"/"landed" events or registration records, a
                          mission summary JSON, or a perch-positions file (README)
  --mission-positions S   registered (default: what registration measured) | landed (the HIL's
                          ground truth of the touchdowns, for scoring)
  --segment-length N      Welch segment length, samples (default 2048)
  --resolution-hz R       alternative: segment length = round(fs / R)
  --overlap X             segment overlap fraction (default 0.5)
  --window W              hann | hamming | rect (default hann)
  --min-segments K        fewest Welch averages accepted (default 4)
  --bands A:B,C:D         one mode per frequency band, Hz (default: automatic peaks)
  --modes N               keep the N highest peaks (default 0: all above the prominence)
  --min-prominence-db P   automatic peak prominence (default 10)
  --f-min-hz F            ignore lines below F (default 0.5)
  --beam E,I,RHO,A,L      beam properties for the theory (default the paper's aluminium beam)
  --no-extrapolate        shape = mean of the band's singular vectors, not their intercept
  --peak-line-shapes      shapes from the peak line only (classic FDD), not the band mean
  --no-plots              do not call the plotting script
  --plot-script P         plotting script (default: perch-modal-plot.py next to this program)
  --python P              interpreter for the script (default /usr/bin/python3 if present)
)";

bool parse_bands(const std::string& s, std::vector<std::pair<double, double>>* bands) {
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.find(':');
    double a = 0.0, b = 0.0;
    if (colon == std::string::npos || !parse_double(item.substr(0, colon), &a) ||
        !parse_double(item.substr(colon + 1), &b) || !(b > a) || a < 0.0) {
      return false;
    }
    bands->emplace_back(a, b);
  }
  return !bands->empty();
}

std::string self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "plan") return pm::cli::run_plan(argc - 1, argv + 1);
  pm::AnalysisOptions o;
  std::string out_dir, positions_path, plot_script, python;
  std::vector<std::string> record_paths, mission_logs;
  std::string mission_positions = "registered";
  bool plots = true;
  double resolution_hz = 0.0;

  std::map<std::string, std::function<bool(const std::string&)>> options;
  options["--out"] = [&](const std::string& v) {
    out_dir = v;
    return !v.empty();
  };
  options["--positions"] = [&](const std::string& v) {
    positions_path = v;
    return !v.empty();
  };
  options["--mission-log"] = [&](const std::string& v) {
    mission_logs.push_back(v);
    return !v.empty();
  };
  options["--mission-positions"] = [&](const std::string& v) {
    mission_positions = v;
    return v == "registered" || v == "landed";
  };
  options["--segment-length"] = [&](const std::string& v) {
    return parse_int(v, &o.welch.segment_length);
  };
  options["--resolution-hz"] = [&](const std::string& v) {
    return parse_double(v, &resolution_hz) && resolution_hz > 0.0;
  };
  options["--overlap"] = [&](const std::string& v) { return parse_double(v, &o.welch.overlap); };
  options["--window"] = [&](const std::string& v) { return pm::parse_window(v, &o.welch.window); };
  options["--min-segments"] = [&](const std::string& v) {
    return parse_int(v, &o.welch.min_segments);
  };
  options["--bands"] = [&](const std::string& v) { return parse_bands(v, &o.peaks.bands_hz); };
  options["--modes"] = [&](const std::string& v) {
    return parse_int(v, &o.peaks.max_modes) && o.peaks.max_modes >= 0;
  };
  options["--min-prominence-db"] = [&](const std::string& v) {
    return parse_double(v, &o.peaks.min_prominence_db);
  };
  options["--f-min-hz"] = [&](const std::string& v) { return parse_double(v, &o.peaks.f_min_hz); };
  options["--beam"] = [&](const std::string& v) {
    std::stringstream ss(v);
    std::string item;
    std::vector<double> p;
    while (std::getline(ss, item, ',')) {
      double x = 0.0;
      if (!parse_double(item, &x) || !(x > 0.0)) return false;
      p.push_back(x);
    }
    if (p.size() != 5) return false;
    o.theory = {p[0], p[1], p[2], p[3], p[4]};
    return true;
  };
  options["--plot-script"] = [&](const std::string& v) {
    plot_script = v;
    return !v.empty();
  };
  options["--python"] = [&](const std::string& v) {
    python = v;
    return !v.empty();
  };

  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key == "-h" || key == "--help") {
      std::cout << kUsage;
      return 0;
    }
    if (key == "--no-plots") {
      plots = false;
      continue;
    }
    if (key == "--no-extrapolate") {
      o.extrapolate = false;
      continue;
    }
    if (key == "--peak-line-shapes") {
      o.shape_average = false;
      continue;
    }
    if (key.rfind("--", 0) != 0) {
      record_paths.push_back(key);
      continue;
    }
    const auto it = options.find(key);
    if (it == options.end()) return fail("unknown option " + key + "\n" + kUsage);
    if (i + 1 >= argc) return fail("option " + key + " needs a value");
    const std::string value = argv[++i];
    if (!it->second(value)) return fail("bad value \"" + value + "\" for " + key);
  }
  if (record_paths.empty()) return fail(std::string("no record given\n") + kUsage);

  std::vector<pm::Record> records;
  for (const std::string& p : record_paths) {
    pm::Result<pm::Record> r = pm::load_record(p);
    if (!r.ok()) return fail(r.error());
    records.push_back(std::move(r).value());
  }
  if (resolution_hz > 0.0) {
    o.welch.segment_length =
        static_cast<int>(std::lround(records.front().sample_rate_hz / resolution_hz));
  }
  pm::PositionMap positions;
  if (!positions_path.empty()) {
    pm::Result<pm::PositionMap> p = pm::load_positions(positions_path);
    if (!p.ok()) return fail(p.error());
    positions = p.value();
  }
  if (!mission_logs.empty()) {
    if (!positions_path.empty()) return fail("give --positions or --mission-log, not both");
    pm::Result<pm::MissionPositions> m = pm::load_mission_logs(mission_logs);
    if (!m.ok()) return fail(m.error());
    // The pads' landing points: the positions in the records' headers (the nominal pads).
    pm::PositionMap pads;
    for (const pm::Record& r : records) {
      for (const pm::SensorInfo& s : r.sensors)
        pads.emplace(s.location, s.pos_along_beam_m);
    }
    const pm::Result<pm::PositionMap> registered = pm::registered_positions(m.value(), pads);
    if (!registered.ok()) return fail(registered.error());
    const bool landed = mission_positions == "landed";
    positions = landed ? m.value().landed : registered.value();
    if (positions.empty()) {
      std::string files;
      for (const std::string& f : mission_logs)
        files += (files.empty() ? "" : ", ") + f;
      return fail(files + ": no \"" + mission_positions + "\" position in the mission log");
    }
    o.positions_source = std::string("mission log (") + mission_positions + ")";
  }
  const pm::Result<pm::ModalAnalysis> a = pm::analyse(records, positions, o);
  if (!a.ok()) return fail(a.error());
  std::cout << pm::summary_table(a.value());
  if (out_dir.empty()) return 0;

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) return fail("cannot create " + out_dir + ": " + ec.message());
  const std::string json_path = out_dir + "/modal.json";
  {
    std::ofstream out(json_path);
    out << pm::to_json(a.value(), o, record_paths, true).dump(1) << "\n";
    if (!out) return fail("cannot write " + json_path);
  }
  std::cout << "wrote " << json_path << "\n";
  if (!plots) return 0;
  if (plot_script.empty()) plot_script = self_dir() + "/perch-modal-plot.py";
  if (python.empty())
    python = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
  std::string cmd = quote(python) + " " + quote(plot_script) + " --report " + quote(json_path) +
                    " --out " + quote(out_dir);
  const int rc = std::system(cmd.c_str());
  if (rc != 0) return fail("plotting failed (" + cmd + "); modal.json is complete");
  return 0;
}
