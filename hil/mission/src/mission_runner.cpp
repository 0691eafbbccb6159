// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/mission_runner.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "perch/companion/mission_companion.hpp"
#include "perch/hil/delay_line.hpp"
#include "perch/hil/stock_ardupilot_setup.hpp"
#include "perch/mission/durable_log.hpp"
#include "perch/sim/rng.hpp"

namespace perch::hil {
namespace {

constexpr uint64_t kFrameStream = 201;
constexpr uint64_t kCalibrationStream = 301;
constexpr double kRad = 180.0 / M_PI;

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double yaw_of(const Eigen::Matrix3d& r) {
  return std::atan2(r(1, 0), r(0, 0));
}

// DESIGN.md default mount: camera x = body y, camera y = -body x, camera z =
// body z, at the airframe's camera position.
companion::CameraMount camera_mount(const sim::Airframe& a) {
  companion::CameraMount m;
  m.rotation_body_from_camera << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  m.lever_arm_body_m = a.camera_pos_body_m;
  m.source = "hil airframe " + a.name;
  return m;
}

// The calibration vehicle `index`'s companion believes in: the renderer's
// own, or one off by the world's camera_error (a draw per run and vehicle).
companion::Calibration companion_calibration(const companion::Calibration& truth,
                                             const CameraError& error, uint64_t seed,
                                             size_t index) {
  if (!error.any()) return truth;
  sim::Rng rng(seed, kCalibrationStream + index);
  companion::Calibration c = truth;
  const double scale = 1.0 + error.focal_sigma_pct * 0.01 * rng.normal();
  c.fx_px *= scale;
  c.fy_px *= scale;
  c.cx_px += error.centre_sigma_px * rng.normal();
  c.cy_px += error.centre_sigma_px * rng.normal();
  c.source = truth.source + " (off by the world's camera_error)";
  return c;
}

// One vehicle with its companion and the lines between them.
struct Slot {
  std::string name;
  WorldVehicle* vehicle = nullptr;
  companion::MissionCompanionConfig config;
  std::optional<companion::MissionCompanion> companion;
  int64_t clock_offset_us = 0;  // companion clock - FC clock
  ByteDelayLine up, down;       // companion -> FC, FC -> companion
  FrameDelayLine frames;
  sim::Rng rng;
  uint64_t next_capture_us = 0;
  uint64_t frame_index = 0;
  std::string log_path;
  mission::DurableLineFile jsonl;  // as the companion writes it: durable_log.hpp
  std::ofstream console_file, frames_file;
  std::ostream* console = nullptr;
  std::optional<uint64_t> kill_us, restart_due_us;
  size_t registrations_seen = 0;
  VehicleOutcome outcome;

  Slot(uint64_t latency_us, uint64_t seed, size_t index)
      : up(latency_us), down(latency_us), rng(seed, kFrameStream + index) {}
  int64_t companion_now(uint64_t fc_us) const {
    return static_cast<int64_t>(fc_us) + clock_offset_us;
  }
};

// Horizontal error of the vehicle's CG from the pad's landing point, and
// where its sensor sits along the structure, while it stands still on it.
void track_landing(const MissionWorld& world, Slot& s) {
  const mission::Mission& m = s.companion->mission();
  if (m.state() != mission::State::kLanded) return;
  const int k = m.location_index();
  if (k < 0 || k >= static_cast<int>(s.outcome.locations.size())) return;
  const sim::Truth& t = s.vehicle->sim().truth();
  if (t.feet_in_contact < 3 || t.body.vel_ned_mps.norm() > 0.05) return;
  LocationTruth& lt = s.outcome.locations[static_cast<size_t>(k)];
  const WorldPad* pad = world.config().find_pad(lt.name);
  const WorldStructure& st = world.config().structure;
  const Eigen::Vector3d sensor = s.vehicle->sensor_site_ned_m();
  const Eigen::Vector3d in_structure = st.site_from_structure().inverse() * sensor;
  lt.on_structure = std::abs(in_structure.z()) < 0.02 && in_structure.x() >= 0 &&
                    in_structure.x() <= st.length_m && std::abs(in_structure.y()) <= st.width_m / 2;
  lt.sensor_along_m = in_structure.x();
  if (pad) {
    const Eigen::Vector3d e = s.vehicle->cg_site_ned_m() - pad->pos_site_ned_m;
    lt.landing_error_n_m = e.x();
    lt.landing_error_e_m = e.y();
    lt.landing_error_m = e.head<2>().norm();
  }
}

// A new registration: compare with the true sensor of the vehicle whose top
// tag it registered.
void track_registrations(const MissionWorld& world, const std::vector<Slot*>& slots, Slot& s) {
  const auto& regs = s.companion->registrations();
  for (; s.registrations_seen < regs.size(); ++s.registrations_seen) {
    const companion::SensorRegistration& r = regs[s.registrations_seen];
    const auto& locs = s.config.vehicle.config.locations;
    for (size_t k = 0; k < locs.size(); ++k) {
      if (locs[k].name != r.location || locs[k].tag_ids.empty()) continue;
      for (const Slot* other : slots) {
        if (other->vehicle->spec().top_tag_id != locs[k].tag_ids.front()) continue;
        LocationTruth& lt = s.outcome.locations[k];
        const Eigen::Vector3d truth = other->vehicle->sensor_site_ned_m();
        const WorldStructure& st = world.config().structure;
        const Eigen::Isometry3d structure_from_site = st.site_from_structure().inverse();
        lt.registered_vehicle = other->name;
        lt.registration_error_m = (r.registration.sensor_structure_m - truth).norm();
        lt.registered_along_m = (structure_from_site * r.registration.sensor_structure_m).x();
        lt.true_along_m = (structure_from_site * truth).x();
      }
    }
  }
}

companion::Status start_companion(Slot& s, int first_location,
                                  const std::vector<std::string>& finished_as) {
  auto c = companion::MissionCompanion::create(s.config, s.jsonl, s.console, first_location,
                                               finished_as);
  if (!c) return companion::make_error(s.name + ": companion: " + c.error());
  s.companion.emplace(std::move(c).value());
  if (s.frames_file.is_open()) s.companion->set_frame_log(&s.frames_file);
  return companion::ok_status();
}

std::string state_line(const Slot& s) {
  if (!s.companion) return s.name + ":(restarting)";
  const mission::Mission& m = s.companion->mission();
  std::string line = s.name + ":" + mission::to_string(m.state());
  const int k = m.location_index();
  const auto& locs = s.config.vehicle.config.locations;
  if (k >= 0 && k < static_cast<int>(locs.size())) line += " " + locs[static_cast<size_t>(k)].name;
  return line;
}

void write_csv_row(std::ostream& csv, double t, const Slot& s) {
  const WorldVehicle& v = *s.vehicle;
  const Eigen::Isometry3d b = v.site_from_body();
  const Eigen::Vector3d p = b.translation();
  const fc::FcStatus& st = v.fc().status();
  csv << t << ',' << s.name << ',' << p.x() << ',' << p.y() << ',' << p.z() << ','
      << yaw_of(b.linear()) * kRad << ',' << fc::to_string(st.mode) << ',' << st.armed << ','
      << (s.companion ? mission::to_string(s.companion->mission().state()) : "RESTARTING") << ','
      << (s.companion ? s.companion->mission().location_index() : -1) << ','
      << v.sim().sensors().battery.remaining * 100 << ',' << v.sim().truth().feet_in_contact
      << '\n';
}

// The layout station's round (layout_station.hpp): every vehicle's view, its orders to the
// companions (logged by each before it acts), the decision to layout.jsonl.
void give_layout_orders(LayoutStation& station, const std::vector<Slot*>& slots,
                        std::ostream& log) {
  std::vector<StationVehicle> views;
  for (const Slot* s : slots) {
    StationVehicle v;
    v.name = s->name;
    v.finished = !s->companion || s->companion->finished();
    if (s->companion) {
      const mission::Mission& m = s->companion->mission();
      v.in_replan = m.state() == mission::State::kReplan;
      const int k = m.location_index();
      if (k >= 0 && k < static_cast<int>(s->outcome.locations.size())) {
        v.location = s->outcome.locations[static_cast<size_t>(k)].name;
        v.true_along_m = s->outcome.locations[static_cast<size_t>(k)].sensor_along_m;
      }
    }
    views.push_back(v);
  }
  const size_t before = station.decisions().size();
  const std::map<std::string, mission::LayoutOrder> orders = station.poll(views);
  for (Slot* s : slots) {
    const auto it = orders.find(s->name);
    if (it != orders.end() && s->companion) s->companion->give_layout_order(it->second);
  }
  for (size_t i = before; i < station.decisions().size(); ++i)
    log << station.decisions()[i] << '\n' << std::flush;
}

// Vehicle `i`'s slot: its companion's configuration (with the calibration
// it believes in), its logs (the previous process's, with --resume), the
// truth it is scored against; its companion started.
companion::Expected<std::unique_ptr<Slot>> open_slot(const WorldConfig& world_cfg,
                                                     const MissionRunOptions& opt, uint64_t seed,
                                                     const std::string& name, WorldVehicle& vehicle,
                                                     size_t i,
                                                     const companion::Calibration& calib) {
  auto s = std::make_unique<Slot>(static_cast<uint64_t>(opt.link_latency_s * 1e6), seed, i);
  s->name = name;
  s->vehicle = &vehicle;
  s->clock_offset_us = 1'000'000 * static_cast<int64_t>(i + 1) + 12'345;
  auto cfg = companion::load_mission_companion_config(
      opt.fleet_file, s->name, companion_calibration(calib, world_cfg.camera_error, seed, i),
      camera_mount(s->vehicle->sim().config().airframe));
  if (!cfg) return companion::make_error(cfg.error());
  s->config = std::move(cfg).value();
  s->log_path = opt.out_dir + "/" + s->name + ".jsonl";
  int first = 0;
  std::vector<std::string> finished_as;
  if (opt.resume) {  // a previous process's log in out_dir: go on from it
    const auto plan = mission::prepare_resume(s->log_path, s->config.vehicle.config);
    if (const auto* why = std::get_if<std::string>(&plan)) return companion::make_error(*why);
    const auto& p = std::get<mission::ResumePlan>(plan);
    first = p.first_location;
    finished_as = p.finished_as;
    s->outcome.resume = mission::describe(p, s->config.vehicle.config);
  }
  if (!s->jsonl.open(s->log_path, !opt.resume))
    return companion::make_error(s->log_path + ": cannot write the mission log");
  if (opt.console) {
    s->console = opt.console;
  } else {
    s->console_file.open(opt.out_dir + "/" + s->name + ".console.txt",
                         opt.resume ? std::ios::app : std::ios::trunc);
    s->console = &s->console_file;
  }
  if (opt.frame_log) {
    const std::string path = opt.out_dir + "/" + s->name + ".frames.jsonl";
    s->frames_file.open(path);
    if (!s->frames_file) return companion::make_error(path + ": cannot write the frame log");
  }
  s->outcome.name = s->name;
  s->outcome.focal_error_pct = (s->config.calib.fx_px / calib.fx_px - 1.0) * 100.0;
  s->outcome.centre_error_px =
      std::hypot(s->config.calib.cx_px - calib.cx_px, s->config.calib.cy_px - calib.cy_px);
  for (const mission::Location& l : s->config.vehicle.config.locations) {
    LocationTruth lt;
    lt.name = l.name;
    lt.action = mission::to_string(l.action);
    s->outcome.locations.push_back(lt);
  }
  s->outcome.battery_start_pct = s->vehicle->sim().sensors().battery.remaining * 100;
  if (auto st = start_companion(*s, first, finished_as); !st)
    return companion::make_error(st.error());
  return s;
}

// --restart: the companion's process dies at kill_us (its lines go quiet),
// and a new one starts down_s later at the first unfinished location of its log.
companion::Status restart_if_due(const MissionRunOptions::Restart& restart, Slot& s, uint64_t now) {
  if (restart.after_event.empty() && !s.kill_us && s.outcome.restarts == 0)
    s.kill_us = static_cast<uint64_t>(restart.at_s * 1e6);
  if (s.companion && s.kill_us && !s.restart_due_us && now >= *s.kill_us) {
    s.companion.reset();  // the process dies: its lines go quiet
    s.jsonl.close();
    s.up.clear();
    s.frames.clear();
    s.restart_due_us = now + static_cast<uint64_t>(restart.down_s * 1e6);
  }
  if (!s.companion && s.restart_due_us && now >= *s.restart_due_us) {
    const auto plan = mission::prepare_resume(s.log_path, s.config.vehicle.config);
    if (const auto* why = std::get_if<std::string>(&plan)) return companion::make_error(*why);
    const auto& p = std::get<mission::ResumePlan>(plan);
    s.outcome.resume = mission::describe(p, s.config.vehicle.config);
    if (!s.jsonl.open(s.log_path, false))
      return companion::make_error(s.log_path + ": cannot write the mission log");
    if (auto st = start_companion(s, p.first_location, p.finished_as); !st)
      return companion::make_error(st.error());
    ++s.outcome.restarts;
  }
  return companion::ok_status();
}

// The companion's share of a tick: the FC's bytes, the frames due, and on
// its own period its tick, with its events passed to the other companions
// (and arming a --restart that waits for one of them).
void feed_companion(const MissionRunOptions& opt, const std::vector<Slot*>& slots, Slot& s,
                    const std::vector<uint8_t>& rx, uint64_t now, bool companion_tick) {
  const int64_t cnow = s.companion_now(now);
  if (!rx.empty()) s.companion->on_fc_bytes(rx.data(), rx.size(), cnow);
  DelayedFrame f;
  while (s.frames.pop_due(now, &f))
    s.up.push(now, s.companion->on_frame(f.gray, s.companion_now(f.capture_us), cnow));
  if (!companion_tick) return;
  s.up.push(now, s.companion->tick(cnow));
  for (const std::string& e : s.companion->take_events()) {
    for (Slot* other : slots)
      if (other != &s && other->companion) other->companion->on_event(e);
    if (opt.restart && opt.restart->vehicle == s.name && !s.kill_us &&
        !opt.restart->after_event.empty() && e == s.name + " " + opt.restart->after_event)
      s.kill_us = now + static_cast<uint64_t>(opt.restart->at_s * 1e6);
  }
}

// The camera of vehicle `vi`: at each capture instant the companion wants a
// frame, one rendered now and due after the camera's latency.
void capture_frame(const render::Renderer& renderer, const MissionWorld& world, size_t vi,
                   const Scenario& cond, uint64_t frame_period_us, uint64_t seed, Slot& s,
                   uint64_t now, uint64_t* frames_rendered) {
  if (now < s.next_capture_us) return;
  s.next_capture_us = now + frame_period_us;
  if (!s.companion->wants_frame(s.companion_now(now))) return;
  const Eigen::Isometry3d cam = render::camera_pose(s.vehicle->site_from_body(), s.config.mount);
  DelayedFrame df;
  df.capture_us = now;
  df.gray = renderer.render(world.scene_for(vi, cam), cam, render::Imaging{},
                            seed * 7919ULL + s.frame_index++);
  const double lat_s = std::max(0.005, cond.camera.latency_mean_ms * 1e-3 +
                                           cond.camera.latency_std_ms * 1e-3 * s.rng.normal());
  df.due_us = now + static_cast<uint64_t>(lat_s * 1e6);
  s.frames.push(std::move(df));
  ++*frames_rendered;
}

// Why the run stops as a hang (the simulated-time or the wall-clock
// limit), or empty.
std::string hang_reason(const MissionRunOptions& opt, uint64_t now, uint32_t tick_us,
                        std::chrono::steady_clock::time_point wall_t0) {
  if (now >= static_cast<uint64_t>(opt.sim_limit_s * 1e6))
    return "simulated-time limit " + std::to_string(opt.sim_limit_s) + " s";
  if (opt.wall_limit_s > 0 && (now & 0x3FFFF) < tick_us) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_t0).count();
    if (wall > opt.wall_limit_s)
      return "wall-clock limit " + std::to_string(opt.wall_limit_s) + " s";
  }
  return "";
}

// A vehicle's outcome at rest: the flight controller's counters, and the
// companion's summary joined with the truth of each location.
void record_outcome(const MissionWorld& world, Slot& s, MissionRunResult& result) {
  VehicleOutcome& o = s.outcome;
  o.at_rest = s.vehicle->resting();
  record_fc_precland(*s.vehicle, o);
  o.battery_end_pct = s.vehicle->sim().sensors().battery.remaining * 100;
  if (!s.companion) return;
  std::vector<std::optional<float>> errors;
  for (const LocationTruth& lt : o.locations)
    errors.push_back(lt.landing_error_m
                         ? std::optional<float>(static_cast<float>(*lt.landing_error_m))
                         : std::nullopt);
  o.summary = s.companion->finish(s.companion_now(world.time_us()), errors);
  o.finished = s.companion->finished();
  o.final_state = o.summary.final_state;
  o.abort_reason = o.summary.abort_reason;
  o.duration_s = o.summary.duration_s;
  for (size_t k = 0; k < o.locations.size() && k < o.summary.locations.size(); ++k) {
    const mission::LocationSummary& ls = o.summary.locations[k];
    LocationTruth& lt = o.locations[k];
    lt.result = ls.result;
    lt.reason = ls.reason;
    lt.landing_attempts = ls.landing_attempts;
    lt.time_to_land_s = ls.time_to_land_s;
    lt.time_on_location_s = ls.time_on_location_s;
    lt.battery_used_pct = ls.battery_used_pct;
    if (ls.result != "landed") {
      lt.landing_error_m.reset();
      lt.landing_error_n_m.reset();
      lt.landing_error_e_m.reset();
    }
  }
  result.vehicles.push_back(o);
}

}  // namespace

void record_fc_precland(const WorldVehicle& v, VehicleOutcome& o) {
  o.fc = v.precland().ardupilot() ? "ardupilot" : "perch";
  if (!v.precland().ardupilot()) return;
  const fc::AcPrecLandCounters& n = v.precland().ac().counters();
  o.fc_acquisitions = n.acquisitions;
  o.fc_init_failures = n.init_failures;
  o.fc_losses = n.losses;
  o.fc_blind_lands = n.blind_lands;
}

companion::Expected<MissionRunResult> run_mission(const WorldConfig& world_cfg,
                                                  const MissionRunOptions& opt) {
  const auto wall_t0 = std::chrono::steady_clock::now();
  const double cpu_t0 = thread_cpu_s();
  MissionRunResult result;
  result.run = opt.run;
  result.seed = opt.seed * 1000003ULL + opt.run;

  const mission::FleetLoad fleet = mission::load_fleet_file(opt.fleet_file);
  if (const auto* errs = std::get_if<std::vector<mission::ConfigError>>(&fleet))
    return companion::make_error(mission::format_errors(*errs));
  const auto& vehicles = std::get<std::vector<mission::VehicleMission>>(fleet);
  std::vector<WorldVehicleSpec> specs = to_world_specs(vehicles);
  for (WorldVehicleSpec& w : specs) {
    // A stock ArduCopter sends nothing on a companion port until asked.
    w.fc_streams_off = opt.fc_streams_off || opt.fc == fc::PrecLandKind::ardupilot;
    w.fc = opt.fc;
  }
  MissionWorld world(world_cfg, specs, result.seed);
  // A stock ArduCopter set up as `perch-companion ardupilot-params` says.
  for (std::size_t i = 0; opt.fc == fc::PrecLandKind::ardupilot && i < world.size(); ++i) {
    WorldVehicle& v = world.vehicle(i);
    const auto refused =
        apply_stock_ardupilot_params(v.params(), v.sim().config().airframe.camera_pos_body_m);
    if (!refused.empty())
      return companion::make_error("stock ArduCopter setup: " + refused.front());
  }

  auto calib = companion::load_calibration(companion::default_calibration_path());
  if (!calib) return companion::make_error("calibration: " + calib.error());
  render::RendererOptions ro;
  ro.supersample = opt.supersample;
  const render::Renderer renderer(*calib, ro);
  const Scenario& cond = world_cfg.conditions;
  const uint64_t frame_period_us = static_cast<uint64_t>(1e6 / cond.camera.rate_hz);

  std::vector<std::unique_ptr<Slot>> slots;
  std::vector<Slot*> slot_ptrs;
  for (size_t i = 0; i < specs.size(); ++i) {
    auto s = open_slot(world_cfg, opt, result.seed, specs[i].name, world.vehicle(i), i, *calib);
    if (!s) return companion::make_error(s.error());
    slot_ptrs.push_back(s->get());
    slots.push_back(std::move(s).value());
  }

  std::optional<LayoutStation> station;
  for (const mission::VehicleMission& v : vehicles) {
    if (v.config.adaptive_layout && !station) station.emplace(world_cfg, opt.layout, result.seed);
  }
  std::ofstream layout_log;
  if (station) layout_log.open(opt.out_dir + "/layout.jsonl");

  std::ofstream csv(opt.out_dir + "/trajectory.csv");
  csv << "time_s,vehicle,n_m,e_m,d_m,yaw_deg,mode,armed,state,location,battery_pct,feet\n";
  const uint64_t csv_every_us = static_cast<uint64_t>(1e6 / opt.csv_rate_hz);
  uint64_t next_csv_us = 0, next_progress_us = 0, next_companion_us = 0;

  auto all_finished = [&] {
    for (const Slot* s : slot_ptrs)
      if (!s->companion || !s->companion->finished()) return false;
    return true;
  };

  while (!all_finished()) {
    const uint64_t now = world.time_us();
    result.hang_reason = hang_reason(opt, now, world.tick_us(), wall_t0);
    if (!result.hang_reason.empty()) {
      result.hang = true;
      break;
    }
    const bool companion_tick = now >= next_companion_us;
    if (companion_tick) next_companion_us = now + static_cast<uint64_t>(opt.companion_period_us);

    for (size_t vi = 0; vi < slot_ptrs.size(); ++vi) {
      Slot* s = slot_ptrs[vi];
      s->vehicle->receive(s->up.take_due(now), now);
      const std::vector<uint8_t> rx = s->down.take_due(now);
      if (opt.restart && opt.restart->vehicle == s->name)
        if (auto st = restart_if_due(*opt.restart, *s, now); !st)
          return companion::make_error(st.error());
      if (!s->companion) continue;
      feed_companion(opt, slot_ptrs, *s, rx, now, companion_tick);
      capture_frame(renderer, world, vi, cond, frame_period_us, result.seed, *s, now,
                    &result.frames_rendered);
      if (companion_tick) {
        track_landing(world, *s);
        track_registrations(world, slot_ptrs, *s);
      }
    }

    if (station && companion_tick) give_layout_orders(*station, slot_ptrs, layout_log);

    world.step();
    const uint64_t after = world.time_us();
    for (Slot* s : slot_ptrs) {
      s->down.push(after, s->vehicle->take_output());
      const Eigen::Matrix3d r = s->vehicle->site_from_body().linear();
      const double tilt = std::acos(std::clamp(r(2, 2), -1.0, 1.0)) * kRad;
      s->outcome.max_tilt_deg = std::max(s->outcome.max_tilt_deg, tilt);
    }
    if (after >= next_csv_us) {
      next_csv_us = after + csv_every_us;
      for (const Slot* s : slot_ptrs)
        write_csv_row(csv, after * 1e-6, *s);
    }
    if (opt.progress && after >= next_progress_us) {
      next_progress_us = after + 1'000'000;
      MissionRunOptions::Progress p{after * 1e-6, {}};
      for (const Slot* s : slot_ptrs)
        p.states.push_back(state_line(*s));
      opt.progress(p);
    }
  }
  result.finished = !result.hang;

  // One second more for the vehicles to settle, then the truth at rest.
  for (int i = 0; i < 400; ++i) {
    world.step();
    for (Slot* s : slot_ptrs)
      if (s->companion) track_landing(world, *s);
  }
  for (Slot* s : slot_ptrs)
    record_outcome(world, *s, result);
  if (station) {
    result.layout_decisions = station->decisions();
    result.layout_identification = station->final_identification();
    result.layout_text = station->text();
    layout_log << "{\"identification\": " << result.layout_identification << "}\n";
  }
  result.sim_time_s = world.time_us() * 1e-6;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_t0).count();
  result.cpu_s = thread_cpu_s() - cpu_t0;
  return result;
}

}  // namespace perch::hil
