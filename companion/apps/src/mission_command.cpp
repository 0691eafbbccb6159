// SPDX-License-Identifier: BSD-3-Clause
// perch-companion mission: one vehicle's share of a sensor-deployment
// mission, live. The adapter around MissionCompanion: a capture thread, the
// serial port, stdin/stdout for the events of other vehicles, signals and
// the monotonic clock; everything else happens in the pure core.
//
// Channels (README.md):
//   stdout  "event: <vehicle> <milestone>" for the other vehicles, one a line
//   stdin   "event: <text>" relayed from other vehicles, "abort",
//           "measurement done"
//   stderr  console: transitions, registrations, status every 5 s, summary
//   --log   the JSON-lines mission log (appended to with --resume), one
//           write(2) per record, fsynced at each state change
//   --frame-log  optional: every processed frame's solve, one JSON line each
//           (MissionCompanion::set_frame_log), for diagnosing a landing
//
// Exit status: 0 mission done (or stopped by a signal), 1 it ended in
// another state, 2 bad option or file, 5 the signing key (--signing-key,
// --accept-unsigned) cannot be used.
#include <poll.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "perch/companion/capture_thread.hpp"
#include "perch/companion/frame_source.hpp"
#include "perch/companion/mission_companion.hpp"
#include "perch/mission/durable_log.hpp"
#include "serial_link.hpp"
#include "signing_option.hpp"

namespace perch::companion {

namespace {

// A camera or serial device that is absent or silent at start: the service
// restarts (the device may appear), unlike exit 2 (bad options or files).
constexpr int kExitDeviceMissing = 3;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

void log(const std::string& s) {
  std::cerr << "perch-companion mission: " << s << std::endl;
}

// Lines arriving on stdin, without blocking the loop.
class StdinLines {
 public:
  std::vector<std::string> poll_lines() {
    std::vector<std::string> out;
    if (closed_) return out;
    pollfd p{STDIN_FILENO, POLLIN, 0};
    while (::poll(&p, 1, 0) > 0 && (p.revents & (POLLIN | POLLHUP)) != 0) {
      char buf[512];
      const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
      if (n <= 0) {
        closed_ = true;
        break;
      }
      partial_.append(buf, static_cast<std::size_t>(n));
    }
    for (std::size_t nl; (nl = partial_.find('\n')) != std::string::npos;) {
      std::string line = partial_.substr(0, nl);
      partial_.erase(0, nl + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) out.push_back(line);
    }
    return out;
  }

 private:
  std::string partial_;
  bool closed_ = false;
};

struct Options {
  std::string serial;
  int baud = 921600;
  std::string camera;
  std::string fleet;
  std::string vehicle;
  std::string log_path;
  std::string frame_log_path;  // empty: none
  bool resume = false;
  int64_t camera_offset_us = 0;
};

Expected<Options> read_options(const cli::Args& a) {
  Options o;
  for (const char* k : {"serial", "fleet", "vehicle", "log"}) {
    if (!a.has(k)) return make_error(std::string("needs --") + k);
  }
  if (a.has("camera") == a.has("frames-socket")) {
    return make_error("needs one of --camera SRC and --frames-socket PATH");
  }
  o.serial = a.get("serial");
  o.camera = a.has("camera") ? a.get("camera") : "unix:" + a.get("frames-socket");
  o.fleet = a.get("fleet");
  o.vehicle = a.get("vehicle");
  o.log_path = a.get("log");
  if (a.has("frame-log")) o.frame_log_path = a.get("frame-log");
  o.resume = a.has("resume");
  auto baud = a.number("baud", 921600);
  if (!baud) return make_error(baud.error());
  auto offset = a.number("camera-offset-us", 0);
  if (!offset) return make_error(offset.error());
  o.baud = static_cast<int>(*baud);
  o.camera_offset_us = static_cast<int64_t>(*offset);
  return o;
}

// The first location to fly: 0, or after --resume the first one the
// previous log does not show finished (its torn last line cut off).
Expected<mission::ResumePlan> resume_plan(const Options& o, const mission::MissionConfig& config) {
  if (!o.resume) return mission::ResumePlan{};
  auto plan = mission::prepare_resume(o.log_path, config);
  if (const auto* why = std::get_if<std::string>(&plan)) return make_error("--resume: " + *why);
  return std::get<mission::ResumePlan>(plan);
}

// " | PLND_* wrong PLND_LAG,PLND_ORIENT", or nothing.
std::string plnd_wrong(const MissionCompanionHealth& h) {
  std::string out;
  for (const std::string& name : h.plnd_wrong)
    out += (out.empty() ? " | PLND_* wrong " : ",") + name;
  return out;
}

std::string status_line(const MissionCompanionHealth& h, const CaptureStats& cam) {
  return std::string("state ") + mission::to_string(h.state) + " | frames " +
         std::to_string(h.frames_in) + " processed " + std::to_string(h.frames_processed) +
         " poses " + std::to_string(h.poses) + " no_nav " + std::to_string(h.poses_without_nav) +
         " | LANDING_TARGET " + std::to_string(h.landing_targets) + " | clock " +
         to_string(h.clock.source) + " offset " + std::to_string(h.clock.offset_us) + " us | fc " +
         (h.fc_alive ? "alive" : "silent") + signing_status(h.signing) + " | dropped frames " +
         std::to_string(cam.overwritten) +
         (h.holding ? " | hold late " + std::to_string(h.hold.late) : std::string(" | hold off")) +
         plnd_wrong(h);
}

}  // namespace

int mission_command(int argc, char** argv) {
  auto values = kVisionValues;
  values.insert({"latency-hold-ms", "latency-hold"});
  values.insert({"serial", "baud", "camera", "frames-socket", "fleet", "vehicle", "log",
                 "frame-log", "camera-offset-us"});
  values.insert(kSigningValues.begin(), kSigningValues.end());
  values.erase("pad");  // each location names its own pad
  auto flags = kVisionFlags;
  flags.insert("resume");
  auto args = cli::parse(argc, argv, 2, values, flags);
  if (!args) {
    log(args.error());
    return 2;
  }
  auto opt = read_options(*args);
  if (!opt) {
    log(opt.error());
    return 2;
  }
  auto setup = vision_setup(*args);
  if (!setup) {
    log(setup.error());
    return 2;
  }
  auto config = load_mission_companion_config(opt->fleet, opt->vehicle, setup->calib, setup->mount);
  if (!config) {
    log(config.error());
    return 2;
  }
  config->pipeline = setup->config;
  auto signing = signing_from_args(*args, log);
  if (!signing) {
    log(signing.error());
    return kExitBadSigningKey;
  }
  if (*signing) log(describe_signing(*args, **signing));
  config->signing = *signing;
  // LANDING_TARGETs held for stock ArduPilot, as in `run` (link_core.hpp).
  auto hold_mode = hold_mode_option(*args);
  auto hold_ms = args->number("latency-hold-ms", kDefaultHoldLatencyUs / 1000);
  if (hold_ms && (*hold_ms < 0 || *hold_ms > kMaxHoldLatencyUs / 1000)) {
    hold_ms =
        make_error("--latency-hold-ms must be in 0.." + std::to_string(kMaxHoldLatencyUs / 1000));
  }
  if (!hold_mode || !hold_ms) {
    log(!hold_mode ? hold_mode.error() : hold_ms.error());
    return 2;
  }
  config->link.hold_mode = *hold_mode;
  config->link.hold.total_latency_us = static_cast<int64_t>(*hold_ms * 1000);
  config->serial_baud = opt->baud;
  auto plan = resume_plan(*opt, config->vehicle.config);
  if (!plan) {
    log(plan.error());
    return 2;
  }
  if (opt->resume) log(mission::describe(*plan, config->vehicle.config));
  const int first = plan->first_location;
  auto serial = SerialLink::open(opt->serial, opt->baud, log);
  if (!serial) {
    log(serial.error());
    // Not there (yet: a USB serial adapter may enumerate late) is exit 3;
    // a path that is no serial device is a bad option.
    std::error_code ec;
    return std::filesystem::exists(opt->serial, ec) ? 2 : kExitDeviceMissing;
  }
  auto source = open_source(opt->camera);
  if (!source) {
    // A camera device that is not there (yet) is exit 3, which the service
    // restarts; a file or folder that cannot be read is a bad option.
    log(source.error());
    return names_camera_device(opt->camera) ? kExitDeviceMissing : 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  CaptureThread capture(std::move(source.value()), monotonic_us, opt->camera_offset_us);
  capture.start();

  // The calibration must match the frames: wait for the first one.
  std::optional<CameraFrame> frame;
  for (int i = 0; i < 100 && !frame && !g_stop && !capture.stats().ended; ++i)
    frame = capture.take_newest(100);
  if (!frame) {
    const CaptureStats st = capture.stats();
    log(opt->camera + ": " +
        (st.last_error.empty() ? std::string("no frame within 10 s") : st.last_error));
    return kExitDeviceMissing;
  }
  auto fitted =
      fit_calibration(config->calib, frame->gray.cols, frame->gray.rows,
                      setup->scale_calibration ? SizePolicy::kScale : SizePolicy::kRefuse);
  if (!fitted) {
    log(fitted.error());
    return 2;
  }
  config->calib = *fitted;

  // One write(2) per record, fsync at each state change (durable_log.hpp).
  mission::DurableLineFile jsonl;
  if (!jsonl.open(opt->log_path, !opt->resume)) {
    log(opt->log_path + ": cannot open the mission log for writing: " +
        std::strerror(jsonl.buffer().first_error()));
    return 2;
  }
  std::ofstream frame_log;  // outlives the companion that writes it
  if (!opt->frame_log_path.empty()) {
    frame_log.open(opt->frame_log_path, opt->resume ? std::ios::app : std::ios::trunc);
    if (!frame_log) {
      log(opt->frame_log_path + ": cannot open the frame log for writing");
      return 2;
    }
  }
  auto created = MissionCompanion::create(std::move(config.value()), jsonl, &std::cerr, first,
                                          plan->finished_as);
  if (!created) {
    log(created.error());
    return 2;
  }
  MissionCompanion& companion = created.value();
  if (frame_log.is_open()) companion.set_frame_log(&frame_log);
  StdinLines stdin_lines;
  int64_t next_status_us = monotonic_us() + 5'000'000;
  auto send = [&](const std::vector<uint8_t>& bytes) { serial->write(bytes); };

  while (!g_stop && !companion.finished()) {
    const std::vector<uint8_t> rx = serial->read(2, monotonic_us());
    if (!rx.empty()) companion.on_fc_bytes(rx.data(), rx.size(), monotonic_us());
    for (const std::string& line : stdin_lines.poll_lines()) {
      if (line.rfind("event: ", 0) == 0) {
        companion.on_event(line.substr(7));
      } else if (line == "abort") {
        companion.request_abort();
      } else if (line == "measurement done") {
        companion.report_measurement_done();
      } else {
        log("stdin: ignored '" + line +
            "' (expected 'event: <text>', 'abort', 'measurement done')");
      }
    }
    if (!frame) frame = capture.take_newest(companion.wants_frame(monotonic_us()) ? 3 : 0);
    if (frame) {
      send(companion.on_frame(frame->gray, frame->capture_time_us, monotonic_us()));
      frame.reset();
    } else if (capture.stats().ended) {
      const CaptureStats st = capture.stats();
      log(st.last_error.empty() ? "camera stream ended" : st.last_error);
      break;
    }
    const int64_t now = monotonic_us();
    send(companion.tick(now));
    for (const std::string& e : companion.take_events())
      std::cout << "event: " << e << std::endl;
    if (now >= next_status_us) {
      next_status_us = now + 5'000'000;
      log(status_line(companion.health(now), capture.stats()));
    }
  }
  capture.stop();
  companion.finish(monotonic_us());
  for (const std::string& e : companion.take_events())
    std::cout << "event: " << e << std::endl;
  if (companion.endpoint().signing_enabled())
    log("signing at the end" + signing_status(companion.endpoint().signing_health()));
  if (g_stop) {
    log("stopped by signal in " + std::string(mission::to_string(companion.mission().state())));
    return 0;
  }
  return companion.mission().state() == mission::State::kDone ? 0 : 1;
}

}  // namespace perch::companion
