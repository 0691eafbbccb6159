// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/realtime_run.hpp"

#include <cmath>
#include <fstream>
#include <optional>

#include "perch/companion/frame_channel.hpp"
#include "perch/companion/frame_source.hpp"
#include "perch/companion/mount.hpp"
#include "perch/fc/hosted_precland.hpp"
#include "perch/fc/mavlink_endpoint.hpp"
#include "perch/fw/params.hpp"
#include "perch/hil/child_process.hpp"
#include "perch/hil/clock.hpp"
#include "perch/hil/closed_loop.hpp"
#include "perch/hil/frame_streamer.hpp"
#include "perch/hil/landing_sequence.hpp"
#include "perch/hil/pty.hpp"
#include "perch/hil/scenario_params.hpp"
#include "perch/hil/scenario_setup.hpp"
#include "perch/hil/stock_ardupilot_setup.hpp"
#include "perch/render/renderer.hpp"

namespace perch::hil {
namespace {

using companion::make_error;
constexpr uint64_t kTickUs = 2500;  // 400 Hz
constexpr uint64_t kCameraStream = 201, kToCompanionStream = 202, kToFcStream = 203;

int64_t mono_us() {
  return companion::monotonic_us();
}

double wrap_deg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

// The companion must know the camera where the renderer puts it: the
// airframe's lever arm, the default (downward) rotation.
companion::CameraMount write_mount(const std::string& path, const Eigen::Vector3d& lever_m,
                                   double landed_height_m) {
  companion::CameraMount m = companion::default_mount();
  m.lever_arm_body_m = lever_m;
  m.landed_height_m = landed_height_m;
  std::ofstream(path) << companion::format_mount(
      m, "written by perch-hil-land: the simulated airframe's camera");
  return m;
}

}  // namespace

companion::Expected<RealtimeResult> run_realtime(const Scenario& s, const RealtimeOptions& opt) {
  using R = RealtimeResult;
  R r;
  const uint64_t seed = run_seed(s, opt.run);
  const sim::SimConfig cfg = sim_config(s, opt.run);
  ClosedLoop loop(cfg, fc_params(s));
  fc::FlightController& fc = loop.fc();
  sim::Simulation& sim = loop.sim();

  fc::ParamStore params;
  params.add(fc.param_source());
  // perch's firmware library, or stock ArduCopter's precision landing
  // (hosted_precland.hpp: the lockstep `--fc ardupilot`'s, the same code).
  fc::HostedPrecLand precland(opt.fc, cfg.airframe.camera_pos_body_m,
                              sim::footprint_depth_m(cfg.airframe.contact));
  params.add(precland.param_source());
  if (precland.ardupilot())
    if (const auto refused = apply_stock_ardupilot_params(params, cfg.airframe.camera_pos_body_m);
        !refused.empty())
      return make_error("stock ArduCopter setup: " + refused.front());
  if (const auto errors = apply_scenario_params(s, params, opt.fc); !errors.empty())
    return make_error(errors.front().to_string());
  for (const auto& [name, value] : opt.params) {
    // A former name of the firmware library's (PLND_YAW_ALIGN is ArduCopter's own).
    if (const char* now = fw::renamed_param(name.c_str()); now && !precland.ardupilot())
      return make_error("parameter " + name + ": renamed to " + now);
    const fc::ParamSetResult pr = params.set(name, value);
    if (pr != fc::ParamSetResult::ok)
      return make_error("parameter " + name + " = " + std::to_string(value) + ": " +
                        std::string(fc::to_string(pr)));
  }
  fc::EndpointConfig ecfg;
  ecfg.mav_type = cfg.airframe.rotors.size() == 8 ? 14 : 2;
  ecfg.battery_cells = cfg.airframe.battery.cells;
  // Stock ArduCopter: no "perchhil" in AUTOPILOT_VERSION (the companion
  // takes it for an ArduPilot that fuses on arrival) and, as on its
  // companion port, no telemetry until the companion asks.
  ecfg.perch_version = !precland.ardupilot();
  if (opt.fc_streams_off || precland.ardupilot()) ecfg.stock_companion_port();
  if (opt.fc_signing_key) {
    fc::EndpointConfig::Signing sig;
    sig.key = *opt.fc_signing_key;
    sig.start_timestamp = opt.fc_signing_timestamp;
    ecfg.signing = sig;
  }
  fc::MavlinkEndpoint endpoint(fc, params, ecfg);

  // Camera: calibration, pad, the airframe's mount, the scene.
  const std::string calib_path =
      opt.calib_path.empty() ? companion::default_calibration_path() : opt.calib_path;
  const std::string pad_path = !opt.pad_path.empty()   ? opt.pad_path
                               : !s.pad.layout.empty() ? s.pad.layout
                                                       : companion::default_pad_path();
  auto calib = companion::load_calibration(calib_path);
  if (!calib) return make_error(calib.error());
  auto pad_layout = companion::load_pad(pad_path);
  if (!pad_layout) return make_error(pad_layout.error());
  const Eigen::Vector3d start = start_ned_m(s, opt.run);
  const double surface_under_start = cfg.terrain.surface_down_m(start.x(), start.y());
  const double cg_height_m = surface_under_start - cfg.initial.pos_ned_m.z();
  const std::string mount_path = opt.work_dir + "/mount.yaml";
  const companion::CameraMount mount = write_mount(
      mount_path, cfg.airframe.camera_pos_body_m, cg_height_m - cfg.airframe.camera_pos_body_m.z());
  const Eigen::Vector3d pad(s.pad.pos_ned_m[0], s.pad.pos_ned_m[1], s.pad.pos_ned_m[2]);
  render::Scene scene;
  Eigen::Isometry3d world_from_pad = Eigen::Isometry3d::Identity();
  world_from_pad.translate(pad);
  world_from_pad.rotate(Eigen::AngleAxisd(s.pad.yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()));
  scene.pads.push_back({*pad_layout, world_from_pad, 0.02});
  // Ground plane under the pad (a structure's sides are not rendered).
  scene.ground.ground_z_m = s.pad.structure ? 0.0 : cfg.terrain.surface_down_m(pad.x(), pad.y());
  scene.ground.seed = seed;
  render::Imaging imaging;
  imaging.exposure = s.camera.lighting;
  render::RendererOptions ropt;
  ropt.supersample = opt.supersample;
  const render::Renderer renderer(*calib, ropt);

  // The two channels, then the companion.
  auto pty = Pty::open(921600);
  if (!pty) return make_error(pty.error());
  const std::string sock = opt.work_dir + "/camera.sock";
  auto server = companion::FrameChannelServer::listen(sock);
  if (!server) return make_error(server.error());
  r.companion_log = opt.work_dir + "/companion.log";
  std::vector<std::string> companion_argv = {
      opt.companion_path, "run",      "--serial", pty->slave_path(), "--camera", "unix:" + sock,
      "--calib",          calib_path, "--pad",    pad_path,          "--mount",  mount_path};
  if (!opt.companion_signing_key_path.empty())
    companion_argv.insert(companion_argv.end(), {"--signing-key", opt.companion_signing_key_path});
  if (!opt.companion_accept_unsigned.empty())
    companion_argv.insert(companion_argv.end(),
                          {"--accept-unsigned", opt.companion_accept_unsigned});
  auto child = ChildProcess::spawn(companion_argv, r.companion_log);
  if (!child) return make_error(child.error());
  if (auto a = server->accept(10000); !a)
    return make_error("companion did not connect to " + sock + " (" + a.error() + "); see " +
                      r.companion_log);
  FrameStreamer camera(renderer, scene, imaging, server.value());

  ByteFaultConfig faults = opt.faults;
  if (opt.faults_from_scenario) {
    faults.corrupt_rate = s.link.byte_corrupt_rate;
    faults.drop_rate = s.link.byte_drop_rate;
  }
  ByteFaultLink to_companion(faults, seed, kToCompanionStream);
  ByteFaultLink to_fc(faults, seed, kToFcStream);
  sim::Rng cam_rng(seed, kCameraStream);
  std::vector<uint8_t> rx, tx;
  uint8_t buf[4096];

  LandingSequenceConfig lcfg;
  lcfg.takeoff_alt_m = surface_under_start - start.z();
  lcfg.start_yaw_rad = s.start.yaw_deg * M_PI / 180;
  lcfg.hold_s = opt.hold_s;
  lcfg.pad_ned_m = pad;
  LandingSequence seq(lcfg);
  using Phase = LandingSequence::Phase;
  bool silent_companion = false;
  uint64_t frame_index = 0;
  const uint64_t frame_period_us = static_cast<uint64_t>(1e6 / s.camera.rate_hz);
  uint64_t next_frame_us = frame_period_us, blackout_end_us = 0;
  const uint64_t end_us = static_cast<uint64_t>(s.timeout_s * 1e6);
  const double cpu0 = cpu_self_s();
  const int64_t epoch = mono_us();  // sim time 0

  auto tick = [&](bool settling) {
    const uint64_t now = sim.time_us();
    const int64_t late_us = mono_us() - (epoch + static_cast<int64_t>(now));
    if (late_us < 0) {
      sleep_until_mono_us(epoch + static_cast<int64_t>(now));
    } else if (late_us > 1000) {
      ++r.overruns;
      r.max_overrun_ms = std::max(r.max_overrun_ms, late_us * 1e-3);
    }
    // Companion -> flight controller.
    for (size_t n; (n = pty->read(buf, sizeof buf)) > 0;)
      to_fc.push(buf, n, now);
    rx.clear();
    to_fc.pop_due(now, rx);
    if (!rx.empty()) endpoint.receive(rx.data(), rx.size(), now);

    const fc::FcInput in = to_fc_input(sim.sensors(), std::nullopt);
    const std::vector<double> u = fc.update(in);
    const auto targets = endpoint.take_landing_targets();
    const fc::PrecLandTick& pl = precland.step(fc, targets);
    const sim::BatteryState& b = sim.sensors().battery;
    endpoint.tick(now, {b.voltage_v, b.current_a, b.consumed_mah, b.remaining});
    const std::vector<uint8_t> out = endpoint.take_output();
    to_companion.push(out.data(), out.size(), now);
    to_companion.pop_due(now, tx);
    pty.value().write_backlog(tx);
    r.landing_targets_in += targets.size();
    r.fused += pl.fused;
    r.rejected += pl.rejected;

    const double t = now * 1e-6;
    const auto& tb = sim.truth().body;
    const Eigen::Vector2d truth_rel = pad.head<2>() - tb.pos_ned_m.head<2>();
    const PadEstimate est{pl.est_valid, pl.est_pos_rel_ne_m};
    if (!settling) {
      if (seq.phase() == Phase::idle) {
        // The companion must be up (heartbeating) before the flight starts.
        if (endpoint.last_heartbeat_us() != 0 && t >= 1.0)
          seq.start(fc);
        else if (t > opt.companion_wait_s)
          silent_companion = true;
      }
      seq.update(t, fc, in, est, tb.pos_ned_m, sim.truth().touchdown_time_us);
      if (seq.phase() == Phase::land && opt.kill_companion_after_land_s >= 0 &&
          !r.companion_killed && seq.time_in_land_s(t) >= opt.kill_companion_after_land_s) {
        child->kill_now();
        r.companion_killed = true;
      }
      if (opt.status && r.ticks % 40 == 0)
        opt.status({t, LandingSequence::to_string(seq.phase()),
                    fc::to_string(fc.status().mode).data(), pad.z() - tb.pos_ned_m.z(),
                    truth_rel.norm(), pl.est_valid,
                    pl.est_valid ? (est.pos_rel_ne_m - truth_rel).norm() : 0.0, pl.state.data(),
                    r.fused, std::max<int64_t>(late_us, 0) * 1e-3});
    }
    sim.step(u);
    ++r.ticks;

    // Camera: capture at the frame instant (the new truth), deliver later.
    const uint64_t t_cap = sim.time_us();
    if (t_cap >= next_frame_us) {
      next_frame_us += frame_period_us;
      const double dt_s = frame_period_us * 1e-6;
      if (s.camera.blackout_rate_hz > 0 && t_cap >= blackout_end_us &&
          cam_rng.uniform() < s.camera.blackout_rate_hz * dt_s)
        blackout_end_us = t_cap + static_cast<uint64_t>(s.camera.blackout_s * 1e6);
      const bool dropped = t_cap < blackout_end_us || cam_rng.uniform() < s.camera.drop_rate;
      const double latency_ms =
          std::max(5.0, cam_rng.normal(s.camera.latency_mean_ms, s.camera.latency_std_ms));
      if (dropped) {
        ++r.frames_dropped;
      } else {
        Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
        world_from_body.translate(sim.truth().body.pos_ned_m);
        world_from_body.rotate(sim.truth().body.q_ned_body);
        FrameJob job;
        job.index = frame_index++;
        job.capture_mono_us = epoch + static_cast<int64_t>(t_cap);
        job.deliver_mono_us = job.capture_mono_us + static_cast<int64_t>(latency_ms * 1e3);
        job.world_from_camera = render::camera_pose(world_from_body, mount);
        camera.post(job);
      }
    }
  };

  while (sim.time_us() < end_us && !seq.done() && !silent_companion)
    tick(false);
  if (seq.done() && !fc.status().armed)
    for (int i = 0; i < 400; ++i)
      tick(true);  // settle on the feet

  camera.stop();
  server->disconnect();
  r.wall_time_s = (mono_us() - epoch) * 1e-6;
  r.cpu_s = cpu_self_s() - cpu0;
  child->stop(3.0);
  r.companion_exit = child->exit_status();
  r.companion_cpu_s = child->cpu_s();

  const mav::ParserStats fps = endpoint.parser_stats();
  r.parser_crc_errors = fps.crc_errors;
  r.parser_bytes = fps.bytes_in;
  r.fc_signed_frames = fps.signed_frames;
  r.fc_bad_signatures = fps.bad_signatures;
  r.fc_unsigned_refused = fps.unsigned_refused;
  r.fc_replayed = fps.replayed_timestamps;
  r.fc_old_timestamps = fps.old_timestamps;
  if (silent_companion) {
    r.failure = "no HEARTBEAT from the companion accepted on " + pty->slave_path() + " within " +
                std::to_string(static_cast<int>(opt.companion_wait_s)) + " s";
    if (fps.signing_refused() > 0) {
      r.failure +=
          "; the FC refused " + std::to_string(fps.signing_refused()) + " frames by signing (" +
          std::to_string(fps.bad_signatures) + " bad signature: another key?, " +
          std::to_string(fps.unsigned_refused) + " unsigned: the companion has no key?, " +
          std::to_string(fps.replayed_timestamps + fps.old_timestamps) + " replayed or old)";
    }
    r.failure += "; see " + r.companion_log;
    r.to_companion = to_companion.stats();
    r.to_fc = to_fc.stats();
    return r;
  }
  const auto& tb = sim.truth().body;
  r.sim_time_s = sim.time_us() * 1e-6;
  r.time_to_land_s = seq.time_to_land_s();
  r.precision = seq.precision_at_touchdown();
  r.landed =
      !fc.status().armed && seq.done() && r.time_to_land_s > 0 && sim.truth().feet_in_contact >= 3;
  const Eigen::Vector2d err = tb.pos_ned_m.head<2>() - pad.head<2>();
  r.landing_error_n_m = err.x();
  r.landing_error_e_m = err.y();
  r.landing_error_m = err.norm();
  r.within_tolerance = r.landed && r.landing_error_m <= opt.tolerance_m;
  r.yaw_error_deg = wrap_deg(yaw_of(tb.q_ned_body) * 180 / M_PI - s.pad.yaw_deg);
  r.est_rmse_m = seq.est_rmse_m();
  r.final_target_state = precland.final_state();
  r.fc = precland.ardupilot() ? "ardupilot" : "perch";
  r.fc_param_reads = endpoint.stats().param_reads_in;
  if (precland.ardupilot()) {
    const fc::AcPrecLandCounters& n = precland.ac().counters();
    r.ac_acquisitions = n.acquisitions;
    r.ac_init_failures = n.init_failures;
    r.ac_losses = n.losses;
    r.ac_blind_lands = n.blind_lands;
  }
  const FrameStreamStats cs = camera.stats();
  r.frames_sent = cs.sent;
  r.frames_skipped_busy = cs.skipped_busy;
  r.frames_late = cs.late;
  r.render_ms_mean = cs.sent + cs.send_errors ? cs.render_ms_sum / (cs.sent + cs.send_errors) : 0;
  r.to_companion = to_companion.stats();
  r.to_fc = to_fc.stats();
  return r;
}

}  // namespace perch::hil
