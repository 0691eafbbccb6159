// SPDX-License-Identifier: BSD-3-Clause
// One horizontal axis of the landing-target filter: a 2-state discrete Kalman
// filter of the landing point relative to the vehicle.
//
// State  x = [p, v]: p = p_target - p_vehicle (m), v = v_target - v_vehicle
// (m/s), along one NED axis (north or east).
// Model  dp/dt = v,  dv/dt = -a_vehicle + w,  w white with spectral density
//        q = PLND_ACC_NSE^2 (m^2/s^3).
// The deterministic part is driven by the vehicle's own navigation velocity
// u(t): over [t0, t1], with T = t1 - t0 and D = integral of u over [t0, t1],
//        v1 = v0 - (u1 - u0)
//        p1 = p0 + (v0 + u0) T - D
// (exact when the target is still: v + u is then the target velocity).
// Covariance, F = [[1, T], [0, 1]], exact discretisation of the continuous
// noise:
//        P1 = F P0 F' + q [[T^3/3, T^2/2], [T^2/2, T]].
// Because this Q(T) composes exactly (Q over T1+T2 equals propagating Q(T1)
// through F(T2) and adding Q(T2)), one jump over T gives the same covariance
// as any sequence of ticks summing to T. The estimator uses that to
// re-propagate a late fusion to "now" in constant time.
//
// Measurement z = p + e, e ~ N(0, r), H = [1, 0]; Joseph-form update
//        P+ = (I - K H) P (I - K H)' + K r K',
// which keeps P symmetric and positive semi-definite for any gain.
#pragma once

#include "perch/fw/vec.hpp"

namespace perch::fw {

struct AxisState {
  float pos_m = 0.0f;
  float vel_mps = 0.0f;
  float p_pp_m2 = 0.0f;     // var(p)
  float p_pv_m2ps = 0.0f;   // cov(p, v)
  float p_vv_m2ps2 = 0.0f;  // var(v)
};

// Inputs of one propagation over T seconds along one axis.
struct AxisInput {
  float dt_s;            // T
  float u0_mps;          // vehicle velocity at the start
  float du_mps;          // vehicle velocity change over T
  float displacement_m;  // integral of the vehicle velocity over T
};

struct AxisInnovation {
  float innovation_m = 0.0f;  // z - p
  float variance_m2 = 0.0f;   // P_pp + r
  float nis = 0.0f;           // innovation^2 / variance
};

// The constants of Q(T) = q [[T^3/3, T^2/2], [T^2/2, T]], computed once per
// parameter change so that a propagation is multiply-adds only.
struct AxisNoise {
  float q_m2ps3 = 0.0f;
  float q_half_m2ps3 = 0.0f;
  float q_third_m2ps3 = 0.0f;
};
inline AxisNoise axis_noise(float q_m2ps3) {
  return {q_m2ps3, 0.5f * q_m2ps3, q_m2ps3 * (1.0f / 3.0f)};
}

// P1 = F P0 F' + Q(T), written as polynomials in T (Horner):
//   P_pp + T (2 P_pv + T (P_vv + T q/3)),  P_pv + T (P_vv + T q/2),  P_vv + T q.
inline AxisState axis_predict(const AxisState& x, const AxisInput& in, const AxisNoise& n) {
  const float t = in.dt_s;
  AxisState y;
  y.vel_mps = x.vel_mps - in.du_mps;
  y.pos_m = x.pos_m + (x.vel_mps + in.u0_mps) * t - in.displacement_m;
  y.p_pp_m2 =
      x.p_pp_m2 + t * ((x.p_pv_m2ps + x.p_pv_m2ps) + t * (x.p_vv_m2ps2 + t * n.q_third_m2ps3));
  y.p_pv_m2ps = x.p_pv_m2ps + t * (x.p_vv_m2ps2 + t * n.q_half_m2ps3);
  y.p_vv_m2ps2 = x.p_vv_m2ps2 + t * n.q_m2ps3;
  return y;
}
inline AxisState axis_predict(const AxisState& x, const AxisInput& in, float q_m2ps3) {
  return axis_predict(x, in, axis_noise(q_m2ps3));
}

inline AxisInnovation axis_innovation(const AxisState& x, float z_m, float r_m2) {
  AxisInnovation i;
  i.innovation_m = z_m - x.pos_m;
  i.variance_m2 = x.p_pp_m2 + r_m2;
  i.nis = i.innovation_m * i.innovation_m / i.variance_m2;
  return i;
}

inline AxisState axis_update(const AxisState& x, const AxisInnovation& i, float r_m2) {
  const float k0 = x.p_pp_m2 / i.variance_m2;
  const float k1 = x.p_pv_m2ps / i.variance_m2;
  const float a = 1.0f - k0;
  AxisState y;
  y.pos_m = x.pos_m + k0 * i.innovation_m;
  y.vel_mps = x.vel_mps + k1 * i.innovation_m;
  y.p_pp_m2 = a * a * x.p_pp_m2 + k0 * k0 * r_m2;
  y.p_pv_m2ps = a * (x.p_pv_m2ps - k1 * x.p_pp_m2) + k0 * k1 * r_m2;
  y.p_vv_m2ps2 = x.p_vv_m2ps2 - 2.0f * k1 * x.p_pv_m2ps + k1 * k1 * (x.p_pp_m2 + r_m2);
  return y;
}

// Both axes propagated from one fixed checkpoint (state x0, vehicle velocity
// u0 and displacement D0 at t0) to a later instant t0 + T, in the form that
// makes each evaluation a handful of multiply-adds: with the target's ground
// position A = p0 + D0 and velocity B = v0 + u0 (still target: both constant),
//   p(T) = A + B T - D(T),   v(T) = B - u(T),
// and the covariance polynomials of axis_predict. Equal to axis_predict from
// the checkpoint up to float rounding.
struct AxisPair {
  Vec2f pos_m;
  Vec2f vel_mps;
  Vec2f p_pp_m2;
  Vec2f p_pv_m2ps;
  Vec2f p_vv_m2ps2;
};

struct CheckpointBasis {
  Vec2f target_pos_m;    // A, in the displacement frame
  Vec2f target_vel_mps;  // B
  Vec2f p_pp_m2;         // P_pp0
  Vec2f two_p_pv_m2ps;   // 2 P_pv0
  Vec2f p_pv_m2ps;       // P_pv0
  Vec2f p_vv_m2ps2;      // P_vv0
};

inline CheckpointBasis checkpoint_basis(const AxisState x[2], Vec2f u0_mps, Vec2f d0_m) {
  CheckpointBasis b;
  b.target_pos_m = Vec2f{x[0].pos_m, x[1].pos_m} + d0_m;
  b.target_vel_mps = Vec2f{x[0].vel_mps, x[1].vel_mps} + u0_mps;
  b.p_pp_m2 = {x[0].p_pp_m2, x[1].p_pp_m2};
  b.p_pv_m2ps = {x[0].p_pv_m2ps, x[1].p_pv_m2ps};
  b.two_p_pv_m2ps = b.p_pv_m2ps + b.p_pv_m2ps;
  b.p_vv_m2ps2 = {x[0].p_vv_m2ps2, x[1].p_vv_m2ps2};
  return b;
}

// The state at t0 + t_s, where the vehicle velocity is u_mps and its
// displacement d_m: the mean (basis_predict_mean, every tick) and the
// covariance (basis_predict_cov, on demand) separately, basis_predict both.
inline void basis_predict_mean(const CheckpointBasis& b, float t_s, Vec2f u_mps, Vec2f d_m,
                               Vec2f* pos_m, Vec2f* vel_mps) {
  *pos_m = b.target_pos_m + t_s * b.target_vel_mps - d_m;
  *vel_mps = b.target_vel_mps - u_mps;
}
inline void basis_predict_cov(const CheckpointBasis& b, float t_s, const AxisNoise& n,
                              AxisPair* out) {
  const float tq3 = t_s * n.q_third_m2ps3;
  const float tq2 = t_s * n.q_half_m2ps3;
  const float tq = t_s * n.q_m2ps3;
  out->p_pp_m2 = b.p_pp_m2 + t_s * (b.two_p_pv_m2ps + t_s * (b.p_vv_m2ps2 + Vec2f{tq3, tq3}));
  out->p_pv_m2ps = b.p_pv_m2ps + t_s * (b.p_vv_m2ps2 + Vec2f{tq2, tq2});
  out->p_vv_m2ps2 = b.p_vv_m2ps2 + Vec2f{tq, tq};
}
inline void basis_predict(const CheckpointBasis& b, float t_s, Vec2f u_mps, Vec2f d_m,
                          const AxisNoise& n, AxisPair* out) {
  basis_predict_mean(b, t_s, u_mps, d_m, &out->pos_m, &out->vel_mps);
  basis_predict_cov(b, t_s, n, out);
}

inline AxisState axis_of(const AxisPair& p, int axis) {
  AxisState x;
  x.pos_m = axis == 0 ? p.pos_m.x : p.pos_m.y;
  x.vel_mps = axis == 0 ? p.vel_mps.x : p.vel_mps.y;
  x.p_pp_m2 = axis == 0 ? p.p_pp_m2.x : p.p_pp_m2.y;
  x.p_pv_m2ps = axis == 0 ? p.p_pv_m2ps.x : p.p_pv_m2ps.y;
  x.p_vv_m2ps2 = axis == 0 ? p.p_vv_m2ps2.x : p.p_vv_m2ps2.y;
  return x;
}

// Starts the axis on a measurement: position z with variance r, velocity v0
// with variance var_v.
inline AxisState axis_init(float z_m, float r_m2, float v0_mps, float var_v_m2ps2) {
  AxisState y;
  y.pos_m = z_m;
  y.vel_mps = v0_mps;
  y.p_pp_m2 = r_m2;
  y.p_pv_m2ps = 0.0f;
  y.p_vv_m2ps2 = var_v_m2ps2;
  return y;
}

}  // namespace perch::fw
