// SPDX-License-Identifier: BSD-3-Clause
// perch::fw::PrecLand — what a flight controller hosts: parameters,
// estimator and setpoint controller behind one call per loop tick.
//
//   PrecLand<> pl;                                // static storage, no heap
//   pl.set_param("PLND_CAM_POS_X", 0.08f);        // ParamError as a value
//   each tick:  const PrecLandOutput& out = pl.step(nav, obs, n_obs);
//
// See firmware/README.md for the full host API.
#pragma once

#include <cstddef>

#include "perch/fw/controller.hpp"
#include "perch/fw/estimator.hpp"
#include "perch/fw/params.hpp"

namespace perch::fw {

struct PrecLandOutput {
  Estimate estimate;
  Setpoints setpoints;
  uint8_t n_fused = 0;  // observations of this step that were fused
  uint8_t n_rejected = 0;
  RejectReason last_reject = RejectReason::kNone;  // of this step
};

class PrecisionLanding {
 public:
  PrecisionLanding(NavSlot* storage, size_t capacity);
  PrecisionLanding(const PrecisionLanding&) = delete;
  PrecisionLanding& operator=(const PrecisionLanding&) = delete;

  const ParamSet& params() const { return params_; }
  ParamError set_param(ParamId id, float value);
  ParamError set_param(const char* name, float value);
  ParamError set_param_at(size_t index, float value);

  // One loop tick: the navigation sample, then the observations that arrived
  // since the previous tick (in arrival order). `results`, when given, gets
  // one ObserveResult per observation.
  // Inline (it is glue): the host's loop calls the three parts directly; the
  // observation loop is out of line, so a tick without one pays nothing for it.
  const PrecLandOutput& step(const NavSample& nav, const Observation* obs = nullptr,
                             size_t n_obs = 0, ObserveResult* results = nullptr) {
    estimator_.push_nav(nav);
    out_.n_fused = 0;
    out_.n_rejected = 0;
    out_.last_reject = RejectReason::kNone;
    if (n_obs > 0) observe_all(obs, n_obs, results);
    estimator_.estimate(&out_.estimate);
    controller_.update(nav, out_.estimate, estimator_.health(), &out_.setpoints);
    return out_;
  }

  const PrecLandOutput& output() const { return out_; }
  const EstimatorHealth& health() const { return estimator_.health(); }
  const LandingEstimator& estimator() const { return estimator_; }
  // Telemetry, derived when called (not per tick): same values as a per-tick
  // computation would give.
  EstimateCovariance covariance() const { return estimator_.covariance(); }
  // Forgets the target and the lost-policy state (e.g. a new landing).
  // kRequired: a pad never seen is searched for (acquisition.hpp);
  // kOpportunistic (default): SEARCHING stays inactive until the first fusion.
  void reset(LandTarget target = LandTarget::kOpportunistic);

 private:
  void apply_params();
  void observe_all(const Observation* obs, size_t n_obs, ObserveResult* results);

  ParamSet params_;
  LandingEstimator estimator_;
  SetpointController controller_;
  PrecLandOutput out_;
};

template <size_t Capacity = 100>
class PrecLand : private NavHistoryStorage<Capacity>, public PrecisionLanding {
 public:
  PrecLand() : PrecisionLanding(this->nav_slots_, Capacity) {}
};

}  // namespace perch::fw
