// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// From a Scenario to the simulation and flight-controller configuration of
// one run. Run i of a campaign uses the seed seed·1000003 + i, so any run can
// be replayed alone.
#include <cstdint>

#include "perch/fc/flight_controller.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/sim/simulation.hpp"

namespace perch::hil {

uint64_t run_seed(const Scenario& s, uint32_t run);
/// The vehicle rests on the surface under the (scattered) start point.
sim::SimConfig sim_config(const Scenario& s, uint32_t run);
fc::FcParams fc_params(const Scenario& s);
/// Terrain with the scenario's structure, if any.
sim::Terrain terrain(const Scenario& s);
/// The start point of run `run` (scatter applied).
Eigen::Vector3d start_ned_m(const Scenario& s, uint32_t run);

}  // namespace perch::hil
