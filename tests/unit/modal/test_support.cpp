// SPDX-License-Identifier: BSD-3-Clause
#include "test_support.hpp"

#include <sstream>

#include "perch/structure/record_csv.hpp"

namespace perch::modal::testing {

std::vector<Record> to_records(const perch::structure::Experiment& ex) {
  std::vector<Record> out;
  for (const auto& r : ex.records) {
    std::stringstream csv;
    perch::structure::write_record_csv(csv, r);
    Result<Record> parsed = parse_record(csv, "setup" + std::to_string(r.setup) + ".csv");
    if (parsed.ok()) out.push_back(std::move(parsed).value());
  }
  return out;
}

PositionMap positions_of(const perch::structure::Experiment& ex, bool registered) {
  PositionMap p;
  for (const auto& lt : ex.locations)
    p[lt.location] = registered ? lt.registered_pos_m : lt.true_pos_m;
  return p;
}

PositionMap nominal_positions_of(const perch::structure::Experiment& ex) {
  PositionMap p;
  for (const auto& lt : ex.locations)
    p[lt.location] = lt.nominal_pos_m;
  return p;
}

}  // namespace perch::modal::testing
