// SPDX-License-Identifier: BSD-3-Clause
// Sensor positions per location (format "perch-positions v1", written by perch-hil-beam and by
// the mission's registration step):
//   {"format": "perch-positions v1",
//    "positions": [{"location": 1, "pos_along_beam_m": 0.4690}, ...]}
// Errors name the file, the entry and the key.
#pragma once

#include <istream>
#include <map>
#include <string>

#include "perch/modal/result.hpp"

namespace perch::modal {

using PositionMap = std::map<int, double>;  // location -> position along the beam [m]

Result<PositionMap> parse_positions(std::istream& in, const std::string& source);
Result<PositionMap> load_positions(const std::string& path);

}  // namespace perch::modal
