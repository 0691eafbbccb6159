// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/landing_run.hpp"

#include <cstdio>
#include <cstdlib>

#include <algorithm>
#include <cmath>
#include <deque>

#include "perch/companion/landing_target.hpp"
#include "perch/companion/latency_hold.hpp"
#include "perch/fc/ac_precland.hpp"
#include "perch/fc/mavlink_endpoint.hpp"
#include "perch/fc/precland_host.hpp"
#include "perch/fw/params.hpp"
#include "perch/hil/closed_loop.hpp"
#include "perch/hil/landing_sequence.hpp"
#include "perch/hil/scenario_params.hpp"
#include "perch/hil/scenario_setup.hpp"
#include "perch/hil/synthetic_camera.hpp"
#include "perch/mavlink/messages.hpp"

namespace perch::hil {
namespace {

constexpr uint64_t kLinkStream = 102;

double wrap_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace

std::string_view to_string(FcKind k) {
  return k == FcKind::ardupilot ? "ardupilot" : "perch";
}

std::optional<FcKind> fc_kind_from_string(std::string_view s) {
  if (s == "perch") return FcKind::perch;
  if (s == "ardupilot") return FcKind::ardupilot;
  return std::nullopt;
}

bool parse_fc_param(const std::string& text, RunOptions* opt, std::string* why) {
  const auto eq = text.find('=');
  char* end = nullptr;
  const double v = eq == std::string::npos ? 0.0 : std::strtod(text.c_str() + eq + 1, &end);
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size() || !end || *end != '\0' ||
      !std::isfinite(v)) {
    *why = "--fc-param needs NAME=VALUE with a finite number, got '" + text + "'";
    return false;
  }
  opt->fc_params.emplace_back(text.substr(0, eq), v);
  return true;
}

bool parse_latency_hold_ms(const std::string& text, RunOptions* opt, std::string* why) {
  char* end = nullptr;
  const double ms = std::strtod(text.c_str(), &end);
  // PLND_LAG's range is 0.02..0.25 s.
  if (text.empty() || !end || *end != '\0' || !(ms >= 0 && ms <= 250)) {
    *why = "--latency-hold-ms needs a number of milliseconds in 0..250, got '" + text + "'";
    return false;
  }
  opt->latency_hold_us = static_cast<int64_t>(std::llround(ms * 1000));
  return true;
}

const char* landing_csv_header() {
  return "time_s,phase,mode,armed,truth_n_m,truth_e_m,truth_d_m,truth_yaw_deg,nav_n_m,nav_e_m,"
         "nav_d_m,pad_rel_truth_n_m,pad_rel_truth_e_m,est_valid,est_rel_n_m,est_rel_e_m,"
         "target_state,sp_vel_n_mps,sp_vel_e_mps,sp_vel_d_mps,obs_arrived,obs_fused,"
         "last_reject,wind_n_mps,wind_e_mps,throttle,touchdown_suspected,feet_in_contact,"
         "truth_vel_n_mps,truth_vel_e_mps";
}

RunResult run_landing(const Scenario& s, uint32_t run, const RunOptions& opt) {
  RunResult r;
  r.run = run;
  r.seed = run_seed(s, run);
  const sim::SimConfig cfg = sim_config(s, run);
  ClosedLoop loop(cfg, fc_params(s));
  fc::FlightController& fc = loop.fc();
  sim::Simulation& sim = loop.sim();

  fc::ParamStore params;
  params.add(fc.param_source());
  fc::HostedPrecLand precland(opt.fc, cfg.airframe.camera_pos_body_m,
                              sim::footprint_depth_m(cfg.airframe.contact));
  // A landing run lands on its pad: a pad not yet seen at LAND is searched
  // for (firmware acquisition), not landed beside blind.
  precland.perch().set_land_target(fw::LandTarget::kRequired);
  // Stock ArduCopter as its user sets it up (hosted_precland.hpp) unless the
  // scenario's params say otherwise.
  const bool ardupilot = precland.ardupilot();
  params.add(precland.param_source());
  apply_scenario_params(s, params, opt.fc);  // checked when the scenario was loaded
  // The companion's hold makes capture-to-arrival L: PLND_LAG = L (no transit
  // here), as `perch-companion ardupilot-params` tells the user.
  if (ardupilot && opt.latency_hold_us > 0)
    params.set("PLND_LAG", static_cast<double>(opt.latency_hold_us) * 1e-6);
  for (const auto& [name, value] : opt.fc_params) {
    const fc::ParamSetResult set = params.set(name, value);
    if (set != fc::ParamSetResult::ok) {
      r.final_target_state = "BAD_FC_PARAM: " + name + ": " + std::string(fc::to_string(set));
      if (const char* now = fw::renamed_param(name.c_str()); now && !ardupilot)
        r.final_target_state += " (renamed to " + std::string(now) + ")";
      std::fprintf(stderr, "%s run %u: %s\n", s.name.c_str(), run, r.final_target_state.c_str());
      return r;
    }
  }
  fc::EndpointConfig ecfg;
  ecfg.mav_type = cfg.airframe.rotors.size() == 8 ? 14 : 2;
  ecfg.battery_cells = cfg.airframe.battery.cells;
  ecfg.perch_version = !ardupilot;
  fc::MavlinkEndpoint endpoint(fc, params, ecfg);

  std::unique_ptr<VisionSource> camera;
  if (opt.vision) {
    camera = opt.vision(s, cfg, r.seed);
  } else {
    auto cam_cfg = synthetic_camera_config(s, cfg.airframe.camera_pos_body_m);
    if (cam_cfg) camera = std::make_unique<SyntheticCamera>(*cam_cfg, r.seed);
  }
  if (!camera) {
    // The camera could not be set up (e.g. the scenario's pad.layout or the
    // calibration does not load): a failed run that says why, not a crash.
    r.final_target_state =
        "NO_CAMERA: the vision source could not be set up (pad.layout '" + s.pad.layout + "')";
    std::fprintf(stderr, "%s run %u: %s\n", s.name.c_str(), run, r.final_target_state.c_str());
    return r;
  }
  mav::Encoder companion(1, 191);  // MAV_COMP_ID_ONBOARD_COMPUTER
  sim::Rng link_rng(r.seed, kLinkStream);
  struct Pending {
    uint64_t arrival_us;
    std::vector<uint8_t> bytes;
  };
  std::deque<Pending> link;
  companion::LatencyHold hold({opt.latency_hold_us});
  // One LANDING_TARGET on the link, with the scenario's byte faults.
  auto transmit = [&](const mav::LandingTarget& msg, uint64_t arrival_us) {
    uint8_t buf[mav::kMaxFrameLength];
    const size_t n = companion.encode(msg, buf, sizeof buf);
    Pending p{arrival_us, {}};
    for (size_t i = 0; i < n; ++i) {
      if (link_rng.uniform() < s.link.byte_drop_rate) continue;
      uint8_t byte = buf[i];
      if (link_rng.uniform() < s.link.byte_corrupt_rate)
        byte ^= static_cast<uint8_t>(1u << (link_rng.next_u64() % 8));
      p.bytes.push_back(byte);
    }
    link.push_back(std::move(p));
  };

  const Eigen::Vector3d pad(s.pad.pos_ned_m[0], s.pad.pos_ned_m[1], s.pad.pos_ned_m[2]);
  const Eigen::Vector3d start = start_ned_m(s, run);
  const double surface_under_start = cfg.terrain.surface_down_m(start.x(), start.y());
  const double takeoff_alt = surface_under_start - start.z();

  LandingSequenceConfig lcfg;
  lcfg.takeoff_alt_m = takeoff_alt;
  lcfg.start_yaw_rad = s.start.yaw_deg * M_PI / 180;
  lcfg.hold_s = opt.hold_s;
  lcfg.hold_over_pad = opt.hold_over_pad;
  lcfg.pad_ned_m = pad;
  LandingSequence seq(lcfg);
  seq.start(fc);
  using Phase = LandingSequence::Phase;
  uint64_t arrived_total = 0;
  const uint64_t end_us = static_cast<uint64_t>(s.timeout_s * 1e6);

  while (sim.time_us() < end_us && !seq.done()) {
    const uint64_t now = sim.time_us();
    const double t = now * 1e-6;
    // Link: LANDING_TARGET frames that have arrived, through the parser.
    while (!link.empty() && link.front().arrival_us <= now) {
      endpoint.receive(link.front().bytes.data(), link.front().bytes.size(), now);
      link.pop_front();
    }
    const fc::FcInput in = to_fc_input(sim.sensors(), std::nullopt);
    const std::vector<double> u = fc.update(in);
    const auto targets = endpoint.take_landing_targets();
    const fc::PrecLandTick& view = precland.step(fc, targets);
    const PadEstimate estimate{view.est_valid, view.est_pos_rel_ne_m};
    const sim::BatteryState& b = sim.sensors().battery;
    endpoint.tick(now, {b.voltage_v, b.current_a, b.consumed_mah, b.remaining});
    endpoint.take_output();  // telemetry to the companion (not consumed by the synthetic source)
    r.observations += targets.size();
    r.fused += view.fused;
    r.rejected += view.rejected;

    seq.update(t, fc, in, estimate, sim.truth().body.pos_ned_m, sim.truth().touchdown_time_us);
    const Phase phase = seq.phase();
    if (!ardupilot) {
      const fw::Setpoints& sp = precland.perch().output().setpoints;
      r.max_retries = std::max<uint32_t>(r.max_retries, sp.retries);
      r.states_seen |= 1u << static_cast<unsigned>(sp.state);
    }

    if (opt.csv && r.ticks % static_cast<uint64_t>(opt.csv_every) == 0) {
      const auto& tb = sim.truth().body;
      const Eigen::Vector2d rel = pad.head<2>() - tb.pos_ned_m.head<2>();
      *opt.csv << t << ',' << static_cast<int>(phase) - 1 << ','
               << static_cast<int>(fc.status().mode) << ',' << fc.status().armed << ','
               << tb.pos_ned_m.x() << ',' << tb.pos_ned_m.y() << ',' << tb.pos_ned_m.z() << ','
               << yaw_of(tb.q_ned_body) * 180 / M_PI << ',' << in.pos_ned_m.x() << ','
               << in.pos_ned_m.y() << ',' << in.pos_ned_m.z() << ',' << rel.x() << ',' << rel.y()
               << ',' << view.est_valid << ',' << static_cast<float>(view.est_pos_rel_ne_m.x())
               << ',' << static_cast<float>(view.est_pos_rel_ne_m.y()) << ',' << view.state << ','
               << static_cast<float>(view.sp_vel_ned_mps.x()) << ','
               << static_cast<float>(view.sp_vel_ned_mps.y()) << ','
               << static_cast<float>(view.sp_vel_ned_mps.z()) << ',' << arrived_total << ','
               << r.fused << ',' << view.last_reject << ',' << sim.truth().wind_ned_mps.x() << ','
               << sim.truth().wind_ned_mps.y() << ',' << fc.status().throttle << ','
               << fc.status().touchdown_suspected << ',' << sim.truth().feet_in_contact << ','
               << tb.vel_ned_mps.x() << ',' << tb.vel_ned_mps.y() << '\n';
    }

    if (opt.status && r.ticks % static_cast<uint64_t>(opt.status_every) == 0) {
      const auto& tb = sim.truth().body;
      opt.status({t, LandingSequence::to_string(phase), fc::to_string(fc.status().mode).data(),
                  pad.z() - tb.pos_ned_m.z(), (tb.pos_ned_m.head<2>() - pad.head<2>()).norm(),
                  view.state.data(), r.observations});
    }
    sim.step(u);
    ++r.ticks;

    // The vision source sees the new truth; its results go on the link.
    // A dead companion sends nothing; a blacked-out camera captures nothing
    // (frames already captured still arrive). Neither renders a frame.
    const double in_land_s = seq.time_in_land_s(t);
    const bool vision_alive = opt.vision_stops_after_land_s < 0 || phase != Phase::land ||
                              in_land_s < opt.vision_stops_after_land_s;
    const double blackout_at = s.camera.blackout_after_land_s;
    const bool blacked_out = blackout_at >= 0 && phase == Phase::land && in_land_s >= blackout_at &&
                             in_land_s < blackout_at + s.camera.blackout_s;
    if (vision_alive && !blacked_out)
      camera->update(sim.time_us(), sim.truth().body, fc.last_input().q_ned_body);
    else if (blacked_out)
      ++r.blackout_ticks;
    for (const CameraObservation& o : camera->take_arrived(UINT64_MAX)) {
      if (!vision_alive) continue;
      ++arrived_total;
      // The companion's own builder (what flies), stamped as the companion
      // stamps it.
      const auto msg =
          companion::build_landing_target(o.measurement, static_cast<int64_t>(o.stamp_us));
      if (!msg) continue;
      if (!hold.enabled()) {
        transmit(*msg, o.arrival_us);
        continue;
      }
      // Ready when it would have arrived; the hold releases it at capture + L
      // (or at once when later than that), on the FC's next tick.
      if (hold.submit(*msg, static_cast<int64_t>(o.stamp_us), static_cast<int64_t>(o.arrival_us)) ==
          companion::HoldVerdict::kLate)
        ++r.hold_late;
    }
    for (const mav::LandingTarget& m : hold.take_due(static_cast<int64_t>(sim.time_us())))
      transmit(m, sim.time_us());
  }

  // Let the vehicle settle on its feet (motors stopped) before measuring where
  // the sensor ended up.
  if (seq.done()) {
    for (int i = 0; i < 400; ++i) {
      sim.step(fc.update(to_fc_input(sim.sensors(), std::nullopt)));
      ++r.ticks;
    }
  }
  const auto& tb = sim.truth().body;
  r.sim_time_s = sim.time_us() * 1e-6;
  // Landed: disarmed at rest on its feet, upright (a frame on its back can
  // touch with three feet too; the crash check disarms it).
  const bool upright = tb.q_ned_body.toRotationMatrix()(2, 2) > std::cos(30.0 * M_PI / 180.0);
  r.landed = !fc.status().armed && seq.done() && sim.truth().feet_in_contact >= 3 && upright;
  r.time_to_land_s = seq.time_to_land_s();
  r.precision = seq.precision_at_touchdown();
  r.hold_offset_m = seq.hold_offset_at_land_m();
  const Eigen::Vector2d err = tb.pos_ned_m.head<2>() - pad.head<2>();
  r.landing_error_n_m = err.x();
  r.landing_error_e_m = err.y();
  r.landing_error_m = err.norm();
  r.yaw_error_deg = wrap_deg(yaw_of(tb.q_ned_body) * 180 / M_PI - s.pad.yaw_deg);
  r.est_rmse_m = seq.est_rmse_m();
  r.final_target_state = precland.final_state();
  r.parser_crc_errors = endpoint.parser_stats().crc_errors;
  r.camera = camera->counters();
  return r;
}

}  // namespace perch::hil
