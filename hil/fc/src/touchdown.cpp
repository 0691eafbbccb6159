// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/touchdown.hpp"

#include <algorithm>

#include "perch/fc/control_math.hpp"

namespace perch::fc {
namespace {
constexpr double kGravity_mps2 = 9.80665;
}  // namespace

void TouchdownDetector::reset() {
  accel_f_ = 0;
  timer_s_ = 0;
  fall_s_ = 0;
  sinking_seen_ = false;
  latched_ = false;
  maybe_supported_ = false;
  supported_ = false;
}

void TouchdownDetector::release(TouchdownRelease why) {
  if (!latched_) return;
  latched_ = false;
  timer_s_ = 0;
  last_release_ = why;
  switch (why) {
    case TouchdownRelease::ended:
      ++counters_.released_ended;
      break;
    case TouchdownRelease::overspeed:
      ++counters_.released_overspeed;
      break;
    case TouchdownRelease::falling:
      ++counters_.released_falling;
      break;
    case TouchdownRelease::tilted:
      ++counters_.released_tilted;
      break;
    case TouchdownRelease::none:
      break;
  }
}

bool TouchdownDetector::update(const TouchdownInput& in, double dt_s) {
  const double a = constrain(in.accel_down_mps2, -2 * kGravity_mps2, 2 * kGravity_mps2);
  accel_f_ += (a - accel_f_) * lowpass_alpha(p_.accel_filter_hz, dt_s);
  const double cmd = in.descent_cmd_mps;
  const double r = std::max(in.thrust_frac, 0.0);
  const double a_free = kGravity_mps2 * (1.0 - r);
  supported_ = r < p_.thrust_max_frac && accel_f_ < a_free - p_.accel_margin_mps2 &&
               in.rate_radps < p_.rate_max_radps;

  if (!in.landing || cmd <= 0.05)
    sinking_seen_ = false;
  else if (in.vel_down_mps > p_.sink_seen_frac * cmd)
    sinking_seen_ = true;
  const bool blocked = sinking_seen_ && in.vel_down_mps < p_.blocked_frac * cmd &&
                       in.vel_down_mps > -p_.rise_max_mps;
  if (blocked && !supported_) ++counters_.unsupported_stall_ticks;
  timer_s_ = blocked ? timer_s_ + dt_s : 0.0;

  fall_s_ = accel_f_ > p_.release_fall_mps2 ? fall_s_ + dt_s : 0.0;
  if (!in.landing || cmd < 0)
    release(TouchdownRelease::ended);
  else if (in.vel_down_mps > cmd + p_.release_overspeed_mps)
    release(TouchdownRelease::overspeed);
  else if (fall_s_ >= p_.release_fall_s)
    release(TouchdownRelease::falling);
  else if (in.tilt_rad > p_.release_tilt_rad)
    release(TouchdownRelease::tilted);

  // The ground stopped the sink: decelerated upward harder than the rotors,
  // below hover, can push (a real lift, not the filter lagging a cut).
  const bool impact = sinking_seen_ && r < p_.thrust_max_frac && accel_f_ < -p_.impact_accel_mps2 &&
                      in.vel_down_mps > -p_.rise_max_mps &&
                      in.rate_radps < p_.impact_rate_max_radps;
  const bool confirmed = timer_s_ >= p_.confirm_s && supported_;
  if (in.landing && !latched_ && (confirmed || impact) && in.tilt_rad <= p_.release_tilt_rad) {
    latched_ = true;
    ++counters_.latched;
    if (!confirmed) ++counters_.latched_on_impact;
  }
  maybe_supported_ = in.landing && in.land_detector_maybe && supported_;
  return suspected();
}

}  // namespace perch::fc
