// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/mission.hpp"

#include "mission_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace perch::mission {

using detail::fixed;
using detail::us;
using detail::uses_setpoint;

const char* to_string(State state) {
  switch (state) {
    case State::kIdle:
      return "IDLE";
    case State::kPreflight:
      return "PREFLIGHT";
    case State::kArming:
      return "ARMING";
    case State::kTakingOff:
      return "TAKING_OFF";
    case State::kTransit:
      return "TRANSIT";
    case State::kSearch:
      return "SEARCH";
    case State::kApproach:
      return "APPROACH";
    case State::kAlignYaw:
      return "ALIGN_YAW";
    case State::kRegister:
      return "REGISTER";
    case State::kPrecisionLand:
      return "PRECISION_LAND";
    case State::kReacquire:
      return "REACQUIRE";
    case State::kLanded:
      return "LANDED";
    case State::kReplan:
      return "REPLAN";
    case State::kLinkLost:
      return "LINK_LOST";
    case State::kReturnHome:
      return "RETURN_HOME";
    case State::kLanding:
      return "LANDING";
    case State::kDone:
      return "DONE";
    case State::kAborted:
      return "ABORTED";
  }
  return "?";
}

const char* to_string(LayoutOrder::Action action) {
  switch (action) {
    case LayoutOrder::Action::kStay:
      return "stay";
    case LayoutOrder::Action::kMove:
      return "move";
    case LayoutOrder::Action::kFinish:
      return "finish";
  }
  return "?";
}

const char* to_string(LocationOutcome::Result result) {
  switch (result) {
    case LocationOutcome::Result::kPending:
      return "pending";
    case LocationOutcome::Result::kLanded:
      return "landed";
    case LocationOutcome::Result::kRegistered:
      return "registered";
    case LocationOutcome::Result::kSkipped:
      return "skipped";
  }
  return "?";
}

Mission::Mission(MissionConfig config, int first_location,
                 const std::vector<std::string>& finished_as)
    : config_(std::move(config)),
      tracker_(us(config_.failsafe.ack_timeout_s), config_.failsafe.command_retries),
      first_location_(std::max(0, first_location)),
      outcomes_(config_.locations.size()) {
  for (int i = 0; i < first_location_ && i < static_cast<int>(outcomes_.size()); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const std::string how = k < finished_as.size() ? finished_as[k] : "";
    outcomes_[k].result = how == "landed"       ? LocationOutcome::Result::kLanded
                          : how == "registered" ? LocationOutcome::Result::kRegistered
                                                : LocationOutcome::Result::kSkipped;
    outcomes_[k].reason = "before restart";
  }
}

StepOutput Mission::step(std::uint64_t now_us, const StepInput& input) {
  StepOutput out;
  in_ = &input;
  out_ = &out;
  if (last_step_us_ == 0 || now_us < last_step_us_) last_step_us_ = now_us;
  now_us_ = now_us;

  if (awaited_mode_ && in_->vehicle.custom_mode == static_cast<std::uint32_t>(*awaited_mode_)) {
    expected_mode_ = awaited_mode_;
    awaited_mode_.reset();
  }
  for (const std::string& e : in_->events) {
    if (std::find(seen_events_.begin(), seen_events_.end(), e) == seen_events_.end()) {
      seen_events_.push_back(e);
    }
  }
  ingest_pads();
  global_failsafes();
  // A transition runs the new state's entry at once (bounded: entries that
  // transition again are rare and never cyclic within one step).
  for (int i = 0; i < 4; ++i) {
    const State before = state_;
    const std::uint64_t entries_before = entries_;
    run_state();
    if (state_ == before && entries_ == entries_before) break;
  }

  if (setpoint_ned_m_ &&
      (setpoint_dirty_ || now_us_ - last_setpoint_sent_us_ >= us(config_.setpoint_period_s))) {
    out.intents.push_back(
        PositionTargetIntent{*setpoint_ned_m_, setpoint_vel_ned_mps_, setpoint_yaw_rad_});
    last_setpoint_sent_us_ = now_us_;
    setpoint_dirty_ = false;
  }
  last_step_us_ = now_us_;
  in_ = nullptr;
  out_ = nullptr;
  return out;
}

// ---- helpers ---------------------------------------------------------------

void Mission::enter(State next, const std::string& event) {
  out_->transitions.push_back(Transition{now_us_, state_, next, location_, event});
  std::string text = std::string(to_string(next));
  if (location_ >= 0) text += " L" + std::to_string(location_ + 1);
  text += ": " + event;
  const bool bad = next == State::kAborted || next == State::kLinkLost || next == State::kLanding;
  emit_status(bad ? Severity::kCritical : Severity::kInfo, text);
  if (next == State::kDone) out_->events.emplace_back("done");
  if (next == State::kAborted) out_->events.emplace_back("aborted");
  state_ = next;
  state_entry_us_ = now_us_;
  ++entries_;
  step_ = std::monostate{};
  settle_since_us_ = 0;
  tracker_.clear();
  if (!uses_setpoint(next)) setpoint_ned_m_.reset();
}

void Mission::emit_status(Severity severity, const std::string& text) {
  // Emplaced: GCC 12 reports push_back of a variant temporary holding a
  // std::string alternative as maybe-uninitialized (see mission_failsafe.cpp).
  out_->intents.emplace_back(std::in_place_type<StatusTextIntent>,
                             StatusTextIntent{severity, text});
}

void Mission::abort(const std::string& why) {
  abort_reason_ = why;
  skip_pending(why);
  enter(State::kAborted, why);
}

void Mission::skip_location(int index, const std::string& why) {
  LocationOutcome& o = outcomes_[static_cast<std::size_t>(index)];
  o.result = LocationOutcome::Result::kSkipped;
  o.reason = why;
  o.leave_time_us = now_us_;
  out_->events.push_back("skipped " + config_.locations[static_cast<std::size_t>(index)].name);
}

void Mission::skip_pending(const std::string& why) {
  for (std::size_t i = 0; i < outcomes_.size(); ++i) {
    if (outcomes_[i].result == LocationOutcome::Result::kPending) {
      skip_location(static_cast<int>(i), why);
    }
  }
}

namespace {

// "V skipped L" for an awaited "V landed L", "V left L" or "V registered L"
// (the milestones a location of vehicle V reaches, or not); empty otherwise.
std::string skipped_counterpart(const std::string& wanted) {
  const std::size_t first = wanted.find(' ');
  const std::size_t last = wanted.rfind(' ');
  if (first == std::string::npos || last == first) return {};
  const std::string verb = wanted.substr(first + 1, last - first - 1);
  if (verb != "landed" && verb != "left" && verb != "registered") return {};
  return wanted.substr(0, first) + " skipped" + wanted.substr(last);
}

}  // namespace

Mission::Gate Mission::gate(int index) {
  const std::string& wanted = config_.locations[static_cast<std::size_t>(index)].wait_for;
  auto seen = [&](const std::string& e) {
    return std::find(seen_events_.begin(), seen_events_.end(), e) != seen_events_.end();
  };
  if (wanted.empty() || seen(wanted)) {
    gate_wait_since_us_ = 0;
    return Gate::kOpen;
  }
  const std::string never = skipped_counterpart(wanted);
  if (!never.empty() && seen(never)) {
    gate_wait_since_us_ = 0;
    return Gate::kNever;
  }
  if (gate_wait_since_us_ == 0) {
    gate_wait_since_us_ = now_us_;
    emit_status(Severity::kInfo, "waiting for '" + wanted + "'");
  }
  if (now_us_ - gate_wait_since_us_ > us(config_.limits.wait_event_s)) {
    gate_wait_since_us_ = 0;
    return Gate::kTimedOut;
  }
  return Gate::kWait;
}

std::string Mission::never_text(int index) const {
  const std::string& wanted = config_.locations[static_cast<std::size_t>(index)].wait_for;
  return "'" + wanted + "' cannot come: " + skipped_counterpart(wanted);
}

std::string Mission::waited_text(int index) const {
  return "waited " + fixed(static_cast<double>(config_.limits.wait_event_s), 0) + " s for '" +
         config_.locations[static_cast<std::size_t>(index)].wait_for + "'";
}

void Mission::send_tracked(const Intent& intent) {
  if (const auto* m = std::get_if<SetModeIntent>(&intent)) {
    awaited_mode_ = m->mode;
    expected_mode_.reset();
  }
  tracker_.send(intent, now_us_, out_->intents);
}

CommandTracker::Status Mission::track(bool confirmed) {
  return tracker_.update(now_us_, in_->acks, confirmed, out_->intents);
}

bool Mission::mode_is(CopterMode mode) const {
  return in_->vehicle.custom_mode == static_cast<std::uint32_t>(mode);
}

bool Mission::link_ok() const {
  const std::uint64_t last = in_->link.last_heartbeat_us;
  return last != 0 &&
         (now_us_ <= last || now_us_ - last <= us(config_.failsafe.heartbeat_timeout_s));
}

bool Mission::pad_fresh() const {
  return pad_last_seen_us_ != 0 &&
         (now_us_ <= pad_last_seen_us_ ||
          now_us_ - pad_last_seen_us_ <= us(config_.failsafe.target_lost_s));
}

bool Mission::pad_confirmed() const {
  return pad_fresh() && pad_consecutive_ >= config_.detections_to_confirm;
}

bool Mission::acquisition_gate_on() const {
  switch (config_.acquisition.mode) {
    case GateMode::kOn:
      return true;
    case GateMode::kOff:
      return false;
    case GateMode::kAuto:
      break;
  }
  const Autopilot a = in_->link.autopilot;
  return a != Autopilot::kPerch && a != Autopilot::kPx4;
}

float Mission::pad_tracked_s() const {
  if (track_last_us_ == 0 ||
      (now_us_ > track_last_us_ && now_us_ - track_last_us_ > us(config_.acquisition.max_gap_s)))
    return 0.0F;
  return static_cast<float>(track_last_us_ - track_start_us_) * 1e-6F;
}

bool Mission::airborne_state() const {
  switch (state_) {
    case State::kTakingOff:
    case State::kTransit:
    case State::kSearch:
    case State::kApproach:
    case State::kAlignYaw:
    case State::kRegister:
    case State::kPrecisionLand:
    case State::kReacquire:
    case State::kLinkLost:
    case State::kReturnHome:
    case State::kLanding:
      return true;
    default:
      return false;
  }
}

Vec3f Mission::position() const {
  return in_->vehicle.pos_ned_m.value_or(Vec3f{0, 0, 0});
}

float Mission::elapsed_s() const {
  return static_cast<float>(now_us_ - state_entry_us_) * 1e-6F;
}

float Mission::dt_s() const {
  return std::min(0.5F, static_cast<float>(now_us_ - last_step_us_) * 1e-6F);
}

Vec3f Mission::hover_point_over_pad() const {
  const Vec3f& m = pad_->pad_pos_ned_m;
  return {m[0], m[1], m[2] - config_.approach_height_m};
}

float Mission::height_over_pad_m() const {
  return pad_->pad_pos_ned_m[2] - position()[2];
}

void Mission::init_setpoint_if_needed() {
  if (setpoint_ned_m_) return;
  setpoint_ned_m_ = position();
  setpoint_vel_ned_mps_ = {0, 0, 0};
  setpoint_yaw_rad_ = hold_yaw_rad_;
  setpoint_dirty_ = true;
}

void Mission::slew_setpoint_toward(const Vec3f& target, float speed_mps, float yaw_rad) {
  init_setpoint_if_needed();
  Vec3f& sp = *setpoint_ned_m_;
  setpoint_yaw_rad_ = yaw_rad;
  setpoint_vel_ned_mps_ = {0, 0, 0};
  const float max_lead_m = 2.0F * config_.tolerance.waypoint_m + 0.5F;
  if (distance_m(position(), sp) > max_lead_m) return;  // let the vehicle catch up
  const float d = distance_m(target, sp);
  const float step = speed_mps * dt_s();
  if (d <= step || d <= 0.0F) {
    sp = target;
    return;
  }
  for (int k = 0; k < 3; ++k) {
    const float u = (target[k] - sp[k]) / d;
    sp[k] += u * step;
    setpoint_vel_ned_mps_[k] = u * speed_mps;
  }
}

void Mission::follow_path() {
  path_.advance(dt_s(), position());
  setpoint_ned_m_ = path_.setpoint_ned_m();
  setpoint_vel_ned_mps_ = path_.velocity_ned_mps();
  setpoint_yaw_rad_ = hold_yaw_rad_;
}

bool Mission::path_done() const {
  return path_.at_end() &&
         distance_m(position(), path_.setpoint_ned_m()) <= config_.tolerance.waypoint_m;
}

bool Mission::settled(bool inside) {
  if (!inside) {
    settle_since_us_ = 0;
    return false;
  }
  if (settle_since_us_ == 0) settle_since_us_ = now_us_;
  return now_us_ - settle_since_us_ >= us(config_.tolerance.settle_s);
}

void Mission::ingest_pads() {
  if (location_ < 0 || location_ >= static_cast<int>(config_.locations.size())) return;
  const std::vector<int>& wanted = config_.locations[static_cast<std::size_t>(location_)].tag_ids;
  for (const PadObservation& obs : in_->pads) {
    // Only a solve made entirely from the wanted pad's tags counts: another
    // pad in view (a neighbour on the beam, another UAV's top tag) is ignored.
    const bool ours =
        !obs.tag_ids.empty() && std::all_of(obs.tag_ids.begin(), obs.tag_ids.end(), [&](int id) {
          return std::find(wanted.begin(), wanted.end(), id) != wanted.end();
        });
    if (!ours) {
      ++ignored_observations_;
      continue;
    }
    if (pad_last_seen_us_ != 0 && obs.capture_time_us > pad_last_seen_us_ &&
        obs.capture_time_us - pad_last_seen_us_ > us(config_.failsafe.target_lost_s)) {
      pad_consecutive_ = 0;
    }
    ++pad_consecutive_;
    // The unbroken run of detections the acquisition gate asks for.
    if (track_last_us_ == 0 ||
        (obs.capture_time_us > track_last_us_ &&
         obs.capture_time_us - track_last_us_ > us(config_.acquisition.max_gap_s))) {
      track_start_us_ = obs.capture_time_us;
    }
    track_last_us_ = std::max(track_last_us_, obs.capture_time_us);
    pad_ = obs;
    pad_last_seen_us_ = std::max(pad_last_seen_us_, obs.capture_time_us);
  }
}

// ---- states ----------------------------------------------------------------

void Mission::run_state() {
  switch (state_) {
    case State::kIdle:
      if (in_->start_requested) enter(State::kPreflight, "start requested");
      return;
    case State::kPreflight:
      return run_preflight();
    case State::kArming:
      return run_arming();
    case State::kTakingOff:
      return run_taking_off();
    case State::kTransit:
      return run_transit();
    case State::kSearch:
      return run_search();
    case State::kApproach:
      return run_approach();
    case State::kAlignYaw:
      return run_align_yaw();
    case State::kRegister:
      return run_register();
    case State::kPrecisionLand:
      return run_precision_land();
    case State::kReacquire:
      return run_reacquire();
    case State::kLanded:
      return run_landed();
    case State::kReplan:
      return run_replan();
    case State::kLinkLost:
      return run_link_lost();
    case State::kReturnHome:
      return run_return_home();
    case State::kLanding:
      return run_landing();
    case State::kDone:
    case State::kAborted:
      return;
  }
}

void Mission::start_location(int index) {
  location_ = index;
  pad_.reset();
  pad_last_seen_us_ = 0;
  pad_consecutive_ = 0;
  track_start_us_ = track_last_us_ = 0;
  search_deadline_us_ = 0;
  land_retries_used_ = 0;
  LocationOutcome& o = outcomes_[static_cast<std::size_t>(index)];
  o.start_time_us = now_us_;
  o.battery_start_pct = in_->vehicle.battery_remaining_pct;
  enter(State::kTransit, "to " + config_.locations[static_cast<std::size_t>(index)].name);
}

void Mission::location_failed(const std::string& why) {
  skip_location(location_, why);
  LocationOutcome& o = outcomes_[static_cast<std::size_t>(location_)];
  o.pad_estimate_ned_m = pad_ ? std::optional<Vec3f>(pad_->pad_pos_ned_m) : std::nullopt;
  out_->intents.emplace_back(std::in_place_type<LandingTargetStreamIntent>,
                             LandingTargetStreamIntent{false, -1});
  const int next = location_ + 1;
  if (config_.failsafe.location_failed == LocationFailedAction::kReturnHome ||
      next >= static_cast<int>(config_.locations.size())) {
    skip_pending("mission ended after " +
                 config_.locations[static_cast<std::size_t>(location_)].name + " failed");
    enter(State::kReturnHome, why);
    return;
  }
  emit_status(
      Severity::kWarning,
      "skipping " + config_.locations[static_cast<std::size_t>(location_)].name + ": " + why);
  start_location(next);
}

void Mission::run_transit() {
  if (elapsed_s() > config_.limits.transit_s) return enter(State::kReturnHome, "transit timed out");
  if (at(TransitStep::kRequestGuided)) init_setpoint_if_needed();
  if (at(TransitStep::kRequestGuided) || at(TransitStep::kAwaitGuided)) {
    const auto st = ensure_guided(TransitStep::kGate);
    if (st == CommandTracker::Status::kFailed) {
      return enter(State::kReturnHome, tracker_.failure_reason());
    }
    if (st != CommandTracker::Status::kAccepted) return;
  }
  if (at(TransitStep::kGate)) {
    // Hover where we are while the location waits for another vehicle.
    const Gate g = gate(location_);
    if (g == Gate::kTimedOut) return location_failed(waited_text(location_));
    if (g == Gate::kNever) return location_failed(never_text(location_));
    if (g == Gate::kWait) {
      setpoint_vel_ned_mps_ = {0, 0, 0};
      state_entry_us_ = now_us_;  // the transit limit starts when the transit does
      return;
    }
  }
  if (at(TransitStep::kGate)) {
    // Climb vertically first, then fly level: never cut across the structure low.
    const Vec3f p = *setpoint_ned_m_;
    const Vec3f& c = config_.locations[static_cast<std::size_t>(location_)].approx_pos_ned_m;
    const float z = -config_.search_height_m;
    path_ = PathFollower({p, {p[0], p[1], z}, {c[0], c[1], z}}, config_.transit_speed_mps,
                         2.0F * config_.tolerance.waypoint_m + 0.5F);
    go(TransitStep::kFlyPath);
  }
  follow_path();
  if (pad_confirmed()) return enter(State::kApproach, "pad seen in transit");
  if (path_done()) enter(State::kSearch, "at search area");
}

void Mission::run_search() {
  if (at(SearchStep::kStart)) {
    init_setpoint_if_needed();
    if (search_deadline_us_ == 0) search_deadline_us_ = now_us_ + us(config_.limits.search_s);
    go(SearchStep::kPlanPattern);
  }
  if (now_us_ >= search_deadline_us_) {
    return location_failed("pad not found in " +
                           fixed(static_cast<double>(config_.limits.search_s), 0) + " s");
  }
  if (at(SearchStep::kPlanPattern) || path_done()) {
    // (Re)start the pattern from where the setpoint is; it repeats until the
    // location's search time is spent.
    const Location& loc = config_.locations[static_cast<std::size_t>(location_)];
    std::vector<Vec3f> points{*setpoint_ned_m_};
    const std::vector<Vec3f> pattern =
        search_waypoints(config_.search, loc.approx_pos_ned_m, config_.search_height_m);
    points.insert(points.end(), pattern.begin(), pattern.end());
    path_ = PathFollower(std::move(points), config_.search_speed_mps,
                         2.0F * config_.tolerance.waypoint_m + 0.5F);
    go(SearchStep::kFlyPattern);
  }
  follow_path();
  if (pad_confirmed()) enter(State::kApproach, "pad found");
}

}  // namespace perch::mission
