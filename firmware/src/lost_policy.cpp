// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/lost_policy.hpp"

#include "perch/fw/time_us.hpp"

namespace perch::fw {

const char* to_string(TargetState s) {
  switch (s) {
    case TargetState::kSearching:
      return "searching";
    case TargetState::kTracking:
      return "tracking";
    case TargetState::kContinuing:
      return "continuing";
    case TargetState::kRetryClimb:
      return "retry_climb";
    case TargetState::kRetryWait:
      return "retry_wait";
    case TargetState::kBlindLand:
      return "blind_land";
    case TargetState::kFailsafeHold:
      return "failsafe_hold";
    case TargetState::kFailsafeLand:
      return "failsafe_land";
    case TargetState::kAcquireLand:
      return "acquire_land";
    case TargetState::kAcquireHold:
      return "acquire_hold";
    case TargetState::kAcquireFailed:
      return "acquire_failed";
  }
  return "?";
}

LostPolicyConfig lost_policy_config(const ParamSet& p) {
  LostPolicyConfig c;
  c.lost_us = seconds_to_us(p.get(ParamId::kLostS));
  c.continue_us = seconds_to_us(p.get(ParamId::kContinueS));
  c.climb_mps = p.get(ParamId::kClimbSpd);
  c.climb_m = p.get(ParamId::kClimbM);
  c.wait_us = seconds_to_us(p.get(ParamId::kRetryWaitS));
  c.retry_max = static_cast<uint8_t>(p.get_int(ParamId::kRetryMax));
  c.failsafe = static_cast<FailsafeAction>(p.get_int(ParamId::kFailsafe));
  c.alt_min_m = p.get(ParamId::kAltMin);
  c.acquire_us = seconds_to_us(p.get(ParamId::kAcqTimeS));
  c.acquire_fallback = static_cast<AcquireFallback>(p.get_int(ParamId::kAcqFail));
  return c;
}

void LostPolicy::enter(TargetState s) {
  if (s != state_) ++transitions_;
  state_ = s;
}

void LostPolicy::next_attempt(const LostPolicyInput& in, const LostPolicyConfig& cfg) {
  if (retries_ >= cfg.retry_max) {
    enter(cfg.failsafe == FailsafeAction::kLand ? TargetState::kFailsafeLand
                                                : TargetState::kFailsafeHold);
    return;
  }
  ++retries_;
  climb_target_d_m_ = in.pos_d_m - cfg.climb_m;
  phase_start_us_ = in.now_us;
  enter(TargetState::kRetryClimb);
}

TargetState LostPolicy::update_transitions(const LostPolicyInput& in, const LostPolicyConfig& cfg) {
  if (!search_started_) {
    search_started_ = true;
    search_start_us_ = in.now_us;
  }
  if (state_ == TargetState::kFailsafeHold || state_ == TargetState::kFailsafeLand ||
      state_ == TargetState::kAcquireFailed) {
    return state_;
  }
  const uint64_t since_fusion_us = in.now_us - in.last_fusion_us;
  const bool fresh = in.has_fusion && since_fusion_us <= cfg.lost_us;
  if (fresh) {
    enter(TargetState::kTracking);
    return state_;
  }
  switch (state_) {
    case TargetState::kSearching:
      if (in.acquire && cfg.acquire_us > 0 && in.now_us - search_start_us_ >= cfg.acquire_us) {
        enter(cfg.acquire_fallback == AcquireFallback::kLand   ? TargetState::kAcquireLand
              : cfg.acquire_fallback == AcquireFallback::kHold ? TargetState::kAcquireHold
                                                               : TargetState::kAcquireFailed);
      }
      break;
    case TargetState::kBlindLand:
    case TargetState::kAcquireLand:
    case TargetState::kAcquireHold:
      break;
    case TargetState::kTracking:
      enter(in.height_valid && in.height_m <= cfg.alt_min_m ? TargetState::kBlindLand
                                                            : TargetState::kContinuing);
      break;
    case TargetState::kContinuing:
      if (since_fusion_us > cfg.continue_us) next_attempt(in, cfg);
      break;
    case TargetState::kRetryClimb: {
      // Reached the height, or took twice as long as the climb should.
      const float climb_s = cfg.climb_m / cfg.climb_mps;
      const uint64_t limit_us = seconds_to_us(2.0f * climb_s + 1.0f);
      if (in.pos_d_m <= climb_target_d_m_ + 0.05f || in.now_us - phase_start_us_ > limit_us) {
        phase_start_us_ = in.now_us;
        enter(TargetState::kRetryWait);
      }
      break;
    }
    case TargetState::kRetryWait:
      if (in.now_us - phase_start_us_ > cfg.wait_us) next_attempt(in, cfg);
      break;
    case TargetState::kFailsafeHold:
    case TargetState::kFailsafeLand:
    case TargetState::kAcquireFailed:
      break;
  }
  return state_;
}

}  // namespace perch::fw
