// SPDX-License-Identifier: BSD-3-Clause
// The flight controller's recent position and attitude, by FC time, so a
// frame's pose can be put in NED with the vehicle state at its capture time
// rather than the state when it is processed.
//
// In: LOCAL_POSITION_NED (NED, metres), ATTITUDE (ZYX Euler) and
// ATTITUDE_QUATERNION, each stamped with time_boot_ms. Out: position
// interpolated linearly and attitude by slerp between the two samples
// around the requested time, or the nearest one at either end; nothing
// when no sample lies within `max_gap_us` of it. Fixed capacity per stream
// (the oldest sample is dropped). Pure: no clock, no I/O.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include <Eigen/Geometry>

#include "perch/mavlink/messages.hpp"

namespace perch::companion {

struct NavState {
  int64_t fc_time_us = 0;  // time of the newest sample used
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond world_from_body = Eigen::Quaterniond::Identity();  // NED from FRD
};

class NavHistory {
 public:
  explicit NavHistory(std::size_t capacity = 128) : capacity_(capacity) {}

  // One decoded frame from the flight controller (a handler of the
  // process's Endpoint); other messages are ignored.
  void on_frame(const mav::Frame& frame);
  // Forgets every sample (the FC clock restarted or jumped).
  void clear() {
    positions_.clear();
    attitudes_.clear();
  }

  std::optional<NavState> at(int64_t fc_time_us, int64_t max_gap_us) const;
  // The attitude alone (no position needed): what a landing without a
  // mission hints the pose solver with.
  std::optional<Eigen::Quaterniond> attitude_at(int64_t fc_time_us, int64_t max_gap_us) const;
  std::optional<NavState> newest() const;

  long positions_in() const { return positions_in_; }
  long attitudes_in() const { return attitudes_in_; }

 private:
  struct Position {
    int64_t fc_time_us;
    Eigen::Vector3d ned_m;
  };
  struct Attitude {
    int64_t fc_time_us;
    Eigen::Quaterniond q;
  };

  std::size_t capacity_;
  std::deque<Position> positions_;
  std::deque<Attitude> attitudes_;
  long positions_in_ = 0;
  long attitudes_in_ = 0;
};

}  // namespace perch::companion
