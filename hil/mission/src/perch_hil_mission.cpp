// SPDX-License-Identifier: BSD-3-Clause
// perch-hil-mission (`perch-hil mission`): sensor-deployment missions in the
// HIL, in lockstep (default) with the companion's own core in-process, or in
// real time over a pty with the real perch-companion (--realtime).
//
//   perch-hil mission --mission FILE [--world FILE] [--runs N] [--first-run K] [--seed S]
//       [--jobs J] [--out DIR] [--sim-limit-s T] [--wall-limit-s T]
//       [--restart VEHICLE[@EVENT]:AT_S[:DOWN_S]] [--supersample K] [--no-plots]
//       [--frame-log] [--realtime] [--resume] [--fc perch|ardupilot]
//   perch-hil mission --mission FILE --report DIR [--report DIR...] [--out DIR]
//       (summary, table and plots from the run_*/truth.json of earlier runs,
//       e.g. of a campaign stopped early or split over several processes)
//
// Writes DIR/run_NNN/{VEHICLE.jsonl, VEHICLE.console.txt, trajectory.csv,
// truth.json, modal_positions.jsonl[, VEHICLE.frames.jsonl]}, DIR/summary.json, the table on
// stdout, a progress bar on stderr and the PNG plots. Exit 0 when every run
// passes (README.md), 1 otherwise, 2 on bad arguments or files.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "perch/hil/landing_run.hpp"
#include "perch/hil/mission_report.hpp"
#include "perch/hil/mission_runner.hpp"
#include "perch/hil/realtime_mission.hpp"

namespace fs = std::filesystem;
using namespace perch::hil;

namespace {

int usage(const char* why) {
  if (why) std::fprintf(stderr, "perch-hil-mission: %s\n", why);
  std::fprintf(
      why ? stderr : stdout,
      "usage: perch-hil mission --mission FILE [--world FILE] [--runs N] [--first-run K]\n"
      "           [--seed S] [--jobs J] [--out DIR] [--sim-limit-s T] [--wall-limit-s T]\n"
      "           [--restart VEHICLE[@EVENT]:AT_S[:DOWN_S]] [--supersample K] [--no-plots]\n"
      "           [--frame-log]  every frame's solve in run_NNN/VEHICLE.frames.jsonl\n"
      "           [--resume]     go on from the logs a killed run left in --out\n"
      "           [--realtime]   one vehicle, real perch-companion over a pty\n"
      "           [--fc ardupilot] the FC lands as stock ArduCopter (its precision landing,\n"
      "                          identity, streams off; --realtime: PLND_* as ardupilot-params)\n"
      "           [--layout-modes 1,2] [--layout-record-s T] [--layout-segment N]\n"
      "                          adaptive_layout missions: the layout station's target modes,\n"
      "                          simulated record per setup (120 s) and Welch segment (2048)\n"
      "       perch-hil mission --mission FILE --report DIR [--report DIR...] [--out DIR]\n"
      "           the table, summary.json and plots of runs already flown\n"
      "  --world defaults to beam-world.yaml beside the mission file.\n"
      "  --first-run K flies runs K..K+N-1 of the seed (run_K..., the same vehicles as a\n"
      "  campaign of K+N runs), e.g. to fly one run of a campaign again with its logs.\n");
  return why ? 2 : 0;
}

// The layout station's decisions of one run and the identification at the end (adaptive).
void print_layout(unsigned run, const MissionRunResult& r) {
  for (const std::string& line : r.layout_text)
    std::printf("run %u %s\n", run, line.c_str());
}

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

bool parse_number(const std::string& s, double* out) {
  char* end = nullptr;
  *out = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

// Summary JSON, table on stdout, plots; exit status 0 when the campaign passes.
int report(const std::string& name, const std::string& mission_file, const std::string& world_file,
           const WorldConfig& world, uint64_t seed, unsigned jobs,
           const std::vector<MissionRunResult>& results, const std::string& out_dir, bool plots) {
  const MissionCampaignSummary sum = summarize_missions(name, results);
  {
    nlohmann::json j = to_json(sum);
    j["mission_file"] = mission_file;
    j["world_file"] = world_file;
    j["seed"] = seed;
    j["jobs"] = jobs;
    j["world"] = to_json(world);
    nlohmann::json rs = nlohmann::json::array();
    for (const MissionRunResult& r : results)
      rs.push_back(to_json(r));
    j["run_results"] = rs;
    std::ofstream f(fs::path(out_dir) / "summary.json");
    f << j.dump(2) << '\n';
  }
  std::printf("%s", summary_table(sum).c_str());
  if (plots) {
    const fs::path script = self_dir() / "perch-hil-mission-plots.py";
    const char* python = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
    const std::string cmd =
        std::string(python) + " '" + script.string() + "' '" + out_dir + "' '" + world_file + "'";
    if (std::system(cmd.c_str()) != 0)
      std::fprintf(stderr, "perch-hil-mission: plotting failed (%s)\n", cmd.c_str());
  }
  return sum.pass() ? 0 : 1;
}

// The runs of earlier campaigns: DIR/run_*/truth.json, copied into out_dir
// when it is another directory (so that the plots find them).
perch::companion::Status read_runs(const std::vector<std::string>& dirs, const fs::path& out_dir,
                                   std::vector<MissionRunResult>* results) {
  for (const std::string& d : dirs) {
    std::error_code ec;
    std::vector<fs::path> run_dirs;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.is_directory() && e.path().filename().string().rfind("run_", 0) == 0 &&
          fs::exists(e.path() / "truth.json"))
        run_dirs.push_back(e.path());
    if (ec) return perch::companion::make_error(d + ": " + ec.message());
    std::sort(run_dirs.begin(), run_dirs.end());
    for (const fs::path& rd : run_dirs) {
      std::ifstream f(rd / "truth.json");
      const auto j = nlohmann::json::parse(f, nullptr, false);
      auto r = run_from_json(j);
      if (!r) return perch::companion::make_error((rd / "truth.json").string() + ": " + r.error());
      results->push_back(std::move(r).value());
      const fs::path target = out_dir / rd.filename();
      if (!fs::equivalent(rd.parent_path(), out_dir, ec)) {
        fs::create_directories(target, ec);
        for (const char* file : {"truth.json", "trajectory.csv", "modal_positions.jsonl"})
          if (fs::exists(rd / file))
            fs::copy_file(rd / file, target / file, fs::copy_options::overwrite_existing, ec);
      }
    }
  }
  if (results->empty())
    return perch::companion::make_error("no run_*/truth.json in the --report folders");
  return perch::companion::ok_status();
}

// The command line.
struct Args {
  std::string mission_file, world_file, out_dir = "/tmp/perch-mission";
  unsigned runs = 1, jobs = 1, first_run = 0;
  double seed = 1;
  bool plots = true;
  bool realtime = false;
  std::vector<std::string> report_dirs;
  MissionRunOptions base;
};

// --restart VEHICLE[@EVENT]:AT_S[:DOWN_S], e.g. uav1@left L1:3:2.
bool parse_restart(std::string v, MissionRunOptions::Restart* out) {
  MissionRunOptions::Restart r;
  const size_t at_sign = v.find('@');
  if (at_sign != std::string::npos) {
    const size_t colon = v.find(':', at_sign);
    r.after_event = v.substr(at_sign + 1, colon == std::string::npos ? colon : colon - at_sign - 1);
    v.erase(at_sign, colon == std::string::npos ? colon : colon - at_sign);
  }
  const size_t c1 = v.find(':');
  const size_t c2 = c1 == std::string::npos ? c1 : v.find(':', c1 + 1);
  double at = 0, down = r.down_s;
  if (c1 == std::string::npos || c1 == 0 ||
      !parse_number(v.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1),
                    &at) ||
      (c2 != std::string::npos && !parse_number(v.substr(c2 + 1), &down)) || at < 0 || down < 0)
    return false;
  r.vehicle = v.substr(0, c1);
  r.at_s = at;
  r.down_s = down;
  *out = r;
  return true;
}

// --layout-modes 1,2: whole modes 1..20; false on anything else.
bool parse_layout_modes(const std::string& v, std::vector<int>* modes) {
  modes->clear();
  std::stringstream ss(v);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    double m = 0;
    if (!parse_number(cell, &m) || m < 1 || m > 20 || m != std::floor(m)) return false;
    modes->push_back(static_cast<int>(m));
  }
  return true;
}

// Fills `args`; -1 to go on, else the exit status (a bad value of a numeric
// option exits with 2 at once).
int parse_args(int argc, char** argv, Args* args) {
  Args& g = *args;
  MissionRunOptions& base = g.base;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "perch-hil-mission: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    auto number = [&](double lo, double hi) {
      const std::string v = value();
      double x = 0;
      if (!parse_number(v, &x) || x < lo || x > hi) {
        std::fprintf(stderr, "perch-hil-mission: %s: '%s' is not a number in [%g, %g]\n", a.c_str(),
                     v.c_str(), lo, hi);
        std::exit(2);
      }
      return x;
    };
    if (a == "--help" || a == "-h") return usage(nullptr);
    if (a == "--mission") {
      g.mission_file = value();
    } else if (a == "--world") {
      g.world_file = value();
    } else if (a == "--runs") {
      g.runs = static_cast<unsigned>(number(1, 100000));
    } else if (a == "--first-run") {
      g.first_run = static_cast<unsigned>(number(0, 100000));
    } else if (a == "--seed") {
      g.seed = number(0, 1e15);
    } else if (a == "--jobs") {
      g.jobs = static_cast<unsigned>(number(1, 64));
    } else if (a == "--out") {
      g.out_dir = value();
    } else if (a == "--sim-limit-s") {
      base.sim_limit_s = number(1, 1e6);
    } else if (a == "--wall-limit-s") {
      base.wall_limit_s = number(0, 1e6);
    } else if (a == "--supersample") {
      base.supersample = static_cast<int>(number(1, 4));
    } else if (a == "--report") {
      g.report_dirs.push_back(value());
    } else if (a == "--realtime") {
      g.realtime = true;
    } else if (a == "--fc") {
      const auto kind = fc_kind_from_string(value());
      if (!kind) return usage("--fc wants perch or ardupilot");
      base.fc = *kind;
    } else if (a == "--frame-log") {
      base.frame_log = true;
    } else if (a == "--resume") {
      base.resume = true;
    } else if (a == "--layout-modes") {
      const std::string v = value();
      if (!parse_layout_modes(v, &base.layout.target_modes)) {
        std::fprintf(stderr, "perch-hil-mission: --layout-modes: '%s' is not a list of modes\n",
                     v.c_str());
        return 2;
      }
      if (base.layout.target_modes.empty()) return usage("--layout-modes: no mode");
    } else if (a == "--layout-record-s") {
      base.layout.record_s = number(10, 3600);
    } else if (a == "--layout-segment") {
      base.layout.segment_length = static_cast<int>(number(64, 65536));
    } else if (a == "--no-plots") {
      g.plots = false;
    } else if (a == "--restart") {
      MissionRunOptions::Restart r;
      if (!parse_restart(value(), &r))
        return usage("--restart: expected VEHICLE[@EVENT]:AT_S[:DOWN_S], e.g. 'uav1@left L1:3:2'");
      base.restart = r;
    } else {
      return usage(("unknown argument '" + a + "'").c_str());
    }
  }
  if (g.mission_file.empty()) return usage("--mission FILE is required");
  if (g.realtime && base.resume) return usage("--resume is for lockstep runs");
  if (g.realtime && (g.jobs > 1 || base.restart))
    return usage("--realtime runs one job and no --restart (kill the companion yourself)");
  if (g.world_file.empty())
    g.world_file = (fs::path(g.mission_file).parent_path() / "beam-world.yaml").string();
  return -1;
}

// Flies the runs on `jobs` threads, each into out_dir/run_NNN (truth.json,
// modal_positions.jsonl), with a progress bar on stderr; a run's error in
// `errors`.
void fly_runs(const Args& g, const WorldConfig& world, const std::string& name,
              std::vector<MissionRunResult>* results, std::vector<std::string>* errors) {
  const unsigned runs = g.runs, first_run = g.first_run;
  results->resize(runs);
  errors->assign(runs, "");
  std::atomic<unsigned> next{0}, done{0}, hangs{0};
  std::mutex io;
  std::string last_state;
  auto last_print = std::chrono::steady_clock::now();
  auto progress = [&] {
    const unsigned d = done.load();
    const int width = 30;
    const int filled = static_cast<int>(width * static_cast<double>(d) / runs);
    std::fprintf(stderr, "\r%s [%.*s%*s] %u/%u hangs %u  %-60.60s", name.c_str(), filled,
                 "##############################", width - filled, "", d, runs, hangs.load(),
                 last_state.c_str());
    std::fflush(stderr);
  };
  auto worker = [&] {
    std::error_code ec;
    for (unsigned i = next++; i < runs; i = next++) {
      char dir[32];
      std::snprintf(dir, sizeof dir, "run_%03u", first_run + i);
      const fs::path run_dir = fs::path(g.out_dir) / dir;
      fs::create_directories(run_dir, ec);
      MissionRunOptions opt = g.base;
      opt.fleet_file = g.mission_file;
      opt.out_dir = run_dir.string();
      opt.run = first_run + i;
      opt.seed = static_cast<uint64_t>(g.seed);
      opt.progress = [&, i](const MissionRunOptions::Progress& p) {
        std::lock_guard<std::mutex> lock(io);
        char head[48];
        std::snprintf(head, sizeof head, "run %u %6.1f s", first_run + i, p.sim_s);
        last_state = head;
        for (const std::string& s : p.states)
          last_state += " " + s;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_print < std::chrono::milliseconds(500)) return;
        last_print = now;
        progress();
      };
      auto r = g.realtime
                   ? run_mission_realtime(
                         world, opt, {(self_dir() / "perch-companion").string(), opt.supersample})
                   : run_mission(world, opt);
      if (!r) {
        (*errors)[i] = r.error();
        ++done;
        continue;
      }
      MissionRunResult& result = (*results)[i];
      result = std::move(r).value();
      for (const VehicleOutcome& v : result.vehicles) {
        if (v.resume.empty()) continue;
        std::lock_guard<std::mutex> lock(io);
        std::fprintf(stderr, "\nrun %u %s: %s\n", first_run + i, v.name.c_str(), v.resume.c_str());
      }
      {
        std::ofstream f(run_dir / "truth.json");
        f << to_json(result).dump(2) << '\n';
        std::ofstream m(run_dir / "modal_positions.jsonl");
        write_modal_positions(world, result, m);
      }
      if (result.hang) ++hangs;
      ++done;
      std::lock_guard<std::mutex> lock(io);
      progress();
    }
  };
  progress();
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < std::min(g.jobs, runs); ++j)
    pool.emplace_back(worker);
  for (std::thread& t : pool)
    t.join();
  std::fprintf(stderr, "\n");
}

}  // namespace

int main(int argc, char** argv) {
  Args g;
  if (const int status = parse_args(argc, argv, &g); status >= 0) return status;
  const auto world = load_world_file(g.world_file);
  if (!world) {
    std::fprintf(stderr, "%s\n", world.error().c_str());
    return 2;
  }
  std::error_code ec;
  fs::create_directories(g.out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "perch-hil-mission: cannot create %s: %s\n", g.out_dir.c_str(),
                 ec.message().c_str());
    return 2;
  }
  const std::string name = fs::path(g.mission_file).stem().string();
  const uint64_t seed = static_cast<uint64_t>(g.seed);

  std::vector<MissionRunResult> results;
  if (!g.report_dirs.empty()) {
    if (auto st = read_runs(g.report_dirs, fs::path(g.out_dir), &results); !st) {
      std::fprintf(stderr, "perch-hil-mission: %s\n", st.error().c_str());
      return 2;
    }
    return report(name, g.mission_file, g.world_file, *world, seed, g.jobs, results, g.out_dir,
                  g.plots);
  }
  std::vector<std::string> errors;
  fly_runs(g, *world, name, &results, &errors);
  for (const std::string& e : errors) {
    if (!e.empty()) {
      std::fprintf(stderr, "%s\n", e.c_str());
      return 2;
    }
  }
  for (size_t i = 0; i < results.size(); ++i)
    print_layout(g.first_run + static_cast<unsigned>(i), results[i]);

  return report(name, g.mission_file, g.world_file, *world, seed, g.jobs, results, g.out_dir,
                g.plots);
}
