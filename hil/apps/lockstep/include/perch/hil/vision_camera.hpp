// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The rendered vision source: each due frame is rendered by perch::render at
// the true camera pose and processed by the companion's own per-frame core
// (perch::companion::Pipeline: libapriltag + multi-tag PnP), with the flight
// controller's attitude as its hint, exactly as the service does; a pose
// becomes a LANDING_TARGET observation delivered with the scenario's latency,
// drops and blackouts (the same delivery model as the synthetic source).
// Deterministic: the frame noise is seeded by the run seed and frame index.
#include <memory>

#include "perch/hil/landing_run.hpp"
#include "perch/hil/synthetic_camera.hpp"

namespace perch::hil {

/// A factory for RunOptions::vision; empty on failure (message in `error`).
VisionFactory rendered_vision_factory(std::string* error);

}  // namespace perch::hil
