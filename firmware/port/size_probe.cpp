// SPDX-License-Identifier: BSD-3-Clause
// The smallest image that uses the whole library (parameters, estimator,
// controller), for the flash/RAM size report: its text/data/bss are the
// library's footprint plus startup and the few libm/libgcc routines it needs.
#include "perch/fw/precland.hpp"

namespace {

perch::fw::PrecLand<> g_precland;
volatile float g_input = 1.0f;
volatile float g_output = 0.0f;

}  // namespace

int main() {
  perch::fw::NavSample nav;
  perch::fw::Observation obs;
  obs.has_capture = true;
  obs.has_orientation = true;
  g_precland.set_param("PLND_NSE_FRAC", g_input * 0.02f);
  for (uint64_t k = 1; k < 4; ++k) {
    nav.time_us = k * 2500u;
    obs.arrival_us = nav.time_us;
    obs.capture_us = nav.time_us - 1000u;
    obs.pos_body_m = {g_input, 0.0f, 5.0f};
    obs.has_position = k != 2;
    obs.distance_m = g_input * 5.0f;
    g_output = g_precland.step(nav, &obs, 1).setpoints.vel_ne_mps.x;
  }
  return 0;
}
