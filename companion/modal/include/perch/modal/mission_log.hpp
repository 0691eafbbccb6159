// SPDX-License-Identifier: BSD-3-Clause
// Sensor positions per location from a mission's logs (issue 6 -> issue 7 hand-off).
//
// Accepted, by content (positions along the beam from support A, metres; location ids are
// integers >= 1 or the mission files' pad names "L<n>"):
//
// 1. JSON lines, one object per line, every other line ignored (blank lines too):
//    - the HIL beam/mission events (format of hil/structure/README.md):
//        {"event": "landed",     "location": 1, "true_pos_along_beam_m": 0.4712}
//        {"event": "registered", "location": 1, "pos_along_beam_m": 0.4690}
//      "landed" is the HIL's ground truth of the touchdown, "registered" what registration
//      measured;
//    - the companion's registration records (companion/mission MissionLog):
//        {"type": "registration", "location": "R1", "pad": "L2",
//         "sensor_pad_m": [0.012, -0.003, -0.05], "along_axis_m": 0.47, ...}
//      the registered sensor on pad "pad" ("location" is the register location the UAV flew
//      to, not the sensor's), in that pad's frame: x along the beam, away from support A (the
//      beam pads' x axis, hil/missions/pads). Its position is the pad's landing point plus x,
//      resolved by registered_positions() with the pads' positions (the records' headers).
//      along_axis_m is not used: its origin is the first structure pad of the fleet file,
//      which the log does not say. sensor_pad_m null: skipped;
//    - the companion's summary record {"type": "summary", "locations": [...]} (below).
// 2. One JSON document (pretty-printed or not):
//    - a mission summary {"locations": [{"name": "R1", "registration": {"pad": "L2",
//      "along_axis_m": 0.915, ...} | null, ...}, ...]} (MissionSummary's JSON), or
//    - a "perch-positions v1" file (positions.hpp), taken as registered positions.
//
// A later record for the same location replaces an earlier one (the last landing counts);
// several files are merged in the order given. Errors name the file, the line (JSON lines)
// and the key.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "perch/modal/positions.hpp"

namespace perch::modal {

struct MissionPositions {
  PositionMap registered;           // what the base station knows: registration
  PositionMap registered_offset_m;  // registration relative to the pad's landing point
  PositionMap landed;               // HIL ground truth (for scoring only)
};

Result<MissionPositions> parse_mission_log(std::istream& in, const std::string& source);

/// Reads the files in order into one map set; a later file's record wins.
Result<MissionPositions> load_mission_logs(const std::vector<std::string>& paths);

/// The registered positions: absolute ones as logged, offsets added to pad_pos_m (location ->
/// the pad's landing point along the beam, m). Fails naming a pad without a known position.
Result<PositionMap> registered_positions(const MissionPositions& m, const PositionMap& pad_pos_m);

}  // namespace perch::modal
