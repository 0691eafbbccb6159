// SPDX-License-Identifier: BSD-3-Clause
// An error in a configuration file: where it is and what is wrong with it.
// The project's one error type (companion/util):
//   "beam.yaml:12: locations[1].dwell_s: must be >= 0, got -3"
#pragma once

#include <string>
#include <vector>

#include "perch/util/expected.hpp"

namespace perch::mission {

using ConfigError = util::Error;
using util::format_errors;

}  // namespace perch::mission
