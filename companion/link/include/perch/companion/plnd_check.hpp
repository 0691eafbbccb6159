// SPDX-License-Identifier: BSD-3-Clause
// Stock ArduCopter's PLND_* parameters against what perch needs (pure, time
// injected): the companion reads them from the flight controller
// (PARAM_REQUEST_READ -> PARAM_VALUE) and names each wrong one with the
// value it should have and why.
//
// What perch needs, with ArduPilot's names, units and ranges (AC_PrecLand's
// parameter table):
//   PLND_ENABLED     1                precision landing on
//   PLND_TYPE        1                MAVLink (LANDING_TARGET from a companion); reboot
//   PLND_EST_TYPE    1                Kalman filter (0 raw sensor follows every jitter)
//   PLND_LAG         L + transit [s]  the companion's hold (latency_hold.hpp), range
//                                     0.02–0.25 s, reboot; not checked when not holding
//   PLND_CAM_POS_X/Y/Z  lever arm [m] the mount file's camera position, body FRD
//   PLND_LAND_OFS_X/Y   lever arm [cm] ArduCopter lands the CAMERA on the target:
//                                     "the camera lands this far forward/right of
//                                     the target" = the lever arm puts the centre of
//                                     gravity on it (range −20..20 cm)
//   PLND_YAW_ALIGN   0 [cdeg]         perch's x, y, z are already in body axes (the
//                                     mount's rotation is applied); ArduCopter would
//                                     rotate them again
//   PLND_ORIENT      25 (down)        likewise: ArduCopter rotates a sensor that is
//                                     not down-facing into body axes; reboot
// Only asked of an ArduPilot (profile kArduPilot): perch's own firmware has
// PLND_* parameters of other meanings.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perch/companion/endpoint.hpp"
#include "perch/mavlink/messages.hpp"

namespace perch::companion {

class LinkCore;
struct LinkConfig;

struct PlndExpectation {
  Eigen::Vector3d cam_pos_body_m = Eigen::Vector3d::Zero();  // the mount's lever arm
  std::optional<double> lag_s;  // PLND_LAG for the companion's hold; none: not holding
  int64_t hold_latency_us = 0;  // for the explanation
};

struct PlndRule {
  std::string name;  // ≤ 16 characters
  double expected = 0;
  double tolerance = 0;  // |fc − expected| ≤ tolerance is right
  std::string unit;
  std::string why;
  bool reboot = false;  // ArduPilot reads it at boot
};
// The rules above for one vehicle, in the order they are asked and reported.
std::vector<PlndRule> plnd_rules(const PlndExpectation& expect);

struct PlndFinding {
  PlndRule rule;
  std::optional<double> fc_value;  // none: the FC did not answer for it
  // "PLND_LAG is 0.02 s on the flight controller, should be 0.081 s (...)".
  std::string text() const;
  // ≤ 50 characters, for one STATUSTEXT: "perch: PLND_LAG 0.02 s, set 0.081".
  std::string short_text() const;
};
// Every rule the FC's values break (a value missing from fc_values is a
// finding too), in rule order; empty when all are right.
std::vector<PlndFinding> check_plnd(const std::vector<PlndRule>& rules,
                                    const std::map<std::string, double>& fc_values);
// A value as ArduPilot's parameter files write it (shortest exact decimal).
std::string param_value_text(double v);

struct PlndCheckConfig {
  PlndExpectation expect;
  int64_t start_after_us = 2'000'000;  // after the FC is known: its AUTOPILOT_VERSION is in
  int64_t retry_us = 1'000'000;        // re-ask the unanswered this often
  int attempts = 3;
};

struct PlndCheckCounters {
  long requests = 0;  // PARAM_REQUEST_READ sent
  long values = 0;    // PARAM_VALUE for a wanted name
  long checks = 0;    // completed checks
};

// The expectation of a vehicle whose companion runs `link` (its hold) with
// the camera at lever_arm_body_m; `baud` for the transit.
PlndCheckConfig plnd_check_config(const Eigen::Vector3d& lever_arm_body_m, const LinkConfig& link,
                                  int baud);

// The reader and the check, a handler of the process's Endpoint.
class PlndCheck {
 public:
  explicit PlndCheck(PlndCheckConfig config = {});

  // A frame from the flight controller (the caller keeps others out).
  void on_frame(const mav::Frame& frame);
  // Requests due now into `out`; the check once every value is in or the
  // attempts are spent: its findings, as log lines (take_reports) and one
  // STATUSTEXT each (WARNING) into `out`.
  void poll(int64_t now_us, const LinkCore& link, Endpoint& out);
  // The FC rebooted (its parameters may have changed): ask again.
  void restart();

  bool done() const { return done_; }
  const std::vector<PlndFinding>& findings() const { return findings_; }
  const std::map<std::string, double>& values() const { return values_; }
  std::vector<std::string> take_reports();
  const PlndCheckCounters& counters() const { return counters_; }

 private:
  void finish(Endpoint& out);

  PlndCheckConfig config_;
  std::vector<PlndRule> rules_;
  std::map<std::string, double> values_;
  std::optional<int64_t> fc_known_at_us_;
  int64_t next_request_us_ = 0;
  int attempts_ = 0;
  bool done_ = false;
  std::vector<PlndFinding> findings_;
  std::vector<std::string> reports_;
  PlndCheckCounters counters_;
};

}  // namespace perch::companion
