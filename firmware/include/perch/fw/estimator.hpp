// SPDX-License-Identifier: BSD-3-Clause
// The landing-target estimator: two axis filters (north, east; see
// axis_filter.hpp), a navigation history (nav_history.hpp) and the
// measurement model (measurement.hpp), with gating and an outlier policy.
//
// Fusion at capture time. The filter keeps a checkpoint: the posterior state
// and covariance at the capture time of the last fused observation, together
// with the navigation sample of that instant. The estimate "now" is the
// checkpoint propagated to the newest navigation sample. An observation
// captured at t_c (anywhere in the history, after the checkpoint) is fused by
//   1. interpolating the navigation state at t_c from the history,
//   2. propagating the checkpoint to t_c (the prior at capture time),
//   3. rotating the measurement with the attitude at t_c, gating, updating,
//   4. making the posterior at t_c the new checkpoint.
// Re-propagation to now, covariance included, is one closed-form jump (the
// discretisation composes exactly, axis_filter.hpp), so the result equals
// tick-by-tick re-propagation through the buffered states while costing O(1)
// instead of O(capacity), and the history stores inputs only (48 bytes per
// slot instead of 88). Observations must therefore arrive in capture order;
// one captured before the last processed one is rejected (out of order).
//
// Variants (PLND_EST_MODE): full uses the capture time, falling back to
// arrival - PLND_FIXED_LAG_S when an observation has none; fixed-lag always uses
// arrival - PLND_FIXED_LAG_S; on-arrival fuses with the newest navigation sample.
#pragma once

#include <cstddef>
#include <cstdint>

#include "perch/fw/axis_filter.hpp"
#include "perch/fw/measurement.hpp"
#include "perch/fw/nav_history.hpp"
#include "perch/fw/params.hpp"
#include "perch/fw/vec.hpp"

namespace perch::fw {

// One tick of the host's navigation solution.
struct NavSample {
  uint64_t time_us = 0;  // FC clock
  Quatf q_body_to_ned;   // attitude
  Vec3f vel_ned_mps;     // vehicle velocity
  Vec3f pos_ned_m;       // vehicle position (local NED)
  bool has_gyro = false;
  Vec3f gyro_body_radps;  // body rates, for the rate-dependent noise term
};

enum class RejectReason : uint8_t {
  kNone,
  kBadValue,    // non-finite or impossible values
  kNoNavData,   // no navigation sample yet
  kFromFuture,  // captured after the newest navigation sample (or after arrival)
  kTooOld,      // captured before the oldest navigation sample in the history
  kStale,       // latency above PLND_MAX_LAT_S
  kOutOfOrder,  // captured at or before the previous observation
  kOutlier,     // NIS above the gate
  kCount
};
constexpr size_t kRejectReasonCount = static_cast<size_t>(RejectReason::kCount);
const char* to_string(RejectReason r);

enum class FuseOutcome : uint8_t { kRejected, kFused, kInitialised, kReinitialised };

struct ObserveResult {
  FuseOutcome outcome = FuseOutcome::kRejected;
  RejectReason reason = RejectReason::kNone;
  uint64_t fused_at_us = 0;  // the instant the observation was fused at
  AxisInnovation innovation[2];
  float nis_joint = 0.0f;
  bool fused() const { return outcome != FuseOutcome::kRejected; }
};

struct EstimatorConfig {
  EstimatorMode mode = EstimatorMode::kFull;
  uint64_t lag_us = 80000;
  uint64_t max_latency_us = 200000;
  uint64_t timeout_us = 1500000;
  float accel_psd_m2ps3 = 0.0049f;  // PLND_ACC_NSE^2
  float init_vel_var_m2ps2 = 0.25f;
  GateMode gate_mode = GateMode::kJoint;
  float gate_axis = 10.83f;
  float gate_joint = 13.82f;
  uint16_t outlier_reset = 5;
  MeasurementConfig measurement;
};
EstimatorConfig estimator_config(const ParamSet& p);

struct EstimatorHealth {
  bool initialised = false;
  uint64_t last_fusion_us = 0;  // capture instant of the last fused observation
  uint32_t observations = 0;
  uint32_t fused = 0;
  uint32_t resets = 0;          // initialisations, re-initialisations included
  uint32_t outlier_resets = 0;  // re-initialisations by the outlier policy
  uint32_t lag_fallbacks = 0;   // observations without capture time in full mode
  uint32_t nav_rejected = 0;    // navigation samples refused (non-finite, not increasing)
  uint32_t rejected[kRejectReasonCount] = {};
  RejectReason last_reject = RejectReason::kNone;
  uint16_t outlier_run = 0;           // current run of consistent gate rejections
  AxisInnovation last_innovation[2];  // of the last gated observation (fused or not)
  float last_nis_joint = 0.0f;
};

// What a tick produces: the mean, the vertical offset and the pad's yaw. The
// covariance is telemetry (read at logging rate), derived on demand by
// LandingEstimator::covariance().
struct Estimate {
  bool valid = false;    // initialised and fused within PLND_EST_TO_S
  uint64_t time_us = 0;  // instant of the estimate (newest nav sample)
  Vec2f pos_rel_ne_m;    // landing point minus vehicle, north/east
  Vec2f vel_rel_ne_mps;
  float pos_rel_d_m = 0.0f;  // down component: height of the vehicle above the pad
  float time_since_fusion_s = 0.0f;
  bool has_pad_yaw = false;
  float pad_yaw_rad = 0.0f;  // NED yaw of the pad's x axis
};

// The covariance of Estimate's north/east state at the same instant (zero
// while not initialised).
struct EstimateCovariance {
  float var_pos_ne_m2[2] = {};
  float cov_pos_vel_ne_m2ps[2] = {};
  float var_vel_ne_m2ps2[2] = {};
};

class LandingEstimator {
 public:
  LandingEstimator(NavSlot* storage, size_t capacity, const EstimatorConfig& cfg);
  LandingEstimator(const LandingEstimator&) = delete;
  LandingEstimator& operator=(const LandingEstimator&) = delete;

  void configure(const EstimatorConfig& cfg);
  const EstimatorConfig& config() const { return cfg_; }
  // Forgets the target (the history is kept).
  void reset_target();

  // One navigation tick; false (and counted) when refused.
  bool push_nav(const NavSample& nav);
  // One observation, after the push_nav of the tick it arrived in.
  ObserveResult observe(const Observation& obs);

  // The estimate at the newest navigation sample.
  void estimate(Estimate* out) const;
  Estimate estimate() const {
    Estimate e;
    estimate(&e);
    return e;
  }
  // The covariance at the newest navigation sample, derived from the
  // checkpoint when called (the tick does not compute it).
  EstimateCovariance covariance() const;
  const EstimatorHealth& health() const { return health_; }
  const NavHistory& history() const { return history_; }

 private:
  struct Checkpoint {
    NavSlot nav;  // navigation state at the checkpoint instant (time included)
    AxisState axis[2];
    CheckpointBasis basis;  // of nav and axis (checkpoint_basis)
    float rel_d_m = 0.0f;
    bool has_pad_yaw = false;
    float pad_yaw_rad = 0.0f;
  };

  RejectReason check_time(const Observation& obs, uint64_t* t_capture_us);
  ObserveResult reject(RejectReason r, ObserveResult result);
  void set_checkpoint(const NavSlot& at, const AxisState x[2]);
  void propagate(const NavSlot& to, AxisPair* out) const;
  void initialise(const NavSlot& at, const Measurement& m);

  EstimatorConfig cfg_;
  AxisNoise noise_;  // of cfg_.accel_psd_m2ps3
  NavHistory history_;
  Checkpoint cp_;
  EstimatorHealth health_;
  bool has_previous_capture_ = false;
  uint64_t previous_capture_us_ = 0;
  Vec2f outlier_anchor_ne_m_;  // last rejected observation, in the displacement frame
  float outlier_anchor_var_m2_ = 0.0f;
};

// The estimator with its history storage. Default capacity: 250 ms at 400 Hz.
template <size_t Capacity = 100>
class Estimator : private NavHistoryStorage<Capacity>, public LandingEstimator {
 public:
  explicit Estimator(const EstimatorConfig& cfg = EstimatorConfig{})
      : LandingEstimator(this->nav_slots_, Capacity, cfg) {}
};

}  // namespace perch::fw
