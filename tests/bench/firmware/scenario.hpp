// SPDX-License-Identifier: BSD-3-Clause
// The benchmark scenario shared by the Google Benchmark program and the
// callgrind driver: a vehicle hovering 5 m above the pad, PrecLand fed at
// 400 Hz until its 100-slot history is full and the filter is tracking.
// tick() must be interleaved with refresh() every 100 ticks to stay in the
// tracking state; worst_case_tick() fuses an observation captured at the oldest slot of the
// full history (PLND_MAX_LAT_S raised so it is not stale).
#pragma once

#include <cstdint>

#include "perch/fw/precland.hpp"

namespace perch::fw::bench {

class Scenario {
 public:
  Scenario() {
    pl_.set_param("PLND_MAX_LAT_S", 0.3f);
    for (int k = 0; k < 200; ++k) {
      const Observation o = observation(now_us_ - 50000);
      step(k % 13 == 0 && k < 60 ? &o : nullptr);
    }
    // The last observation is now older than the whole history, so every
    // worst-case observation (at the oldest slot) is in capture order.
  }

  // One 400 Hz tick without an observation.
  const PrecLandOutput& tick() { return step(nullptr); }
  // A tick with an ordinary observation (60 ms latency): called every 100
  // ticks, outside the measurement, so the filter stays valid and tracking.
  const PrecLandOutput& refresh() {
    const Observation o = observation(now_us_ - 60000);
    return step(&o);
  }
  // One tick with an observation captured at the oldest slot in the history.
  const PrecLandOutput& worst_case_tick() {
    const Observation o = observation(pl_.estimator().history().oldest().time_us + 2500);
    return step(&o);
  }
  const PrecisionLanding& precland() const { return pl_; }
  ParamError set_param(const char* name, float value) { return pl_.set_param(name, value); }

 private:
  Observation observation(uint64_t capture_us) const {
    Observation o;
    o.arrival_us = now_us_ + 2500;
    o.has_capture = true;
    o.capture_us = capture_us;
    o.pos_body_m = {1.0f, 0.5f, 5.0f};
    o.has_orientation = true;
    return o;
  }
  // The host's navigation sample: filled once, only its time moves (what the
  // benchmark counts is the library's tick, not the host filling a struct).
  static NavSample hover() {
    NavSample nav;
    nav.pos_ned_m = {0.0f, 0.0f, -5.0f};
    nav.has_gyro = true;
    nav.gyro_body_radps = {0.01f, -0.02f, 0.005f};
    return nav;
  }
  const PrecLandOutput& step(const Observation* o) {
    now_us_ += 2500;
    nav_.time_us = now_us_;
    return pl_.step(nav_, o, o != nullptr ? 1 : 0);
  }

  PrecLand<> pl_;
  NavSample nav_ = hover();
  uint64_t now_us_ = 1000000;
};

// The acquisition search: LAND started and the pad never seen; constructed
// 2 s in (past PLND_ACQ_WAIT_S), so every tick flies the expanding square.
class SearchScenario {
 public:
  SearchScenario() {
    nav_.pos_ned_m = {0.0f, 0.0f, -5.0f};
    nav_.has_gyro = true;
    pl_.reset(LandTarget::kRequired);
    for (int k = 0; k < 800; ++k)
      tick();
  }
  const PrecLandOutput& tick() {
    now_us_ += 2500;
    nav_.time_us = now_us_;
    return pl_.step(nav_, nullptr, 0);
  }
  const PrecisionLanding& precland() const { return pl_; }

 private:
  PrecLand<> pl_;
  NavSample nav_;
  uint64_t now_us_ = 1000000;
};

// The estimator alone (no setpoints): same hover, 100-slot history.
class EstimatorScenario {
 public:
  EstimatorScenario() {
    EstimatorConfig cfg;
    cfg.max_latency_us = 300000;
    est_.configure(cfg);
    for (int k = 0; k < 200; ++k) {
      push();
      if (k % 13 == 0) refresh();
    }
  }
  // One tick without an observation: navigation sample in, estimate out.
  const Estimate& estimator_tick() {
    push();
    est_.estimate(&estimate_);
    return estimate_;
  }
  void refresh() {
    Observation o;
    o.arrival_us = now_us_;
    o.has_capture = true;
    o.capture_us = now_us_ - 60000;
    o.pos_body_m = {1.0f, 0.5f, 5.0f};
    est_.observe(o);
  }
  bool valid() const { return estimate_.valid; }

 private:
  void push() {
    now_us_ += 2500;
    NavSample nav;
    nav.time_us = now_us_;
    nav.pos_ned_m = {0.0f, 0.0f, -5.0f};
    nav.has_gyro = true;
    nav.gyro_body_radps = {0.01f, -0.02f, 0.005f};
    est_.push_nav(nav);
  }
  Estimator<> est_;
  Estimate estimate_;
  uint64_t now_us_ = 1000000;
};

}  // namespace perch::fw::bench
