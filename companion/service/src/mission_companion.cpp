// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/mission_companion.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

#include "perch/companion/pad_measurement.hpp"

namespace perch::companion {

namespace {

bool vision_active(mission::State s) {
  switch (s) {
    case mission::State::kPreflight:
    case mission::State::kTransit:
    case mission::State::kSearch:
    case mission::State::kApproach:
    case mission::State::kAlignYaw:
    case mission::State::kRegister:
    case mission::State::kPrecisionLand:
    case mission::State::kReacquire:
      return true;
    default:
      return false;
  }
}

// The mission's view of the autopilot profile (its acquisition gate).
mission::Autopilot mission_autopilot(AutopilotProfile p) {
  switch (p) {
    case AutopilotProfile::kArduPilot:
      return mission::Autopilot::kArduPilot;
    case AutopilotProfile::kPx4:
      return mission::Autopilot::kPx4;
    case AutopilotProfile::kPerch:
      return mission::Autopilot::kPerch;
    case AutopilotProfile::kUnknown:
      break;
  }
  return mission::Autopilot::kUnknown;
}

Eigen::Isometry3d isometry(const PadPose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = pose.rotation_camera_from_pad;
  t.translation() = pose.landing_point_camera_m;
  return t;
}

// One frame-log line (see set_frame_log).
void write_frame_line(std::ostream& out, int64_t capture_us, mission::State state, int loc,
                      const FrameResult& r, const std::optional<NavState>& nav,
                      const std::optional<Eigen::Vector3d>& pad_ned) {
  char buf[160];
  std::snprintf(buf, sizeof buf,
                R"({"t_us":%)" PRId64 R"(,"state":"%s","loc":%d,"status":"%s","tags":[)",
                capture_us, mission::to_string(state), loc, to_string(r.status));
  out << buf;
  for (std::size_t i = 0; i < r.estimate.tag_ids.size(); ++i)
    out << (i ? "," : "") << r.estimate.tag_ids[i];
  std::snprintf(buf, sizeof buf, R"(],"rms_px":%.3f,"alt_rms_px":%.3f,"choice":"%s")",
                r.estimate.rms_px, r.estimate.alternative_rms_px, to_string(r.estimate.choice));
  out << buf;
  auto vec = [&](const char* key, const Eigen::Vector3d& v) {
    std::snprintf(buf, sizeof buf, R"(,"%s":[%.4f,%.4f,%.4f])", key, v.x(), v.y(), v.z());
    out << buf;
  };
  if (pad_ned) vec("pad_ned_m", *pad_ned);
  if (nav) vec("vehicle_ned_m", nav->pos_ned_m);
  out << "}\n";
}

}  // namespace

struct MissionCompanion::Impl {
  Impl(MissionCompanionConfig c, std::ostream& jsonl, std::ostream* console, int first_location,
       const std::vector<std::string>& finished_as, std::vector<Pipeline> p, SensorRegistrar r)
      : config(std::move(c)),
        session(config.vehicle.config, config.adapter, jsonl, console, first_location, finished_as),
        endpoint(config.link.system_id, config.link.component_id, config.signing),
        console_out(console),
        link(config.link),
        plnd(plnd_check_config(config.mount.lever_arm_body_m, config.link, config.serial_baud)),
        pipelines(std::move(p)),
        registrar(std::move(r)) {}

  void step(int64_t now_us);
  void follow_registration(int64_t now_us);
  std::optional<NavState> nav_at(int64_t capture_us, int64_t now_us);

  MissionCompanionConfig config;
  mission::MissionSession session;
  Endpoint endpoint;          // the one parser, encoder (component 191), signing and outbox
  std::ostream* console_out;  // transition lines and stream reports (may be null)
  LinkCore link;              // handlers of its frames: link, nav, the mission adapter
  PlndCheck plnd;             // stock ArduCopter's PLND_* against the mount and the hold
  NavHistory nav;
  std::vector<Pipeline> pipelines;  // one per location
  SensorRegistrar registrar;

  std::vector<mav::Frame> rx;                 // for the mission adapter, since the last step
  std::vector<mission::PadObservation> pads;  // since the last step
  std::vector<std::string> events_in;
  std::vector<std::string> events_out;
  int64_t last_frame_us = 0;
  std::optional<int64_t> next_step_us;
  bool start_sent = false;
  bool abort_requested = false;
  bool measurement_done = false;
  std::optional<mission::LayoutOrder> layout_order;
  bool streaming = false;
  int stream_location = -1;
  std::vector<SensorRegistration> registrations;
  MissionCompanionHealth counts;
  std::ostream* frame_log = nullptr;
};

Expected<MissionCompanion> MissionCompanion::create(MissionCompanionConfig config,
                                                    std::ostream& jsonl, std::ostream* console,
                                                    int first_location,
                                                    const std::vector<std::string>& finished_as) {
  const auto& locations = config.vehicle.config.locations;
  if (config.location_pads.size() != locations.size()) {
    return make_error("mission companion: " + std::to_string(config.location_pads.size()) +
                      " pads for " + std::to_string(locations.size()) + " locations");
  }
  if (first_location < 0 || first_location > static_cast<int>(locations.size())) {
    return make_error("mission companion: first location " + std::to_string(first_location) +
                      " outside 0.." + std::to_string(locations.size()));
  }
  if (config.mission_period_us <= 0) {
    return make_error("mission companion: mission_period_us must be > 0");
  }
  std::vector<Pipeline> pipelines;
  for (std::size_t i = 0; i < locations.size(); ++i) {
    auto p = Pipeline::create(config.calib, config.location_pads[i], config.mount, config.pipeline);
    if (!p) return make_error("location " + locations[i].name + ": " + p.error());
    pipelines.push_back(std::move(p.value()));
  }
  auto registrar =
      SensorRegistrar::create(config.structure, config.axis, config.sensor_in_top_tag_m,
                              config.pipeline.detector, config.pipeline.pose);
  if (!registrar) return make_error(registrar.error());
  // The mission adapter sends this companion's HEARTBEAT; the link core
  // TIMESYNC and LANDING_TARGET, to the adapter's flight controller.
  config.link.heartbeat = false;
  config.link.fc_system_id = config.adapter.target_system;
  config.link.fc_component_id = config.adapter.target_component;
  // What the mission and the vision use, asked of the FC (a stock
  // ArduCopter sends none of it on a companion port).
  if (config.link.streams.wanted.empty()) config.link.streams.wanted = mission_streams();
  return MissionCompanion(std::make_unique<Impl>(std::move(config), jsonl, console, first_location,
                                                 finished_as, std::move(pipelines),
                                                 std::move(registrar.value())));
}

MissionCompanion::MissionCompanion(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
MissionCompanion::MissionCompanion(MissionCompanion&&) noexcept = default;
MissionCompanion& MissionCompanion::operator=(MissionCompanion&&) noexcept = default;
MissionCompanion::~MissionCompanion() = default;

void MissionCompanion::on_fc_bytes(const uint8_t* data, std::size_t n, int64_t now_us) {
  Impl& m = *impl_;
  m.endpoint.on_bytes(data, n, [&](const mav::Frame& f) {
    const FrameVerdict v = m.link.on_frame(f, now_us, m.endpoint);
    if (v.clock_reset) {
      m.nav.clear();  // indexed by the FC clock that just moved
      m.plnd.restart();
    }
    if (v.from_fc) {
      m.nav.on_frame(f);
      m.plnd.on_frame(f);
    }
    // The adapter takes its frames at the next mission step, with the
    // step's time, as it took the bytes before there was one parser.
    m.rx.push_back(f);
  });
}

void MissionCompanion::set_frame_log(std::ostream* out) {
  impl_->frame_log = out;
}

bool MissionCompanion::wants_frame(int64_t /*now_us*/) const {
  return vision_active(impl_->session.mission().state());
}

std::optional<NavState> MissionCompanion::Impl::nav_at(int64_t capture_us, int64_t now_us) {
  const auto fc_us = link.timesync().to_fc_us(capture_us, now_us);
  if (!fc_us) {
    ++counts.nav_unsynced;
    return nav.newest();
  }
  return nav.at(*fc_us, config.nav_match_us);
}

std::vector<uint8_t> MissionCompanion::on_frame(const cv::Mat& gray, int64_t capture_us,
                                                int64_t now_us) {
  Impl& m = *impl_;
  ++m.counts.frames_in;
  m.last_frame_us = std::max(m.last_frame_us, capture_us);
  const mission::Mission& mission = m.session.mission();
  const int loc = mission.location_index();
  if (!vision_active(mission.state()) || loc < 0 || loc >= static_cast<int>(m.pipelines.size())) {
    ++m.counts.frames_idle;
    return {};
  }
  const std::optional<NavState> nav = m.nav_at(capture_us, now_us);
  std::optional<Eigen::Quaterniond> attitude;
  if (nav) attitude = nav->world_from_body;
  Pipeline& pipeline = m.pipelines[static_cast<std::size_t>(loc)];
  ++m.counts.frames_processed;
  const FrameResult r = pipeline.process(gray, capture_us, attitude);
  if (!r.ok()) {
    if (m.frame_log) write_frame_line(*m.frame_log, capture_us, mission.state(), loc, r, nav, {});
    return {};
  }

  std::vector<uint8_t> out;
  if (m.streaming && m.stream_location == loc) {
    if (m.link.landing_target(pad_measurement(r, pipeline.pad()), now_us, m.endpoint)) {
      ++m.counts.landing_targets;
    }
    out = m.endpoint.take_output();
  }
  if (mission.state() == mission::State::kRegister && m.registrar.active()) {
    // The camera pose cancels out of the registration; the attitude only
    // hints the structure pads' normal (level pads: NED down).
    std::optional<Eigen::Vector3d> normal_camera;
    if (nav) {
      normal_camera =
          m.config.mount.rotation_body_from_camera.transpose() *
          (nav->world_from_body.toRotationMatrix().transpose() * Eigen::Vector3d::UnitZ());
    }
    m.registrar.add_frame(gray, pipeline.calibration(), isometry(r.estimate.pose), normal_camera);
  }
  if (!nav) {
    ++m.counts.poses_without_nav;
    if (m.frame_log) write_frame_line(*m.frame_log, capture_us, mission.state(), loc, r, nav, {});
    return out;
  }
  const Eigen::Matrix3d world_from_body = nav->world_from_body.toRotationMatrix();
  const Eigen::Vector3d pad_ned =
      nav->pos_ned_m + world_from_body * (m.config.mount.lever_arm_body_m + r.landing_point_body_m);
  if (m.frame_log)
    write_frame_line(*m.frame_log, capture_us, mission.state(), loc, r, nav, pad_ned);
  const Eigen::Matrix3d world_from_pad = world_from_body * r.pad_in_body.toRotationMatrix();
  mission::PadObservation o;
  o.capture_time_us = static_cast<std::uint64_t>(std::max<int64_t>(capture_us, 0));
  o.tag_ids = r.estimate.tag_ids;
  o.pad_pos_ned_m = {static_cast<float>(pad_ned.x()), static_cast<float>(pad_ned.y()),
                     static_cast<float>(pad_ned.z())};
  o.pad_yaw_rad = static_cast<float>(std::atan2(world_from_pad(1, 0), world_from_pad(0, 0)));
  m.pads.push_back(o);
  ++m.counts.poses;
  return out;
}

void MissionCompanion::Impl::step(int64_t now_us) {
  mission::CompanionState cs;
  cs.pads.swap(pads);
  cs.last_frame_us = static_cast<std::uint64_t>(std::max<int64_t>(last_frame_us, 0));
  cs.time_synced = link.timesync().estimate(now_us).source == ClockSource::kTimesync;
  cs.autopilot = mission_autopilot(link.streams().profile());
  cs.start_requested = config.auto_start && !start_sent;
  start_sent = true;
  cs.abort_requested = abort_requested;
  cs.measurement_done = measurement_done;
  cs.layout_order.swap(layout_order);
  abort_requested = false;
  measurement_done = false;
  cs.events.swap(events_in);
  const mission::TickResult r = session.tick(
      static_cast<std::uint64_t>(std::max<int64_t>(now_us, 0)), rx, cs, endpoint.encoder());
  rx.clear();
  endpoint.append_encoded(r.bytes);
  for (const mission::LandingTargetStreamIntent& s : r.landing_target_stream) {
    streaming = s.enable;
    stream_location = s.location_index;
  }
  for (const std::string& e : r.events)
    events_out.push_back(config.vehicle.name + " " + e);
  follow_registration(now_us);
}

void MissionCompanion::Impl::follow_registration(int64_t now_us) {
  const mission::Mission& mission = session.mission();
  const bool hovering = mission.state() == mission::State::kRegister;
  if (hovering && !registrar.active()) {
    const auto i = static_cast<std::size_t>(mission.location_index());
    const PadLayout& target = config.location_pads[i];
    registrar.begin(config.vehicle.config.locations[i].name, target.name);
  } else if (!hovering && registrar.active()) {
    if (auto rec = registrar.end()) {
      session.log().record_registration(static_cast<std::uint64_t>(std::max<int64_t>(now_us, 0)),
                                        *rec);
      registrations.push_back(*rec);
      ++counts.registrations;
    }
  }
}

std::vector<uint8_t> MissionCompanion::tick(int64_t now_us) {
  Impl& m = *impl_;
  m.link.poll(now_us, m.endpoint);
  m.plnd.poll(now_us, m.link, m.endpoint);
  for (const std::string& r : m.link.take_stream_reports())
    if (m.console_out) *m.console_out << m.config.vehicle.name << ": " << r << "\n";
  for (const std::string& r : m.endpoint.take_signing_reports())
    if (m.console_out) *m.console_out << m.config.vehicle.name << ": " << r << "\n";
  for (const std::string& r : m.plnd.take_reports())
    if (m.console_out) *m.console_out << m.config.vehicle.name << ": " << r << "\n";
  if (!m.next_step_us || now_us >= *m.next_step_us) {
    m.next_step_us = now_us + m.config.mission_period_us;
    m.step(now_us);
  }
  return m.endpoint.take_output();
}

void MissionCompanion::on_event(const std::string& event) {
  impl_->events_in.push_back(event);
}

std::vector<std::string> MissionCompanion::take_events() {
  std::vector<std::string> out;
  out.swap(impl_->events_out);
  return out;
}

void MissionCompanion::request_abort() {
  impl_->abort_requested = true;
}

void MissionCompanion::report_measurement_done() {
  impl_->measurement_done = true;
}

void MissionCompanion::give_layout_order(mission::LayoutOrder order) {
  impl_->layout_order = std::move(order);
}

bool MissionCompanion::finished() const {
  return impl_->session.mission().finished();
}

mission::MissionSummary MissionCompanion::finish(
    int64_t now_us, const std::vector<std::optional<float>>& landing_error_m) {
  Impl& m = *impl_;
  if (m.registrar.active()) {
    if (auto rec = m.registrar.end()) {
      m.session.log().record_registration(static_cast<std::uint64_t>(std::max<int64_t>(now_us, 0)),
                                          *rec);
      m.registrations.push_back(*rec);
      ++m.counts.registrations;
    }
  }
  return m.session.finish(static_cast<std::uint64_t>(std::max<int64_t>(now_us, 0)),
                          landing_error_m);
}

MissionCompanionHealth MissionCompanion::health(int64_t now_us) const {
  const Impl& m = *impl_;
  MissionCompanionHealth h = m.counts;
  h.fc_alive = m.link.fc_alive(now_us);
  h.clock = m.link.timesync().estimate(now_us);
  h.state = m.session.mission().state();
  h.location_index = m.session.mission().location_index();
  if (h.location_index >= 0 && h.location_index < static_cast<int>(m.pipelines.size())) {
    h.pipeline = m.pipelines[static_cast<std::size_t>(h.location_index)].counters();
  }
  h.link = m.link.counters();
  h.signing = m.endpoint.signing_health();
  h.autopilot = m.link.streams().profile();
  h.holding = m.link.holding();
  h.hold = m.link.hold().counters();
  for (const PlndFinding& f : m.plnd.findings())
    h.plnd_wrong.push_back(f.rule.name);
  h.missing_streams = m.link.streams().missing();
  return h;
}

const mission::Mission& MissionCompanion::mission() const {
  return impl_->session.mission();
}
const MissionCompanionConfig& MissionCompanion::config() const {
  return impl_->config;
}
const Endpoint& MissionCompanion::endpoint() const {
  return impl_->endpoint;
}
const LinkCore& MissionCompanion::link() const {
  return impl_->link;
}
const PlndCheck& MissionCompanion::plnd() const {
  return impl_->plnd;
}

const NavHistory& MissionCompanion::nav() const {
  return impl_->nav;
}
const std::vector<SensorRegistration>& MissionCompanion::registrations() const {
  return impl_->registrations;
}

}  // namespace perch::companion
