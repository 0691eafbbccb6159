// SPDX-License-Identifier: BSD-3-Clause
// perch-companion: the onboard service.
//
//   perch-companion detect --calib C --pad P (--images DIR | --video F | --camera DEV)
//   perch-companion run --serial DEV [--baud B] --camera SRC --calib C --pad P
//   perch-companion mission --serial DEV (--camera SRC | --frames-socket PATH) --calib C
//                           --fleet F --vehicle NAME --log FILE [--frame-log FILE] [--resume]
//   perch-companion doctor [--config /etc/perch/companion.yaml] [options]
//   perch-companion run|mission --config /etc/perch/companion.yaml [options]   (the service)
//
// Common options: --mount M, --scale-calib, --decimate D, --sigma S,
// --threads N, --no-track, --response-gamma G. See companion/apps/README.md.
#include <iostream>

#include "commands.hpp"
#include "perch/companion/frame_source.hpp"
#include "service_config.hpp"
#include "service_runtime.hpp"

namespace perch::companion {

Expected<VisionSetup> vision_setup(const cli::Args& args) {
  VisionSetup s;
  auto calib = load_calibration(args.get("calib", default_calibration_path()));
  if (!calib) return make_error(calib.error());
  auto pad = load_pad(args.get("pad", default_pad_path()));
  if (!pad) return make_error(pad.error());
  auto mount =
      args.has("mount") ? load_mount(args.get("mount")) : Expected<CameraMount>(default_mount());
  if (!mount) return make_error(mount.error());
  s.calib = *calib;
  s.pad = *pad;
  s.mount = *mount;
  s.scale_calibration = args.has("scale-calib");
  auto decimate = args.number("decimate", s.config.detector.search_decimate);
  auto sigma = args.number("sigma", s.config.detector.sigma_px);
  auto threads = args.number("threads", s.config.detector.threads);
  if (!decimate) return make_error(decimate.error());
  if (!sigma) return make_error(sigma.error());
  if (!threads) return make_error(threads.error());
  s.config.detector.search_decimate = *decimate;
  s.config.tracker.search_decimate = *decimate;
  s.config.detector.sigma_px = *sigma;
  s.config.detector.threads = static_cast<int>(*threads);
  s.config.tracker.enabled = !args.has("no-track");
  // The camera's tone curve: the calibration's, unless --response-gamma.
  auto gamma = args.number("response-gamma", s.calib.response_gamma);
  if (!gamma) return make_error(gamma.error());
  if (!(*gamma >= 0.5 && *gamma <= 4.0))
    return make_error("--response-gamma: must be within 0.5..4 (1: a linear camera), not " +
                      args.get("response-gamma"));
  s.config.detector.response_gamma = *gamma;
  return s;
}

Expected<Pipeline> make_pipeline(const VisionSetup& setup, int width_px, int height_px,
                                 MicrosClock clock) {
  auto fitted = fit_calibration(setup.calib, width_px, height_px,
                                setup.scale_calibration ? SizePolicy::kScale : SizePolicy::kRefuse);
  if (!fitted) return make_error(fitted.error());
  return Pipeline::create(*fitted, setup.pad, setup.mount, setup.config, std::move(clock));
}

}  // namespace perch::companion

namespace {

bool has_config_option(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--config") return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  const bool config = has_config_option(argc, argv);
  if (config && (cmd == "run" || cmd == "mission"))
    return perch::companion::service_main(cmd, argc, argv);
  if (cmd == "doctor") {
    if (!config) return perch::companion::doctor_command(argc, argv);
    auto expanded = perch::companion::expand_config_option(argc, argv, 2);
    if (!expanded) {
      std::cerr << "perch-companion doctor: " << expanded.error() << "\n";
      return 2;
    }
    std::vector<char*> args;
    for (auto& a : expanded.value())
      args.push_back(a.data());
    args.push_back(nullptr);
    return perch::companion::doctor_command(static_cast<int>(args.size()) - 1, args.data());
  }
  if (cmd == "detect") return perch::companion::detect_command(argc, argv);
  if (cmd == "run") return perch::companion::run_command(argc, argv);
  if (cmd == "mission") return perch::companion::mission_command(argc, argv);
  if (cmd == "ardupilot-params") return perch::companion::ardupilot_params_command(argc, argv);
  // Asked for, the usage goes to stdout with status 0; otherwise it is an
  // error (stderr, status 2).
  const bool asked = cmd == "--help" || cmd == "-h";
  (asked ? std::cout : std::cerr)
      << "usage: perch-companion detect --calib C --pad P (--images DIR | --video F | "
         "--camera DEV) [options]\n"
         "       perch-companion run --serial DEV [--baud 921600] --camera SRC --calib C "
         "--pad P [options]\n"
         "       perch-companion mission --serial DEV [--baud 921600] (--camera SRC | "
         "--frames-socket PATH) --calib C --fleet F --vehicle NAME --log FILE [--frame-log FILE] "
         "[--resume] [options]\n"
         "       perch-companion doctor [--config FILE] [--serial DEV] [--camera SRC] [--calib C] "
         "[--pad P] [options]\n"
         "       perch-companion run|mission --config FILE [options]   (as the systemd service)\n"
         "       perch-companion ardupilot-params [--mount FILE] [--latency-hold-ms 80] "
         "[--baud 921600] [--serial-port 2]\n"
         "       perch-companion --version\n";
  return asked ? 0 : 2;
}
