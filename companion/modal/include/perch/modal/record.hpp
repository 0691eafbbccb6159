// SPDX-License-Identifier: BSD-3-Clause
// Acceleration records of one measurement setup, read from the CSV format written by
// hil/structure (perch-beam-record v1; see hil/structure/README.md):
//
//   # perch-beam-record v1                       (required first line)
//   # setup: 1                                   (optional)
//   # sample_rate_hz: 100                        (optional; else from the time column)
//   # sensor: name=s1 location=1 pos_along_beam_m=0.456250   (one per data column, in order)
//   time_s,s1_acc_mps2,s2_acc_mps2               (column header)
//   0.000000,0.0123,-0.0045                      (data rows)
//
// Other "# ..." lines are comments. Refused, with "file:line: reason": a missing or unknown
// format line, sensor lines that do not match the columns, a row with the wrong number of
// columns, a value that is not a finite number, a time column that is not uniform (each step
// within 1 % of the nominal step), fewer than 2 rows.
#pragma once

#include <Eigen/Dense>
#include <istream>
#include <string>
#include <vector>

#include "perch/modal/result.hpp"

namespace perch::modal {

struct SensorInfo {
  std::string name;
  int location = 0;
  double pos_along_beam_m = 0.0;  // as written by the base station (nominal)
};

struct Record {
  std::string source;  // file name, used in messages
  int setup = 0;
  double sample_rate_hz = 0.0;
  int last_line = 0;  // line number of the last data row
  std::vector<SensorInfo> sensors;
  Eigen::MatrixXd acc_mps2;  // samples x channels
};

Result<Record> parse_record(std::istream& in, const std::string& source);
Result<Record> load_record(const std::string& path);

}  // namespace perch::modal
