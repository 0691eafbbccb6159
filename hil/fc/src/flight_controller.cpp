// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/flight_controller.hpp"

#include <cmath>

namespace perch::fc {
namespace {

constexpr uint8_t kSeverityWarning = 4;
constexpr uint8_t kSeverityNotice = 5;
constexpr uint8_t kSeverityInfo = 6;

}  // namespace

std::string_view to_string(CommandResult r) {
  switch (r) {
    case CommandResult::accepted:
      return "accepted";
    case CommandResult::temporarily_rejected:
      return "temporarily rejected";
    case CommandResult::denied:
      return "denied";
    case CommandResult::unsupported:
      return "unsupported";
    case CommandResult::failed:
      return "failed";
  }
  return "unknown";
}

FlightController::FlightController(const FcParams& p)
    : p_(p),
      mixer_(p.frame, p.output),
      att_(p.attitude),
      pos_(p.position),
      land_(p.land_detector),
      touchdown_(p.touchdown),
      out_(mixer_.idle(false)) {
  status_.thr_hover = pos_.thr_hover();
}

void FlightController::text(uint8_t severity, std::string t) {
  texts_.push_back({severity, std::move(t)});
  while (texts_.size() > 32)
    texts_.pop_front();
}

void FlightController::notify(uint8_t severity, std::string t) {
  text(severity, std::move(t));
}

std::vector<StatusText> FlightController::take_status_texts() {
  std::vector<StatusText> out(texts_.begin(), texts_.end());
  texts_.clear();
  return out;
}

void FlightController::hold_here() {
  targets_.hold(in_);
}

FlightMode& FlightController::active_mode() {
  switch (status_.mode) {
    case Mode::stabilize:
      return stabilize_;
    case Mode::guided:
      return guided_;
    case Mode::loiter:
      return loiter_;
    case Mode::rtl:
      return rtl_;
    case Mode::land:
      return land_mode_;
  }
  return stabilize_;
}

const FlightMode& FlightController::active_mode() const {
  return const_cast<FlightController*>(this)->active_mode();
}

void FlightController::enter_mode(Mode m) {
  status_.mode = m;
  hold_here();
  guided_.reset();
  rtl_.reset();
  if (m == Mode::rtl)
    targets_.pos_ned_m.z() = std::min(in_.pos_ned_m.z(), status_.home_ned_m.z() - p_.rtl_alt_m);
  text(kSeverityInfo, "Mode " + std::string(to_string(m)));
}

CommandResult FlightController::set_mode(Mode m) {
  if (m != Mode::stabilize && !in_.nav_healthy) return CommandResult::denied;
  if (m == status_.mode) return CommandResult::accepted;
  enter_mode(m);
  return CommandResult::accepted;
}

CommandResult FlightController::arm() {
  if (status_.armed) return CommandResult::accepted;
  if (!allows_arming(status_.mode)) {
    text(kSeverityWarning, "Arm: Mode not armable");
    return CommandResult::denied;
  }
  if (!in_.nav_healthy) {
    text(kSeverityWarning, "Arm: Need Position Estimate");
    return CommandResult::denied;
  }
  status_.armed = true;
  status_.home_ned_m = in_.pos_ned_m;
  landed_idle_s_ = 0;
  crash_timer_s_ = 0;
  flying_ = false;
  land_.set_landed(true);
  hold_here();
  text(kSeverityInfo, "Arming motors");
  return CommandResult::accepted;
}

CommandResult FlightController::disarm(bool force) {
  if (!status_.armed) return CommandResult::accepted;
  if (flying_ && !force) {
    text(kSeverityWarning, "Disarm: vehicle is flying");
    return CommandResult::denied;
  }
  status_.armed = false;
  flying_ = false;
  guided_.reset();
  text(kSeverityInfo, "Disarming motors");
  return CommandResult::accepted;
}

CommandResult FlightController::takeoff(double alt_m) {
  if (status_.mode != Mode::guided || !status_.armed) return CommandResult::denied;
  if (flying_) return CommandResult::failed;
  if (!(alt_m > 0) || !std::isfinite(alt_m)) return CommandResult::denied;
  hold_here();
  targets_.pos_ned_m.z() = status_.home_ned_m.z() - alt_m;
  guided_.start_takeoff();
  text(kSeverityInfo, "Takeoff to " + std::to_string(alt_m).substr(0, 5) + " m");
  return CommandResult::accepted;
}

CommandResult FlightController::set_guided_position(const Eigen::Vector3d& pos,
                                                    std::optional<double> yaw) {
  if (status_.mode != Mode::guided) return CommandResult::denied;
  if (!flying_ && !guided_.taking_off()) return CommandResult::temporarily_rejected;
  if (!pos.allFinite()) return CommandResult::denied;
  targets_.pos_ned_m = pos;
  if (yaw) targets_.yaw_rad = wrap_pi(*yaw);
  guided_.set_position();
  return CommandResult::accepted;
}

CommandResult FlightController::set_guided_velocity(const Eigen::Vector3d& vel,
                                                    std::optional<double> yaw) {
  if (status_.mode != Mode::guided) return CommandResult::denied;
  if (!flying_) return CommandResult::temporarily_rejected;
  if (!vel.allFinite()) return CommandResult::denied;
  targets_.vel_ned_mps = vel;
  if (yaw) targets_.yaw_rad = wrap_pi(*yaw);
  guided_.set_velocity(in_.time_us);
  return CommandResult::accepted;
}

double FlightController::land_descent_mps() const {
  const double height = in_.range_m ? *in_.range_m : status_.home_ned_m.z() - in_.pos_ned_m.z();
  return height > p_.land_alt_low_m ? p_.position.speed_dn_mps : p_.land_speed_mps;
}

const std::vector<double>& FlightController::update(const FcInput& in) {
  double dt = 0.0025;
  if (have_time_ && in.time_us > in_.time_us)
    dt = constrain((in.time_us - in_.time_us) * 1e-6, 1e-4, 0.1);
  in_ = in;
  have_time_ = true;
  status_.time_us = in.time_us;
  status_.precland_active = false;

  if (!status_.armed) {
    out_ = mixer_.idle(false);
    status_.landed_state = LandedState::on_ground;
    status_.throttle = 0;
    return out_;
  }
  const bool wants_flight = (status_.mode == Mode::guided && guided_.taking_off()) ||
                            (status_.mode == Mode::stabilize && pilot_.throttle > 0.05);
  if (!flying_ && wants_flight) {
    flying_ = true;
    land_.set_landed(false);
    att_.reset();
    pos_.reset_xy();
    pos_.reset_z(pos_.thr_hover());
    touchdown_.reset();
  }
  if (!flying_) {
    out_ = mixer_.idle(true);
    status_.throttle = 0;
    status_.landed_state = LandedState::on_ground;
    landed_idle_s_ += dt;
    if (status_.mode == Mode::land || status_.mode == Mode::rtl) {
      disarm(true);
    } else if (landed_idle_s_ >= p_.disarm_delay_s) {
      text(kSeverityNotice, "Auto disarm: landed");
      disarm(true);
    }
    return out_;
  }
  landed_idle_s_ = 0;
  run_flight(dt);
  if (crash_check(dt)) return out_;

  const bool lower = mixer_.limits().throttle_lower;
  if (land_.update(lower, in_.accel_ned_mps2, in_.gyro_body_radps, in_.vel_ned_mps.z(), dt)) {
    flying_ = false;
    out_ = mixer_.idle(true);
    text(kSeverityInfo, "Land complete");
    if (status_.mode == Mode::land || status_.mode == Mode::rtl) disarm(true);
    status_.landed_state = LandedState::on_ground;
    return out_;
  }
  if (active_mode().taking_off())
    status_.landed_state = LandedState::takeoff;
  else if (active_mode().landing())
    status_.landed_state = LandedState::landing;
  else
    status_.landed_state = LandedState::in_air;
  return out_;
}

bool FlightController::crash_check(double dt) {
  // ArduCopter's crash check (crash_check.cpp): in an automatic mode, the
  // attitude has been more than CRASH_CHECK_ANGLE_DEVIATION_DEG 30° off its
  // target for CRASH_CHECK_TRIGGER_SEC 2 s without moving fast (a vehicle on
  // its side or back on the ground, or hung in a structure): disarm, so the
  // motors do not run on a wreck. The angle is between the target's and the
  // body's thrust axes.
  const Eigen::Vector3d z_body = in_.q_ned_body * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z_tgt = status_.attitude_target * Eigen::Vector3d::UnitZ();
  const double err_rad = std::acos(constrain(z_body.dot(z_tgt), -1.0, 1.0));
  const bool candidate = status_.mode != Mode::stabilize && err_rad > p_.crash_angle_rad &&
                         in_.vel_ned_mps.norm() < p_.crash_speed_max_mps;
  crash_timer_s_ = candidate ? crash_timer_s_ + dt : 0.0;
  if (crash_timer_s_ < p_.crash_trigger_s) return false;
  crash_timer_s_ = 0;
  ++status_.crash_disarms;
  text(kSeverityWarning, "Crash: Disarming");
  disarm(true);
  out_ = mixer_.idle(false);
  status_.landed_state = LandedState::on_ground;
  status_.throttle = 0;
  return true;
}

bool FlightController::touchdown_update(const ModeDemand& d, double dt) {
  // Touchdown suspected (touchdown.hpp): in a landing, the vehicle stopped
  // sinking against the commanded descent while the rotors carry well under
  // its weight and it does not fall as free air would make it. The
  // horizontal controller then only levels and the collective spools down.
  TouchdownInput td;
  td.landing = active_mode().landing();
  td.descent_cmd_mps = d.vel_ff_down_mps;
  td.vel_down_mps = in_.vel_ned_mps.z();
  td.accel_down_mps2 = in_.accel_ned_mps2.z();
  td.thrust_frac = status_.throttle / std::max(pos_.thr_hover(), 0.05);
  td.tilt_rad = std::acos(constrain(in_.q_ned_body.toRotationMatrix()(2, 2), -1.0, 1.0));
  td.rate_radps = in_.gyro_body_radps.norm();
  td.land_detector_maybe = land_.maybe_landed();
  return touchdown_.update(td, dt);
}

void FlightController::run_flight(double dt) {
  const Eigen::Vector3d& p = in_.pos_ned_m;
  const Eigen::Vector3d& v = in_.vel_ned_mps;
  ModeContext ctx{in_, p_,       status_.home_ned_m, land_sp_, land_descent_mps(),
                  dt,  targets_, mode_events_};
  const ModeDemand dem = active_mode().run(ctx);
  for (std::string& e : mode_events_)
    text(kSeverityInfo, std::move(e));
  mode_events_.clear();
  status_.precland_active = dem.precland_active;
  const std::optional<Eigen::Vector2d>& pxy = dem.pos_ne_m;
  const std::optional<double>& pz = dem.pos_down_m;
  const double vzff = dem.vel_ff_down_mps;

  const bool soft = touchdown_update(dem, dt);

  double thrust;
  Eigen::Quaterniond q_tgt;
  if (soft) {
    // Feet on the ground (ArduCopter's land_complete_maybe: soften the
    // position controller, relax the attitude): level the vehicle and unload
    // the rotors quickly. Leaning to hold zero velocity with a foot on the
    // ground pivots the frame about that foot and walks it downwind; level
    // and with the weight on its feet, friction (μ·m·g ≈ 16 N on the X8)
    // holds it against the wind's drag (≈ 1–5 N).
    pos_.reset_xy();
    q_tgt = attitude_for_accel(Eigen::Vector2d::Zero(), targets_.yaw_rad, p_.position.lean_max_rad);
    const double z_out =
        pos_.update_z(std::nullopt, vzff, p.z(), v.z(), in_.accel_ned_mps2.z(), dt,
                      mixer_.limits().throttle_lower, mixer_.limits().throttle_upper);
    thrust = std::min(z_out, status_.throttle - pos_.thr_hover() * dt / p_.touchdown_spool_s);
    thrust = std::max(thrust, -0.05);
  } else if (dem.manual) {
    targets_.yaw_rad = wrap_pi(targets_.yaw_rad + pilot_.yaw * p_.pilot_yaw_rate_max_radps * dt);
    q_tgt = Eigen::Quaterniond(
        Eigen::AngleAxisd(targets_.yaw_rad, Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(pilot_.pitch * p_.pilot_angle_max_rad, Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(pilot_.roll * p_.pilot_angle_max_rad, Eigen::Vector3d::UnitX()));
    thrust = pilot_.throttle;
  } else {
    const Eigen::Vector2d a =
        pos_.update_xy(pxy, dem.vel_ff_ne_mps, p.head<2>(), v.head<2>(), dt, dem.accel_ff_ne_mps2);
    q_tgt = attitude_for_accel(a, targets_.yaw_rad, p_.position.lean_max_rad);
    thrust = pos_.update_z(pz, vzff, p.z(), v.z(), in_.accel_ned_mps2.z(), dt,
                           mixer_.limits().throttle_lower, mixer_.limits().throttle_upper);
    if (!land_.maybe_landed() && status_.landed_state != LandedState::takeoff)
      pos_.learn_hover(thrust, v.z(), dt);
  }
  // Angle boost: keep the vertical thrust component when tilted.
  const double cos_tilt = in_.q_ned_body.toRotationMatrix()(2, 2);
  const double boosted = thrust / std::max(cos_tilt, 0.5);

  const Eigen::Vector3d rate_tgt =
      att_.rate_target(in_.q_ned_body, q_tgt, Eigen::Vector3d::Zero(), dt);
  RateDemand d = att_.rate_control(rate_tgt, in_.gyro_body_radps, mixer_.limits(), dt);
  if (soft) {
    // On the feet the frame cannot follow the attitude target, so the rate
    // integrators would wind up and the mixer would raise the collective to
    // make room for them (rotors lifting one side, the frame pivoting
    // downwind). As ArduCopter does after land_complete_maybe, clear the
    // integrators and give the throttle priority (its throttle_mix_min):
    // roll and pitch authority shrinks with the collective as it spools
    // down, and the mixer fits what is left under the collective instead of
    // raising it. Yaw keeps its demand inside that room: the first foot's
    // friction twists the frame while the rotors unload (paper-x8 yaw p95
    // 3.1° with yaw scaled like roll and pitch, 2.9° without); raising the
    // collective for it instead would unload the feet and, in gusts to
    // 9 m/s, tip the frame over (gusty).
    const double authority = constrain(thrust / std::max(pos_.thr_hover(), 0.05), 0.0, 1.0);
    d.roll *= authority;
    d.pitch *= authority;
  }
  out_ = mixer_.mix(d.roll, d.pitch, d.yaw, boosted, soft);

  status_.throttle = thrust;
  status_.touchdown_suspected = soft;
  status_.touchdown = touchdown_.counters();
  status_.thr_hover = pos_.thr_hover();
  status_.attitude_target = q_tgt;
  status_.rate_target_body_radps = rate_tgt;
  status_.pos_target_ned_m =
      Eigen::Vector3d(pxy ? pxy->x() : p.x(), pxy ? pxy->y() : p.y(), pz ? *pz : p.z());
  status_.vel_target_ned_mps = Eigen::Vector3d(
      pos_.vel_target_ne_mps().x(), pos_.vel_target_ne_mps().y(), pos_.vel_target_down_mps());
  status_.mixer_saturations = mixer_.saturation_count();
}

}  // namespace perch::fc

namespace perch::fc {

ParamSource FlightController::param_source() {
  ParamSource s;
  s.info = {
      {"LAND_SPEED", 30, 200, "cm/s", "Descent speed of the final stage of landing"},
      {"LAND_ALT_LOW", 100, 10000, "cm", "Altitude below which LAND slows to LAND_SPEED"},
      {"RTL_ALT", 200, 8000, "cm", "Return altitude of RTL"},
      {"RTL_LOIT_TIME", 0, 60000, "ms", "Loiter time over home before landing"},
      {"DISARM_DELAY", 0, 127, "s", "Delay before an idle landed vehicle disarms"},
      {"WPNAV_SPEED", 20, 2000, "cm/s", "Horizontal speed limit"},
      {"WPNAV_SPEED_UP", 10, 1000, "cm/s", "Climb speed limit"},
      {"WPNAV_SPEED_DN", 10, 500, "cm/s", "Descent speed limit"},
      {"ANGLE_MAX", 1000, 8000, "cdeg", "Maximum lean angle"},
      {"MOT_THST_HOVER", 0.125, 0.6875, "", "Hover thrust fraction (learnt)"},
      {"PSC_POSXY_P", 0, 5, "1/s", "Horizontal position error to velocity gain"},
      {"PSC_VELXY_P", 0, 10, "1/s", "Horizontal velocity error to acceleration gain"},
      {"PSC_VELXY_I", 0, 10, "1/s/s", "Horizontal velocity integral gain"},
      {"PSC_VELXY_D", 0, 2, "", "Horizontal velocity derivative gain"},
  };
  s.get = [this](size_t i) -> double {
    switch (i) {
      case 0:
        return p_.land_speed_mps * 100;
      case 1:
        return p_.land_alt_low_m * 100;
      case 2:
        return p_.rtl_alt_m * 100;
      case 3:
        return p_.rtl_loit_time_s * 1000;
      case 4:
        return p_.disarm_delay_s;
      case 5:
        return pos_.params().speed_xy_mps * 100;
      case 6:
        return pos_.params().speed_up_mps * 100;
      case 7:
        return pos_.params().speed_dn_mps * 100;
      case 8:
        return pos_.params().lean_max_rad * 18000 / M_PI;
      case 9:
        return pos_.thr_hover();
      case 10:
        return pos_.params().posxy_p;
      case 11:
        return pos_.params().velxy.kp;
      case 12:
        return pos_.params().velxy.ki;
      case 13:
        return pos_.params().velxy.kd;
      default:
        return 0;
    }
  };
  s.set = [this](size_t i, double v) {
    switch (i) {
      case 0:
        p_.land_speed_mps = v / 100;
        break;
      case 1:
        p_.land_alt_low_m = v / 100;
        break;
      case 2:
        p_.rtl_alt_m = v / 100;
        break;
      case 3:
        p_.rtl_loit_time_s = v / 1000;
        break;
      case 4:
        p_.disarm_delay_s = v;
        break;
      case 5:
        pos_.params().speed_xy_mps = p_.position.speed_xy_mps = v / 100;
        break;
      case 6:
        pos_.params().speed_up_mps = p_.position.speed_up_mps = v / 100;
        break;
      case 7:
        pos_.params().speed_dn_mps = p_.position.speed_dn_mps = v / 100;
        break;
      case 8:
        pos_.params().lean_max_rad = p_.position.lean_max_rad = v * M_PI / 18000;
        break;
      case 9:
        pos_.set_thr_hover(v);
        break;
      case 10:
        pos_.params().posxy_p = p_.position.posxy_p = v;
        break;
      case 11:
      case 12:
      case 13: {
        PidGains g = pos_.params().velxy;
        (i == 11 ? g.kp : i == 12 ? g.ki : g.kd) = v;
        p_.position.velxy = g;
        pos_.set_velxy_gains(g);
        break;
      }
      default:
        break;
    }
  };
  return s;
}

}  // namespace perch::fc
