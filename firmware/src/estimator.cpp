// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/estimator.hpp"

#include "perch/fw/time_us.hpp"

namespace perch::fw {

const char* to_string(RejectReason r) {
  switch (r) {
    case RejectReason::kNone:
      return "none";
    case RejectReason::kBadValue:
      return "bad_value";
    case RejectReason::kNoNavData:
      return "no_nav_data";
    case RejectReason::kFromFuture:
      return "from_future";
    case RejectReason::kTooOld:
      return "too_old";
    case RejectReason::kStale:
      return "stale";
    case RejectReason::kOutOfOrder:
      return "out_of_order";
    case RejectReason::kOutlier:
      return "outlier";
    case RejectReason::kCount:
      break;
  }
  return "?";
}

EstimatorConfig estimator_config(const ParamSet& p) {
  EstimatorConfig c;
  c.mode = static_cast<EstimatorMode>(p.get_int(ParamId::kEstMode));
  c.lag_us = seconds_to_us(p.get(ParamId::kFixedLagS));
  c.max_latency_us = seconds_to_us(p.get(ParamId::kMaxLatS));
  c.timeout_us = seconds_to_us(p.get(ParamId::kEstTimeoutS));
  const float nd = p.get(ParamId::kAccNoise);
  c.accel_psd_m2ps3 = nd * nd;
  const float vsd = p.get(ParamId::kInitVelSd);
  c.init_vel_var_m2ps2 = vsd * vsd;
  c.gate_mode = static_cast<GateMode>(p.get_int(ParamId::kGateMode));
  c.gate_axis = p.get(ParamId::kGateAxis);
  c.gate_joint = p.get(ParamId::kGateJoint);
  c.outlier_reset = static_cast<uint16_t>(p.get_int(ParamId::kOutlierReset));
  c.measurement.cam_pos_body_m = {p.get(ParamId::kCamPosX), p.get(ParamId::kCamPosY),
                                  p.get(ParamId::kCamPosZ)};
  c.measurement.noise_frac = p.get(ParamId::kNoiseFrac);
  c.measurement.noise_min_m = p.get(ParamId::kNoiseMinM);
  c.measurement.noise_rate_s = p.get(ParamId::kNoiseRateS);
  return c;
}

LandingEstimator::LandingEstimator(NavSlot* storage, size_t capacity, const EstimatorConfig& cfg)
    : cfg_(cfg), noise_(axis_noise(cfg.accel_psd_m2ps3)), history_(storage, capacity) {}

void LandingEstimator::reset_target() {
  health_.initialised = false;
  health_.outlier_run = 0;
  has_previous_capture_ = false;
}

bool LandingEstimator::push_nav(const NavSample& nav) {
  const Quatf& q = nav.q_body_to_ned;
  float sum = q.w + q.x + q.y + q.z + nav.vel_ned_mps.x + nav.vel_ned_mps.y + nav.vel_ned_mps.z +
              nav.pos_ned_m.x + nav.pos_ned_m.y + nav.pos_ned_m.z;
  if (nav.has_gyro) sum += nav.gyro_body_radps.x + nav.gyro_body_radps.y + nav.gyro_body_radps.z;
  const bool finite = sum_is_finite(sum);
  const bool first = history_.empty();
  if (!finite || (!first && nav.time_us <= history_.newest().time_us)) {
    ++health_.nav_rejected;
    return false;
  }
  const Vec2f vel{nav.vel_ned_mps.x, nav.vel_ned_mps.y};
  Vec2f displacement;
  if (!first) {
    const NavSlot& prev = history_.newest();
    const float dt = seconds_since(prev.time_us, nav.time_us);  // > 0, checked above
    displacement = prev.displacement_ne_m + (0.5f * dt) * (prev.vel_ne_mps + vel);
  }
  NavSlot& s = history_.push_slot();
  s.time_us = nav.time_us;
  s.q_body_to_ned = nav.q_body_to_ned;
  s.vel_ne_mps = vel;
  s.displacement_ne_m = displacement;
  s.pos_d_m = nav.pos_ned_m.z;
  s.body_rate_radps = nav.has_gyro ? norm(nav.gyro_body_radps) : 0.0f;
  return true;
}

void LandingEstimator::configure(const EstimatorConfig& cfg) {
  cfg_ = cfg;
  noise_ = axis_noise(cfg.accel_psd_m2ps3);
}

void LandingEstimator::set_checkpoint(const NavSlot& at, const AxisState x[2]) {
  cp_.nav = at;
  cp_.axis[0] = x[0];
  cp_.axis[1] = x[1];
  cp_.basis = checkpoint_basis(x, at.vel_ne_mps, at.displacement_ne_m);
}

// The checkpoint never lies after `to`: observations are fused in capture
// order and the estimate is at the newest sample.
void LandingEstimator::propagate(const NavSlot& to, AxisPair* out) const {
  basis_predict(cp_.basis, seconds_since(cp_.nav.time_us, to.time_us), to.vel_ne_mps,
                to.displacement_ne_m, noise_, out);
}

void LandingEstimator::initialise(const NavSlot& at, const Measurement& m) {
  const AxisState x[2] = {
      axis_init(m.pos_rel_ned_m.x, m.variance_m2, -at.vel_ne_mps.x, cfg_.init_vel_var_m2ps2),
      axis_init(m.pos_rel_ned_m.y, m.variance_m2, -at.vel_ne_mps.y, cfg_.init_vel_var_m2ps2)};
  set_checkpoint(at, x);
  cp_.rel_d_m = m.pos_rel_ned_m.z;
  cp_.has_pad_yaw = false;
  health_.initialised = true;
  health_.outlier_run = 0;
  ++health_.resets;
}

RejectReason LandingEstimator::check_time(const Observation& obs, uint64_t* t_capture_us) {
  const uint64_t newest_us = history_.newest().time_us;
  uint64_t t = 0;
  switch (cfg_.mode) {
    case EstimatorMode::kFull:
      if (obs.has_capture) {
        if (obs.capture_us > obs.arrival_us) return RejectReason::kFromFuture;
        t = obs.capture_us;
      } else {
        ++health_.lag_fallbacks;
        t = obs.arrival_us > cfg_.lag_us ? obs.arrival_us - cfg_.lag_us : 0;
      }
      break;
    case EstimatorMode::kFixedLag:
      t = obs.arrival_us > cfg_.lag_us ? obs.arrival_us - cfg_.lag_us : 0;
      break;
    case EstimatorMode::kOnArrival:
      t = newest_us;
      break;
  }
  if (t > newest_us) return RejectReason::kFromFuture;
  if (t < history_.oldest().time_us) return RejectReason::kTooOld;
  if (obs.arrival_us > t && obs.arrival_us - t > cfg_.max_latency_us) return RejectReason::kStale;
  if (has_previous_capture_ && t <= previous_capture_us_) return RejectReason::kOutOfOrder;
  *t_capture_us = t;
  return RejectReason::kNone;
}

ObserveResult LandingEstimator::reject(RejectReason r, ObserveResult result) {
  result.outcome = FuseOutcome::kRejected;
  result.reason = r;
  ++health_.rejected[static_cast<size_t>(r)];
  health_.last_reject = r;
  return result;
}

ObserveResult LandingEstimator::observe(const Observation& obs) {
  ++health_.observations;
  ObserveResult result;
  Vec3f pos_cam_body_m;
  if (!observation_pos_body(obs, &pos_cam_body_m) ||
      (obs.has_orientation && !is_finite(obs.q_pad_to_body))) {
    return reject(RejectReason::kBadValue, result);
  }
  if (history_.empty()) return reject(RejectReason::kNoNavData, result);
  uint64_t t_c = 0;
  const RejectReason time_reason = check_time(obs, &t_c);
  if (time_reason != RejectReason::kNone) return reject(time_reason, result);
  has_previous_capture_ = true;
  previous_capture_us_ = t_c;

  NavSlot at;
  history_.sample_at(t_c, &at);  // cannot fail: t_c was checked against the history
  const Measurement m =
      make_measurement(pos_cam_body_m, at.q_body_to_ned, at.body_rate_radps, cfg_.measurement);
  result.fused_at_us = t_c;

  // Same rule as Estimate::valid: once the estimate is invalid, start afresh.
  const bool timed_out =
      health_.initialised && history_.newest().time_us - cp_.nav.time_us > cfg_.timeout_us;
  if (!health_.initialised || timed_out) {
    initialise(at, m);
    result.outcome = FuseOutcome::kInitialised;
  } else {
    AxisPair predicted;
    propagate(at, &predicted);
    const AxisState prior[2] = {axis_of(predicted, 0), axis_of(predicted, 1)};
    const float z[2] = {m.pos_rel_ned_m.x, m.pos_rel_ned_m.y};
    for (int a = 0; a < 2; ++a)
      result.innovation[a] = axis_innovation(prior[a], z[a], m.variance_m2);
    result.nis_joint = result.innovation[0].nis + result.innovation[1].nis;
    health_.last_innovation[0] = result.innovation[0];
    health_.last_innovation[1] = result.innovation[1];
    health_.last_nis_joint = result.nis_joint;

    const bool outlier = cfg_.gate_mode == GateMode::kJoint
                             ? result.nis_joint > cfg_.gate_joint
                             : (result.innovation[0].nis > cfg_.gate_axis ||
                                result.innovation[1].nis > cfg_.gate_axis);
    if (outlier) {
      // The target's position in the displacement frame (fixed to the ground
      // for a still target): a run of rejections that agree with each other
      // means the estimate, not the observations, is wrong.
      const Vec2f anchor = Vec2f{z[0], z[1]} + at.displacement_ne_m;
      const Vec2f d = anchor - outlier_anchor_ne_m_;
      const bool consistent =
          health_.outlier_run > 0 &&
          dot(d, d) / (outlier_anchor_var_m2_ + m.variance_m2) <= cfg_.gate_joint;
      health_.outlier_run = consistent ? static_cast<uint16_t>(health_.outlier_run + 1) : 1;
      outlier_anchor_ne_m_ = anchor;
      outlier_anchor_var_m2_ = m.variance_m2;
      if (cfg_.outlier_reset == 0 || health_.outlier_run < cfg_.outlier_reset) {
        return reject(RejectReason::kOutlier, result);
      }
      ++health_.rejected[static_cast<size_t>(RejectReason::kOutlier)];
      ++health_.outlier_resets;
      initialise(at, m);
      result.outcome = FuseOutcome::kReinitialised;
    } else {
      const AxisState posterior[2] = {axis_update(prior[0], result.innovation[0], m.variance_m2),
                                      axis_update(prior[1], result.innovation[1], m.variance_m2)};
      set_checkpoint(at, posterior);
      cp_.rel_d_m = m.pos_rel_ned_m.z;
      health_.outlier_run = 0;
      result.outcome = FuseOutcome::kFused;
    }
  }
  if (obs.has_orientation) {
    cp_.has_pad_yaw = true;
    cp_.pad_yaw_rad = pad_yaw_ned_rad(obs.q_pad_to_body, at.q_body_to_ned);
  }
  ++health_.fused;
  health_.last_fusion_us = t_c;
  return result;
}

void LandingEstimator::estimate(Estimate* e) const {
  if (!health_.initialised || history_.empty()) {
    *e = Estimate{};
    return;
  }
  const NavSlot& now = history_.newest();
  // propagate(), mean only, spelled out so that t serves twice.
  const float t_s = seconds_since(cp_.nav.time_us, now.time_us);
  Vec2f pos;  // locals: e may alias the state, so each store would force reloads
  Vec2f vel;
  basis_predict_mean(cp_.basis, t_s, now.vel_ne_mps, now.displacement_ne_m, &pos, &vel);
  e->pos_rel_ne_m = pos;
  e->vel_rel_ne_mps = vel;
  e->valid = now.time_us - cp_.nav.time_us <= cfg_.timeout_us;
  e->time_us = now.time_us;
  e->pos_rel_d_m = cp_.rel_d_m - (now.pos_d_m - cp_.nav.pos_d_m);
  e->time_since_fusion_s = t_s;
  e->has_pad_yaw = cp_.has_pad_yaw;
  e->pad_yaw_rad = cp_.pad_yaw_rad;
}

EstimateCovariance LandingEstimator::covariance() const {
  EstimateCovariance c;
  if (!health_.initialised || history_.empty()) return c;
  AxisPair x;
  basis_predict_cov(cp_.basis, seconds_since(cp_.nav.time_us, history_.newest().time_us), noise_,
                    &x);
  c.var_pos_ne_m2[0] = x.p_pp_m2.x;
  c.var_pos_ne_m2[1] = x.p_pp_m2.y;
  c.cov_pos_vel_ne_m2ps[0] = x.p_pv_m2ps.x;
  c.cov_pos_vel_ne_m2ps[1] = x.p_pv_m2ps.y;
  c.var_vel_ne_m2ps2[0] = x.p_vv_m2ps2.x;
  c.var_vel_ne_m2ps2[1] = x.p_vv_m2ps2.y;
  return c;
}

}  // namespace perch::fw
