// SPDX-License-Identifier: BSD-3-Clause
// perch-companion run: the live service. One loop owns the link: serial
// bytes in, heartbeat/TIMESYNC/held LANDING_TARGETs out, waking for the next
// release; the newest frame -> pose runs on a worker thread (frame_worker.hpp)
// and its result becomes a LANDING_TARGET in the loop.
// The serial port is reopened after errors (SerialLink), a bounded number
// of times; SIGINT/SIGTERM stop cleanly.
//
// LANDING_TARGETs are held to capture + --latency-hold-ms (default 80) for
// an autopilot that fuses them on arrival (stock ArduPilot; --latency-hold
// auto|on|off, auto by default: link_core.hpp, latency_hold.hpp); the status
// line says the PLND_LAG that matches.
//
// Exit status: 0 stopped by SIGINT/SIGTERM; 2 bad option, file or camera
// source; 3 the camera failed (its stream ended or gave no frame within
// 10 s); 4 the link was lost (the serial port could not be opened for
// --serial-retries consecutive attempts, one a second); 5 the signing key
// (--signing-key, --accept-unsigned) cannot be used.
//
// With --signing-key every frame sent is signed and only frames that pass
// the signing check reach the link; refusals are reported once per reason
// and counted on the status line and in the last line at the stop.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "frame_worker.hpp"
#include "perch/companion/capture_thread.hpp"
#include "perch/companion/endpoint.hpp"
#include "perch/companion/frame_source.hpp"
#include "perch/companion/link_core.hpp"
#include "perch/companion/nav_history.hpp"
#include "perch/companion/pad_measurement.hpp"
#include "perch/companion/plnd_check.hpp"
#include "serial_link.hpp"
#include "signing_option.hpp"

namespace perch::companion {

namespace {

// An attitude sample this close to the capture time (ATTITUDE comes at
// 50 Hz or more), else the pose solver goes without.
constexpr int64_t kAttitudeMatchUs = 50'000;
constexpr int64_t kFirstFrameWithinUs = 10'000'000;

enum ExitCode { kStopped = 0, kBadOption = 2, kCameraFailed = 3, kLinkLost = 4 };

// A whole number in [lo, hi], or an error naming the option.
Expected<long long> integer_option(const cli::Args& args, const std::string& key,
                                   long long fallback, long long lo, long long hi) {
  auto v = args.number(key, static_cast<double>(fallback));
  if (!v) return make_error(v.error());
  const double x = *v;
  if (!std::isfinite(x) || x != std::floor(x) || x < static_cast<double>(lo) ||
      x > static_cast<double>(hi)) {
    return make_error("--" + key + ": '" + args.get(key) + "' is not a whole number in " +
                      std::to_string(lo) + ".." + std::to_string(hi));
  }
  return static_cast<long long>(x);
}

bool supported_baud(long long baud) {
  for (const long long b : {57600, 115200, 230400, 460800, 500000, 921600, 1000000, 1500000})
    if (baud == b) return true;
  return false;
}

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

void log(const std::string& s) {
  std::cerr << "perch-companion run: " << s << std::endl;
}

// " | missing ATTITUDE,LOCAL_POSITION_NED", or nothing.
std::string missing_streams(const LinkCore& link) {
  std::string out;
  for (const std::string& name : link.streams().missing())
    out += (out.empty() ? " | missing " : ",") + name;
  return out;
}

// " | hold 80 ms (PLND_LAG 0.081) late 2 max +3.1 ms release +0.4/1.9 ms",
// or " | hold off".
std::string hold_status(const LinkCore& link, int baud) {
  const LatencyHold& h = link.hold();
  if (!link.holding()) return " | hold off";
  const LatencyHoldCounters& c = h.counters();
  const double mean_ms =
      c.held > 0 ? static_cast<double>(c.sum_release_delay_us) * 1e-3 / static_cast<double>(c.held)
                 : 0.0;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                " | hold %lld ms (PLND_LAG %.3f) late %ld max +%.1f ms release +%.2f/%.2f ms",
                static_cast<long long>(h.config().total_latency_us / 1000),
                plnd_lag_s(h.config().total_latency_us, baud), c.late,
                static_cast<double>(c.max_late_excess_us) * 1e-3, mean_ms,
                static_cast<double>(c.max_release_delay_us) * 1e-3);
  return buf;
}

// The 5 s status line (the worker idle: the pipeline's counters are ours).
std::string status_line(const Pipeline& pipeline, const LinkCore& link, const Endpoint& endpoint,
                        const CaptureThread& capture, int64_t t, int baud) {
  const auto& c = pipeline.counters();
  const auto clock = link.timesync().estimate(t);
  return "frames " + std::to_string(c.frames) + " ok " + std::to_string(c.ok) + " no_tags " +
         std::to_string(c.no_pad_tags) + " rms_gate " + std::to_string(c.rms_too_high) +
         " | LANDING_TARGET " + std::to_string(link.counters().landing_targets_out) + " | clock " +
         to_string(clock.source) + " offset " + std::to_string(clock.offset_us) + " us rtt " +
         std::to_string(clock.rtt_us) + " us | fc " + (link.fc_alive(t) ? "alive" : "silent") +
         " | autopilot " + to_string(link.streams().profile()) + missing_streams(link) +
         signing_status(endpoint.signing_health()) + " | dropped frames " +
         std::to_string(capture.stats().overwritten) + hold_status(link, baud);
}

}  // namespace

int run_command(int argc, char** argv) {
  auto values = kVisionValues;
  values.insert({"serial", "baud", "camera", "camera-offset-us", "target-num", "fc-system",
                 "fc-component", "serial-retries", "latency-hold-ms", "latency-hold"});
  values.insert(kSigningValues.begin(), kSigningValues.end());
  auto args = cli::parse(argc, argv, 2, values, kVisionFlags);
  if (!args) {
    log(args.error());
    return 2;
  }
  if (!args->has("serial") || !args->has("camera")) {
    log("needs --serial DEV and --camera SRC");
    return 2;
  }
  auto setup = vision_setup(*args);
  if (args->get("serial").empty()) {
    log("--serial: empty device path (a tty such as /dev/ttyAMA0 or /dev/ttyUSB0)");
    return kBadOption;
  }
  auto baud = integer_option(*args, "baud", 921600, 1, 100'000'000);
  if (baud && !supported_baud(*baud)) {
    baud = make_error("--baud " + std::to_string(*baud) +
                      ": unsupported (57600, 115200, 230400, 460800, 500000, 921600, 1000000, "
                      "1500000)");
  }
  auto offset = integer_option(*args, "camera-offset-us", 0, -60'000'000, 60'000'000);
  auto target_num = integer_option(*args, "target-num", 0, 0, 255);
  auto fc_system = integer_option(*args, "fc-system", 0, 0, 255);
  auto fc_component = integer_option(*args, "fc-component", 1, 0, 255);
  auto retries = integer_option(*args, "serial-retries", 10, 1, 1'000'000);
  auto hold_ms = integer_option(*args, "latency-hold-ms", kDefaultHoldLatencyUs / 1000, 0,
                                kMaxHoldLatencyUs / 1000);
  auto hold_mode = hold_mode_option(*args);
  if (!hold_mode) {
    log(hold_mode.error());
    return kBadOption;
  }
  for (const auto* e :
       {&baud, &offset, &target_num, &fc_system, &fc_component, &retries, &hold_ms}) {
    if (!*e) {
      log(e->error());
      return kBadOption;
    }
  }
  if (!setup) {
    log(setup.error());
    return 2;
  }
  auto signing = signing_from_args(*args, log);
  if (!signing) {
    log(signing.error());
    return kExitBadSigningKey;
  }
  if (*signing) log(describe_signing(*args, **signing));
  auto source = open_source(args->get("camera"));
  if (!source) {
    // A device that is not there (yet) is a camera failure, restarted by the
    // service; a file or folder that cannot be read is a bad option.
    log(source.error());
    return names_camera_device(args->get("camera")) ? kCameraFailed : kBadOption;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  CaptureThread capture(std::move(source.value()), monotonic_us, static_cast<int64_t>(*offset));
  capture.start();
  LinkConfig link_cfg;
  link_cfg.landing_target.target_num = static_cast<uint8_t>(*target_num);
  link_cfg.fc_system_id = static_cast<uint8_t>(*fc_system);  // 0: the first autopilot heartbeat's
  link_cfg.fc_component_id = static_cast<uint8_t>(*fc_component);
  link_cfg.streams.wanted = run_streams();  // asked of the FC: stock ArduCopter sends none
  link_cfg.hold_mode = *hold_mode;
  link_cfg.hold.total_latency_us = *hold_ms * 1000;
  // The one parser and encoder (and signing).
  Endpoint endpoint(link_cfg.system_id, link_cfg.component_id, *signing);
  LinkCore link(link_cfg);
  NavHistory nav;  // the FC's attitudes, for the pose solver at capture time
  // Stock ArduCopter's PLND_* against the mount and the hold.
  PlndCheck plnd(
      plnd_check_config(setup->mount.lever_arm_body_m, link_cfg, static_cast<int>(*baud)));
  SerialLink serial(args->get("serial"), static_cast<int>(*baud), log);
  int64_t next_status_us = monotonic_us() + 5000000;
  std::optional<Pipeline> pipeline;
  std::optional<FrameWorker> worker;  // after `pipeline`: destroyed first
  auto flush = [&] { serial.write(endpoint.take_output()); };

  const int64_t started_us = monotonic_us();
  int exit_code = kStopped;
  while (!g_stop) {
    if (serial.failed_opens() >= *retries) {
      log("link lost: " + serial.last_error() + " (gave up after " + std::to_string(*retries) +
          " attempts, one a second)");
      exit_code = kLinkLost;
      break;
    }
    // Wake for the next held LANDING_TARGET (latency_hold.hpp) from the
    // port's own poll timeout, not after a detection: those run on the
    // worker (frame_worker.hpp).
    int wait_ms = 2;
    int64_t release_us = 0;
    if (link.hold().next_release_us(&release_us)) {
      const int64_t until = release_us - monotonic_us();
      wait_ms = static_cast<int>(std::clamp<int64_t>((until + 999) / 1000, 0, 2));
    }
    const std::vector<uint8_t> rx = serial.read(wait_ms, monotonic_us());
    if (!serial.is_open()) std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
    if (!rx.empty()) {
      const int64_t now = monotonic_us();
      endpoint.on_bytes(rx.data(), rx.size(), [&](const mav::Frame& f) {
        const FrameVerdict v = link.on_frame(f, now, endpoint);
        if (v.clock_reset) {
          nav.clear();
          plnd.restart();
        }
        if (v.from_fc) {
          nav.on_frame(f);
          plnd.on_frame(f);
        }
      });
      for (const std::string& report : endpoint.take_signing_reports())
        log(report);
    }
    link.poll(monotonic_us(), endpoint);
    plnd.poll(monotonic_us(), link, endpoint);
    flush();
    for (const std::string& report : link.take_stream_reports())
      log(report);
    for (const std::string& report : plnd.take_reports())
      log(report);

    // A detection done: its LANDING_TARGET (held for a stock ArduPilot).
    // The worker is idle from here until the next start(), so the pipeline
    // is the loop's to read.
    if (worker) {
      if (auto r = worker->take_result()) {
        const int64_t t = monotonic_us();
        link.landing_target(pad_measurement(*r, pipeline->pad()), t, endpoint);
        flush();
        if (t >= next_status_us) {
          next_status_us = t + 5000000;
          log(status_line(*pipeline, link, endpoint, capture, t, static_cast<int>(*baud)));
        }
      }
      if (worker->busy()) continue;
    }

    // The worker is free: the newest frame, waited for (up to the next
    // release) only while nothing else is due.
    auto frame = capture.take_newest(wait_ms);
    if (!frame) {
      const CaptureStats st = capture.stats();
      if (st.ended) {
        log("camera failed: " + (st.last_error.empty() ? "its stream ended" : st.last_error));
        exit_code = kCameraFailed;
        break;
      }
      if (!pipeline && monotonic_us() - started_us > kFirstFrameWithinUs) {
        log("camera failed: no frame from " + args->get("camera") + " within 10 s");
        exit_code = kCameraFailed;
        break;
      }
      continue;
    }
    if (!pipeline) {
      auto p = make_pipeline(*setup, frame->gray.cols, frame->gray.rows, monotonic_us);
      if (!p) {
        log(p.error());
        return kBadOption;
      }
      pipeline.emplace(std::move(p.value()));
      worker.emplace(*pipeline);
    }
    const auto fc_us = link.timesync().to_fc_us(frame->capture_time_us, monotonic_us());
    const std::optional<Eigen::Quaterniond> attitude =
        fc_us ? nav.attitude_at(*fc_us, kAttitudeMatchUs) : std::nullopt;
    worker->start(std::move(frame->gray), frame->capture_time_us, attitude);
  }
  worker.reset();  // a detection in progress ends before the pipeline goes
  capture.stop();
  if (endpoint.signing_enabled()) {
    log("LANDING_TARGET " + std::to_string(link.counters().landing_targets_out) +
        signing_status(endpoint.signing_health()));
  }
  log(exit_code == kStopped ? "stopped" : "stopped (exit " + std::to_string(exit_code) + ")");
  return exit_code;
}

}  // namespace perch::companion
