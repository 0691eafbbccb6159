// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/precland_host.hpp"

#include <cmath>

namespace perch::fc {

fw::Observation to_observation(const ReceivedLandingTarget& t) {
  fw::Observation o;
  o.arrival_us = t.arrival_us;
  o.has_capture = t.msg.time_usec != 0;
  o.capture_us = t.msg.time_usec;
  o.has_position = t.msg.position_valid != 0;
  o.pos_body_m = {t.msg.x, t.msg.y, t.msg.z};
  o.angle_x_rad = t.msg.angle_x;
  o.angle_y_rad = t.msg.angle_y;
  o.distance_m = t.msg.distance;
  // A zero quaternion means "not set" (MAVLink's convention for q).
  const auto& q = t.msg.q;
  o.has_orientation = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) > 0.5f;
  o.q_pad_to_body = {q[0], q[1], q[2], q[3]};
  return o;
}

fw::NavSample to_nav_sample(const FcInput& in) {
  fw::NavSample n;
  n.time_us = in.time_us;
  n.q_body_to_ned = {static_cast<float>(in.q_ned_body.w()), static_cast<float>(in.q_ned_body.x()),
                     static_cast<float>(in.q_ned_body.y()), static_cast<float>(in.q_ned_body.z())};
  n.vel_ned_mps = {static_cast<float>(in.vel_ned_mps.x()), static_cast<float>(in.vel_ned_mps.y()),
                   static_cast<float>(in.vel_ned_mps.z())};
  n.pos_ned_m = {static_cast<float>(in.pos_ned_m.x()), static_cast<float>(in.pos_ned_m.y()),
                 static_cast<float>(in.pos_ned_m.z())};
  n.has_gyro = true;
  n.gyro_body_radps = {static_cast<float>(in.gyro_body_radps.x()),
                       static_cast<float>(in.gyro_body_radps.y()),
                       static_cast<float>(in.gyro_body_radps.z())};
  return n;
}

PrecLandHost::PrecLandHost(const Eigen::Vector3d& cam, double foot_z_m) {
  pl_.set_param("PLND_CAM_POS_X", static_cast<float>(cam.x()));
  pl_.set_param("PLND_CAM_POS_Y", static_cast<float>(cam.y()));
  pl_.set_param("PLND_CAM_POS_Z", static_cast<float>(cam.z()));
  pl_.set_param("PLND_FOOT_Z", static_cast<float>(foot_z_m));
}

const fw::PrecLandOutput& PrecLandHost::step(FlightController& fc,
                                             const std::vector<ReceivedLandingTarget>& targets) {
  const Mode mode = fc.status().mode;
  if (mode == Mode::land && last_mode_ != Mode::land) pl_.reset(land_target_);
  last_mode_ = mode;

  obs_.clear();
  for (const ReceivedLandingTarget& t : targets)
    obs_.push_back(to_observation(t));
  results_.assign(obs_.size(), fw::ObserveResult{});
  const fw::PrecLandOutput& out =
      pl_.step(to_nav_sample(fc.last_input()), obs_.data(), obs_.size(), results_.data());
  const fw::Setpoints& sp = out.setpoints;
  if (mode == Mode::land && fc.status().armed && sp.active) {
    LandSetpoint l;
    l.vel_ne_mps = {sp.vel_ne_mps.x, sp.vel_ne_mps.y};
    // The position controller steers to the library's point with its
    // velocity and acceleration as feed-forward: stiffer in gusts than flying
    // the velocity alone (paper-x8, 40 runs: p50 6.2 cm against 9.5 cm).
    l.pos_ne_m = Eigen::Vector2d(sp.pos_ne_m.x, sp.pos_ne_m.y);
    l.accel_ne_mps2 = {sp.accel_ne_mps2.x, sp.accel_ne_mps2.y};
    l.descent_mps = sp.vel_d_mps;
    if (sp.yaw_valid) l.yaw_rad = sp.yaw_rad;
    fc.set_land_setpoint(l);
  } else {
    fc.set_land_setpoint(std::nullopt);
  }
  return out;
}

ParamSource PrecLandHost::param_source() {
  ParamSource s;
  for (size_t i = 0; i < fw::kParamCount; ++i) {
    const fw::ParamInfo* p = fw::param_info_at(i);
    s.info.push_back({p->name, p->min_value, p->max_value, p->unit, p->description});
  }
  s.get = [this](size_t i) {
    return static_cast<double>(pl_.params().get(static_cast<fw::ParamId>(i)));
  };
  s.set = [this](size_t i, double v) { pl_.set_param_at(i, static_cast<float>(v)); };
  return s;
}

}  // namespace perch::fc
