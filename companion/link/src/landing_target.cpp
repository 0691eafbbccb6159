// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/landing_target.hpp"

#include <cmath>

namespace perch::companion {

std::optional<mav::LandingTarget> build_landing_target(const geometry::PadMeasurement& pm,
                                                       int64_t capture_time_fc_us,
                                                       const LandingTargetConfig& config) {
  if (capture_time_fc_us < 0) return std::nullopt;
  mav::LandingTarget m;
  m.time_usec = static_cast<uint64_t>(capture_time_fc_us);
  m.target_num = config.target_num;
  m.frame = static_cast<uint8_t>(mav::MavFrame::kBodyFrd);
  m.type = static_cast<uint8_t>(mav::LandingTargetType::kVisionFiducial);
  m.position_valid = 1;
  m.x = static_cast<float>(pm.landing_point_body_m.x());
  m.y = static_cast<float>(pm.landing_point_body_m.y());
  m.z = static_cast<float>(pm.landing_point_body_m.z());
  const double xd = m.x, yd = m.y, zd = m.z;
  m.distance = static_cast<float>(std::sqrt(xd * xd + yd * yd + zd * zd));

  const Eigen::Vector3d& c = pm.landing_point_camera_m;
  m.angle_x = static_cast<float>(std::atan2(c.x(), c.z()));
  m.angle_y = static_cast<float>(std::atan2(c.y(), c.z()));
  m.size_x = static_cast<float>(pm.size_x_rad);
  m.size_y = static_cast<float>(pm.size_y_rad);

  const Eigen::Quaterniond& q = pm.q_body_from_pad;
  m.q = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
         static_cast<float>(q.z())};
  return m;
}

}  // namespace perch::companion
