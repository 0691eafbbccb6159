// SPDX-License-Identifier: BSD-3-Clause
// Shared setup of the mission-core tests: a three-location mission, the fake
// copter with its pads, and a fixture holding both.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "fake_copter.hpp"
#include "perch/mission/mission.hpp"

namespace perch::mission::testing {

// Three pads 1 m apart on a line; approximate positions 1.5 m east of the
// truth, out of the camera's view from there: the search must find them.
inline MissionConfig three_pads() {
  MissionConfig c;
  c.name = "test";
  c.search_height_m = 3.0F;
  c.approach_height_m = 1.2F;
  c.limits.search_s = 60.0F;
  c.search.half_width_m = 2.0F;
  c.search.lane_spacing_m = 1.0F;
  for (int i = 0; i < 3; ++i) {
    Location l;
    l.name = "L" + std::to_string(i + 1);
    l.tag_ids = {10 * (i + 1), 10 * (i + 1) + 1};
    l.approx_pos_ned_m = {4.0F, 1.0F * static_cast<float>(i) - 0.8F + 1.5F, -0.5F};
    l.dwell_s = 10.0F;
    c.locations.push_back(l);
  }
  return c;
}

inline FakeCopter copter_with_pads(const MissionConfig& c) {
  FakeCopter fc;
  for (std::size_t i = 0; i < c.locations.size(); ++i) {
    FakePad p;
    p.tag_ids = c.locations[i].tag_ids;
    p.pos_ned_m = {4.0F, 1.0F * static_cast<float>(i) - 0.5F - 0.3F, -0.5F};
    p.yaw_rad = 0.3F;
    fc.pads.push_back(p);
  }
  return fc;
}

// Operator start on the first step.
inline void start(FakeCopter& fc, Mission& m) {
  StepInput in = fc.input();
  in.start_requested = true;
  fc.step(m, 0.05F, in);
}

// Steps until the mission is in `s` (the fake copter's time limit turns a
// state that never comes into a failure, not a hang).
inline void step_until(FakeCopter& fc, Mission& m, State s, float dt_s = 0.05F) {
  while (m.state() != s)
    fc.step(m, dt_s);
}

inline std::vector<State> states_visited(const FakeCopter& fc) {
  std::vector<State> s;
  for (const Transition& t : fc.transitions)
    s.push_back(t.to);
  return s;
}

// `c` is the test's mission (adjust it first), `fc` the vehicle; build()
// makes both from `c`, fly() also starts the mission.
class MissionFlight : public ::testing::Test {
 protected:
  Mission& build(int first_location = 0) {
    mission_.emplace(c, first_location);
    fc = copter_with_pads(c);
    return *mission_;
  }
  Mission& fly() {
    Mission& m = build();
    start(fc, m);
    return m;
  }

  MissionConfig c = three_pads();
  FakeCopter fc;

 private:
  std::optional<Mission> mission_;
};

}  // namespace perch::mission::testing
