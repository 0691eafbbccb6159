// SPDX-License-Identifier: BSD-3-Clause
// perch-hil-campaign: Monte Carlo precision landings of a scenario in
// lockstep (hil/README.md).
//
//   perch-hil campaign --scenario FILE --out DIR [--runs N] [--seed S] [--jobs J]
//                      [--estimator full|fixed-lag|on-arrival] [--camera synthetic|rendered]
//                      [--fc perch|ardupilot] [--no-plots] [--shard I/N]
//                      [--latency-hold-ms N] [--fc-param NAME=VALUE ...]
//   perch-hil campaign merge --out DIR [--no-plots] SHARD_DIR...
//
// --fc ardupilot lands with stock ArduCopter's precision landing (hil/fc
// ac_precland.hpp) instead of perch's firmware library; the summary's
// estimator then reads "ardupilot". --latency-hold-ms N holds each
// LANDING_TARGET to capture + N ms with the companion's LatencyHold (and sets
// PLND_LAG to N ms for --fc ardupilot); --fc-param sets a flight-controller
// parameter after the scenario's. Both are named in the estimator field
// ("ardupilot+hold80ms").
//
// Writes DIR/runs/run_NNN.csv (per-tick log), DIR/runs.csv (one line per
// run), DIR/summary.json, DIR/shard.json (the results, exactly), the summary
// table on stdout, a progress bar on stderr and, unless --no-plots, the PNG
// figures (python3-matplotlib). --shard I/N runs only the runs i with
// i mod N == I (0 <= I < N); `merge` combines the shards' directories into
// the outputs of the unsharded campaign (campaign.hpp).
// Exit status: 0 when every run (of the shard) landed, 1 otherwise, 2 for bad
// arguments or shards that do not merge.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>

#include <unistd.h>
#include <vector>

#include "perch/hil/campaign.hpp"
#include "perch/hil/landing_run.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/hil/scenario_params.hpp"
#include "perch/hil/scenario_setup.hpp"
#ifdef PERCH_HIL_VISION
#include "perch/hil/vision_camera.hpp"
#endif

namespace fs = std::filesystem;
using namespace perch::hil;

namespace {

int usage(const char* why) {
  if (why) std::fprintf(stderr, "perch-hil-campaign: %s\n", why);
  std::fprintf(stderr,
               "usage: perch-hil campaign --scenario FILE --out DIR [--runs N] [--seed S]\n"
               "                          [--jobs J] [--estimator full|fixed-lag|on-arrival]\n"
               "                          [--camera synthetic|rendered] [--fc perch|ardupilot]\n"
               "                          [--latency-hold-ms N] [--fc-param NAME=VALUE ...]\n"
               "                          [--no-plots] [--shard I/N]\n"
               "       perch-hil campaign merge --out DIR [--no-plots] SHARD_DIR...\n");
  return why ? 2 : 0;
}

bool parse_uint(const char* s, unsigned long long& out) {
  char* end = nullptr;
  out = std::strtoull(s, &end, 10);
  return end && *end == '\0' && s[0] != '-';
}

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

bool read_text(const fs::path& p, std::string* out) {
  std::ifstream f(p, std::ios::binary);
  if (!f) return false;
  std::ostringstream ss;
  ss << f.rdbuf();
  *out = ss.str();
  return true;
}

// runs.csv, summary.json, shard.json, the table and the plots of `results`
// (in run order); the same for a campaign, a shard and a merge.
int write_outputs(const std::string& out_dir, const ShardManifest& m,
                  const std::vector<RunResult>& results, bool plots) {
  {
    std::ofstream f(fs::path(out_dir) / "runs.csv");
    f << runs_csv(results);
  }
  {
    std::ofstream f(fs::path(out_dir) / "shard.json");
    f << to_shard_json(m, results);
  }
  const CampaignSummary sum = summarize(m.scenario, m.estimator, results);
  {
    std::ofstream f(fs::path(out_dir) / "summary.json");
    f << to_json(sum, m.wall_s, m.jobs);
  }
  std::printf("%s", to_table(sum).c_str());
  std::printf("  simulated %.0f s in %.1f s wall (%u jobs): %.0fx real time\n", sum.sim_time_s,
              m.wall_s, m.jobs, m.wall_s > 0 ? sum.sim_time_s / m.wall_s : 0.0);
  if (plots) {
    const fs::path script = self_dir() / "perch-hil-plots.py";
    // Debian's interpreter carries python3-matplotlib; a python3 earlier on
    // PATH (pyenv, a virtualenv) may not.
    const char* python = access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
    const std::string cmd = std::string(python) + " '" + script.string() + "' '" + out_dir + "'";
    if (std::system(cmd.c_str()) != 0)
      std::fprintf(stderr, "perch-hil-campaign: plotting failed (%s)\n", cmd.c_str());
  }
  return sum.landed == sum.runs ? 0 : 1;
}

// perch-hil campaign merge --out DIR [--no-plots] SHARD_DIR...
int merge_main(int argc, char** argv) {
  std::string out_dir;
  bool plots = true;
  std::vector<std::string> dirs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out") {
      if (i + 1 >= argc) return usage("merge: --out needs a directory");
      out_dir = argv[++i];
    } else if (a == "--no-plots") {
      plots = false;
    } else if (!a.empty() && a[0] == '-') {
      return usage(("merge: unknown argument '" + a + "'").c_str());
    } else {
      dirs.push_back(a);
    }
  }
  if (out_dir.empty()) return usage("merge: --out is required");
  if (dirs.empty()) return usage("merge: no shard directories");
  std::vector<ShardManifest> manifests(dirs.size());
  std::vector<std::vector<RunResult>> results(dirs.size());
  for (size_t k = 0; k < dirs.size(); ++k) {
    const fs::path p = fs::path(dirs[k]) / "shard.json";
    std::string text, err;
    if (!read_text(p, &text)) {
      std::fprintf(stderr, "perch-hil-campaign: merge: cannot read %s\n", p.c_str());
      return 2;
    }
    if (!from_shard_json(text, &manifests[k], &results[k], &err)) {
      std::fprintf(stderr, "perch-hil-campaign: merge: %s: %s\n", p.c_str(), err.c_str());
      return 2;
    }
  }
  ShardManifest merged;
  std::vector<RunResult> all;
  std::string err;
  if (!merge_shards(manifests, results, dirs, &merged, &all, &err)) {
    std::fprintf(stderr, "perch-hil-campaign: merge: %s\n", err.c_str());
    return 2;
  }
  std::error_code ec;
  fs::create_directories(fs::path(out_dir) / "runs", ec);
  if (ec) {
    std::fprintf(stderr, "perch-hil-campaign: cannot create %s: %s\n", out_dir.c_str(),
                 ec.message().c_str());
    return 2;
  }
  for (size_t k = 0; k < dirs.size(); ++k) {
    for (const RunResult& r : results[k]) {
      char name[32];
      std::snprintf(name, sizeof name, "run_%03u.csv", r.run);
      fs::copy_file(fs::path(dirs[k]) / "runs" / name, fs::path(out_dir) / "runs" / name,
                    fs::copy_options::overwrite_existing, ec);
      if (ec) {
        std::fprintf(stderr, "perch-hil-campaign: merge: %s/runs/%s: %s\n", dirs[k].c_str(), name,
                     ec.message().c_str());
        return 2;
      }
    }
  }
  return write_outputs(out_dir, merged, all, plots);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "merge") return merge_main(argc - 1, argv + 1);
  std::string scenario_path, out_dir, estimator;
  uint32_t shard_index = 0, shard_count = 1;
  long long runs = -1, seed = -1;
  unsigned jobs = 1;
  bool plots = true;
  std::string camera = "synthetic";
  FcKind fc_kind = FcKind::perch;
  RunOptions base;  // --latency-hold-ms, --fc-param
  std::string why;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    unsigned long long v = 0;
    if (a == "--help" || a == "-h") return usage(nullptr);
    if (a == "--scenario") {
      const char* s = value();
      if (!s) return usage("--scenario needs a file");
      scenario_path = s;
    } else if (a == "--out") {
      const char* s = value();
      if (!s) return usage("--out needs a directory");
      out_dir = s;
    } else if (a == "--runs") {
      const char* s = value();
      if (!s || !parse_uint(s, v) || v == 0) return usage("--runs needs a positive integer");
      runs = static_cast<long long>(v);
    } else if (a == "--seed") {
      const char* s = value();
      if (!s || !parse_uint(s, v)) return usage("--seed needs a non-negative integer");
      seed = static_cast<long long>(v);
    } else if (a == "--jobs") {
      const char* s = value();
      if (!s || !parse_uint(s, v) || v == 0 || v > 256) return usage("--jobs needs 1..256");
      jobs = static_cast<unsigned>(v);
    } else if (a == "--estimator") {
      const char* s = value();
      if (!s || !estimator_from_string(s))
        return usage("--estimator must be full, fixed-lag or on-arrival");
      estimator = s;
    } else if (a == "--camera") {
      const char* c = value();
      if (!c || (std::string(c) != "synthetic" && std::string(c) != "rendered"))
        return usage("--camera must be synthetic or rendered");
      camera = c;
    } else if (a == "--fc") {
      const char* f = value();
      const auto k = f ? fc_kind_from_string(f) : std::nullopt;
      if (!k) return usage("--fc must be perch or ardupilot");
      fc_kind = *k;
    } else if (a == "--fc-param") {
      const char* f = value();
      if (!f || !parse_fc_param(f, &base, &why))
        return usage(f ? why.c_str() : "--fc-param needs NAME=VALUE");
    } else if (a == "--latency-hold-ms") {
      const char* f = value();
      if (!f || !parse_latency_hold_ms(f, &base, &why))
        return usage(f ? why.c_str() : "--latency-hold-ms needs N");
    } else if (a == "--fc-param") {
      const char* f = value();
      if (!f) return usage("--fc-param needs NAME=VALUE");
      if (!parse_fc_param(f, &base, &why)) return usage(why.c_str());
    } else if (a == "--latency-hold-ms") {
      const char* f = value();
      if (!f) return usage("--latency-hold-ms needs N");
      if (!parse_latency_hold_ms(f, &base, &why)) return usage(why.c_str());
    } else if (a == "--no-plots") {
      plots = false;
    } else if (a == "--shard") {
      const char* sh = value();
      if (!sh || !parse_shard(sh, &shard_index, &shard_count))
        return usage("--shard needs I/N with 0 <= I < N");
    } else {
      return usage(("unknown argument '" + a + "'").c_str());
    }
  }
  if (scenario_path.empty()) return usage("--scenario is required");
  if (out_dir.empty()) return usage("--out is required");

  ScenarioLoad load = load_scenario_file(scenario_path);
  if (!load.ok()) {
    for (const perch::util::Error& e : load.errors)
      std::fprintf(stderr, "%s\n", e.to_string().c_str());
    return 2;
  }
  Scenario s = *load.scenario;
  if (const auto errors = check_scenario_params(s); !errors.empty()) {
    for (const perch::util::Error& e : errors)
      std::fprintf(stderr, "%s\n", e.to_string().c_str());
    return 2;
  }
  if (runs > 0) s.runs = static_cast<uint32_t>(runs);
  if (seed >= 0) s.seed = static_cast<uint64_t>(seed);
  if (!estimator.empty()) s.estimator = *estimator_from_string(estimator);

  std::error_code ec;
  fs::create_directories(fs::path(out_dir) / "runs", ec);
  if (ec) {
    std::fprintf(stderr, "perch-hil-campaign: cannot create %s: %s\n", out_dir.c_str(),
                 ec.message().c_str());
    return 2;
  }

  VisionFactory vision;
  if (camera == "rendered") {
#ifdef PERCH_HIL_VISION
    std::string err;
    vision = rendered_vision_factory(&err);
    if (!vision) {
      std::fprintf(stderr, "perch-hil-campaign: rendered camera: %s\n", err.c_str());
      return 2;
    }
#else
    return usage("--camera rendered: built without hil/render and companion/vision");
#endif
  }
  const std::vector<uint32_t> slice = shard_runs(s.runs, shard_index, shard_count);
  const uint32_t n_runs = static_cast<uint32_t>(slice.size());
  std::vector<RunResult> results(n_runs);
  std::atomic<uint32_t> next{0}, done{0}, landed{0};
  std::mutex io;
  const auto t0 = std::chrono::steady_clock::now();
  auto progress = [&] {
    const uint32_t d = done.load();
    const int width = 30;
    const int filled = n_runs ? static_cast<int>(width * static_cast<double>(d) / n_runs) : width;
    std::fprintf(stderr, "\r%s [%.*s%*s] %u/%u landed %u", s.name.c_str(), filled,
                 "##############################", width - filled, "", d, n_runs, landed.load());
    std::fflush(stderr);
  };
  auto worker = [&] {
    for (uint32_t k = next++; k < n_runs; k = next++) {
      const uint32_t i = slice[k];
      char name[32];
      std::snprintf(name, sizeof name, "run_%03u.csv", i);
      std::ofstream csv(fs::path(out_dir) / "runs" / name);
      csv << landing_csv_header() << '\n';
      RunOptions opt = base;
      opt.fc = fc_kind;
      opt.csv = &csv;
      opt.vision = vision;
      results[k] = run_landing(s, i, opt);
      if (results[k].landed) ++landed;
      ++done;
      std::lock_guard<std::mutex> lock(io);
      progress();
    }
  };
  progress();
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < std::min<unsigned>(jobs, n_runs); ++j)
    pool.emplace_back(worker);
  for (std::thread& t : pool)
    t.join();
  std::fprintf(stderr, "\n");
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  ShardManifest m;
  m.scenario = s.name;
  m.estimator = fc_kind == FcKind::ardupilot ? "ardupilot" : to_string(s.estimator);
  // A compensated campaign is another campaign (the merge keeps them apart).
  if (base.latency_hold_us > 0)
    m.estimator += "+hold" + std::to_string(base.latency_hold_us / 1000) + "ms";
  for (const auto& [name, value] : base.fc_params)
    m.estimator += "+" + name + "=" + std::to_string(value);
  m.camera = camera;
  m.seed = s.seed;
  m.runs = s.runs;
  std::string scenario_text;
  read_text(scenario_path, &scenario_text);
  m.scenario_hash = fnv1a64(scenario_text);
  m.shard_index = shard_index;
  m.shard_count = shard_count;
  m.wall_s = wall_s;
  m.jobs = jobs;
  return write_outputs(out_dir, m, results, plots);
}
