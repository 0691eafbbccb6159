// SPDX-License-Identifier: BSD-3-Clause
// perch-hil-lockstep: one precision landing of a scenario with a live status
// line, in simulated time (lockstep) paced to the wall clock unless --fast.
//
//   perch-hil lockstep --scenario FILE [--run I] [--estimator E] [--camera synthetic|rendered]
//                  [--fc perch|ardupilot] [--fast] [--csv FILE] [--latency-hold-ms N]
//                  [--fc-param NAME=VALUE ...]
//
// --latency-hold-ms N: each LANDING_TARGET held to capture + N ms by the
// companion's LatencyHold (PLND_LAG = N ms for --fc ardupilot); --fc-param
// NAME=VALUE sets a flight-controller parameter after the scenario's.
// --fc ardupilot: the flight controller lands with stock ArduCopter's
// precision landing (hil/fc/include/perch/fc/ac_precland.hpp) instead of
// perch's firmware library.
//
// Prints the result (landing error, yaw error, time to land) and exits 0 when
// the vehicle landed, 1 when it did not, 2 for bad arguments.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "perch/hil/landing_run.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/hil/scenario_params.hpp"
#include "perch/hil/scenario_setup.hpp"
#ifdef PERCH_HIL_VISION
#include "perch/hil/vision_camera.hpp"
#endif

using namespace perch::hil;

namespace {
int usage(const char* why) {
  if (why) std::fprintf(stderr, "perch-hil-lockstep: %s\n", why);
  std::fprintf(stderr,
               "usage: perch-hil lockstep --scenario FILE [--run I] [--estimator full|fixed-lag|"
               "on-arrival] [--camera synthetic|rendered] [--fc perch|ardupilot] [--fast] "
               "[--csv FILE] [--latency-hold-ms N] [--fc-param NAME=VALUE ...]\n");
  return why ? 2 : 0;
}
}  // namespace

int main(int argc, char** argv) {
  std::string scenario_path, csv_path, estimator;
  unsigned long run = 0;
  bool fast = false;
  std::string camera = "synthetic";
  FcKind fc_kind = FcKind::perch;
  RunOptions opt;
  std::string why;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--help" || a == "-h") return usage(nullptr);
    if (a == "--fast") {
      fast = true;
    } else if (a == "--scenario" && v) {
      scenario_path = v;
      ++i;
    } else if (a == "--camera" && v) {
      camera = v;
      if (camera != "synthetic" && camera != "rendered")
        return usage("--camera must be synthetic or rendered");
      ++i;
    } else if (a == "--fc" && v) {
      const auto k = fc_kind_from_string(v);
      if (!k) return usage("--fc must be perch or ardupilot");
      fc_kind = *k;
      ++i;
    } else if (a == "--fc-param" && v) {
      if (!parse_fc_param(v, &opt, &why)) return usage(why.c_str());
      ++i;
    } else if (a == "--latency-hold-ms" && v) {
      if (!parse_latency_hold_ms(v, &opt, &why)) return usage(why.c_str());
      ++i;
    } else if (a == "--csv" && v) {
      csv_path = v;
      ++i;
    } else if (a == "--estimator" && v) {
      if (!estimator_from_string(v))
        return usage("--estimator must be full, fixed-lag or on-arrival");
      estimator = v;
      ++i;
    } else if (a == "--run" && v) {
      char* end = nullptr;
      run = std::strtoul(v, &end, 10);
      if (!end || *end) return usage("--run needs a non-negative integer");
      ++i;
    } else {
      return usage(("unknown or incomplete argument '" + a + "'").c_str());
    }
  }
  if (scenario_path.empty()) return usage("--scenario is required");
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
  if (!estimator.empty()) s.estimator = *estimator_from_string(estimator);

  std::ofstream csv;
  opt.fc = fc_kind;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::fprintf(stderr, "perch-hil-lockstep: cannot write %s\n", csv_path.c_str());
      return 2;
    }
    csv << landing_csv_header() << '\n';
    opt.csv = &csv;
  }
  if (camera == "rendered") {
#ifdef PERCH_HIL_VISION
    std::string err;
    opt.vision = rendered_vision_factory(&err);
    if (!opt.vision) {
      std::fprintf(stderr, "perch-hil-lockstep: rendered camera: %s\n", err.c_str());
      return 2;
    }
#else
    return usage("--camera rendered: built without hil/render and companion/vision");
#endif
  }
  const auto t0 = std::chrono::steady_clock::now();
  opt.status = [&](const RunOptions::Status& st) {
    if (!fast) {
      std::this_thread::sleep_until(
          t0 + std::chrono::microseconds(static_cast<int64_t>(st.time_s * 1e6)));
    }
    std::fprintf(stderr,
                 "\r t %6.1f s  %-7s %-9s height %6.2f m  offset %5.3f m  target %-13s obs %5llu",
                 st.time_s, st.phase, st.mode, st.height_m, st.offset_m, st.target,
                 static_cast<unsigned long long>(st.observations));
    std::fflush(stderr);
  };
  opt.status_every = 40;  // 10 Hz
  const RunResult r = run_landing(s, static_cast<uint32_t>(run), opt);
  std::fprintf(stderr, "\n");
  std::printf(
      "%s run %lu (seed %llu): %s, landing error %.3f m (N %+.3f, E %+.3f), yaw error "
      "%+.2f deg, time to land %.1f s, estimate RMSE %.3f m, %llu observations (%llu "
      "fused), final target state %s\n",
      s.name.c_str(), run, static_cast<unsigned long long>(r.seed),
      r.landed ? (r.precision ? "precision landing" : "landed (vertical)") : "NOT landed",
      r.landing_error_m, r.landing_error_n_m, r.landing_error_e_m, r.yaw_error_deg,
      r.time_to_land_s, r.est_rmse_m, static_cast<unsigned long long>(r.observations),
      static_cast<unsigned long long>(r.fused), r.final_target_state.c_str());
  if (opt.latency_hold_us > 0) {
    std::printf("latency hold %.0f ms: %llu LANDING_TARGETs late (sent at once)\n",
                static_cast<double>(opt.latency_hold_us) * 1e-3,
                static_cast<unsigned long long>(r.hold_late));
  }
  return r.landed ? 0 : 1;
}
