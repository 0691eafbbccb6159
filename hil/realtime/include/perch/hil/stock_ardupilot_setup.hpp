// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A stock ArduCopter flight controller set up as its user sets it up for
// perch: the PLND_* values `perch-companion ardupilot-params --mount M`
// writes (companion/link plnd_check.hpp: PLND_CAM_POS_* = the lever arm,
// PLND_LAND_OFS_* = the lever arm in cm, PLND_LAG = the companion's default
// hold + the serial transit at 921600 baud, ...), applied to the simulated
// FC's parameter table (its AcPrecLand's PLND_* table). The pty runs do this
// for `--fc ardupilot` before the user's `--param`s, so a `--param` can set a
// wrong value on purpose (the companion's PLND_* check then names it).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perch/fc/params.hpp"

namespace perch::hil {

/// Sets every PLND_* rule's value; returns "NAME: reason" for each the table
/// refused (empty when all were set).
std::vector<std::string> apply_stock_ardupilot_params(fc::ParamStore& params,
                                                      const Eigen::Vector3d& lever_arm_body_m);

}  // namespace perch::hil
