// SPDX-License-Identifier: BSD-3-Clause
// The service configuration, /etc/perch/companion.yaml: what the systemd
// units (packaging/systemd/) and `perch-companion doctor` need to know
// about the vehicle, in one file. `perch-companion run|mission|doctor
// --config FILE [options]` turns it into the command's own options
// (command_line()), so every option keeps one meaning and one parser; an
// option given after --config wins over the file.
//
//   serial:      {device: /dev/ttyAMA0, baud: 921600}
//   camera:      {source: /dev/video0, width_px: 640, height_px: 480,
//                 rate_hz: 30, offset_us: 0}
//   calibration: FILE    pad: FILE    mount: FILE   (paths, as --calib ...)
//   log_dir:     /var/log/perch
//   fc:          {system_id: 1}                     (doctor: expected sysid)
//   mission:     {fleet: FILE, vehicle: uav1, log: mission.jsonl, resume: true}
//   doctor:      {min_free_mb: 200, min_attitude_hz: 20, paper: A2}
//   signing_key: FILE                  (MAVLink 2 signing: --signing-key)
//   accept_unsigned: [RADIO_STATUS]    (or "RADIO_STATUS,HEARTBEAT": --accept-unsigned)
//
// Only serial.device, camera.source, calibration and pad are required;
// every other key has the default shown. Unknown keys are errors (a typo
// must not silently fall back to a default), each naming file:line.
#pragma once

#include <string>
#include <vector>

#include "perch/companion/expected.hpp"

namespace perch::companion {

struct ServiceConfig {
  std::string source;  // the file, for messages
  std::string serial_device;
  int baud = 921600;
  std::string camera;
  int camera_width_px = 640;
  int camera_height_px = 480;
  double camera_rate_hz = 30.0;
  double camera_offset_us = 0.0;
  std::string calibration;
  std::string pad;
  std::string mount;  // empty: the built-in default mount
  std::string log_dir = "/var/log/perch";
  int fc_system_id = 1;
  // fc.latency_hold_ms: --latency-hold-ms of run, mission and doctor
  // (PLND_LAG for stock ArduPilot); < 0: not set, the programs' default (80).
  double latency_hold_ms = -1;
  std::string fleet;  // mission only
  std::string vehicle;
  std::string mission_log = "mission.jsonl";  // relative: inside log_dir
  bool mission_resume = true;
  double min_free_mb = 200.0;
  double min_attitude_hz = 20.0;
  std::string paper = "A2";     // the default pad is 342 x 500 mm
  std::string signing_key;      // empty: unsigned link
  std::string accept_unsigned;  // comma-separated message names; empty: refuse all
};

Expected<ServiceConfig> parse_service_config(const std::string& yaml_text,
                                             const std::string& source);
Expected<ServiceConfig> load_service_config(const std::string& path);

// The options of `perch-companion <command>` ("run", "mission" or "doctor")
// that the file stands for, without the program and command names.
// mission needs mission.fleet and mission.vehicle.
Expected<std::vector<std::string>> command_line(const ServiceConfig& config,
                                                const std::string& command);

// argv for <command> with --config FILE replaced by the file's options and
// the other options kept after them (so they win). `first` is the index of
// the first option (2 for "perch-companion run ...").
Expected<std::vector<std::string>> expand_config_option(int argc, char** argv, int first);

}  // namespace perch::companion
