// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Control building blocks in the form ArduPilot uses them.
//
// Pid: u = ff·target + kp·e_f + ∫ki·e_f + kd·d(e_f)/dt, with the error
// low-passed at `filt_e_hz` and the derivative at `filt_d_hz`, the integrator
// limited to ±imax and frozen when the caller reports the output saturated in
// the direction the integrator would move (anti-windup).
//
// sqrt_controller: P control that becomes a constant-deceleration profile
// far from the target, so a large error gives a velocity the vehicle can stop
// from at `accel_max`:
//   |e| ≤ a/k²:  u = k e
//   otherwise:   u = sign(e)·sqrt(2 a (|e| − a/(2k²)))
// and never more than |e|/dt (it must not overshoot in one step).
namespace perch::fc {

struct PidGains {
  double kp = 0, ki = 0, kd = 0, ff = 0;
  double imax = 0;
  double filt_e_hz = 0;  // 0: no filter
  double filt_d_hz = 20;
};

class Pid {
 public:
  Pid() = default;
  explicit Pid(const PidGains& g) : g_(g) {}

  /// `limit_sign`: +1 when the output is saturated high, −1 low, 0 free.
  double update(double target, double measurement, double dt_s, int limit_sign = 0);
  void reset(double integrator = 0.0);
  double integrator() const { return i_; }
  double p_term() const { return p_; }
  double d_term() const { return d_; }
  const PidGains& gains() const { return g_; }
  PidGains& gains() { return g_; }

 private:
  PidGains g_;
  double e_ = 0, d_ = 0, p_ = 0, i_ = 0;
  bool primed_ = false;
};

double sqrt_controller(double error, double k, double accel_max, double dt_s);

/// First-order low-pass y += (x − y)·(1 − exp(−2π f dt)); f = 0 passes through.
double lowpass_alpha(double cutoff_hz, double dt_s);

double constrain(double x, double lo, double hi);
double wrap_pi(double a);

}  // namespace perch::fc
