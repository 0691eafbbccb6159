// SPDX-License-Identifier: BSD-3-Clause
// What `run` and `mission` share for a stock ArduPilot flight controller, and
// `perch-companion ardupilot-params`: the parameter file of what perch needs.
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "perch/companion/latency_hold.hpp"
#include "perch/companion/plnd_check.hpp"
#include "perch/companion/streams.hpp"

namespace perch::companion {

Expected<HoldMode> hold_mode_option(const cli::Args& args) {
  const std::string v = args.get("latency-hold", "auto");
  if (v == "auto") return HoldMode::kAuto;
  if (v == "on") return HoldMode::kOn;
  if (v == "off") return HoldMode::kOff;
  return make_error("--latency-hold: '" + v +
                    "' is not auto, on or off (auto: hold LANDING_TARGETs for an autopilot that "
                    "ignores time_usec, stock ArduPilot)");
}

namespace {

int params_usage(const std::string& why) {
  std::cerr << "perch-companion ardupilot-params: " << why
            << "\nusage: perch-companion ardupilot-params [--mount FILE] [--latency-hold-ms N] "
               "[--baud 921600] [--serial-port 2]\n";
  return 2;
}

}  // namespace

int ardupilot_params_command(int argc, char** argv) {
  auto args = cli::parse(argc, argv, 2, {"mount", "latency-hold-ms", "baud", "serial-port"}, {});
  if (!args) return params_usage(args.error());
  CameraMount mount = default_mount();
  if (args->has("mount")) {
    auto m = load_mount(args->get("mount"));
    if (!m) return params_usage(m.error());
    mount = *m;
  }
  auto hold_ms = args->number("latency-hold-ms", kDefaultHoldLatencyUs / 1000);
  auto baud = args->number("baud", 921600);
  auto port = args->number("serial-port", 2);
  if (!hold_ms || !baud || !port) {
    return params_usage(!hold_ms ? hold_ms.error() : !baud ? baud.error() : port.error());
  }
  if (*hold_ms < 0 || *hold_ms > kMaxHoldLatencyUs / 1000)
    return params_usage("--latency-hold-ms must be in 0.." +
                        std::to_string(kMaxHoldLatencyUs / 1000));
  if (*baud <= 0 || *port < 1 || *port > 9 || *port != static_cast<int>(*port))
    return params_usage("--baud must be positive and --serial-port a SERIALn number 1..9");
  const int n = static_cast<int>(*port);
  const int baud_i = static_cast<int>(*baud);

  LinkConfig link;
  link.hold_mode = *hold_ms > 0 ? HoldMode::kAuto : HoldMode::kOff;
  link.hold.total_latency_us = static_cast<int64_t>(*hold_ms * 1000);
  const PlndCheckConfig c = plnd_check_config(mount.lever_arm_body_m, link, baud_i);
  std::cout << "# ArduCopter parameters for perch's companion on SERIAL" << n
            << " (MAVProxy / Mission Planner .parm: NAME VALUE)\n"
            << "# mount: " << (mount.source.empty() ? "built-in default" : mount.source) << "\n"
            << "# Load, check, then reboot the flight controller (PLND_TYPE, PLND_LAG,\n"
            << "# PLND_ORIENT and the serial settings are read at boot).\n"
            << "SERIAL" << n << "_PROTOCOL 2\n"
            << "# 2: MAVLink 2 (the companion sends MAVLink 2 frames)\n"
            << "SERIAL" << n << "_BAUD " << (baud_i >= 1000 ? baud_i / 1000 : baud_i) << "\n"
            << "# baud/1000 (921: 921600), as perch-companion --baud " << baud_i << "\n";
  for (const PlndRule& r : plnd_rules(c.expect)) {
    std::cout << r.name << " " << param_value_text(r.expected) << "\n# " << r.name << ": " << r.why
              << (r.unit.empty() ? "" : " [" + r.unit + "]") << "\n";
  }
  if (!c.expect.lag_s) {
    std::cout << "# PLND_LAG: not set here: without --latency-hold-ms the companion does not hold\n"
                 "# its LANDING_TARGETs, set it to the pipeline's mean latency\n";
  }
  // The stream rates are a fallback only: the companion asks for its
  // messages itself (SET_MESSAGE_INTERVAL, else REQUEST_DATA_STREAM). Each
  // group at the fastest rate `mission` (a superset of `run`) wants in it.
  const int mav = n + 1;
  std::cout
      << "# Stream rates [Hz], a fallback only: the companion asks for each message it uses\n"
         "# itself (SET_MESSAGE_INTERVAL, else REQUEST_DATA_STREAM) and names a missing one.\n"
         "# ArduPilot 4.6 and older call them SRm_*, m counting MAVLink ports from 0 (SR"
      << n << " for SERIAL" << n << " when SERIAL0.." << n
      << " all speak MAVLink);\n"
         "# 4.7 and later renamed them MAVk_* with k = m + 1 (MAV"
      << mav
      << "_*). A parameter file with\n"
         "# the other spelling is silently ignored: keep the block your firmware lists and\n"
         "# delete the other.\n";
  struct Group {
    DataStream id;
    const char* suffix;
    double rate_hz;
  };
  std::vector<Group> groups = {{DataStream::kExtra1, "EXTRA1", 0},
                               {DataStream::kPosition, "POSITION", 0},
                               {DataStream::kExtendedStatus, "EXT_STAT", 0},
                               {DataStream::kExtra3, "EXTRA3", 0}};
  for (const WantedStream& w : mission_streams())
    for (Group& g : groups)
      if (g.id == w.group) g.rate_hz = std::max(g.rate_hz, w.rate_hz);
  for (const char* prefix : {"SR", "MAV"}) {
    for (const Group& g : groups) {
      std::cout << prefix << (prefix[0] == 'S' ? n : mav) << "_" << g.suffix << " "
                << param_value_text(g.rate_hz) << "\n";
    }
  }
  return 0;
}

}  // namespace perch::companion
