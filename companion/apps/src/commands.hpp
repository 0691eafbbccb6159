// SPDX-License-Identifier: BSD-3-Clause
// The sub-commands of perch-companion and what they share.
#pragma once

#include <optional>
#include <string>

#include "args.hpp"
#include "perch/companion/link_core.hpp"
#include "perch/companion/pipeline.hpp"

namespace perch::companion {

int detect_command(int argc, char** argv);
int run_command(int argc, char** argv);
int mission_command(int argc, char** argv);
int doctor_command(int argc, char** argv);
int ardupilot_params_command(int argc, char** argv);
// --latency-hold auto|on|off (auto by default): see link_core.hpp.
Expected<HoldMode> hold_mode_option(const cli::Args& args);

// Options common to all: --calib --pad --mount --scale-calib --decimate
// --sigma --threads --no-track --response-gamma (the calibration's
// response_gamma by default).
struct VisionSetup {
  Calibration calib;
  PadLayout pad;
  CameraMount mount;
  PipelineConfig config;
  bool scale_calibration = false;
};

Expected<VisionSetup> vision_setup(const cli::Args& args);
// Fits the calibration to the first frame's size (scaled only with
// --scale-calib) and builds the pipeline.
Expected<Pipeline> make_pipeline(const VisionSetup& setup, int width_px, int height_px,
                                 MicrosClock clock);

inline const std::set<std::string> kVisionValues{"calib", "pad",     "mount",         "decimate",
                                                 "sigma", "threads", "response-gamma"};
inline const std::set<std::string> kVisionFlags{"scale-calib", "no-track"};

}  // namespace perch::companion
