// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/realtime_mission.hpp"

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "perch/companion/frame_channel.hpp"
#include "perch/companion/frame_source.hpp"
#include "perch/companion/mount.hpp"
#include "perch/hil/child_process.hpp"
#include "perch/hil/clock.hpp"
#include "perch/hil/frame_streamer.hpp"
#include "perch/hil/pty.hpp"
#include "perch/hil/stock_ardupilot_setup.hpp"
#include "perch/mission/mission_yaml.hpp"
#include "perch/sim/rng.hpp"

namespace perch::hil {
namespace {

using companion::make_error;
constexpr uint64_t kCameraStream = 211;

// The simulated airframe's camera as a mount file for the companion.
companion::CameraMount write_mount(const std::string& path, const sim::Airframe& a,
                                   double landed_height_m) {
  companion::CameraMount m = companion::default_mount();
  m.lever_arm_body_m = a.camera_pos_body_m;
  m.landed_height_m = landed_height_m;
  std::ofstream(path) << companion::format_mount(
      m, "written by perch-hil-mission: the simulated " + a.name + "'s camera");
  return m;
}

// While the vehicle stands still on the structure, its error from the
// nearest pad (within 0.3 m) is that pad's landing truth.
void track_rest(const MissionWorld& world, VehicleOutcome& o) {
  const WorldVehicle& v = world.vehicle(0);
  const sim::Truth& t = v.sim().truth();
  if (t.feet_in_contact < 3 || t.body.vel_ned_mps.norm() > 0.05) return;
  const WorldStructure& st = world.config().structure;
  const Eigen::Vector3d in_structure = st.site_from_structure().inverse() * v.sensor_site_ned_m();
  if (std::abs(in_structure.z()) > 0.02 || std::abs(in_structure.y()) > st.width_m / 2) return;
  const Eigen::Vector3d cg = v.cg_site_ned_m();
  for (const WorldPad& p : world.config().pads) {
    const Eigen::Vector3d e = cg - p.pos_site_ned_m;
    if (e.head<2>().norm() > 0.3) continue;
    for (LocationTruth& lt : o.locations) {
      if (lt.name != p.name) continue;
      lt.on_structure = true;
      lt.sensor_along_m = in_structure.x();
      lt.landing_error_n_m = e.x();
      lt.landing_error_e_m = e.y();
      lt.landing_error_m = e.head<2>().norm();
    }
  }
}

std::optional<double> number_or_null(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

std::string text_or_empty(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end()) return {};
  const std::string* s = it->get_ptr<const std::string*>();
  return s ? *s : std::string();
}

// The companion's summary record (the last line of type "summary").
void read_summary(const std::string& log_path, VehicleOutcome& o) {
  std::ifstream in(log_path);
  nlohmann::json summary;
  for (std::string line; std::getline(in, line);) {
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && text_or_empty(j, "type") == "summary") summary = std::move(j);
  }
  if (!summary.is_object()) return;
  o.final_state = text_or_empty(summary, "final_state");
  o.abort_reason = text_or_empty(summary, "abort_reason");
  o.duration_s = summary.value("duration_s", 0.0);
  o.finished = o.final_state == "DONE" || o.final_state == "ABORTED";
  const auto locs = summary.find("locations");
  if (locs == summary.end() || !locs->is_array()) return;
  for (const nlohmann::json& l : *locs) {
    for (LocationTruth& lt : o.locations) {
      if (lt.name != text_or_empty(l, "name")) continue;
      lt.result = text_or_empty(l, "result");
      lt.reason = text_or_empty(l, "reason");
      lt.landing_attempts = l.value("landing_attempts", 0);
      lt.time_to_land_s = number_or_null(l, "time_to_land_s");
      lt.time_on_location_s = number_or_null(l, "time_on_location_s");
      lt.battery_used_pct = number_or_null(l, "battery_used_pct");
      if (lt.result != "landed") lt.landing_error_m.reset();
    }
  }
}

}  // namespace

companion::Expected<MissionRunResult> run_mission_realtime(const WorldConfig& world_cfg,
                                                           const MissionRunOptions& opt,
                                                           const RealtimeMissionOptions& rt) {
  MissionRunResult result;
  result.run = opt.run;
  result.seed = opt.seed * 1000003ULL + opt.run;
  const mission::FleetLoad fleet = mission::load_fleet_file(opt.fleet_file);
  if (const auto* errs = std::get_if<std::vector<mission::ConfigError>>(&fleet))
    return make_error(mission::format_errors(*errs));
  const auto& vehicles = std::get<std::vector<mission::VehicleMission>>(fleet);
  if (vehicles.size() != 1)
    return make_error(opt.fleet_file + ": --realtime flies one vehicle; the file has " +
                      std::to_string(vehicles.size()));
  const mission::VehicleMission& vm = vehicles.front();
  std::vector<WorldVehicleSpec> specs = to_world_specs(vehicles);
  // A stock ArduCopter sends nothing on a companion port until asked.
  specs.front().fc = opt.fc;
  specs.front().fc_streams_off = opt.fc_streams_off || opt.fc == fc::PrecLandKind::ardupilot;
  MissionWorld world(world_cfg, specs, result.seed);
  WorldVehicle& vehicle = world.vehicle(0);
  const sim::Airframe& airframe = vehicle.sim().config().airframe;
  if (opt.fc == fc::PrecLandKind::ardupilot) {
    const auto refused = apply_stock_ardupilot_params(vehicle.params(), airframe.camera_pos_body_m);
    if (!refused.empty()) return make_error("stock ArduCopter setup: " + refused.front());
  }

  const std::string calib_path = companion::default_calibration_path();
  auto calib = companion::load_calibration(calib_path);
  if (!calib) return make_error(calib.error());
  const double cg_height_m = vehicle.sim().config().terrain.surface_down_m(0, 0) -
                             vehicle.sim().truth().body.pos_ned_m.z();
  const std::string mount_path = opt.out_dir + "/mount.yaml";
  const companion::CameraMount mount =
      write_mount(mount_path, airframe, cg_height_m - airframe.camera_pos_body_m.z());
  render::RendererOptions ro;
  ro.supersample = rt.supersample;
  const render::Renderer renderer(*calib, ro);

  auto pty = Pty::open(921600);
  if (!pty) return make_error(pty.error());
  const std::string sock = opt.out_dir + "/camera.sock";
  auto server = companion::FrameChannelServer::listen(sock);
  if (!server) return make_error(server.error());
  const std::string log_path = opt.out_dir + "/" + vm.name + ".jsonl";
  const std::string console_path = opt.out_dir + "/" + vm.name + ".console.txt";
  auto child =
      ChildProcess::spawn({rt.companion_path, "mission", "--serial", pty->slave_path(),
                           "--frames-socket", sock, "--calib", calib_path, "--mount", mount_path,
                           "--fleet", opt.fleet_file, "--vehicle", vm.name, "--log", log_path},
                          console_path);
  if (!child) return make_error(child.error());
  if (auto a = server->accept(10000); !a)
    return make_error("companion did not connect to " + sock + " (" + a.error() + "); see " +
                      console_path);
  FrameStreamer camera(renderer, world.scene_for(0, Eigen::Isometry3d::Identity()),
                       render::Imaging{}, server.value());

  VehicleOutcome outcome;
  outcome.name = vm.name;
  for (const mission::Location& l : vm.config.locations) {
    LocationTruth lt;
    lt.name = l.name;
    lt.action = mission::to_string(l.action);
    outcome.locations.push_back(lt);
  }
  outcome.battery_start_pct = vehicle.sim().sensors().battery.remaining * 100;

  std::ofstream csv(opt.out_dir + "/trajectory.csv");
  csv << "time_s,vehicle,n_m,e_m,d_m,yaw_deg,mode,armed,state,location,battery_pct,feet\n";
  const Scenario& cond = world_cfg.conditions;
  const uint64_t frame_period_us = static_cast<uint64_t>(1e6 / cond.camera.rate_hz);
  const uint64_t limit_us = static_cast<uint64_t>(
      (opt.wall_limit_s > 0 ? std::min(opt.wall_limit_s, opt.sim_limit_s) : opt.sim_limit_s) * 1e6);
  sim::Rng cam_rng(result.seed, kCameraStream);
  std::vector<uint8_t> tx;
  uint8_t buf[4096];
  uint64_t next_frame_us = frame_period_us, next_csv_us = 0, next_progress_us = 0, frame_index = 0;
  const double cpu0 = cpu_self_s();
  const int64_t epoch = companion::monotonic_us();  // sim time 0

  while (child->running()) {
    const uint64_t now = world.time_us();
    if (now >= limit_us) {
      result.hang = true;
      result.hang_reason = "time limit " + std::to_string(limit_us * 1e-6) + " s";
      break;
    }
    const int64_t late_us = companion::monotonic_us() - (epoch + static_cast<int64_t>(now));
    if (late_us < 0) sleep_until_mono_us(epoch + static_cast<int64_t>(now));
    std::vector<uint8_t> rx;
    for (size_t n; (n = pty->read(buf, sizeof buf)) > 0;)
      rx.insert(rx.end(), buf, buf + n);
    vehicle.receive(rx, now);
    world.step();
    const std::vector<uint8_t> out = vehicle.take_output();
    tx.insert(tx.end(), out.begin(), out.end());
    pty.value().write_backlog(tx);
    track_rest(world, outcome);
    const Eigen::Matrix3d r = vehicle.site_from_body().linear();
    outcome.max_tilt_deg =
        std::max(outcome.max_tilt_deg, std::acos(std::clamp(r(2, 2), -1.0, 1.0)) * 180 / M_PI);

    const uint64_t t_cap = world.time_us();
    if (t_cap >= next_frame_us) {
      next_frame_us += frame_period_us;
      const double latency_ms =
          std::max(5.0, cam_rng.normal(cond.camera.latency_mean_ms, cond.camera.latency_std_ms));
      FrameJob job;
      job.index = frame_index++;
      job.capture_mono_us = epoch + static_cast<int64_t>(t_cap);
      job.deliver_mono_us = job.capture_mono_us + static_cast<int64_t>(latency_ms * 1e3);
      job.world_from_camera = render::camera_pose(vehicle.site_from_body(), mount);
      camera.post(job);
    }
    if (t_cap >= next_csv_us) {
      next_csv_us = t_cap + 100'000;
      const Eigen::Vector3d p = vehicle.cg_site_ned_m();
      const fc::FcStatus& st = vehicle.fc().status();
      csv << t_cap * 1e-6 << ',' << vm.name << ',' << p.x() << ',' << p.y() << ',' << p.z() << ','
          << std::atan2(r(1, 0), r(0, 0)) * 180 / M_PI << ',' << fc::to_string(st.mode) << ','
          << st.armed << ",-,-1," << vehicle.sim().sensors().battery.remaining * 100 << ','
          << vehicle.sim().truth().feet_in_contact << '\n';
    }
    if (opt.progress && t_cap >= next_progress_us) {
      next_progress_us = t_cap + 1'000'000;
      opt.progress(
          {t_cap * 1e-6, {vm.name + ":" + std::string(fc::to_string(vehicle.fc().status().mode))}});
    }
  }
  // One second more for the vehicle to settle.
  for (int i = 0; i < 400; ++i) {
    world.step();
    track_rest(world, outcome);
  }
  camera.stop();
  server->disconnect();
  child->stop(3.0);
  result.wall_time_s = (companion::monotonic_us() - epoch) * 1e-6;
  result.cpu_s = cpu_self_s() - cpu0 + child->cpu_s();
  result.sim_time_s = world.time_us() * 1e-6;
  result.frames_rendered = camera.stats().sent;
  outcome.at_rest = vehicle.resting();
  record_fc_precland(vehicle, outcome);
  outcome.battery_end_pct = vehicle.sim().sensors().battery.remaining * 100;
  read_summary(log_path, outcome);
  result.finished = !result.hang && outcome.finished && child->exit_status() >= 0;
  if (!result.hang && !outcome.finished) {
    result.hang = true;
    result.hang_reason = "companion exited (" + std::to_string(child->exit_status()) +
                         ") without a finished mission; see " + console_path;
  }
  result.vehicles.push_back(outcome);
  return result;
}

}  // namespace perch::hil
