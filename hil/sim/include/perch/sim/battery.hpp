// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Battery and power model (what a power module measures).
//
// Electrical power from momentum theory per rotor,
//   P_i = T_i^{3/2} / sqrt(2 ρ A) / (FM · η),   A = π r²,
// with figure of merit FM and motor+ESC efficiency η, plus an avionics load.
// The pack is `cells` LiPo cells in series: open-circuit voltage per cell
// falls linearly from 4.2 V full to 3.7 V at 15 % charge and steeply to
// 3.3 V empty; terminal voltage V = V_oc − I R; current I = P / V (solved by
// fixed-point iteration); charge is integrated in mAh.
#include <vector>

namespace perch::sim {

struct BatterySpec {
  int cells = 4;
  double capacity_mah = 5000;
  double internal_resistance_ohm = 0.02;
  double rotor_radius_m = 0.127;
  double figure_of_merit = 0.6;
  double drive_efficiency = 0.8;
  double avionics_w = 5.0;
  double air_density_kg_per_m3 = 1.225;
};

struct BatteryState {
  double voltage_v = 0;
  double current_a = 0;
  double consumed_mah = 0;
  double remaining = 1;  // fraction of capacity
};

class Battery {
 public:
  explicit Battery(const BatterySpec& spec);
  /// Advances by dt with the rotor thrusts held.
  const BatteryState& step(double dt_s, const std::vector<double>& rotor_thrust_n);
  const BatteryState& state() const { return state_; }
  double open_circuit_v() const;

 private:
  BatterySpec spec_;
  BatteryState state_;
};

}  // namespace perch::sim
