// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the modal tests: run the simulated experiment and hand its records to the
// analysis through the real CSV writer and parser.
#pragma once

#include <vector>

#include "perch/modal/analysis.hpp"
#include "perch/structure/experiment.hpp"

namespace perch::modal::testing {

std::vector<Record> to_records(const perch::structure::Experiment& ex);

/// Positions per location from the experiment: true (registered = false) or registered.
PositionMap positions_of(const perch::structure::Experiment& ex, bool registered);
PositionMap nominal_positions_of(const perch::structure::Experiment& ex);

}  // namespace perch::modal::testing
