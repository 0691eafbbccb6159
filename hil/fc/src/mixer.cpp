// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/mixer.hpp"

#include <algorithm>
#include <cmath>

#include "perch/fc/control_math.hpp"

namespace perch::fc {
namespace {

struct Arm {
  double angle_deg;
  int yaw;
};

std::vector<MotorFactor> from_arms(const std::vector<Arm>& arms) {
  std::vector<MotorFactor> f;
  double rmax = 0, pmax = 0, ymax = 0;
  for (const Arm& a : arms) {
    const double th = a.angle_deg * M_PI / 180.0;
    MotorFactor m{std::cos(th + M_PI / 2), std::cos(th), static_cast<double>(a.yaw)};
    rmax = std::max(rmax, std::abs(m.roll));
    pmax = std::max(pmax, std::abs(m.pitch));
    ymax = std::max(ymax, std::abs(m.yaw));
    f.push_back(m);
  }
  for (MotorFactor& m : f) {
    m.roll *= 0.5 / rmax;
    m.pitch *= 0.5 / pmax;
    m.yaw *= 0.5 / ymax;
  }
  return f;
}

}  // namespace

std::vector<MotorFactor> frame_factors(FrameClass f) {
  switch (f) {
    case FrameClass::quad_x:
      return from_arms({{45, 1}, {-135, 1}, {-45, -1}, {135, -1}});
    case FrameClass::octa_quad_x:
      return from_arms(
          {{45, 1}, {-45, -1}, {-135, 1}, {135, -1}, {45, -1}, {-45, 1}, {-135, -1}, {135, 1}});
  }
  return {};
}

Mixer::Mixer(FrameClass f, const OutputParams& out) : factors_(frame_factors(f)), out_(out) {}

double Mixer::thrust_to_actuator(double thrust) const {
  thrust = constrain(thrust, 0.0, 1.0);
  const double e = out_.thrust_expo;
  double lin = thrust;
  if (e > 0) lin = (-(1 - e) + std::sqrt((1 - e) * (1 - e) + 4 * e * thrust)) / (2 * e);
  return out_.spin_min + (out_.spin_max - out_.spin_min) * lin;
}

std::vector<double> Mixer::mix(double roll, double pitch, double yaw, double throttle,
                               bool throttle_priority) {
  limits_ = MixerLimits{};
  roll = constrain(roll, -1, 1);
  pitch = constrain(pitch, -1, 1);
  yaw = constrain(yaw, -1, 1);
  if (throttle < 0) limits_.throttle_lower = true;
  if (throttle > 1) limits_.throttle_upper = true;
  throttle = constrain(throttle, 0, 1);

  const size_t n = factors_.size();
  std::vector<double> rp(n), yw(n);
  double rp_hi = -1e9, rp_lo = 1e9;
  for (size_t i = 0; i < n; ++i) {
    rp[i] = roll * factors_[i].roll + pitch * factors_[i].pitch;
    yw[i] = yaw * factors_[i].yaw;
    rp_hi = std::max(rp_hi, rp[i]);
    rp_lo = std::min(rp_lo, rp[i]);
  }
  // Roll and pitch must fit in [0, 1] around some collective: scale them.
  double rp_scale = 1.0;
  if (rp_hi - rp_lo > 1.0) {
    rp_scale = 1.0 / (rp_hi - rp_lo);
    limits_.roll_pitch = true;
  }
  // Yaw gets the headroom left by roll and pitch around the collective.
  double y_hi = -1e9, y_lo = 1e9;
  for (size_t i = 0; i < n; ++i) {
    y_hi = std::max(y_hi, rp_scale * rp[i] + yw[i]);
    y_lo = std::min(y_lo, rp_scale * rp[i] + yw[i]);
  }
  double y_scale = 1.0;
  if (y_hi - y_lo > 1.0) {
    // Largest yaw share that still fits: search the linear bound.
    const double rp_span = rp_scale * (rp_hi - rp_lo);
    const double room = std::max(0.0, 1.0 - rp_span);
    double y_span = 0;
    for (size_t i = 0; i < n; ++i)
      y_span = std::max(y_span, std::abs(yw[i]));
    y_scale = y_span > 0 ? std::min(1.0, room / (2 * y_span)) : 1.0;
    limits_.yaw = true;
  }
  double hi = -1e9, lo = 1e9;
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) {
    t[i] = rp_scale * rp[i] + y_scale * yw[i];
    hi = std::max(hi, t[i]);
    lo = std::min(lo, t[i]);
  }
  // Throttle priority (on the ground): the attitude terms shrink to what
  // fits under the commanded collective instead of raising it.
  if (throttle_priority && throttle + lo < 0.0 && lo < 0.0) {
    const double k = throttle / -lo;
    for (size_t i = 0; i < n; ++i)
      t[i] *= k;
    hi *= k;
    lo = -throttle;
    limits_.yaw = true;
  }
  // Move the collective as little as needed to fit every motor in [0, 1].
  double collective = throttle;
  if (collective + hi > 1.0) {
    collective = 1.0 - hi;
    limits_.throttle_upper = true;
  }
  if (collective + lo < 0.0) {
    collective = -lo;
    limits_.throttle_lower = true;
  }
  if (limits_.roll_pitch || limits_.yaw) ++saturations_;
  std::vector<double> u(n);
  for (size_t i = 0; i < n; ++i)
    u[i] = thrust_to_actuator(collective + t[i]);
  return u;
}

std::vector<double> Mixer::idle(bool armed) const {
  return std::vector<double>(factors_.size(), armed ? out_.spin_arm : 0.0);
}

}  // namespace perch::fc
