// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Tuned parameter sets for the two simulated airframes (perch::sim presets),
// the way a pilot would leave them after ArduCopter's autotune. Values and
// the step responses they give are in hil/fc/README.md.
#include "perch/fc/flight_controller.hpp"

namespace perch::fc {

FcParams params_x8();
FcParams params_qav210();

}  // namespace perch::fc
