// SPDX-License-Identifier: BSD-3-Clause
// The firmware's acquisition search hosted by the simulated flight
// controller (label hil, lockstep, synthetic camera): LAND starts with the pad
// out of view and the search finds it; a pad beyond the search's reach ends
// in the configured fallback, never in a landing counted as precision.
#include <string>

#include <gtest/gtest.h>

#include "perch/fw/lost_policy.hpp"
#include "perch/hil/landing_run.hpp"
#include "perch/hil/scenario.hpp"

namespace perch::hil {
namespace {

// paper-x8's wind and latency, the start `offset_n_m` north of the pad and
// downwind of it (wind from the south), so that the camera looks away.
Scenario downwind_start(double offset_n_m, const std::string& extra_params) {
  const std::string yaml =
      "vehicle: x8\nseed: 77\ntimeout_s: 45\n"
      "wind: {mean_mps: 5.4, gust_mps: 6.7, direction_deg: 180}\n"
      "start: {pos_ned_m: [" +
      std::to_string(offset_n_m) +
      ", 0, -5]}\n"
      "params:\n  PLND_SLOW_ALT: 1.0\n" +
      extra_params;
  const ScenarioLoad l = load_scenario_string(yaml, "acquisition_test.yaml");
  EXPECT_TRUE(l.ok());
  return *l.scenario;
}

bool seen(const RunResult& r, fw::TargetState s) {
  return (r.states_seen >> static_cast<unsigned>(s)) & 1u;
}

TEST(HilAcquisition, ThePadOutOfViewAtLandIsFoundAndLandedOn) {
  const RunResult r = run_landing(downwind_start(2.8, ""), 0);
  EXPECT_TRUE(r.landed);
  EXPECT_TRUE(r.precision);
  EXPECT_LT(r.landing_error_m, 0.08);
  // LAND began 2.8 m off (the pre-LAND hold never saw the pad).
  EXPECT_GT(r.hold_offset_m, 2.0);
}

TEST(HilAcquisition, APadOutOfReachEndsInTheConfiguredFallback) {
  // 12 m off: beyond PLND_ACQ_RAD_M plus the camera's footprint.
  const std::string quick = "  PLND_ACQ_TIME_S: 15\n";
  {
    const RunResult r = run_landing(downwind_start(12.0, quick + "  PLND_ACQ_FAIL: 0\n"), 0);
    EXPECT_EQ(r.final_target_state, "acquire_land");
    EXPECT_TRUE(r.landed);      // the flight controller's own landing
    EXPECT_FALSE(r.precision);  // and it is not counted as precision
    EXPECT_GT(r.landing_error_m, 8.0);
  }
  for (const char* fallback : {"1", "2"}) {
    const RunResult r =
        run_landing(downwind_start(12.0, quick + "  PLND_ACQ_FAIL: " + fallback + "\n"), 0);
    EXPECT_EQ(r.final_target_state,
              std::string(fallback) == "1" ? "acquire_hold" : "acquire_failed");
    EXPECT_FALSE(r.landed) << "still holding at the timeout";
    EXPECT_FALSE(seen(r, fw::TargetState::kTracking));
  }
}

}  // namespace
}  // namespace perch::hil
