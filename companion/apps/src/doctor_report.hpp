// SPDX-License-Identifier: BSD-3-Clause
// What the checks of `perch-companion doctor` share (doctor_command.cpp):
// the PASS/FAIL/SKIP report, the options, and the serial-link / flight
// controller checks (doctor_link.cpp).
#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "perch/companion/endpoint.hpp"
#include "perch/companion/latency_hold.hpp"

namespace perch::companion::doctor {

enum class Outcome { kPass, kFail, kSkip };

struct CheckLine {
  Outcome outcome;
  std::string name;
  std::string detail;
};

// Prints each line as it is added and keeps them for the summary.
class Report {
 public:
  void add(Outcome o, const std::string& name, const std::string& detail) {
    lines_.push_back({o, name, detail});
    const char* tag = o == Outcome::kPass ? "PASS" : o == Outcome::kFail ? "FAIL" : "SKIP";
    std::printf("%s  %-18s %s\n", tag, name.c_str(), detail.c_str());
    std::fflush(stdout);
  }
  void pass(const std::string& n, const std::string& d) { add(Outcome::kPass, n, d); }
  void fail(const std::string& n, const std::string& d) { add(Outcome::kFail, n, d); }
  void skip(const std::string& n, const std::string& d) { add(Outcome::kSkip, n, d); }
  int failures() const {
    int n = 0;
    for (const auto& l : lines_)
      n += l.outcome == Outcome::kFail;
    return n;
  }
  int count(Outcome o) const {
    int n = 0;
    for (const auto& l : lines_)
      n += l.outcome == o;
    return n;
  }

 private:
  std::vector<CheckLine> lines_;
};

inline std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

struct Options {
  std::string serial, camera, log_dir, paper;
  int baud = 921600, width_px = 640, height_px = 480, system_id = 1;
  double rate_hz = 30, min_free_mb = 200, min_attitude_hz = 20, listen_s = 4, camera_s = 2;
  double camera_offset_us = 0;
  std::optional<EndpointSigning> signing;
  double latency_hold_ms = kDefaultHoldLatencyUs / 1000;       // what `run` holds (PLND_LAG)
  Eigen::Vector3d lever_arm_body_m = Eigen::Vector3d::Zero();  // the mount's
};

// serial, fc heartbeat, fc signing, timesync, attitude rate, plnd params:
// listens for o.listen_s on o.serial with run's Endpoint and LinkCore.
void check_link(const Options& o, Report& report);

}  // namespace perch::companion::doctor
