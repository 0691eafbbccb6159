// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/precland.hpp"

namespace perch::fw {

PrecisionLanding::PrecisionLanding(NavSlot* storage, size_t capacity)
    : estimator_(storage, capacity, estimator_config(params_)) {
  apply_params();
}

void PrecisionLanding::apply_params() {
  estimator_.configure(estimator_config(params_));
  controller_.configure(controller_config(params_));
}

ParamError PrecisionLanding::set_param(ParamId id, float value) {
  const ParamError e = params_.set(id, value);
  if (e == ParamError::kOk) apply_params();
  return e;
}

ParamError PrecisionLanding::set_param(const char* name, float value) {
  const ParamError e = params_.set(name, value);
  if (e == ParamError::kOk) apply_params();
  return e;
}

ParamError PrecisionLanding::set_param_at(size_t index, float value) {
  const ParamError e = params_.set_at(index, value);
  if (e == ParamError::kOk) apply_params();
  return e;
}

void PrecisionLanding::reset(LandTarget target) {
  estimator_.reset_target();
  controller_.reset(target);
  out_ = PrecLandOutput{};
}

void PrecisionLanding::observe_all(const Observation* obs, size_t n_obs, ObserveResult* results) {
  for (size_t i = 0; i < n_obs; ++i) {
    const ObserveResult r = estimator_.observe(obs[i]);
    if (results != nullptr) results[i] = r;
    if (r.fused()) {
      ++out_.n_fused;
    } else {
      ++out_.n_rejected;
      out_.last_reject = r.reason;
    }
  }
}

}  // namespace perch::fw
