// SPDX-License-Identifier: BSD-3-Clause
// Target-lost policy: what the vehicle does when observations stop.
//
//   SEARCHING (never fused since reset(); acquisition.hpp flies the search)
//     --fusion--> TRACKING; PLND_ACQ_TIME_S without one -> the fallback
//     PLND_ACQ_FAIL: ACQUIRE_LAND or ACQUIRE_HOLD (a fusion -> TRACKING) or
//     ACQUIRE_FAILED (final until reset()); PLND_ACQ_TIME_S 0: no time limit
//   TRACKING --nothing fused for PLND_LOST_S--> CONTINUING
//   CONTINUING: keep going on the propagated estimate; fusion -> TRACKING;
//     PLND_CONT_S since the last fusion -> retry (or failsafe when the
//     PLND_RET_MAX attempts are used up)
//   retry: RETRY_CLIMB (climb PLND_CLIMB_M at PLND_CLIMB_SPD above the last
//     known pad position) -> RETRY_WAIT (PLND_RET_WAIT) -> next retry;
//     fusion in either -> TRACKING (the attempt stays counted)
//   below PLND_ALT_MIN the pad is too close to see: a loss there gives
//     BLIND_LAND (vertical descent at PLND_FINAL_SPD), never a retry
//   FAILSAFE_HOLD / FAILSAFE_LAND (PLND_FAILSAFE) are final until reset().
// Time is the flight controller's (microseconds), handed in: no clock reads.
#pragma once

#include <cstdint>

#include "perch/fw/acquisition.hpp"
#include "perch/fw/params.hpp"

namespace perch::fw {

enum class TargetState : uint8_t {
  kSearching,
  kTracking,
  kContinuing,
  kRetryClimb,
  kRetryWait,
  kBlindLand,
  kFailsafeHold,
  kFailsafeLand,
  kAcquireLand,    // search timed out: the host lands on its own (setpoints inactive)
  kAcquireHold,    // search timed out: hold the start point, still looking
  kAcquireFailed,  // search timed out: hold, final; the host reports it
};
// The states before the first fusion: the search and its fallbacks.
inline bool is_acquisition(TargetState s) {
  return s == TargetState::kSearching || s == TargetState::kAcquireLand ||
         s == TargetState::kAcquireHold || s == TargetState::kAcquireFailed;
}
const char* to_string(TargetState s);

struct LostPolicyConfig {
  uint64_t lost_us = 400000;
  uint64_t continue_us = 1000000;
  float climb_mps = 0.5f;
  float climb_m = 1.5f;
  uint64_t wait_us = 2000000;
  uint8_t retry_max = 2;
  FailsafeAction failsafe = FailsafeAction::kHold;
  float alt_min_m = 0.5f;
  uint64_t acquire_us = 60000000;  // PLND_ACQ_TIME_S; 0: SEARCHING has no time limit
  AcquireFallback acquire_fallback = AcquireFallback::kHold;
};
LostPolicyConfig lost_policy_config(const ParamSet& p);

struct LostPolicyInput {
  uint64_t now_us = 0;
  bool has_fusion = false;  // the estimator has fused at least once since reset
  uint64_t last_fusion_us = 0;
  bool height_valid = false;
  float height_m = 0.0f;  // above the pad
  float pos_d_m = 0.0f;   // vehicle down position (NED)
  bool acquire = false;   // this landing searches (LandTarget::kRequired, PLND_ACQ_TIME_S > 0)
};

class LostPolicy {
 public:
  void reset() { *this = LostPolicy{}; }
  TargetState update(const LostPolicyInput& in, const LostPolicyConfig& cfg) {
    if (still_tracking(in.now_us, in.has_fusion, in.last_fusion_us, cfg)) return state_;
    return update_transitions(in, cfg);
  }
  // The common case of update(), for a caller that builds the input only
  // when needed: tracking, and the last fusion is fresh (no transition).
  bool still_tracking(uint64_t now_us, bool has_fusion, uint64_t last_fusion_us,
                      const LostPolicyConfig& cfg) const {
    return state_ == TargetState::kTracking && has_fusion && now_us - last_fusion_us <= cfg.lost_us;
  }
  TargetState state() const { return state_; }
  uint8_t retries() const { return retries_; }
  // Down position the current climb aims for (RETRY_CLIMB).
  float climb_target_d_m() const { return climb_target_d_m_; }
  uint32_t transitions() const { return transitions_; }
  // When SEARCHING began (the first update after reset()).
  uint64_t search_start_us() const { return search_start_us_; }

 private:
  TargetState update_transitions(const LostPolicyInput& in, const LostPolicyConfig& cfg);
  void enter(TargetState s);
  void next_attempt(const LostPolicyInput& in, const LostPolicyConfig& cfg);

  TargetState state_ = TargetState::kSearching;
  uint8_t retries_ = 0;
  float climb_target_d_m_ = 0.0f;
  uint64_t phase_start_us_ = 0;
  bool search_started_ = false;
  uint64_t search_start_us_ = 0;
  uint32_t transitions_ = 0;
};

}  // namespace perch::fw
