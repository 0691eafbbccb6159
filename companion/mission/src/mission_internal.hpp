// SPDX-License-Identifier: BSD-3-Clause
// Internal helpers shared by the mission's source files.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "perch/mission/mission.hpp"

namespace perch::mission::detail {

inline std::uint64_t us(float seconds) {
  return static_cast<std::uint64_t>(std::llround(seconds * 1e6F));
}

// A number with a fixed count of decimals, for event texts.
inline std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

inline bool uses_setpoint(State s) {
  return s == State::kTransit || s == State::kSearch || s == State::kApproach ||
         s == State::kAlignYaw || s == State::kRegister || s == State::kReacquire ||
         s == State::kLinkLost;
}

}  // namespace perch::mission::detail

namespace perch::mission {

template <class Step>
CommandTracker::Status Mission::ensure_guided(Step in_guided) {
  if (at(Step::kRequestGuided)) {
    if (mode_is(CopterMode::kGuided)) {
      go(in_guided);
    } else {
      send_tracked(SetModeIntent{CopterMode::kGuided});
      go(Step::kAwaitGuided);
    }
  }
  if (!at(Step::kAwaitGuided)) return CommandTracker::Status::kAccepted;
  const auto st = track(mode_is(CopterMode::kGuided));
  if (st == CommandTracker::Status::kAccepted) go(in_guided);
  return st;
}

}  // namespace perch::mission
