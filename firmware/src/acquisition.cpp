// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/acquisition.hpp"

#include <cmath>

#include "perch/fw/time_us.hpp"

namespace perch::fw {

AcquisitionConfig acquisition_config(const ParamSet& p) {
  AcquisitionConfig c;
  c.time_us = seconds_to_us(p.get(ParamId::kAcqTimeS));
  c.wait_us = seconds_to_us(p.get(ParamId::kAcqWaitS));
  c.radius_m = p.get(ParamId::kAcqRadM);
  c.step_m = p.get(ParamId::kAcqStepM);
  c.speed_mps = p.get(ParamId::kAcqSpd);
  c.climb_m = p.get(ParamId::kAcqClimbM);
  c.climb_mps = p.get(ParamId::kClimbSpd);
  c.fallback = static_cast<AcquireFallback>(p.get_int(ParamId::kAcqFail));
  return c;
}

namespace {

// Pairs of legs in one square: N = ceil(2 r / s) + 1.
int32_t square_pairs(float step_m, float radius_m) {
  const float q = 2.0f * radius_m / step_m;
  int32_t n = static_cast<int32_t>(q);
  if (static_cast<float>(n) < q) ++n;
  return n + 1;
}

}  // namespace

float expanding_square_length_m(float step_m, float radius_m) {
  const int32_t n = square_pairs(step_m, radius_m);
  return step_m * static_cast<float>(n) * static_cast<float>(n + 1);
}

Vec2f expanding_square_ne_m(float path_m, float step_m, float radius_m) {
  if (!(path_m > 0.0f) || !(step_m > 0.0f)) return {};
  const float period_m = expanding_square_length_m(step_m, radius_m);
  if (path_m >= period_m) {
    path_m -= period_m * static_cast<float>(static_cast<int32_t>(path_m / period_m));
  }
  const float u = path_m / step_m;
  // The pair n with n(n+1) <= u < (n+1)(n+2); the root is corrected for
  // rounding both ways.
  int32_t n = static_cast<int32_t>((std::sqrt(1.0f + 4.0f * u) - 1.0f) * 0.5f);
  while (n > 0 && static_cast<float>(n) * static_cast<float>(n + 1) > u)
    --n;
  while (static_cast<float>(n + 1) * static_cast<float>(n + 2) <= u)
    ++n;
  const float corner =
      (n % 2 != 0) ? 0.5f * static_cast<float>(n + 1) : -0.5f * static_cast<float>(n);
  const float sign = (n % 2 != 0) ? -1.0f : 1.0f;
  const float leg = static_cast<float>(n + 1);
  const float rem = u - static_cast<float>(n) * static_cast<float>(n + 1);
  Vec2f p{corner, corner};
  if (rem < leg) {
    p.x += sign * rem;
  } else {
    p.x += sign * leg;
    p.y += sign * (rem - leg);
  }
  p = {p.x * step_m, p.y * step_m};
  const float r2 = dot(p, p);
  if (r2 > radius_m * radius_m) {
    const float k = radius_m / std::sqrt(r2);
    p = {p.x * k, p.y * k};
  }
  return p;
}

AcquisitionTarget acquisition_target(float elapsed_s, float start_d_m,
                                     const AcquisitionConfig& cfg) {
  AcquisitionTarget t;
  t.pos_d_m = start_d_m;
  const float wait_s = static_cast<float>(static_cast<uint32_t>(cfg.wait_us)) * 1e-6f;
  if (elapsed_s <= wait_s) return t;
  t.pos_d_m = start_d_m - cfg.climb_m;
  t.offset_ne_m =
      expanding_square_ne_m((elapsed_s - wait_s) * cfg.speed_mps, cfg.step_m, cfg.radius_m);
  return t;
}

}  // namespace perch::fw
