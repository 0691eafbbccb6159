// SPDX-License-Identifier: BSD-3-Clause
#include "synthetic.hpp"

#include <algorithm>
#include <cmath>

namespace perch::fw::test {
namespace {

struct V3 {
  double x, y, z;
};
V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 scale(double s, V3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
V3 unit(V3 a) {
  return scale(1.0 / std::sqrt(dot(a, a)), a);
}

struct VehicleState {
  V3 pos, vel, acc;
  V3 col[3];  // body axes in NED (columns of R body->NED)
};

VehicleState vehicle_at(double t, double a) {
  // north: 0.446 sin(3.14 t) (1.4 m/s, 4.4 m/s^2); east: 1.3 sin(1.07 t + 0.5)
  // (1.4 m/s, 1.5 m/s^2): at most 1.98 m/s and 25 degrees of tilt together.
  const double an = a * 0.446, wn = 3.14, ae = a * 1.3, we = 1.07;
  VehicleState s;
  s.pos = {an * std::sin(wn * t), ae * std::sin(we * t + 0.5), -5.0 + 0.3 * std::sin(0.5 * t)};
  s.vel = {an * wn * std::cos(wn * t), ae * we * std::cos(we * t + 0.5),
           0.3 * 0.5 * std::cos(0.5 * t)};
  s.acc = {-an * wn * wn * std::sin(wn * t), -ae * we * we * std::sin(we * t + 0.5),
           -0.3 * 0.25 * std::sin(0.5 * t)};
  const V3 specific_force = s.acc - V3{0, 0, 9.80665};
  const V3 zb = unit(scale(-1.0, specific_force));
  const double yaw = 0.3 * std::sin(0.4 * t);
  const V3 heading{std::cos(yaw), std::sin(yaw), 0.0};
  const V3 yb = unit(cross(zb, heading));
  const V3 xb = cross(yb, zb);
  s.col[0] = xb;
  s.col[1] = yb;
  s.col[2] = zb;
  return s;
}

Quatf quat_from_columns(const V3 c[3]) {
  // R(i, j) = c[j].i
  const double r00 = c[0].x, r11 = c[1].y, r22 = c[2].z;
  const double r21 = c[1].z, r12 = c[2].y, r02 = c[2].x, r20 = c[0].z, r10 = c[0].y, r01 = c[1].x;
  double w, x, y, z;
  const double tr = r00 + r11 + r22;
  if (tr > 0) {
    const double s = std::sqrt(tr + 1.0) * 2;
    w = 0.25 * s;
    x = (r21 - r12) / s;
    y = (r02 - r20) / s;
    z = (r10 - r01) / s;
  } else if (r00 > r11 && r00 > r22) {
    const double s = std::sqrt(1.0 + r00 - r11 - r22) * 2;
    w = (r21 - r12) / s;
    x = 0.25 * s;
    y = (r01 + r10) / s;
    z = (r02 + r20) / s;
  } else if (r11 > r22) {
    const double s = std::sqrt(1.0 + r11 - r00 - r22) * 2;
    w = (r02 - r20) / s;
    x = (r01 + r10) / s;
    y = 0.25 * s;
    z = (r12 + r21) / s;
  } else {
    const double s = std::sqrt(1.0 + r22 - r00 - r11) * 2;
    w = (r10 - r01) / s;
    x = (r02 + r20) / s;
    y = (r12 + r21) / s;
    z = 0.25 * s;
  }
  return {static_cast<float>(w), static_cast<float>(x), static_cast<float>(y),
          static_cast<float>(z)};
}

uint64_t to_us(double t_s) {
  return static_cast<uint64_t>(std::llround(t_s * 1e6));
}

struct PendingObs {
  double arrival_s;
  Observation obs;
  bool outlier;
};

}  // namespace

std::vector<SyntheticTick> make_flight(const SyntheticConfig& cfg) {
  std::mt19937 rng(cfg.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const double t0 = 1.0;  // FC clock starts at 1 s
  const size_t n_ticks = static_cast<size_t>(cfg.duration_s / cfg.tick_s);

  // Target: random walk in velocity, one step per tick (kept per tick so
  // frames between ticks can interpolate).
  std::vector<V3> target_pos(n_ticks + 1), target_vel(n_ticks + 1);
  V3 tp{0, 0, 0}, tv{0, 0, 0};
  for (size_t k = 0; k <= n_ticks; ++k) {
    const double t = static_cast<double>(k) * cfg.tick_s;
    if (cfg.jump_at_s >= 0 && k > 0 && t >= cfg.jump_at_s && t - cfg.tick_s < cfg.jump_at_s) {
      tp.x += cfg.jump_m;
    }
    target_pos[k] = tp;
    target_vel[k] = tv;
    const double sd = cfg.target_accel_nd * std::sqrt(cfg.tick_s);
    const V3 dv{sd * gauss(rng), sd * gauss(rng), 0.0};
    tp = tp + scale(cfg.tick_s, tv + scale(0.5, dv));
    tv = tv + dv;
  }
  auto target_at = [&](double t) {
    const size_t k = std::min(n_ticks, static_cast<size_t>(t / cfg.tick_s));
    return target_pos[k] + scale(t - static_cast<double>(k) * cfg.tick_s, target_vel[k]);
  };

  // Frames, in capture order.
  std::vector<PendingObs> frames;
  const double frame_dt = 1.0 / cfg.obs_rate_hz;
  double last_arrival = 0.0;
  const double tick = cfg.tick_s;
  for (double tc = 0.2; tc < cfg.duration_s - 0.2; tc += frame_dt) {
    if (tc >= cfg.blackout_from_s && tc < cfg.blackout_to_s) continue;
    const VehicleState v = vehicle_at(tc, cfg.amplitude_scale);
    const V3 rel = target_at(tc) - v.pos;
    const V3 lever{cfg.cam_pos_body_m.x, cfg.cam_pos_body_m.y, cfg.cam_pos_body_m.z};
    V3 body{dot(v.col[0], rel) - lever.x, dot(v.col[1], rel) - lever.y,
            dot(v.col[2], rel) - lever.z};
    const double dist = std::sqrt(dot(body, body));
    const double sigma = std::max(cfg.noise_min_m, cfg.noise_frac * dist);
    body = body + V3{sigma * gauss(rng), sigma * gauss(rng), sigma * gauss(rng)};
    const bool outlier = uni(rng) < cfg.outlier_probability;
    if (outlier) {
      const double ang = 2.0 * M_PI * uni(rng);
      body = body + V3{cfg.outlier_m * std::cos(ang), cfg.outlier_m * std::sin(ang), 0.0};
    }
    double arrival = tc;
    if (!cfg.zero_latency) {
      const double lat = cfg.latency_min_s + (cfg.latency_max_s - cfg.latency_min_s) * uni(rng);
      arrival = std::max(tc + lat, last_arrival);
    }
    last_arrival = arrival;
    PendingObs p;
    p.arrival_s = arrival;
    p.outlier = outlier;
    p.obs.has_capture = true;
    p.obs.capture_us = to_us(t0 + tc);
    p.obs.pos_body_m = {static_cast<float>(body.x), static_cast<float>(body.y),
                        static_cast<float>(body.z)};
    // Pad level, x axis at yaw 0.3 rad: q_pad_to_body = q_ned_to_body * q_pad_to_ned.
    p.obs.has_orientation = true;
    const Quatf q_bn = quat_from_columns(v.col);
    const Quatf q_nb{q_bn.w, -q_bn.x, -q_bn.y, -q_bn.z};
    const Quatf q_pad{std::cos(0.15f), 0.0f, 0.0f, std::sin(0.15f)};
    p.obs.q_pad_to_body = multiply(q_nb, q_pad);
    frames.push_back(p);
  }

  std::vector<SyntheticTick> out(n_ticks);
  size_t next_frame = 0;
  for (size_t k = 0; k < n_ticks; ++k) {
    const double t = static_cast<double>(k) * tick;
    const VehicleState v = vehicle_at(t, cfg.amplitude_scale);
    SyntheticTick& s = out[k];
    s.nav.time_us = to_us(t0 + t);
    s.nav.q_body_to_ned = quat_from_columns(v.col);
    s.nav.vel_ned_mps = {static_cast<float>(v.vel.x), static_cast<float>(v.vel.y),
                         static_cast<float>(v.vel.z)};
    s.nav.pos_ned_m = {static_cast<float>(v.pos.x), static_cast<float>(v.pos.y),
                       static_cast<float>(v.pos.z)};
    const V3 rel = target_pos[k] - v.pos;
    s.truth_rel_n_m = rel.x;
    s.truth_rel_e_m = rel.y;
    s.truth_rel_d_m = rel.z;
    s.tilt_rad = std::acos(std::min(1.0, v.col[2].z));
    s.speed_mps = std::sqrt(v.vel.x * v.vel.x + v.vel.y * v.vel.y);
    while (next_frame < frames.size() && frames[next_frame].arrival_s <= t + 1e-9) {
      Observation o = frames[next_frame].obs;
      o.arrival_us = s.nav.time_us;
      s.arrivals.push_back(o);
      s.arrival_is_outlier.push_back(frames[next_frame].outlier);
      ++next_frame;
    }
  }
  return out;
}

Quatf attitude_for(double acc_n, double acc_e, double acc_d, double yaw_rad) {
  const V3 specific_force = V3{acc_n, acc_e, acc_d} - V3{0, 0, 9.80665};
  const V3 zb = unit(scale(-1.0, specific_force));
  const V3 heading{std::cos(yaw_rad), std::sin(yaw_rad), 0.0};
  const V3 yb = unit(cross(zb, heading));
  const V3 cols[3] = {cross(yb, zb), yb, zb};
  return quat_from_columns(cols);
}

ParamSet synthetic_params(const SyntheticConfig& cfg) {
  ParamSet p;
  p.set(ParamId::kCamPosX, cfg.cam_pos_body_m.x);
  p.set(ParamId::kCamPosY, cfg.cam_pos_body_m.y);
  p.set(ParamId::kCamPosZ, cfg.cam_pos_body_m.z);
  return p;
}

}  // namespace perch::fw::test
