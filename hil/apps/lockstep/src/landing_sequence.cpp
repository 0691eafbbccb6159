// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/landing_sequence.hpp"

#include <cmath>

namespace perch::hil {

const char* LandingSequence::to_string(Phase p) {
  switch (p) {
    case Phase::idle:
      return "wait";
    case Phase::takeoff:
      return "takeoff";
    case Phase::hold:
      return "hold";
    case Phase::land:
      return "land";
    case Phase::done:
      return "done";
  }
  return "?";
}

bool LandingSequence::start(fc::FlightController& fc) {
  const bool ok = fc.set_mode(fc::Mode::guided) == fc::CommandResult::accepted &&
                  fc.arm() == fc::CommandResult::accepted &&
                  fc.takeoff(cfg_.takeoff_alt_m) == fc::CommandResult::accepted;
  phase_ = Phase::takeoff;
  return ok;
}

void LandingSequence::update(double t, fc::FlightController& fc, const fc::FcInput& nav,
                             const fw::PrecLandOutput& pl, const Eigen::Vector3d& truth_pos,
                             const std::optional<uint64_t>& touchdown_time_us) {
  const PadEstimate est{pl.estimate.valid,
                        Eigen::Vector2d(pl.estimate.pos_rel_ne_m.x, pl.estimate.pos_rel_ne_m.y)};
  update(t, fc, nav, est, truth_pos, touchdown_time_us);
}

void LandingSequence::update(double t, fc::FlightController& fc, const fc::FcInput& nav,
                             const PadEstimate& pl, const Eigen::Vector3d& truth_pos,
                             const std::optional<uint64_t>& touchdown_time_us) {
  switch (phase_) {
    case Phase::idle:
    case Phase::done:
      break;
    case Phase::takeoff:
      if (fc.status().landed_state == fc::LandedState::in_air) {
        phase_ = Phase::hold;
        phase_t0_s_ = t;
        hold_z_m_ = fc.status().pos_target_ned_m.z();
        // Hold above the take-off point in the navigation frame (its
        // GPS-grade error would otherwise move the vehicle off the start).
        fc.set_guided_position(Eigen::Vector3d(nav.pos_ned_m.x(), nav.pos_ned_m.y(), hold_z_m_),
                               cfg_.start_yaw_rad);
      }
      break;
    case Phase::hold: {
      if (cfg_.hold_over_pad && pl.valid) {
        const Eigen::Vector3d over_pad(nav.pos_ned_m.x() + pl.pos_rel_ne_m.x(),
                                       nav.pos_ned_m.y() + pl.pos_rel_ne_m.y(), hold_z_m_);
        fc.set_guided_position(over_pad, cfg_.start_yaw_rad);
      }
      if (t - phase_t0_s_ >= cfg_.hold_s) {
        const Eigen::Vector2d hold_truth =
            truth_pos.head<2>() + (fc.status().pos_target_ned_m - nav.pos_ned_m).head<2>();
        hold_offset_at_land_m_ = (hold_truth - cfg_.pad_ned_m.head<2>()).norm();
        fc.set_mode(fc::Mode::land);
        phase_ = Phase::land;
        land_t0_s_ = t;
      }
      break;
    }
    case Phase::land:
      if (pl.valid) {
        const Eigen::Vector2d truth_rel = cfg_.pad_ned_m.head<2>() - truth_pos.head<2>();
        est_sq_ += (pl.pos_rel_ne_m - truth_rel).squaredNorm();
        ++est_n_;
      }
      if (touchdown_time_us && time_to_land_s_ == 0) {
        time_to_land_s_ = static_cast<double>(*touchdown_time_us) * 1e-6 - land_t0_s_;
        precision_ = fc.status().precland_active;
      }
      if (!fc.status().armed) phase_ = Phase::done;
      break;
  }
}

double LandingSequence::est_rmse_m() const {
  return est_n_ ? std::sqrt(est_sq_ / static_cast<double>(est_n_)) : std::nan("");
}

}  // namespace perch::hil
