// SPDX-License-Identifier: BSD-3-Clause
// Writes a setup record as CSV (format "perch-beam-record v1", read by companion/modal):
//
//   # perch-beam-record v1
//   # setup: 1
//   # sample_rate_hz: 100
//   # time: reference clock of the base station, s; acceleration: m/s^2, vertical
//   # sensor: name=s1 location=1 pos_along_beam_m=0.456250
//   # sensor: name=s2 location=2 pos_along_beam_m=0.912500
//   time_s,s1_acc_mps2,s2_acc_mps2
//   0.000000,0.0123,-0.0045
//   ...
//
// One "# sensor:" line per data column, in column order. pos_along_beam_m is the position
// known to the base station (the pad's nominal position); true positions, which only the
// simulation knows, go to the side file truth.json.
#pragma once

#include <ostream>

#include "perch/structure/beam_sim.hpp"

namespace perch::structure {

void write_record_csv(std::ostream& out, const SetupRecord& record);

}  // namespace perch::structure
