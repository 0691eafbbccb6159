// SPDX-License-Identifier: BSD-3-Clause
// Minimal fixed-size vector and quaternion types for the freestanding library.
//
// Single precision throughout (an STM32F4 has a single-precision FPU only).
// Quaternions are Hamilton, scalar first (w, x, y, z), as in MAVLink. A
// quaternion named q_a_to_b rotates a vector expressed in frame a into frame b:
//   v_b = q v_a q*   (rotate(q_a_to_b, v_a)).
#pragma once

#include <cmath>

namespace perch::fw {

struct Vec2f {
  float x = 0.0f;
  float y = 0.0f;
};

struct Vec3f {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
};

struct Quatf {
  float w = 1.0f;
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
};

inline Vec2f operator+(Vec2f a, Vec2f b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2f operator-(Vec2f a, Vec2f b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2f operator*(float s, Vec2f a) {
  return {s * a.x, s * a.y};
}
inline float dot(Vec2f a, Vec2f b) {
  return a.x * b.x + a.y * b.y;
}
inline float norm(Vec2f a) {
  return std::sqrt(dot(a, a));
}

inline Vec3f operator+(Vec3f a, Vec3f b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3f operator-(Vec3f a, Vec3f b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3f operator*(float s, Vec3f a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline float dot(Vec3f a, Vec3f b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline float norm(Vec3f a) {
  return std::sqrt(dot(a, a));
}
inline Vec3f cross(Vec3f a, Vec3f b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline bool is_finite(float v) {
  return std::isfinite(v);
}
// True when a sum of values is finite, hence every term is: a NaN or an
// infinity anywhere makes the sum NaN or infinite, and s - s is then NaN.
// (Also refuses finite terms whose sum overflows, i.e. magnitudes near
// FLT_MAX, which no navigation value has.)
inline bool sum_is_finite(float sum) {
  return sum - sum == 0.0f;
}
inline bool is_finite(Vec2f v) {
  return is_finite(v.x) && is_finite(v.y);
}
inline bool is_finite(Vec3f v) {
  return is_finite(v.x) && is_finite(v.y) && is_finite(v.z);
}
inline bool is_finite(const Quatf& q) {
  return is_finite(q.w) && is_finite(q.x) && is_finite(q.y) && is_finite(q.z);
}

inline float norm(const Quatf& q) {
  return std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
}

// Rotates v by the unit quaternion q: v' = v + 2w (u x v) + 2 u x (u x v),
// with u the vector part. 15 multiplies, no trigonometry.
inline Vec3f rotate(const Quatf& q, Vec3f v) {
  const Vec3f u{q.x, q.y, q.z};
  const Vec3f t = 2.0f * cross(u, v);
  return v + q.w * t + cross(u, t);
}

inline Quatf multiply(const Quatf& a, const Quatf& b) {
  return {
      a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// Normalised linear interpolation between two attitudes a few milliseconds
// apart (shortest arc). Accurate to well below a microradian at 400 Hz.
inline Quatf nlerp(const Quatf& a, const Quatf& b, float s) {
  const float d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  const float sb = d < 0.0f ? -s : s;
  const float sa = 1.0f - s;
  Quatf r{sa * a.w + sb * b.w, sa * a.x + sb * b.x, sa * a.y + sb * b.y, sa * a.z + sb * b.z};
  const float n = norm(r);
  const float inv = n > 0.0f ? 1.0f / n : 0.0f;
  return {r.w * inv, r.x * inv, r.y * inv, r.z * inv};
}

constexpr float kPi = 3.14159265358979f;

// Wraps an angle to (-pi, pi].
inline float wrap_pi(float a_rad) {
  while (a_rad > kPi)
    a_rad -= 2.0f * kPi;
  while (a_rad <= -kPi)
    a_rad += 2.0f * kPi;
  return a_rad;
}

inline float clampf(float v, float lo, float hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

}  // namespace perch::fw
