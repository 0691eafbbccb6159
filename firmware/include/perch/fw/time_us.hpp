// SPDX-License-Identifier: BSD-3-Clause
// Microsecond time arithmetic. The flight controller's clock is uint64_t
// microseconds; durations inside the library are short, so conversions go
// through 32 bits: on a Cortex-M4F a 64-bit <-> float conversion is a soft
// library call (and pulls in double-precision emulation), a 32-bit one is a
// single VCVT instruction.
#pragma once

#include <cstdint>

namespace perch::fw {

// to_us - from_us in seconds, clamped to +-2147 s.
inline float seconds_between(uint64_t from_us, uint64_t to_us) {
  int64_t d = static_cast<int64_t>(to_us - from_us);
  if (d > INT32_MAX) d = INT32_MAX;
  if (d < -INT32_MAX) d = -INT32_MAX;
  return static_cast<float>(static_cast<int32_t>(d)) * 1e-6f;
}

// to_us - from_us in seconds for to_us >= from_us, clamped to 4294 s: the
// cheap form for durations known not to be negative (one compare, one
// unsigned 32-bit conversion).
inline float seconds_since(uint64_t from_us, uint64_t to_us) {
  const uint64_t d = to_us - from_us;
  return static_cast<float>(d > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(d)) * 1e-6f;
}

// A non-negative duration in seconds (at most 4294 s) to microseconds.
inline uint64_t seconds_to_us(float s) {
  if (!(s > 0.0f)) return 0;
  if (s >= 4294.0f) return 4294000000u;
  return static_cast<uint32_t>(s * 1e6f + 0.5f);
}

}  // namespace perch::fw
