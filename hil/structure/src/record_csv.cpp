// SPDX-License-Identifier: BSD-3-Clause
#include "perch/structure/record_csv.hpp"

#include <cstdio>

namespace perch::structure {

void write_record_csv(std::ostream& out, const SetupRecord& record) {
  char buf[128];
  out << "# perch-beam-record v1\n";
  out << "# setup: " << record.setup << "\n";
  std::snprintf(buf, sizeof buf, "%.9g", record.sample_rate_hz);
  out << "# sample_rate_hz: " << buf << "\n";
  out << "# time: reference clock of the base station, s; acceleration: m/s^2, vertical\n";
  for (const SensorPlacement& s : record.sensors) {
    std::snprintf(buf, sizeof buf, "%.6f", s.nominal_pos_m);
    out << "# sensor: name=" << s.name << " location=" << s.location << " pos_along_beam_m=" << buf
        << "\n";
  }
  out << "time_s";
  for (const SensorPlacement& s : record.sensors)
    out << "," << s.name << "_acc_mps2";
  out << "\n";
  const size_t n = record.acc_mps2.empty() ? 0 : record.acc_mps2.front().size();
  for (size_t k = 0; k < n; ++k) {
    std::snprintf(buf, sizeof buf, "%.6f", static_cast<double>(k) / record.sample_rate_hz);
    out << buf;
    for (const auto& ch : record.acc_mps2) {
      std::snprintf(buf, sizeof buf, ",%.6g", ch[k]);
      out << buf;
    }
    out << "\n";
  }
}

}  // namespace perch::structure
