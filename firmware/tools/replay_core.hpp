// SPDX-License-Identifier: BSD-3-Clause
// The replay driver shared by perch-replay (host) and the Cortex-M test image
// (firmware/port): it groups a stream of navigation ticks and target
// observations into PrecLand steps and formats one output line per tick.
// Freestanding like the library: no heap, no I/O, no printf.
//
// Grouping: a target record belongs to the tick of the nav record before it
// (it arrived during that tick); a tick is stepped when the next nav record or
// the end of the stream comes, so its line reflects its observations.
#pragma once

#include <cstddef>
#include <cstdint>

#include "perch/fw/precland.hpp"

namespace perch::fw::replay {

struct Record {
  enum class Kind : uint8_t { kNav, kTarget };
  Kind kind = Kind::kNav;
  NavSample nav;    // kNav
  Observation obs;  // kTarget
};

// A record flattened to plain data, for input sequences compiled into an
// image (perch-fw-fixture-to-c writes arrays of these).
//   nav:    v = q(4) vel_ned_mps(3) pos_ned_m(3) gyro_radps(3)
//   target: v = pos_body_m(3) q_pad_body(4) angle_x_rad angle_y_rad distance_m
struct FlatRecord {
  uint8_t kind;   // 0 nav, 1 target
  uint8_t flags;  // kFlag* below
  uint64_t t_us;
  uint64_t capture_us;
  float v[13];
};
constexpr uint8_t kFlagGyro = 1;
constexpr uint8_t kFlagCapture = 2;
constexpr uint8_t kFlagOrientation = 4;
constexpr uint8_t kFlagPosition = 8;
Record from_flat(const FlatRecord& f);
FlatRecord to_flat(const Record& r);

// One output line, as in the perch-replay JSON format.
struct Line {
  uint64_t t_us = 0;
  bool valid = false;
  float pos_rel_ne_m[2] = {};
  float vel_rel_ne_mps[2] = {};
  float nis[2] = {};                            // per axis, of the most recent gated observation
  bool fused = false;                           // an observation was fused in this tick
  RejectReason rejected = RejectReason::kNone;  // last rejection of this tick
  // With setpoints (perch-replay --setpoints):
  TargetState state = TargetState::kSearching;
  float vel_sp_ne_mps[2] = {};
  float vel_sp_d_mps = 0.0f;
};

enum class FeedError : uint8_t { kOk, kTargetBeforeNav, kTooManyTargets };
const char* to_string(FeedError e);

constexpr size_t kMaxTargetsPerTick = 8;

class Replayer {
 public:
  explicit Replayer(PrecisionLanding& pl) : pl_(pl) {}
  // Returns true and fills *line when a tick completed.
  FeedError feed(const Record& r, bool* completed, Line* line);
  bool finish(Line* line);

 private:
  Line step();

  PrecisionLanding& pl_;
  bool has_nav_ = false;
  NavSample nav_;
  Observation obs_[kMaxTargetsPerTick];
  size_t n_obs_ = 0;
};

// Formats a line as one JSON object plus '\n' into buf (NUL-terminated);
// returns the length, 0 when buf is too small. Numbers have six decimals.
size_t format_line(const Line& line, bool with_setpoints, char* buf, size_t size);

}  // namespace perch::fw::replay
