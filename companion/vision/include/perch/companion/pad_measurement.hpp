// SPDX-License-Identifier: BSD-3-Clause
// The pipeline's result as the measurement LANDING_TARGET is built from
// (companion/link's build_landing_target), so that the link needs no vision
// code.
#pragma once

#include <optional>

#include "perch/companion/pad.hpp"
#include "perch/companion/pipeline.hpp"
#include "perch/geometry/pad_measurement.hpp"

namespace perch::companion {

// nullopt when the result is not ok. Sizes: the angular extent of every
// tag's outer square at the solved pose (geometry::angular_extent).
std::optional<geometry::PadMeasurement> pad_measurement(const FrameResult& result,
                                                        const PadLayout& pad);

}  // namespace perch::companion
