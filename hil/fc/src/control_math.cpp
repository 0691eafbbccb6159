// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/control_math.hpp"

#include <algorithm>
#include <cmath>

namespace perch::fc {

double lowpass_alpha(double cutoff_hz, double dt_s) {
  if (cutoff_hz <= 0) return 1.0;
  return 1.0 - std::exp(-2.0 * M_PI * cutoff_hz * dt_s);
}

double constrain(double x, double lo, double hi) {
  return std::min(hi, std::max(lo, x));
}

double wrap_pi(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return a - M_PI;
}

double Pid::update(double target, double measurement, double dt_s, int limit_sign) {
  const double err = target - measurement;
  if (!primed_) {
    e_ = err;
    d_ = 0;
    primed_ = true;
  } else {
    const double prev = e_;
    e_ += (err - e_) * lowpass_alpha(g_.filt_e_hz, dt_s);
    const double d_raw = dt_s > 0 ? (e_ - prev) / dt_s : 0.0;
    d_ += (d_raw - d_) * lowpass_alpha(g_.filt_d_hz, dt_s);
  }
  p_ = g_.kp * e_;
  const double di = g_.ki * e_ * dt_s;
  // Integrate unless that would push further into the reported limit.
  if (!((limit_sign > 0 && di > 0) || (limit_sign < 0 && di < 0))) {
    i_ = constrain(i_ + di, -g_.imax, g_.imax);
  }
  return g_.ff * target + p_ + i_ + g_.kd * d_;
}

void Pid::reset(double integrator) {
  i_ = constrain(integrator, -g_.imax, g_.imax);
  primed_ = false;
  d_ = 0;
}

double sqrt_controller(double error, double k, double accel_max, double dt_s) {
  double out;
  if (accel_max <= 0) {
    out = k * error;
  } else if (k <= 0) {
    out = error > 0 ? std::sqrt(2 * accel_max * error) : -std::sqrt(-2 * accel_max * error);
  } else {
    const double linear = accel_max / (k * k);
    if (std::abs(error) <= linear) {
      out = k * error;
    } else {
      const double s = std::sqrt(2 * accel_max * (std::abs(error) - linear / 2));
      out = error > 0 ? s : -s;
    }
  }
  if (dt_s > 0) out = constrain(out, -std::abs(error) / dt_s, std::abs(error) / dt_s);
  return out;
}

}  // namespace perch::fc
