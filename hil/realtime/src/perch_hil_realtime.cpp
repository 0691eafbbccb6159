// SPDX-License-Identifier: BSD-3-Clause
// perch-hil-land: one precision landing in real time over a pty, with the
// real perch-companion as a child process (README.md).
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "perch/hil/landing_run.hpp"
#include "perch/hil/realtime_run.hpp"
#include "signing_key_file.hpp"

namespace {

constexpr const char* kUsage =
    "usage: perch-hil-land --scenario FILE [--run I] [--start-alt-m H] [--hold-s S]\n"
    "         [--timeout-s S] [--tolerance-m M] [--corrupt R] [--drop R] [--delay R]\n"
    "         [--delay-ms MS] [--supersample N] [--kill-companion-after-land S] [--param "
    "NAME=VALUE]...\n"
    "         [--companion PATH] [--calib C] [--pad P] [--work-dir DIR] [--json FILE] [--quiet]\n"
    "         [--fc-streams-off] [--fc-signing-key FILE] [--signing-key FILE]\n"
    "         [--accept-unsigned LIST] [--companion-wait-s S] [--fc perch|ardupilot]\n"
    "One landing in real time: this process is the simulated flight controller on a pty\n"
    "master; perch-companion runs on the slave and gets rendered frames over a UNIX socket.\n"
    "Prints the landing and yaw error and a summary JSON on stdout; exit 0 when it landed\n"
    "within --tolerance-m (default 0.10), 1 otherwise, 2 on bad arguments or setup errors\n"
    "or when no companion HEARTBEAT was accepted within --companion-wait-s (default 10).\n"
    "Signing: --fc-signing-key makes the FC sign and verify as ArduPilot with a stored key;\n"
    "--signing-key and --accept-unsigned are passed to perch-companion run.\n"
    "--fc ardupilot: LAND flies stock ArduCopter's precision landing (fused on arrival\n"
    "minus PLND_LAG, acquired after 2 s of updates, no yaw alignment), the FC identifies as\n"
    "a stock ArduPilot and starts with every stream off; default perch (the firmware library).\n";

std::string self_dir() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : p.parent_path().string();
}

bool parse_double(const std::string& flag, const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  if (end == text || *end != '\0') {
    std::cerr << "perch-hil-land: " << flag << ": not a number: '" << text << "'\n";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace perch::hil;
  std::string scenario_path, json_path, work_dir;
  double start_alt_m = -1, timeout_s = -1;
  bool quiet = false, fault_flags = false;
  RealtimeOptions opt;
  opt.companion_path = self_dir() + "/perch-companion";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (a == "--quiet") {
      quiet = true;
      continue;
    }
    if (a == "--fc-streams-off") {  // a stock ArduCopter companion port: none until asked
      opt.fc_streams_off = true;
      continue;
    }
    if (i + 1 >= argc) {
      std::cerr << "perch-hil-land: " << a << ": unknown or missing its value\n" << kUsage;
      return 2;
    }
    const char* v = argv[++i];
    double x = 0;
    auto num = [&](double& out) { return parse_double(a, v, out); };
    if (a == "--scenario") {
      scenario_path = v;
    } else if (a == "--json") {
      json_path = v;
    } else if (a == "--work-dir") {
      work_dir = v;
    } else if (a == "--fc") {
      const auto kind = fc_kind_from_string(v);
      if (!kind) {
        std::cerr << "perch-hil-land: --fc wants perch or ardupilot, got '" << v << "'\n";
        return 2;
      }
      opt.fc = *kind;
    } else if (a == "--companion") {
      opt.companion_path = v;
    } else if (a == "--calib") {
      opt.calib_path = v;
    } else if (a == "--pad") {
      opt.pad_path = v;
    } else if (a == "--fc-signing-key") {
      const perch::mav::SigningKeyLoad key = perch::mav::load_signing_key_file(v);
      if (!key.ok()) {
        std::cerr << "perch-hil-land: --fc-signing-key: " << key.error << "\n";
        return 2;
      }
      opt.fc_signing_key = key.key;
      opt.fc_signing_timestamp = perch::mav::signing_timestamp_now();  // an FC with GPS time
    } else if (a == "--signing-key") {
      opt.companion_signing_key_path = v;
    } else if (a == "--accept-unsigned") {
      opt.companion_accept_unsigned = v;
    } else if (a == "--companion-wait-s" && num(opt.companion_wait_s) &&
               opt.companion_wait_s >= 1 && opt.companion_wait_s <= 600) {
    } else if (a == "--param") {
      const char* eq = std::strchr(v, '=');
      if (!eq || !parse_double(a, eq + 1, x)) {
        std::cerr << "perch-hil-land: --param wants NAME=VALUE, got '" << v << "'\n";
        return 2;
      }
      opt.params[std::string(v, eq)] = x;
    } else if (a == "--supersample" && num(x) && x >= 1 && x <= 4) {
      opt.supersample = static_cast<int>(x);
    } else if (a == "--run" && num(x) && x >= 0) {
      opt.run = static_cast<uint32_t>(x);
    } else if (a == "--start-alt-m" && num(start_alt_m) && start_alt_m > 0.5) {
    } else if (a == "--timeout-s" && num(timeout_s) && timeout_s > 0) {
    } else if (a == "--hold-s" && num(opt.hold_s) && opt.hold_s >= 0) {
    } else if (a == "--tolerance-m" && num(opt.tolerance_m) && opt.tolerance_m > 0) {
    } else if (a == "--kill-companion-after-land-s" || a == "--kill-companion-after-land") {
      if (!num(opt.kill_companion_after_land_s)) return 2;
    } else if ((a == "--corrupt" || a == "--drop" || a == "--delay") && num(x) && x >= 0 &&
               x <= 1) {
      (a == "--corrupt" ? opt.faults.corrupt_rate
       : a == "--drop"  ? opt.faults.drop_rate
                        : opt.faults.delay_rate) = x;
      fault_flags = true;
    } else if (a == "--delay-ms" && num(x) && x >= 0) {
      opt.faults.delay_us = static_cast<uint64_t>(x * 1e3);
    } else {
      std::cerr << "perch-hil-land: " << a << " " << v << ": unknown option or bad value\n"
                << kUsage;
      return 2;
    }
  }
  if (scenario_path.empty()) {
    std::cerr << "perch-hil-land: needs --scenario FILE\n" << kUsage;
    return 2;
  }
  ScenarioLoad load = load_scenario_file(scenario_path);
  if (!load.ok()) {
    for (const perch::util::Error& e : load.errors)
      std::cerr << e.to_string() << "\n";
    return 2;
  }
  Scenario s = *load.scenario;
  if (start_alt_m > 0) {
    s.start.pos_ned_m[2] = s.pad.pos_ned_m[2] - start_alt_m;
    s.start.scatter_m = 0;
  }
  if (timeout_s > 0) s.timeout_s = timeout_s;
  if (fault_flags) {
    opt.faults_from_scenario = false;
  }
  if (work_dir.empty()) {
    char tmpl[] = "/tmp/perch-hil-rt-XXXXXX";
    if (!::mkdtemp(tmpl)) {
      std::perror("perch-hil-land: mkdtemp");
      return 2;
    }
    work_dir = tmpl;
  }
  std::error_code ec;
  std::filesystem::create_directories(work_dir, ec);
  if (ec) {
    std::cerr << "perch-hil-land: --work-dir " << work_dir << ": " << ec.message() << "\n";
    return 2;
  }
  opt.work_dir = work_dir;
  if (!quiet) {
    opt.status = [](const RealtimeOptions::Status& st) {
      char line[200];
      std::snprintf(line, sizeof line,
                    "\r%6.1f s %-7s %-9s alt %5.2f m  off %5.3f m  est %s%5.3f m  %-13s fused "
                    "%5llu  late %4.1f ms\033[K",
                    st.time_s, st.phase, st.mode, st.height_m, st.offset_m,
                    st.est_valid ? "err " : "--- ", st.est_error_m, st.target,
                    static_cast<unsigned long long>(st.fused), st.overrun_ms);
      std::cerr << line << std::flush;
    };
  }
  ::signal(SIGPIPE, SIG_IGN);
  auto r = run_realtime(s, opt);
  if (!quiet) std::cerr << "\n";
  if (!r) {
    std::cerr << "perch-hil-land: " << r.error() << "\n";
    return 2;
  }
  if (!r->failure.empty()) {
    std::cerr << "perch-hil-land: " << r->failure << "\n";
    const std::string json = to_json(s, *r);
    std::printf("%s\n", json.c_str());
    if (!json_path.empty()) std::ofstream(json_path) << json << "\n";
    return 2;
  }
  std::printf("landing error %.4f m (N %+.4f, E %+.4f)%s\nyaw error %+.2f deg\n",
              r->landing_error_m, r->landing_error_n_m, r->landing_error_e_m,
              r->landed ? "" : "  (did not land)", r->yaw_error_deg);
  const std::string json = to_json(s, *r);
  std::printf("%s\n", json.c_str());
  if (!json_path.empty()) std::ofstream(json_path) << json << "\n";
  return r->within_tolerance ? 0 : 1;
}
