// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/nav_history.hpp"

namespace perch::fw {

bool NavHistory::sample_at(uint64_t time_us, NavSlot* out) const {
  if (size_ == 0 || time_us < oldest().time_us || time_us > newest().time_us) return false;
  // Binary search for the last sample at or before time_us.
  size_t lo = 0;
  size_t hi = size_ - 1;
  while (lo < hi) {
    const size_t mid = (lo + hi + 1) / 2;
    if (at(mid).time_us <= time_us) {
      lo = mid;
    } else {
      hi = mid - 1;
    }
  }
  const NavSlot& a = at(lo);
  if (a.time_us == time_us || lo + 1 == size_) {
    *out = a;
    return true;
  }
  const NavSlot& b = at(lo + 1);
  // Neighbouring samples are microseconds to seconds apart: 32 bits suffice.
  const float s = static_cast<float>(static_cast<uint32_t>(time_us - a.time_us)) /
                  static_cast<float>(static_cast<uint32_t>(b.time_us - a.time_us));
  out->time_us = time_us;
  out->q_body_to_ned = nlerp(a.q_body_to_ned, b.q_body_to_ned, s);
  out->vel_ne_mps = a.vel_ne_mps + s * (b.vel_ne_mps - a.vel_ne_mps);
  out->displacement_ne_m = a.displacement_ne_m + s * (b.displacement_ne_m - a.displacement_ne_m);
  out->pos_d_m = a.pos_d_m + s * (b.pos_d_m - a.pos_d_m);
  out->body_rate_radps = a.body_rate_radps + s * (b.body_rate_radps - a.body_rate_radps);
  return true;
}

}  // namespace perch::fw
