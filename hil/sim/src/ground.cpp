// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/ground.hpp"

#include <algorithm>
#include <cmath>

namespace perch::sim {

double footprint_depth_m(const ContactSpec& spec) {
  if (spec.feet_body_m.empty()) return 0.0;
  double sum_m = 0.0;
  for (const Eigen::Vector3d& f : spec.feet_body_m)
    sum_m += f.z();
  return sum_m / static_cast<double>(spec.feet_body_m.size());
}

bool TerrainBox::covers(double north_m, double east_m) const {
  const double dn = north_m - center_ne_m.x();
  const double de = east_m - center_ne_m.y();
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double x = c * dn + s * de;
  const double y = -s * dn + c * de;
  return std::abs(x) <= length_m / 2 && std::abs(y) <= width_m / 2;
}

double Terrain::surface_down_m(double north_m, double east_m) const {
  double d = ground_down_m;
  for (const TerrainBox& b : boxes)
    if (b.covers(north_m, east_m)) d = std::min(d, b.top_down_m);
  return d;
}

double Terrain::support_down_m(double north_m, double east_m, double point_down_m) const {
  double d = ground_down_m;
  for (const TerrainBox& b : boxes) {
    if (point_down_m > b.top_down_m + kBoxCaptureDepthM || b.top_down_m >= d) continue;
    if (b.covers(north_m, east_m)) d = b.top_down_m;
  }
  return d;
}

ContactResult ground_contact(const RigidBodyState& s, const ContactSpec& spec,
                             const Terrain& terrain) {
  ContactResult out;
  const Eigen::Matrix3d r_nb = s.q_ned_body.toRotationMatrix();
  for (const Eigen::Vector3d& foot : spec.feet_body_m) {
    const Eigen::Vector3d arm_ned = r_nb * foot;
    const Eigen::Vector3d p = s.pos_ned_m + arm_ned;
    const double surface = terrain.support_down_m(p.x(), p.y(), p.z());
    const double depth = p.z() - surface;
    if (depth <= 0) continue;
    const Eigen::Vector3d v = s.vel_ned_mps + r_nb * s.rate_body_radps.cross(foot);
    const double fn =
        std::max(0.0, spec.stiffness_n_per_m * depth + spec.damping_n_s_per_m * v.z());
    if (fn <= 0) continue;
    const Eigen::Vector2d vt(v.x(), v.y());
    const Eigen::Vector2d ft =
        -spec.friction_mu * fn * vt / std::max(vt.norm(), spec.slip_speed_mps);
    const Eigen::Vector3d f(ft.x(), ft.y(), -fn);
    out.wrench.force_ned_n += f;
    out.wrench.torque_body_nm += foot.cross(r_nb.transpose() * f);
    out.normal_force_n += fn;
    ++out.feet_in_contact;
  }
  return out;
}

}  // namespace perch::sim
