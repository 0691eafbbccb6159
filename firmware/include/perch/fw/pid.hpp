// SPDX-License-Identifier: BSD-3-Clause
// Horizontal PID: offset of the landing point (m, NED north/east) to a
// velocity setpoint (m/s) for the flight controller's velocity loop.
//
//   u = Kp e + I + Kd d,   I = integral of Ki e dt (|I| <= PLND_PID_IMAX,
//   accumulated only while |e| < PLND_PID_IZONE),
//   d = first-order low-pass (PLND_PID_DHZ) of de/dt,
//   |u| <= PLND_VEL_MAX (norm); while saturated the integral is frozen
//   (conditional integration, the anti-windup);
//   the setpoint follows u with |dv/dt| <= PLND_ACC_MAX, and that dv/dt is the
//   acceleration feed-forward.
#pragma once

#include "perch/fw/params.hpp"
#include "perch/fw/vec.hpp"

namespace perch::fw {

struct PidConfig {
  float kp = 1.0f;
  float ki = 0.1f;
  float kd = 0.05f;
  float i_max_mps = 0.5f;
  float i_zone_m = 0.3f;
  float d_cutoff_hz = 5.0f;
  float out_max_mps = 1.5f;
  float accel_max_mps2 = 2.0f;
};
PidConfig pid_config(const ParamSet& p);

struct HorizontalCommand {
  Vec2f vel_ne_mps;
  Vec2f accel_ne_mps2;
  bool saturated = false;
};

// The per-step constants of one (configuration, time step): the loop rate is
// constant, so the host computes them when the step or a parameter changes
// and each tick is multiply-adds and compares. The derivative low-pass
//   d += alpha (de/dt - d),  alpha = dt / (dt + tau),  tau = 1 / (2 pi f_c)
// is folded to d = keep d + gain de, keep = 1 - alpha, gain = alpha / dt.
// Squared limits let the norm tests skip the square root.
struct PidStep {
  bool step = false;  // dt > 0: derivative, slew limit and feed-forward run
  float kp = 0.0f;
  float kd = 0.0f;
  float inv_dt = 0.0f;
  float d_keep = 0.0f;
  float d_gain = 0.0f;
  float ki_dt_s = 0.0f;  // ki dt
  float i_zone_sq_m2 = 0.0f;
  float i_max_mps = 0.0f;
  float i_max_sq = 0.0f;
  float out_max_mps = 0.0f;
  float out_max_sq = 0.0f;
  float accel_dt_mps = 0.0f;  // accel_max dt: largest setpoint change per step
  float accel_dt_sq = 0.0f;
};

inline PidStep pid_step(const PidConfig& cfg, float dt_s) {
  PidStep k;
  k.step = dt_s > 0.0f;
  k.kp = cfg.kp;
  k.kd = cfg.kd;
  if (k.step) {
    k.inv_dt = 1.0f / dt_s;
    const float tau = 1.0f / (2.0f * kPi * cfg.d_cutoff_hz);
    const float alpha = dt_s / (dt_s + tau);
    k.d_keep = 1.0f - alpha;
    k.d_gain = alpha * k.inv_dt;
  }
  k.ki_dt_s = cfg.ki * dt_s;
  k.i_zone_sq_m2 = cfg.i_zone_m * cfg.i_zone_m;
  k.i_max_mps = cfg.i_max_mps;
  k.i_max_sq = cfg.i_max_mps * cfg.i_max_mps;
  k.out_max_mps = cfg.out_max_mps;
  k.out_max_sq = cfg.out_max_mps * cfg.out_max_mps;
  k.accel_dt_mps = cfg.accel_max_mps2 * dt_s;
  k.accel_dt_sq = k.accel_dt_mps * k.accel_dt_mps;
  return k;
}

class HorizontalPid {
 public:
  void reset() { *this = HorizontalPid{}; }
  HorizontalCommand update(Vec2f error_ne_m, const PidStep& k) {
    HorizontalCommand out;
    out.saturated = k.step ? step<true>(error_ne_m, k, &out.vel_ne_mps, &out.accel_ne_mps2)
                           : step<false>(error_ne_m, k, &out.vel_ne_mps, &out.accel_ne_mps2);
    return out;
  }
  HorizontalCommand update(Vec2f error_ne_m, float dt_s, const PidConfig& cfg) {
    return update(error_ne_m, pid_step(cfg, dt_s));
  }
  // The same, written straight into the caller's storage; kStep must equal
  // k.step (known at the call site: the 400 Hz tick always has a step).
  // Returns whether the output is saturated.
  template <bool kStep>
  bool step(Vec2f error_ne_m, const PidStep& k, Vec2f* vel_ne_mps, Vec2f* accel_ne_mps2);
  Vec2f integral_mps() const { return integral_mps_; }

 private:
  Vec2f integral_mps_;
  Vec2f previous_error_m_;
  Vec2f derivative_mps_;
  Vec2f setpoint_mps_;
  bool has_previous_ = false;
};

// (limit / |v|) v, |v|^2 = n2 > limit^2. Out of line (pid.cpp): the library
// is built without errno, so the square root is one instruction wherever the
// inline caller is compiled.
Vec2f scale_to_norm(Vec2f v, float n2, float limit);

// Scales v down to norm <= limit (limit_sq = limit^2).
inline Vec2f limit_norm(Vec2f v, float limit, float limit_sq) {
  const float n2 = dot(v, v);
  if (__builtin_expect(n2 <= limit_sq, 1)) return v;  // the limits bind rarely
  return scale_to_norm(v, n2, limit);
}
inline Vec2f limit_norm(Vec2f v, float limit) {
  return limit_norm(v, limit, limit * limit);
}

// Inline: called once per 400 Hz tick, and small.
template <bool kStep>
inline bool HorizontalPid::step(Vec2f error_ne_m, const PidStep& k, Vec2f* vel_ne_mps,
                                Vec2f* accel_ne_mps2) {
  if (kStep && has_previous_) {
    derivative_mps_ = k.d_keep * derivative_mps_ + k.d_gain * (error_ne_m - previous_error_m_);
  }
  previous_error_m_ = error_ne_m;
  has_previous_ = true;

  const Vec2f pd = k.kp * error_ne_m + k.kd * derivative_mps_;
  const bool in_zone = dot(error_ne_m, error_ne_m) < k.i_zone_sq_m2;
  const Vec2f i_candidate =
      in_zone ? limit_norm(integral_mps_ + k.ki_dt_s * error_ne_m, k.i_max_mps, k.i_max_sq)
              : integral_mps_;
  const Vec2f u = pd + i_candidate;
  Vec2f target = u;
  bool saturated = false;
  if (dot(u, u) > k.out_max_sq) {
    saturated = true;  // keep the old integral: no wind-up while limited
    target = limit_norm(pd + integral_mps_, k.out_max_mps, k.out_max_sq);
  } else {
    integral_mps_ = i_candidate;
  }

  if (kStep) {
    const Vec2f delta = limit_norm(target - setpoint_mps_, k.accel_dt_mps, k.accel_dt_sq);
    setpoint_mps_ = setpoint_mps_ + delta;
    *accel_ne_mps2 = k.inv_dt * delta;
  } else {
    *accel_ne_mps2 = Vec2f{};
  }
  *vel_ne_mps = setpoint_mps_;
  return saturated;
}

}  // namespace perch::fw
