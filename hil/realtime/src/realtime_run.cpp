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

// The flight controller's parameters: stock ArduCopter's setup (`--fc
// ardupilot`), the scenario's `params:`, then the options'.
companion::Status set_fc_params(const Scenario& s, const RealtimeOptions& opt,
                                const sim::SimConfig& cfg, const fc::HostedPrecLand& precland,
                                fc::ParamStore& params) {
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
  return companion::ok_status();
}

fc::EndpointConfig endpoint_config(const RealtimeOptions& opt, const sim::SimConfig& cfg,
                                   bool ardupilot) {
  fc::EndpointConfig ecfg;
  ecfg.mav_type = cfg.airframe.rotors.size() == 8 ? 14 : 2;
  ecfg.battery_cells = cfg.airframe.battery.cells;
  // Stock ArduCopter: no "perchhil" in AUTOPILOT_VERSION (the companion
  // takes it for an ArduPilot that fuses on arrival) and, as on its
  // companion port, no telemetry until the companion asks.
  ecfg.perch_version = !ardupilot;
  if (opt.fc_streams_off || ardupilot) ecfg.stock_companion_port();
  if (opt.fc_signing_key) {
    fc::EndpointConfig::Signing sig;
    sig.key = *opt.fc_signing_key;
    sig.start_timestamp = opt.fc_signing_timestamp;
    ecfg.signing = sig;
  }
  return ecfg;
}

// The camera: calibration, pad, the airframe's mount (written for the
// companion), the scene the renderer draws.
struct CameraSetup {
  std::string calib_path, pad_path, mount_path;
  companion::Calibration calib;
  companion::CameraMount mount;
  render::Scene scene;
  render::Imaging imaging;
};

companion::Expected<CameraSetup> camera_setup(const Scenario& s, const RealtimeOptions& opt,
                                              const sim::SimConfig& cfg, uint64_t seed,
                                              const Eigen::Vector3d& pad) {
  CameraSetup c;
  c.calib_path = opt.calib_path.empty() ? companion::default_calibration_path() : opt.calib_path;
  c.pad_path = !opt.pad_path.empty()   ? opt.pad_path
               : !s.pad.layout.empty() ? s.pad.layout
                                       : companion::default_pad_path();
  auto calib = companion::load_calibration(c.calib_path);
  if (!calib) return make_error(calib.error());
  c.calib = std::move(calib).value();
  auto pad_layout = companion::load_pad(c.pad_path);
  if (!pad_layout) return make_error(pad_layout.error());
  const Eigen::Vector3d start = start_ned_m(s, opt.run);
  const double surface_under_start = cfg.terrain.surface_down_m(start.x(), start.y());
  const double cg_height_m = surface_under_start - cfg.initial.pos_ned_m.z();
  c.mount_path = opt.work_dir + "/mount.yaml";
  c.mount = write_mount(c.mount_path, cfg.airframe.camera_pos_body_m,
                        cg_height_m - cfg.airframe.camera_pos_body_m.z());
  Eigen::Isometry3d world_from_pad = Eigen::Isometry3d::Identity();
  world_from_pad.translate(pad);
  world_from_pad.rotate(Eigen::AngleAxisd(s.pad.yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()));
  c.scene.pads.push_back({*pad_layout, world_from_pad, 0.02});
  // Ground plane under the pad (a structure's sides are not rendered).
  c.scene.ground.ground_z_m = s.pad.structure ? 0.0 : cfg.terrain.surface_down_m(pad.x(), pad.y());
  c.scene.ground.seed = seed;
  c.imaging = rendered_imaging(s);  // as the lockstep's rendered camera
  return c;
}

std::vector<std::string> companion_argv(const RealtimeOptions& opt, const std::string& serial,
                                        const std::string& sock, const CameraSetup& cam) {
  std::vector<std::string> argv = {
      opt.companion_path, "run", "--serial", serial, "--camera", "unix:" + sock, "--calib",
      cam.calib_path, "--pad", cam.pad_path, "--mount", cam.mount_path,
      // The simulated camera's tone curve, as its calibration would declare it.
      "--response-gamma", std::to_string(render::response_gamma_of(cam.imaging))};
  if (!opt.companion_signing_key_path.empty())
    argv.insert(argv.end(), {"--signing-key", opt.companion_signing_key_path});
  if (!opt.companion_accept_unsigned.empty())
    argv.insert(argv.end(), {"--accept-unsigned", opt.companion_accept_unsigned});
  return argv;
}

// The 400 Hz loop over what run_realtime set up: each tick relays the pty,
// steps the flight controller, the precision landing and the sequence,
// then the vehicle, and posts the frame captured at the new instant.
class RealtimeLoop {
 public:
  struct Parts {
    sim::Simulation& sim;
    fc::FlightController& fc;
    fc::HostedPrecLand& precland;
    fc::MavlinkEndpoint& endpoint;
    Pty& pty;
    ChildProcess& child;
    FrameStreamer& camera;
    const companion::CameraMount& mount;
  };
  RealtimeLoop(const Scenario& s, const RealtimeOptions& opt, const Parts& parts, uint64_t seed,
               const Eigen::Vector3d& pad, const LandingSequenceConfig& lcfg, RealtimeResult& r)
      : s_(s),
        opt_(opt),
        p_(parts),
        pad_(pad),
        r_(r),
        to_companion_(faults(s, opt), seed, kToCompanionStream),
        to_fc_(faults(s, opt), seed, kToFcStream),
        cam_rng_(seed, kCameraStream),
        seq_(lcfg),
        frame_period_us_(static_cast<uint64_t>(1e6 / s.camera.rate_hz)),
        next_frame_us_(frame_period_us_) {}

  // Until the landing sequence is done, the scenario's timeout or no
  // companion; then a second on the feet if it landed.
  void fly() {
    const uint64_t end_us = static_cast<uint64_t>(s_.timeout_s * 1e6);
    epoch_ = mono_us();  // sim time 0
    while (p_.sim.time_us() < end_us && !seq_.done() && !silent_companion_)
      tick(false);
    if (seq_.done() && !p_.fc.status().armed)
      for (int i = 0; i < 400; ++i)
        tick(true);  // settle on the feet
  }

  int64_t epoch() const { return epoch_; }
  bool silent_companion() const { return silent_companion_; }
  const LandingSequence& sequence() const { return seq_; }
  ByteFaultStats to_companion_stats() const { return to_companion_.stats(); }
  ByteFaultStats to_fc_stats() const { return to_fc_.stats(); }

 private:
  using Phase = LandingSequence::Phase;

  static ByteFaultConfig faults(const Scenario& s, const RealtimeOptions& opt) {
    ByteFaultConfig f = opt.faults;
    if (opt.faults_from_scenario) {
      f.corrupt_rate = s.link.byte_corrupt_rate;
      f.drop_rate = s.link.byte_drop_rate;
    }
    return f;
  }

  void tick(bool settling) {
    const uint64_t now = p_.sim.time_us();
    const int64_t late_us = keep_time(now);
    relay_to_fc(now);
    const fc::FcInput in = to_fc_input(p_.sim.sensors(), std::nullopt);
    const std::vector<double> u = control(now, in);
    if (!settling) fly_sequence(now, in, late_us);
    p_.sim.step(u);
    ++r_.ticks;
    capture(p_.sim.time_us());
  }

  // Sleeps until the tick's instant, or counts it late; how late it is.
  int64_t keep_time(uint64_t now) {
    const int64_t late_us = mono_us() - (epoch_ + static_cast<int64_t>(now));
    if (late_us < 0) {
      sleep_until_mono_us(epoch_ + static_cast<int64_t>(now));
    } else if (late_us > 1000) {
      ++r_.overruns;
      r_.max_overrun_ms = std::max(r_.max_overrun_ms, late_us * 1e-3);
    }
    return late_us;
  }

  // Companion -> flight controller.
  void relay_to_fc(uint64_t now) {
    for (size_t n; (n = p_.pty.read(buf_, sizeof buf_)) > 0;)
      to_fc_.push(buf_, n, now);
    rx_.clear();
    to_fc_.pop_due(now, rx_);
    if (!rx_.empty()) p_.endpoint.receive(rx_.data(), rx_.size(), now);
  }

  // The controller and the precision landing, flight controller ->
  // companion; the motor commands.
  std::vector<double> control(uint64_t now, const fc::FcInput& in) {
    const std::vector<double> u = p_.fc.update(in);
    const auto targets = p_.endpoint.take_landing_targets();
    pl_ = &p_.precland.step(p_.fc, targets);
    const sim::BatteryState& b = p_.sim.sensors().battery;
    p_.endpoint.tick(now, {b.voltage_v, b.current_a, b.consumed_mah, b.remaining});
    const std::vector<uint8_t> out = p_.endpoint.take_output();
    to_companion_.push(out.data(), out.size(), now);
    to_companion_.pop_due(now, tx_);
    p_.pty.write_backlog(tx_);
    r_.landing_targets_in += targets.size();
    r_.fused += pl_->fused;
    r_.rejected += pl_->rejected;
    return u;
  }

  // The landing sequence (it starts at the companion's first heartbeat),
  // the companion's kill, the status line.
  void fly_sequence(uint64_t now, const fc::FcInput& in, int64_t late_us) {
    const fc::PrecLandTick& pl = *pl_;
    const double t = now * 1e-6;
    const auto& tb = p_.sim.truth().body;
    const Eigen::Vector2d truth_rel = pad_.head<2>() - tb.pos_ned_m.head<2>();
    const PadEstimate est{pl.est_valid, pl.est_pos_rel_ne_m};
    if (seq_.phase() == Phase::idle) {
      // The companion must be up (heartbeating) before the flight starts.
      if (p_.endpoint.last_heartbeat_us() != 0 && t >= 1.0)
        seq_.start(p_.fc);
      else if (t > opt_.companion_wait_s)
        silent_companion_ = true;
    }
    seq_.update(t, p_.fc, in, est, tb.pos_ned_m, p_.sim.truth().touchdown_time_us);
    if (seq_.phase() == Phase::land && opt_.kill_companion_after_land_s >= 0 &&
        !r_.companion_killed && seq_.time_in_land_s(t) >= opt_.kill_companion_after_land_s) {
      p_.child.kill_now();
      r_.companion_killed = true;
    }
    if (opt_.status && r_.ticks % 40 == 0)
      opt_.status({t, LandingSequence::to_string(seq_.phase()),
                   fc::to_string(p_.fc.status().mode).data(), pad_.z() - tb.pos_ned_m.z(),
                   truth_rel.norm(), pl.est_valid,
                   pl.est_valid ? (est.pos_rel_ne_m - truth_rel).norm() : 0.0, pl.state.data(),
                   r_.fused, std::max<int64_t>(late_us, 0) * 1e-3});
  }

  // Camera: capture at the frame instant (the new truth), deliver later.
  void capture(uint64_t t_cap) {
    if (t_cap < next_frame_us_) return;
    next_frame_us_ += frame_period_us_;
    const double dt_s = frame_period_us_ * 1e-6;
    if (s_.camera.blackout_rate_hz > 0 && t_cap >= blackout_end_us_ &&
        cam_rng_.uniform() < s_.camera.blackout_rate_hz * dt_s)
      blackout_end_us_ = t_cap + static_cast<uint64_t>(s_.camera.blackout_s * 1e6);
    const bool dropped = t_cap < blackout_end_us_ || cam_rng_.uniform() < s_.camera.drop_rate;
    const double latency_ms =
        std::max(5.0, cam_rng_.normal(s_.camera.latency_mean_ms, s_.camera.latency_std_ms));
    if (dropped) {
      ++r_.frames_dropped;
      return;
    }
    Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
    world_from_body.translate(p_.sim.truth().body.pos_ned_m);
    world_from_body.rotate(p_.sim.truth().body.q_ned_body);
    FrameJob job;
    job.index = frame_index_++;
    job.capture_mono_us = epoch_ + static_cast<int64_t>(t_cap);
    job.deliver_mono_us = job.capture_mono_us + static_cast<int64_t>(latency_ms * 1e3);
    job.world_from_camera = render::camera_pose(world_from_body, p_.mount);
    const auto& body = p_.sim.truth().body;
    job.motion =
        render::camera_motion(body.q_ned_body, body.vel_ned_mps, body.rate_body_radps, p_.mount);
    p_.camera.post(job);
  }

  const Scenario& s_;
  const RealtimeOptions& opt_;
  Parts p_;
  const Eigen::Vector3d pad_;
  RealtimeResult& r_;
  ByteFaultLink to_companion_, to_fc_;
  sim::Rng cam_rng_;
  LandingSequence seq_;
  const fc::PrecLandTick* pl_ = nullptr;  // this tick's precision landing
  std::vector<uint8_t> rx_, tx_;
  uint8_t buf_[4096];
  bool silent_companion_ = false;
  uint64_t frame_index_ = 0;
  const uint64_t frame_period_us_;
  uint64_t next_frame_us_, blackout_end_us_ = 0;
  int64_t epoch_ = 0;
};

// The FC parser's counters, and why the flight did not start when the
// companion never heartbeat.
void record_link(const mav::ParserStats& fps, bool silent_companion, const std::string& serial,
                 const RealtimeOptions& opt, RealtimeResult& r) {
  r.parser_crc_errors = fps.crc_errors;
  r.parser_bytes = fps.bytes_in;
  r.fc_signed_frames = fps.signed_frames;
  r.fc_bad_signatures = fps.bad_signatures;
  r.fc_unsigned_refused = fps.unsigned_refused;
  r.fc_replayed = fps.replayed_timestamps;
  r.fc_old_timestamps = fps.old_timestamps;
  if (!silent_companion) return;
  r.failure = "no HEARTBEAT from the companion accepted on " + serial + " within " +
              std::to_string(static_cast<int>(opt.companion_wait_s)) + " s";
  if (fps.signing_refused() > 0) {
    r.failure += "; the FC refused " + std::to_string(fps.signing_refused()) +
                 " frames by signing (" + std::to_string(fps.bad_signatures) +
                 " bad signature: another key?, " + std::to_string(fps.unsigned_refused) +
                 " unsigned: the companion has no key?, " +
                 std::to_string(fps.replayed_timestamps + fps.old_timestamps) + " replayed or old)";
  }
  r.failure += "; see " + r.companion_log;
}

// Where and how it landed, and the precision landing's own counters.
void record_landing(const Scenario& s, const RealtimeOptions& opt, const sim::Simulation& sim,
                    const fc::FlightController& fc, const fc::HostedPrecLand& precland,
                    const LandingSequence& seq, const Eigen::Vector3d& pad, RealtimeResult& r) {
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
  if (precland.ardupilot()) {
    const fc::AcPrecLandCounters& n = precland.ac().counters();
    r.ac_acquisitions = n.acquisitions;
    r.ac_init_failures = n.init_failures;
    r.ac_losses = n.losses;
    r.ac_blind_lands = n.blind_lands;
  }
}

void record_camera(const FrameStreamStats& cs, RealtimeResult& r) {
  r.frames_sent = cs.sent;
  r.frames_skipped_busy = cs.skipped_busy;
  r.frames_late = cs.late;
  r.render_ms_mean = cs.sent + cs.send_errors ? cs.render_ms_sum / (cs.sent + cs.send_errors) : 0;
}

}  // namespace

companion::Expected<RealtimeResult> run_realtime(const Scenario& s, const RealtimeOptions& opt) {
  RealtimeResult r;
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
  if (auto st = set_fc_params(s, opt, cfg, precland, params); !st) return make_error(st.error());
  fc::MavlinkEndpoint endpoint(fc, params, endpoint_config(opt, cfg, precland.ardupilot()));

  const Eigen::Vector3d pad(s.pad.pos_ned_m[0], s.pad.pos_ned_m[1], s.pad.pos_ned_m[2]);
  auto cam = camera_setup(s, opt, cfg, seed, pad);
  if (!cam) return make_error(cam.error());
  render::RendererOptions ropt;
  ropt.supersample = opt.supersample;
  const render::Renderer renderer(cam->calib, ropt);

  // The two channels, then the companion.
  auto pty = Pty::open(921600);
  if (!pty) return make_error(pty.error());
  const std::string sock = opt.work_dir + "/camera.sock";
  auto server = companion::FrameChannelServer::listen(sock);
  if (!server) return make_error(server.error());
  r.companion_log = opt.work_dir + "/companion.log";
  auto child =
      ChildProcess::spawn(companion_argv(opt, pty->slave_path(), sock, *cam), r.companion_log);
  if (!child) return make_error(child.error());
  if (auto a = server->accept(10000); !a)
    return make_error("companion did not connect to " + sock + " (" + a.error() + "); see " +
                      r.companion_log);
  FrameStreamer camera(renderer, cam->scene, cam->imaging, server.value());

  const Eigen::Vector3d start = start_ned_m(s, opt.run);
  LandingSequenceConfig lcfg;
  lcfg.takeoff_alt_m = cfg.terrain.surface_down_m(start.x(), start.y()) - start.z();
  lcfg.start_yaw_rad = s.start.yaw_deg * M_PI / 180;
  lcfg.hold_s = opt.hold_s;
  lcfg.pad_ned_m = pad;
  RealtimeLoop rt(s, opt,
                  {sim, fc, precland, endpoint, pty.value(), child.value(), camera, cam->mount},
                  seed, pad, lcfg, r);
  const double cpu0 = cpu_self_s();
  rt.fly();

  camera.stop();
  server->disconnect();
  r.wall_time_s = (mono_us() - rt.epoch()) * 1e-6;
  r.cpu_s = cpu_self_s() - cpu0;
  child->stop(3.0);
  r.companion_exit = child->exit_status();
  r.companion_cpu_s = child->cpu_s();

  record_link(endpoint.parser_stats(), rt.silent_companion(), pty->slave_path(), opt, r);
  r.to_companion = rt.to_companion_stats();
  r.to_fc = rt.to_fc_stats();
  if (rt.silent_companion()) return r;
  record_landing(s, opt, sim, fc, precland, rt.sequence(), pad, r);
  r.fc_param_reads = endpoint.stats().param_reads_in;
  record_camera(camera.stats(), r);
  return r;
}

}  // namespace perch::hil
