// SPDX-License-Identifier: BSD-3-Clause
// perch-companion doctor, the link checks: the serial device opens; the
// flight controller's HEARTBEAT arrives with --system-id; TIMESYNC
// converges; ATTITUDE arrives at >= --min-attitude-hz; fc signing; stock
// ArduPilot's PLND_* parameters (doctor_command.cpp lists every check).
#include <algorithm>
#include <exception>

#include "doctor_report.hpp"
#include "perch/companion/frame_source.hpp"  // monotonic_us
#include "perch/companion/link_core.hpp"
#include "perch/companion/plnd_check.hpp"
#include "perch/companion/serial_port.hpp"

namespace perch::companion::doctor {

namespace {

const char* autopilot_name(uint8_t a) {
  switch (static_cast<mav::MavAutopilot>(a)) {
    case mav::MavAutopilot::kArdupilotmega:
      return "ArduPilot";
    case mav::MavAutopilot::kGeneric:
      return "generic";
    default:
      return a == 12 ? "PX4" : "other";
  }
}

// Frames from the flight controller's components (not from this companion's
// component id) that reached the handlers.
struct FcSigning {
  long frames = 0;
  long is_signed = 0;
  long authenticated = 0;
};

// Whether the flight controller signs with the configured key.
void check_signing(const Options& o, const FcSigning& fc, const SigningHealth& h, Report& report) {
  const char* name = "fc signing";
  if (!o.signing) {
    if (fc.is_signed > 0) {
      return report.fail(name, std::to_string(fc.is_signed) + " of " + std::to_string(fc.frames) +
                                   " frames of the flight controller are signed, but no signing "
                                   "key is configured: it refuses this companion's unsigned "
                                   "frames (signing_key / --signing-key)");
    }
    return;  // an unsigned link, as configured: no line
  }
  const std::string refused = h.refused() == 0
                                  ? ""
                                  : " (" + std::to_string(h.refused()) +
                                        " refused: " + std::to_string(h.bad_signatures) +
                                        " bad signature, " + std::to_string(h.unsigned_refused) +
                                        " unsigned, " + std::to_string(h.replayed) + " replayed, " +
                                        std::to_string(h.old_timestamps) + " old)";
  if (fc.authenticated > 0) {
    return report.pass(
        name, std::to_string(fc.authenticated) + " frames verified with the key" + refused);
  }
  if (h.bad_signatures > 0) {
    return report.fail(name, "the flight controller's frames are signed with another key" +
                                 refused + ": set up the same key on both (README, Flying it)");
  }
  if (h.unsigned_refused > 0) {
    return report.fail(name, "the flight controller does not sign its frames" + refused +
                                 ": set up its signing key, or remove signing_key here");
  }
  if (h.old_timestamps > 0) {
    return report.fail(name,
                       "the flight controller's signing timestamps are more than a "
                       "minute behind this computer's clock" +
                           refused);
  }
  report.fail(name, "no frame from the flight controller to verify" + refused);
}

// Stock ArduCopter's PLND_* against the mount and the hold (plnd_check.hpp).
void check_plnd_params(const LinkCore& link, const PlndCheck& plnd, Report& report) {
  if (link.streams().profile() != AutopilotProfile::kArduPilot) {
    return report.skip("plnd params", std::string("autopilot ") +
                                          to_string(link.streams().profile()) +
                                          ": not stock ArduPilot's PLND_* parameters");
  }
  if (!plnd.done()) return report.fail("plnd params", "no PARAM_VALUE answers for PLND_*");
  if (plnd.findings().empty())
    return report.pass("plnd params", std::to_string(plnd.values().size()) + " PLND_* as needed");
  std::string all;
  for (const PlndFinding& f : plnd.findings())
    all += (all.empty() ? "" : "; ") + f.text();
  report.fail("plnd params", all);
}

}  // namespace

// Listens for o.listen_s with run's LinkCore, reading the FC's own
// HEARTBEAT (system id, autopilot) from the same bytes.
void check_link(const Options& o, Report& report) {
  if (o.serial.empty()) {
    report.fail("serial", "no serial device given (--serial or serial.device)");
    for (const char* n : {"fc heartbeat", "fc signing", "timesync", "attitude rate", "plnd params"})
      if (o.signing || std::string(n) != "fc signing") report.skip(n, "needs the serial link");
    return;
  }
  std::optional<SerialPort> port;
  try {
    auto p = SerialPort::open(o.serial, o.baud);
    if (p) {
      port.emplace(std::move(p.value()));
    } else {
      report.fail("serial", p.error());
    }
  } catch (const std::exception& e) {
    report.fail("serial", o.serial + ": " + e.what());
  }
  if (!port) {
    for (const char* n : {"fc heartbeat", "fc signing", "timesync", "attitude rate", "plnd params"})
      if (o.signing || std::string(n) != "fc signing") report.skip(n, "needs the serial link");
    return;
  }
  report.pass("serial", o.serial + " open at " + std::to_string(o.baud) + " baud");

  // The one endpoint of the process, as in run: each byte parsed once, the
  // FC's HEARTBEAT read by the same handler pass that feeds the link.
  Endpoint endpoint(1, static_cast<uint8_t>(mav::MavComponent::kOnboardComputer), o.signing);
  LinkConfig link_cfg;  // as `run`: the stock ArduPilot hold decides PLND_LAG
  link_cfg.hold_mode = o.latency_hold_ms > 0 ? HoldMode::kAuto : HoldMode::kOff;
  link_cfg.hold.total_latency_us = static_cast<int64_t>(o.latency_hold_ms * 1000);
  LinkCore link(link_cfg);
  PlndCheckConfig plnd_cfg = plnd_check_config(o.lever_arm_body_m, link_cfg, o.baud);
  plnd_cfg.start_after_us = 1'000'000;  // AUTOPILOT_VERSION has answered by then
  PlndCheck plnd(plnd_cfg);
  std::optional<mav::Frame> fc_heartbeat;
  FcSigning fc_signing;
  long attitudes_at_first_hb = 0;
  int64_t first_hb_us = 0;
  const int64_t start_us = monotonic_us();
  const int64_t end_us = start_us + static_cast<int64_t>(o.listen_s * 1e6);
  std::string io_error;
  // ATTITUDE is counted for at least 1.5 s after the first heartbeat (the
  // window is stretched by up to 3 s for a flight controller that boots late).
  int64_t stop_us = end_us;
  for (int64_t now = start_us; now < stop_us; now = monotonic_us()) {
    auto in = port->read_some(20);
    if (!in) {
      io_error = in.error();
      break;
    }
    now = monotonic_us();
    if (!in->empty()) {
      endpoint.on_bytes(in->data(), in->size(), [&](const mav::Frame& f) {
        if (link.on_frame(f, now, endpoint).from_fc) plnd.on_frame(f);
        if (f.component_id != static_cast<uint8_t>(mav::MavComponent::kOnboardComputer)) {
          ++fc_signing.frames;
          fc_signing.is_signed += f.is_signed;
          fc_signing.authenticated += f.authenticated;
        }
        if (f.msgid == mav::Heartbeat::kId && !fc_heartbeat &&
            f.component_id != static_cast<uint8_t>(mav::MavComponent::kOnboardComputer)) {
          fc_heartbeat = f;
          first_hb_us = now;
          attitudes_at_first_hb = link.counters().attitudes_in;
          stop_us = std::max(end_us, std::min(now + 1'500'000, end_us + 3'000'000));
        }
      });
    }
    link.poll(now, endpoint);
    plnd.poll(now, link, endpoint);
    // A stock ArduPilot's PLND_* answers take a few round trips: wait for
    // them (3 s at most past the window).
    if (now + 20'000 >= stop_us && !plnd.done() &&
        link.streams().profile() == AutopilotProfile::kArduPilot && stop_us < end_us + 3'000'000)
      stop_us = std::min(now + 500'000, end_us + 3'000'000);
    const auto out = endpoint.take_output();
    if (!out.empty()) {
      if (auto w = port->write(out); !w) {
        io_error = w.error();
        break;
      }
    }
  }
  const int64_t now = monotonic_us();
  const SigningHealth sh = endpoint.signing_health();
  if (!fc_heartbeat) {
    const std::string refused = sh.refused() > 0 ? "; " + std::to_string(sh.refused()) +
                                                       " frames refused by signing (see fc signing)"
                                                 : "";
    report.fail(
        "fc heartbeat",
        "no HEARTBEAT from a flight controller in " + fixed(o.listen_s, 1) + " s on " + o.serial +
            (io_error.empty() ? " (wiring, baud, SERIALn_PROTOCOL=2?)" : " (" + io_error + ")") +
            refused);
    check_signing(o, fc_signing, sh, report);
    for (const char* n : {"timesync", "attitude rate", "plnd params"})
      report.skip(n, "needs the flight controller's heartbeat");
    return;
  }
  const mav::Heartbeat hb = mav::Heartbeat::unpack(fc_heartbeat->payload);
  const std::string who = "system " + std::to_string(fc_heartbeat->system_id) + " component " +
                          std::to_string(fc_heartbeat->component_id) + ", " +
                          autopilot_name(hb.autopilot) + ", MAV_TYPE " + std::to_string(hb.type);
  if (fc_heartbeat->system_id != o.system_id) {
    report.fail("fc heartbeat", who + "; expected system " + std::to_string(o.system_id) +
                                    " (fc.system_id / --system-id, SYSID_THISMAV)");
  } else {
    report.pass("fc heartbeat", who);
  }
  check_signing(o, fc_signing, sh, report);
  const ClockEstimate clock = link.timesync().estimate(now);
  const auto& tc = link.timesync().counters();
  if (clock.source != ClockSource::kTimesync) {
    report.fail("timesync", std::string("no TIMESYNC estimate (clock ") + to_string(clock.source) +
                                "; " + std::to_string(tc.requests) + " requests, " +
                                std::to_string(tc.replies) + " replies, " +
                                std::to_string(tc.rejected_rtt) + " rejected for rtt)");
  } else {
    report.pass("timesync", "offset " + fixed(clock.offset_us * 1e-6, 6) + " s, rtt " +
                                fixed(clock.rtt_us * 1e-3, 1) + " ms (" +
                                std::to_string(tc.replies) + " replies)");
  }
  const double span_s = (now - first_hb_us) * 1e-6;
  const double att_hz =
      span_s > 0.5 ? (link.counters().attitudes_in - attitudes_at_first_hb) / span_s : 0.0;
  if (att_hz < o.min_attitude_hz) {
    report.fail("attitude rate", fixed(att_hz, 1) + " Hz ATTITUDE, needs >= " +
                                     fixed(o.min_attitude_hz, 1) + " Hz (SRn_EXTRA1)");
  } else {
    report.pass("attitude rate", fixed(att_hz, 1) + " Hz ATTITUDE");
  }
  check_plnd_params(link, plnd, report);
}

}  // namespace perch::companion::doctor
