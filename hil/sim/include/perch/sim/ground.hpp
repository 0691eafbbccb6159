// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Terrain and ground contact.
//
// Terrain: a flat ground plane at `ground_down_m` plus raised boxes (a beam,
// a deck) whose top faces are horizontal at `top_down_m` (NED: a higher
// surface has a more negative down coordinate).
//
// Contact: each landing-gear foot is a point r_i (body). With the foot at
// p_i = p + R r_i and the surface at d(p_i), the penetration is
// δ = p_i,down − d(p_i). When δ > 0 the surface pushes up with a
// spring–damper  F_n = max(0, k δ + c δ')  and resists sliding with
// regularised Coulomb friction  F_t = −μ F_n · v_t / max(|v_t|, v_slip)
// (viscous below v_slip, so a vehicle at rest in wind creeps by at most
// v_slip · F_wind / (μ F_n)).
#include <vector>

#include <Eigen/Core>

#include "perch/sim/rigid_body.hpp"

namespace perch::sim {

struct TerrainBox {
  Eigen::Vector2d center_ne_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;   // box x axis from north, clockwise
  double length_m = 1.0;  // along box x
  double width_m = 1.0;   // along box y
  double top_down_m = 0.0;

  /// Whether (north, east) lies over the box's top face.
  bool covers(double north_m, double east_m) const;
};

struct Terrain {
  double ground_down_m = 0.0;
  std::vector<TerrainBox> boxes;

  /// Down coordinate of the highest surface under (north, east).
  double surface_down_m(double north_m, double east_m) const;
  /// The surface that supports a point at `point_down_m`: the highest one
  /// under (north, east) that the point is not more than
  /// kBoxCaptureDepthM below. A foot that reaches a box's footprint from
  /// the side, below its top, is beside the box, not on it (the box's
  /// sides are not modelled as walls); without this it was put on the top
  /// with metres of penetration and thrown up at 10–30 m/s.
  double support_down_m(double north_m, double east_m, double point_down_m) const;
  /// Deepest a foot can be below a top face and still be on it: far more
  /// than any landing compresses the gear (≈ 1 cm at 1 m/s on the X8).
  static constexpr double kBoxCaptureDepthM = 0.05;
};

struct ContactSpec {
  std::vector<Eigen::Vector3d> feet_body_m;
  double stiffness_n_per_m = 5000.0;  // per foot
  double damping_n_s_per_m = 100.0;   // per foot
  double friction_mu = 0.6;
  double slip_speed_mps = 0.01;
};

struct ContactResult {
  Wrench wrench;
  int feet_in_contact = 0;
  double normal_force_n = 0.0;
};

/// Depth of the feet's plane below the CG (body down, m; the mean of the
/// feet's z): the footprint a precision landing steers (PLND_FOOT_Z).
double footprint_depth_m(const ContactSpec& spec);

ContactResult ground_contact(const RigidBodyState& s, const ContactSpec& spec,
                             const Terrain& terrain);

}  // namespace perch::sim
