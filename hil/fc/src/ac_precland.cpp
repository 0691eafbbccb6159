// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/ac_precland.hpp"

#include <algorithm>
#include <cmath>

#include "perch/mavlink/messages.hpp"

namespace perch::fc {
namespace {

constexpr uint8_t kSeverityWarning = 4;
constexpr uint8_t kSeverityInfo = 6;
// NIS gate of the Kalman estimator and the run of rejections after which an
// observation is fused anyway (the estimate, not the sensor, is wrong).
constexpr double kNisGate = 3.0;
constexpr int kOutlierRunMax = 3;
// Initial velocity uncertainty of a new estimate (the target is taken as
// still: relative velocity = −vehicle velocity).
constexpr double kInitVelSigmaMps = 2.0;
// Navigation samples kept: PLND_LAG's range (≤ 0.25 s) with margin.
constexpr uint64_t kHistoryUs = 400000;

}  // namespace

std::string_view to_string(AcTargetState s) {
  switch (s) {
    case AcTargetState::none:
      return "none";
    case AcTargetState::initialising:
      return "initialising";
    case AcTargetState::acquired:
      return "acquired";
  }
  return "?";
}

void AcAxisFilter::init(double pos, double pos_var, double vel, double vel_var) {
  pos_m = pos;
  vel_mps = vel;
  p00 = pos_var;
  p01 = 0;
  p11 = vel_var;
}

void AcAxisFilter::predict(double dt, double dv, double sigma_a) {
  // x' = [p + v dt − dv dt/2, v − dv]; the velocity change carries white
  // noise of variance (σ_a dt)², entering through G = [dt/2, 1].
  pos_m += vel_mps * dt - 0.5 * dv * dt;
  vel_mps -= dv;
  const double q = sigma_a * sigma_a * dt * dt;
  const double n00 = p00 + 2 * dt * p01 + dt * dt * p11 + q * dt * dt / 4;
  const double n01 = p01 + dt * p11 + q * dt / 2;
  const double n11 = p11 + q;
  p00 = n00;
  p01 = n01;
  p11 = n11;
}

double AcAxisFilter::nis(double meas, double var) const {
  const double y = meas - pos_m;
  return y * y / (p00 + var);
}

void AcAxisFilter::fuse(double meas, double var) {
  const double s = p00 + var;
  const double k0 = p00 / s, k1 = p01 / s;
  const double y = meas - pos_m;
  pos_m += k0 * y;
  vel_mps += k1 * y;
  const double n00 = (1 - k0) * p00;
  const double n01 = (1 - k0) * p01;
  const double n11 = p11 - k1 * p01;
  p00 = n00;
  p01 = n01;
  p11 = n11;
}

std::optional<Eigen::Vector3d> AcPrecLand::measure(const mav::LandingTarget& m,
                                                   const NavRecord& at) {
  if (m.frame != static_cast<uint8_t>(mav::MavFrame::kBodyFrd)) {
    ++n_.bad_frame;
    return std::nullopt;
  }
  Eigen::Vector3d los_body;
  if (m.position_valid) {
    los_body = Eigen::Vector3d(m.x, m.y, m.z);
  } else {
    // Angles in the image: angle_x about the camera's x (body right),
    // angle_y about its y (body back); the line of sight scaled to the
    // distance, or to the height above home without one.
    const Eigen::Vector3d dir(-std::tan(m.angle_y), std::tan(m.angle_x), 1.0);
    double dist = m.distance;
    if (!(dist > 0)) {
      const Eigen::Vector3d dir_ned = at.q_ned_body * dir.normalized();
      dist = dir_ned.z() > 0.1 ? at.height_m / dir_ned.z() : 0.0;
    }
    los_body = dir.normalized() * dist;
  }
  if (!los_body.allFinite() || !(los_body.norm() > 0)) {
    ++n_.bad_value;
    return std::nullopt;
  }
  const Eigen::Vector3d sensor =
      Eigen::AngleAxisd(p_.yaw_align_rad, Eigen::Vector3d::UnitZ()) * los_body;
  return at.q_ned_body * (sensor + p_.cam_pos_body_m);
}

void AcPrecLand::drop() {
  est_.state = AcTargetState::none;
  outlier_run_ = 0;
}

void AcPrecLand::start(const Eigen::Vector3d& rel, const NavRecord& at, uint64_t now_us) {
  const double dist = rel.norm();
  const double sigma = 0.02 + 0.01 * dist * (1.0 + at.rate_radps);
  for (int a = 0; a < 2; ++a)
    kf_[a].init(rel[a], sigma * sigma, -at.vel_ned_mps[a], kInitVelSigmaMps * kInitVelSigmaMps);
  est_.state = AcTargetState::initialising;
  first_update_us_ = last_update_us_ = now_us;
  outlier_run_ = 0;
  ++n_.fused;
}

void AcPrecLand::fuse(const Eigen::Vector3d& rel, const NavRecord& at) {
  if (p_.est_type == AcEstimatorType::raw_sensor) {
    for (int a = 0; a < 2; ++a) {
      kf_[a].pos_m = rel[a];
      kf_[a].vel_mps = -at.vel_ned_mps[a];
    }
    ++n_.fused;
    return;
  }
  const double dist = rel.norm();
  const double sigma = 0.02 + 0.01 * dist * (1.0 + at.rate_radps);
  const double var = sigma * sigma;
  const bool inlier = kf_[0].nis(rel.x(), var) < kNisGate && kf_[1].nis(rel.y(), var) < kNisGate;
  if (!inlier && outlier_run_ < kOutlierRunMax) {
    ++outlier_run_;
    ++n_.outliers;
    return;
  }
  outlier_run_ = 0;
  kf_[0].fuse(rel.x(), var);
  kf_[1].fuse(rel.y(), var);
  ++n_.fused;
}

void AcPrecLand::advance_delayed(const NavRecord& d) {
  if (delayed_ && est_.state != AcTargetState::none && d.time_us > delayed_->time_us) {
    const double dt = static_cast<double>(d.time_us - delayed_->time_us) * 1e-6;
    for (int a = 0; a < 2; ++a) {
      if (p_.est_type == AcEstimatorType::raw_sensor) {
        kf_[a].pos_m -= d.pos_ned_m[a] - delayed_->pos_ned_m[a];
        kf_[a].vel_mps = -d.vel_ned_mps[a];
      } else {
        kf_[a].predict(dt, d.vel_ned_mps[a] - delayed_->vel_ned_mps[a], p_.acc_noise_mps2);
      }
    }
  }
  delayed_ = d;
}

void AcPrecLand::compute_output(const NavRecord& now) {
  const NavRecord& d = *delayed_;
  const double dt = static_cast<double>(now.time_us - d.time_us) * 1e-6;
  for (int a = 0; a < 2; ++a) {
    // Carry the estimate from the filter's horizon (PLND_LAG ago) to now
    // with the vehicle's own motion: a still target stays where it was.
    est_.pos_rel_ne_m[a] = kf_[a].pos_m + kf_[a].vel_mps * dt -
                           (now.pos_ned_m[a] - d.pos_ned_m[a] - d.vel_ned_mps[a] * dt);
    est_.vel_rel_ne_mps[a] = kf_[a].vel_mps - (now.vel_ned_mps[a] - d.vel_ned_mps[a]);
  }
  // Lens over the target, then the land offset (both body, rotated by the
  // current attitude; horizontal parts).
  const Eigen::Vector3d cam_h(p_.cam_pos_body_m.x(), p_.cam_pos_body_m.y(), 0.0);
  const Eigen::Vector3d ofs(p_.land_ofs_body_m.x(), p_.land_ofs_body_m.y(), 0.0);
  const Eigen::Vector3d shift_ned = now.q_ned_body * (ofs - cam_h);
  est_.land_pos_ne_m = now.pos_ned_m.head<2>() + est_.pos_rel_ne_m + shift_ned.head<2>();
}

const AcEstimate& AcPrecLand::update(const FcInput& nav,
                                     const std::vector<ReceivedLandingTarget>& targets,
                                     bool in_land, double height_above_home_m) {
  const uint64_t now = nav.time_us;
  NavRecord rec{
      now, nav.q_ned_body, nav.vel_ned_mps, nav.pos_ned_m, 0.0, nav.gyro_body_radps.norm()};
  rec.height_m = nav.range_m ? *nav.range_m : height_above_home_m;
  history_.push_back(rec);
  while (history_.size() > 2 && history_.front().time_us + kHistoryUs < now)
    history_.pop_front();

  // The filter's horizon: the newest sample at or before now − PLND_LAG.
  const uint64_t lag_us = static_cast<uint64_t>(std::max(0.0, p_.lag_s) * 1e6 + 0.5);
  const uint64_t horizon_us = now > lag_us ? now - lag_us : 0;
  const NavRecord* at = &history_.front();
  for (const NavRecord& h : history_)
    if (h.time_us <= horizon_us) at = &h;
  advance_delayed(*at);

  const bool entered_land = in_land && !in_land_;
  in_land_ = in_land;

  if (p_.enabled && p_.type == 1) {
    for (const ReceivedLandingTarget& t : targets) {
      ++n_.received;
      const std::optional<Eigen::Vector3d> rel = measure(t.msg, *delayed_);
      if (!rel) continue;
      if (est_.state == AcTargetState::none) {
        start(*rel, *delayed_, t.arrival_us);
        continue;
      }
      if (est_.state == AcTargetState::initialising &&
          static_cast<double>(t.arrival_us - last_update_us_) * 1e-6 > p_.init_max_gap_s) {
        // The sensor paused while the estimator was initialising: start over.
        ++n_.init_failures;
        if (in_land) events_.emplace_back("PrecLand: Init Failed");
        start(*rel, *delayed_, t.arrival_us);
        continue;
      }
      fuse(*rel, *delayed_);
      last_update_us_ = t.arrival_us;
    }
  }

  const double since_update_s =
      now > last_update_us_ ? static_cast<double>(now - last_update_us_) * 1e-6 : 0.0;
  if (est_.state == AcTargetState::initialising) {
    if (since_update_s > p_.init_max_gap_s) {
      ++n_.init_failures;
      if (in_land) events_.emplace_back("PrecLand: Init Failed");
      drop();
    } else if (static_cast<double>(last_update_us_ - first_update_us_) * 1e-6 >= p_.init_time_s) {
      est_.state = AcTargetState::acquired;
      ++n_.acquisitions;
      events_.emplace_back("PrecLand: Target Acquired");
    }
  } else if (est_.state == AcTargetState::acquired && since_update_s > p_.lost_timeout_s) {
    ++n_.losses;
    events_.emplace_back("PrecLand: Target Lost");
    drop();
  }
  if (entered_land && !est_.acquired()) {
    ++n_.blind_lands;
    events_.emplace_back("PrecLand: Init Failed, landing normally");
  }
  if (est_.state != AcTargetState::none) compute_output(rec);
  return est_;
}

std::optional<LandSetpoint> AcPrecLand::land_setpoint(const FcInput& nav) const {
  if (!p_.enabled || !est_.acquired()) return std::nullopt;
  LandSetpoint sp;
  sp.pos_ne_m = est_.land_pos_ne_m;
  // The target's own velocity (≈ 0 for a pad): vehicle + relative.
  sp.vel_ne_mps = nav.vel_ned_mps.head<2>() + est_.vel_rel_ne_mps;
  return sp;
}

const AcEstimate& AcPrecLand::step(FlightController& fc,
                                   const std::vector<ReceivedLandingTarget>& targets) {
  const bool in_land = fc.status().mode == Mode::land && fc.status().armed;
  update(fc.last_input(), targets, in_land,
         fc.status().home_ned_m.z() - fc.last_input().pos_ned_m.z());
  for (std::string& e : take_events()) {
    const bool warning = e.rfind("PrecLand: Init Failed", 0) == 0 || e == "PrecLand: Target Lost";
    fc.notify(warning ? kSeverityWarning : kSeverityInfo, std::move(e));
  }
  fc.set_land_setpoint(in_land ? land_setpoint(fc.last_input()) : std::nullopt);
  return est_;
}

std::vector<std::string> AcPrecLand::take_events() {
  std::vector<std::string> out;
  out.swap(events_);
  return out;
}

ParamSource AcPrecLand::param_source() {
  ParamSource s;
  s.info = {
      {"PLND_ENABLED", 0, 1, "", "Precision landing enabled"},
      {"PLND_TYPE", 0, 4, "", "Sensor type (1: companion computer, MAVLink LANDING_TARGET)"},
      {"PLND_EST_TYPE", 0, 1, "", "Estimator: 0 raw sensor, 1 Kalman filter"},
      {"PLND_LAG", 0.02, 0.25, "s", "Sensor lag: each target is fused at arrival minus this"},
      {"PLND_CAM_POS_X", -5, 5, "m", "Camera forward of the CG (body FRD)"},
      {"PLND_CAM_POS_Y", -5, 5, "m", "Camera right of the CG (body FRD)"},
      {"PLND_CAM_POS_Z", -5, 5, "m", "Camera below the CG (body FRD)"},
      {"PLND_LAND_OFS_X", -20, 20, "cm", "Camera lands this far forward of the target"},
      {"PLND_LAND_OFS_Y", -20, 20, "cm", "Camera lands this far right of the target"},
      {"PLND_ACC_P_NSE", 0.5, 5, "m/s/s", "Kalman filter accelerometer noise"},
      {"PLND_YAW_ALIGN", 0, 36000, "cdeg", "Sensor yaw about body z"},
      {"PLND_ORIENT", 0, 40, "", "Sensor orientation (25: down; only down is modelled)"},
  };
  s.get = [this](size_t i) -> double {
    switch (i) {
      case 0:
        return p_.enabled ? 1 : 0;
      case 1:
        return p_.type;
      case 2:
        return static_cast<double>(p_.est_type);
      case 3:
        return p_.lag_s;
      case 4:
      case 5:
      case 6:
        return p_.cam_pos_body_m[static_cast<int>(i - 4)];
      case 7:
      case 8:
        return p_.land_ofs_body_m[static_cast<int>(i - 7)] * 100;
      case 9:
        return p_.acc_noise_mps2;
      case 10:
        return p_.yaw_align_rad * 18000 / M_PI;
      case 11:
        return p_.orient;
      default:
        return 0;
    }
  };
  s.set = [this](size_t i, double v) {
    switch (i) {
      case 0:
        p_.enabled = v >= 0.5;
        break;
      case 1:
        p_.type = static_cast<int>(std::lround(v));  // only 1 has a back end here
        break;
      case 2:
        p_.est_type = v >= 0.5 ? AcEstimatorType::kalman_filter : AcEstimatorType::raw_sensor;
        break;
      case 3:
        p_.lag_s = v;
        break;
      case 4:
      case 5:
      case 6:
        p_.cam_pos_body_m[static_cast<int>(i - 4)] = v;
        break;
      case 7:
      case 8:
        p_.land_ofs_body_m[static_cast<int>(i - 7)] = v / 100;
        break;
      case 9:
        p_.acc_noise_mps2 = v;
        break;
      case 10:
        p_.yaw_align_rad = v * M_PI / 18000;
        break;
      case 11:
        p_.orient = static_cast<int>(std::lround(v));
        break;
      default:
        break;
    }
  };
  return s;
}

}  // namespace perch::fc
