// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A scenario's `params:` block: flight-controller (ArduCopter names) and
// firmware-library (PLND_*) parameters set before a run, the way a ground
// station sets them over PARAM_SET. Part of perch::hil_landing because the
// check needs the library's parameter table.
#include <vector>

#include "perch/fc/params.hpp"
#include "perch/hil/landing_run.hpp"
#include "perch/hil/scenario.hpp"

namespace perch::hil {

/// Sets the scenario's `params:` (after PLND_EST_MODE from `estimator`) in a
/// store that holds the controller's and the precision landing's tables
/// (the firmware library's for `FcKind::perch`, stock ArduCopter's for
/// `FcKind::ardupilot`). An entry that only the other kind's table knows is
/// skipped (a scenario tunes both). Returns one error per entry that is
/// unknown to both or out of range, naming file, line and key, and one per
/// former name of a firmware-library parameter (fw::renamed_param), which
/// names the new one: PLND_YAW_ALIGN, which was perch's yaw-to-pad switch
/// and is also ArduCopter's sensor yaw, is refused for both kinds.
std::vector<util::Error> apply_scenario_params(const Scenario& s, fc::ParamStore& store,
                                               FcKind kind = FcKind::perch);
/// The same check against throw-away controllers of both kinds, for the
/// command-line tools to call right after loading (nothing is flown).
std::vector<util::Error> check_scenario_params(const Scenario& s);
}  // namespace perch::hil
