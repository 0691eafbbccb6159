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

class HorizontalPid {
 public:
  void reset() { *this = HorizontalPid{}; }
  HorizontalCommand update(Vec2f error_ne_m, float dt_s, const PidConfig& cfg);
  Vec2f integral_mps() const { return integral_mps_; }

 private:
  // The per-step constants for the last (dt, configuration): the loop rate
  // is constant, so the divisions happen once. The derivative low-pass
  //   d += alpha (de/dt - d),  alpha = dt / (dt + tau),  tau = 1 / (2 pi f_c)
  // is folded to d = keep d + gain de, keep = 1 - alpha, gain = alpha / dt.
  struct StepConstants {
    float dt_s = -1.0f;
    float d_cutoff_hz = -1.0f;
    float inv_dt = 0.0f;
    float d_keep = 0.0f;
    float d_gain = 0.0f;
  };
  void prepare(float dt_s, const PidConfig& cfg);

  Vec2f integral_mps_;
  Vec2f previous_error_m_;
  Vec2f derivative_mps_;
  Vec2f setpoint_mps_;
  bool has_previous_ = false;
  StepConstants k_;
};

// Scales v down to norm <= limit.
inline Vec2f limit_norm(Vec2f v, float limit) {
  const float n2 = dot(v, v);
  if (n2 <= limit * limit) return v;
  return (limit / std::sqrt(n2)) * v;
}

inline void HorizontalPid::prepare(float dt_s, const PidConfig& cfg) {
  k_.dt_s = dt_s;
  k_.d_cutoff_hz = cfg.d_cutoff_hz;
  k_.inv_dt = 1.0f / dt_s;
  const float tau = 1.0f / (2.0f * kPi * cfg.d_cutoff_hz);
  const float alpha = dt_s / (dt_s + tau);
  k_.d_keep = 1.0f - alpha;
  k_.d_gain = alpha * k_.inv_dt;
}

// Inline: called once per 400 Hz tick, and small.
inline HorizontalCommand HorizontalPid::update(Vec2f error_ne_m, float dt_s, const PidConfig& cfg) {
  HorizontalCommand out;
  const bool step = dt_s > 0.0f;
  if (step && (dt_s != k_.dt_s || cfg.d_cutoff_hz != k_.d_cutoff_hz)) {
    prepare(dt_s, cfg);
  }
  if (step && has_previous_) {
    derivative_mps_ = k_.d_keep * derivative_mps_ + k_.d_gain * (error_ne_m - previous_error_m_);
  }
  previous_error_m_ = error_ne_m;
  has_previous_ = true;

  const Vec2f pd = cfg.kp * error_ne_m + cfg.kd * derivative_mps_;
  const bool in_zone = dot(error_ne_m, error_ne_m) < cfg.i_zone_m * cfg.i_zone_m;
  const Vec2f i_candidate =
      in_zone ? limit_norm(integral_mps_ + (cfg.ki * dt_s) * error_ne_m, cfg.i_max_mps)
              : integral_mps_;
  const Vec2f u = pd + i_candidate;
  Vec2f target = u;
  if (dot(u, u) > cfg.out_max_mps * cfg.out_max_mps) {
    out.saturated = true;  // keep the old integral: no wind-up while limited
    target = limit_norm(pd + integral_mps_, cfg.out_max_mps);
  } else {
    integral_mps_ = i_candidate;
  }

  if (step) {
    const Vec2f delta = limit_norm(target - setpoint_mps_, cfg.accel_max_mps2 * dt_s);
    setpoint_mps_ = setpoint_mps_ + delta;
    out.accel_ne_mps2 = k_.inv_dt * delta;
  }
  out.vel_ne_mps = setpoint_mps_;
  return out;
}

}  // namespace perch::fw
