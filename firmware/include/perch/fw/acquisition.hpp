// SPDX-License-Identifier: BSD-3-Clause
// Acquisition: what the vehicle does when LAND starts and the pad has never
// been seen (TargetState SEARCHING, no fusion since reset()).
//
// Only for a landing that requires the target: the host says so per landing,
// reset(LandTarget::kRequired) (MAVLink's MAV_CMD_NAV_LAND param2 = 2,
// PRECISION_LAND_MODE_REQUIRED, is the natural source). reset() alone is
// opportunistic (param2 = 1; a LAND at home, an emergency landing): SEARCHING
// keeps the setpoints inactive until the first fusion, as before.
//
// At the first tick after reset() the controller records the start point
// (local NED, horizontal p0 and down d0). It then
//   1. holds p0 at d0 for PLND_ACQ_WAIT_S (a pad already in view is fused
//      within a frame or two and the landing begins where it started);
//   2. flies a carrot along an expanding square around p0 at PLND_ACQ_SPD,
//      legs of 1, 1, 2, 2, 3, 3, ... times PLND_ACQ_STEP_M heading N, E, S,
//      W, N, ..., clipped to the disc |p - p0| <= PLND_ACQ_RAD_M, and climbs
//      (at most PLND_CLIMB_SPD) to d0 - PLND_ACQ_CLIMB_M, which widens the
//      camera's footprint; once the square covers the disc the carrot returns
//      to p0 and the square repeats;
//   3. after PLND_ACQ_TIME_S in SEARCHING without a fusion, the fallback
//      PLND_ACQ_FAIL: ACQUIRE_LAND (the setpoints go inactive: the host lands
//      as it would without this library, ArduCopter's behaviour),
//      ACQUIRE_HOLD (hold p0 at the search height, still looking) or
//      ACQUIRE_FAILED (hold, final until reset(): the host reports it and a
//      mission decides).
// A fusion in SEARCHING, ACQUIRE_HOLD or ACQUIRE_LAND starts the precision
// landing (TRACKING); a target lost after that is the target-lost policy's
// (lost_policy.hpp), never a new search. PLND_ACQ_TIME_S 0 disables all of
// this: SEARCHING keeps the setpoints inactive until the first fusion.
//
// The square, in units of the step s with u = path length / s: after n pairs
// of legs the path length is n(n+1) and the corner is c_n (1, 1) with
// c_n = (n+1)/2 for odd n, -n/2 for even n; pair n goes N then E (even n) or
// S then W (odd n), each leg n+1 long. A square of N pairs reaches n/2 steps
// from p0 on every side, so N = ceil(2 r / s) + 1 pairs cover the disc.
#pragma once

#include <cstdint>

#include "perch/fw/params.hpp"
#include "perch/fw/vec.hpp"

namespace perch::fw {

// What a landing asks of the target (PrecisionLanding::reset).
enum class LandTarget : uint8_t { kOpportunistic = 0, kRequired = 1 };

// PLND_ACQ_FAIL.
enum class AcquireFallback : uint8_t { kLand = 0, kHold = 1, kReport = 2 };

struct AcquisitionConfig {
  uint64_t time_us = 60000000;  // 0: no search
  uint64_t wait_us = 1000000;
  float radius_m = 4.0f;
  float step_m = 2.0f;
  float speed_mps = 1.0f;
  float climb_m = 1.0f;
  float climb_mps = 0.5f;  // PLND_CLIMB_SPD
  AcquireFallback fallback = AcquireFallback::kHold;
  bool enabled() const { return time_us > 0; }
};
AcquisitionConfig acquisition_config(const ParamSet& p);

// Offset (north, east) from the start point of the expanding square after
// `path_m` metres along it, clipped to the disc of `radius_m`; periodic in
// path_m (see the header). step_m > 0.
Vec2f expanding_square_ne_m(float path_m, float step_m, float radius_m);

// Length of one full square (the period of expanding_square_ne_m).
float expanding_square_length_m(float step_m, float radius_m);

// Where the search steers at `elapsed_s` since it started: the horizontal
// offset from the start point and the down position. Pure.
struct AcquisitionTarget {
  Vec2f offset_ne_m;
  float pos_d_m = 0.0f;
};
AcquisitionTarget acquisition_target(float elapsed_s, float start_d_m,
                                     const AcquisitionConfig& cfg);

// Vertical speed (positive down) toward `target_d_m`: 1/s proportional,
// limited to the climb speed both ways, so the search height is held, never
// overshot by more than the host's tracking error.
inline float acquisition_vel_d_mps(float pos_d_m, float target_d_m, float climb_mps) {
  const float v = target_d_m - pos_d_m;
  return v > climb_mps ? climb_mps : (v < -climb_mps ? -climb_mps : v);
}

}  // namespace perch::fw
