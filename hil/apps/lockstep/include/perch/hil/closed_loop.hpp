// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The simulated vehicle and the flight-controller core in one loop, in
// simulated time. Each tick (one IMU period, 2.5 ms): the controller reads
// the navigation solution of time t_k and commands the motors, then the
// vehicle advances to t_{k+1}. Truth stays on the simulation side; the
// controller only ever sees SensorFrame values.
#include <optional>

#include "perch/fc/flight_controller.hpp"
#include "perch/sim/simulation.hpp"

namespace perch::hil {

/// Navigation solution (and rangefinder) as the controller's input.
/// A rangefinder reading older than 200 ms is not passed on.
fc::FcInput to_fc_input(const sim::SensorFrame& s,
                        const std::optional<sim::RangeSample>& last_range);

class ClosedLoop {
 public:
  ClosedLoop(const sim::SimConfig& sim_cfg, const fc::FcParams& fc_params);

  /// One controller tick and one sensor period of simulation.
  void step();
  /// Steps until `seconds` of simulated time have passed.
  void run_for(double seconds);
  /// Steps until `done()` or the timeout; true when `done()` held.
  template <class Done>
  bool run_until(Done&& done, double timeout_s) {
    const uint64_t end = sim_.time_us() + static_cast<uint64_t>(timeout_s * 1e6);
    while (sim_.time_us() < end) {
      if (done()) return true;
      step();
    }
    return done();
  }

  sim::Simulation& sim() { return sim_; }
  fc::FlightController& fc() { return fc_; }
  const sim::Simulation& sim() const { return sim_; }
  const fc::FlightController& fc() const { return fc_; }
  double time_s() const { return static_cast<double>(sim_.time_us()) * 1e-6; }

 private:
  sim::Simulation sim_;
  fc::FlightController fc_;
  std::optional<sim::RangeSample> range_;
};

}  // namespace perch::hil
