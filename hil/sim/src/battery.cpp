// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/battery.hpp"

#include <algorithm>
#include <cmath>

namespace perch::sim {

Battery::Battery(const BatterySpec& spec) : spec_(spec) {
  state_.voltage_v = open_circuit_v();
}

double Battery::open_circuit_v() const {
  const double soc = std::clamp(state_.remaining, 0.0, 1.0);
  const double cell = soc > 0.15 ? 3.7 + (4.2 - 3.7) * (soc - 0.15) / 0.85 : 3.3 + 0.4 * soc / 0.15;
  return cell * spec_.cells;
}

const BatteryState& Battery::step(double dt_s, const std::vector<double>& thrust) {
  const double area = M_PI * spec_.rotor_radius_m * spec_.rotor_radius_m;
  double p = spec_.avionics_w;
  for (double t : thrust)
    p += std::pow(std::max(0.0, t), 1.5) / std::sqrt(2 * spec_.air_density_kg_per_m3 * area) /
         (spec_.figure_of_merit * spec_.drive_efficiency);
  const double voc = open_circuit_v();
  double v = voc;
  double i = 0;
  for (int k = 0; k < 4; ++k) {
    i = p / std::max(v, 1.0);
    v = voc - i * spec_.internal_resistance_ohm;
  }
  state_.voltage_v = v;
  state_.current_a = i;
  state_.consumed_mah += i * dt_s / 3.6;
  state_.remaining = std::max(0.0, 1.0 - state_.consumed_mah / spec_.capacity_mah);
  return state_;
}

}  // namespace perch::sim
