// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Touchdown evidence for LAND and RTL's final descent (ArduCopter's
// land_complete_maybe, made to need ground contact).
//
// A landing vehicle is on its feet when something other than its rotors
// carries its weight. In free air, with the collective at a fraction
// r = T / T_hover of the hover thrust (angle boost keeps the vertical
// component), the vehicle accelerates down at
//     a_free = g · (1 − r)        (drag neglected; NED, down positive)
// so a vehicle that, against a commanded descent, stops sinking while the
// rotors carry well under its weight and it does not accelerate down as
// a_free says, stands on something. Touchdown is suspected when, for
// `confirm_s`, all of:
//   - it has sunk at ≥ `sink_seen_frac` of the commanded descent since the
//     landing began (entering LAND from a hover is not a touchdown);
//   - it sinks at < `blocked_frac` of the commanded descent (a foot that
//     touches first rocks the frame, so any slower speed, either sign, counts);
//   - r < `thrust_max_frac` (the rotors are not what holds it up);
//   - a_down (clamped to ±2 g, low-passed at `accel_filter_hz`) <
//     `free_accel_frac` · a_free (an impact's spike must not hold the filter);
//   - body rates < `rate_max_radps` (a tumbling vehicle is not sitting on
//     anything, whatever its accelerometer says).
// An impact latches at once, without waiting for the sink criterion: after
// sinking, with the rotors below hover and not rising faster than
// `rise_max_mps`, the vehicle decelerates UP at more than `impact_accel_mps2`
// (3 m/s², filtered). Rotors below hover cannot do that, nor can a vertical
// gust (a 2 m/s one's drag on the X8, C_dA 0.15 m², is 0.4 N: 0.13 m/s²);
// the ground does, stopping a 0.2–0.5 m/s sink within the 10–30 ms the gear
// needs (−4.6 m/s² filtered at first contact in the run below). The sink
// criterion alone reads the navigation's vertical velocity, whose error
// (σ 0.03 m/s, τ 5 s) is of the order of `blocked_frac` · the final descent
// rate (0.08 m/s at 0.2 m/s): on two feet, pivoting and sliding downwind, a
// frame read 0.09–0.10 m/s for 0.7 s and slid 12 cm before it latched
// (paper-x8 rendered, seed 1, run 9: rest 13.7 cm off, 2.7 cm with the
// impact rule). An impact counts only under `impact_rate_max_radps`: feet
// striking a beam's edge with one side spin the frame (66°/s in
// RaisedHome.RtlOntoTheBeamsEdgeNeverSpoolsDownInTheAir, which then tips
// off), two feet on flat ground in the paper's wind 18–36°/s.
// A bounce or an upward kick fails the last two: the rotors are unloaded
// but the vehicle, in the air, decelerates at a_free. The land detector's
// "maybe" (collective at its floor, still, for 0.2 s) counts only with the
// same support evidence.
//
// Once suspected it holds (re-arming full thrust on a bounce lifts the
// vehicle and walks it downwind) until one of the release reasons, each
// counted: the landing ended or asks to climb; the vehicle sinks
// `release_overspeed_mps` faster than commanded, or accelerates down at more
// than `release_fall_mps2` for `release_fall_s` (it was not on the ground,
// or slid off an edge); or it tilts past `release_tilt_rad` (it is not
// standing on its feet: tipping over the edge of a beam). Spooled down in
// the air, a vehicle falls at ≈ g, so the fall release fires within a few
// ticks: the motors are never held at idle in free air.
#include <cstdint>

namespace perch::fc {

struct TouchdownParams {
  double sink_seen_frac = 0.7;
  double blocked_frac = 0.4;
  double rise_max_mps = 0.5;
  double confirm_s = 0.1;
  double thrust_max_frac = 1.0;
  double accel_margin_mps2 = 1.0;
  double impact_accel_mps2 = 3.0;      // latch at once on an upward deceleration this hard
  double impact_rate_max_radps = 0.8;  // ≈ 46°/s: an edge strike spins the frame faster
  double accel_filter_hz = 10.0;
  double rate_max_radps = 1.5;  // ≈ 86°/s: loose, a first foot's pivot stays under it
  double release_overspeed_mps = 0.25;
  double release_fall_mps2 = 6.0;  // ≈ 0.6 g: a spooled-down vehicle in the air falls at ≈ g
  double release_fall_s = 0.02;
  double release_tilt_rad = 0.436;  // 25°
};

/// One tick of evidence, from the navigation solution and the controller.
struct TouchdownInput {
  bool landing = false;        // LAND, or RTL's final descent
  double descent_cmd_mps = 0;  // commanded descent rate (down positive)
  double vel_down_mps = 0;     // navigation vertical velocity
  double accel_down_mps2 = 0;  // navigation kinematic acceleration, down
  double thrust_frac = 1;      // applied collective / hover collective
  double tilt_rad = 0;         // angle between body z and the vertical
  double rate_radps = 0;       // body rate magnitude
  bool land_detector_maybe = false;
};

enum class TouchdownRelease : uint8_t {
  none,
  ended,      // the landing ended or asks to climb
  overspeed,  // sinking faster than commanded
  falling,    // accelerating down: not on the ground
  tilted,     // tipping over: not standing on its feet
};

struct TouchdownCounters {
  uint32_t latched = 0;
  uint32_t latched_on_impact = 0;  // of `latched`: by the impact rule
  uint32_t released_ended = 0;
  uint32_t released_overspeed = 0;
  uint32_t released_falling = 0;
  uint32_t released_tilted = 0;
  /// Ticks the sinking had stopped but the support evidence was missing
  /// (an upward kick or a free-air stall that the old rule latched on).
  uint32_t unsupported_stall_ticks = 0;
};

class TouchdownDetector {
 public:
  explicit TouchdownDetector(const TouchdownParams& p = {}) : p_(p) {}

  /// Returns suspected().
  bool update(const TouchdownInput& in, double dt_s);
  /// Touchdown suspected: the controller unloads the rotors and levels.
  bool suspected() const { return latched_ || maybe_supported_; }
  /// The support evidence of the last tick (rotors unloaded, not falling).
  bool supported() const { return supported_; }
  double accel_down_filtered_mps2() const { return accel_f_; }
  TouchdownRelease last_release() const { return last_release_; }
  const TouchdownCounters& counters() const { return counters_; }
  /// A new flight (takeoff): forget the filter and the latch.
  void reset();

 private:
  void release(TouchdownRelease why);

  TouchdownParams p_;
  double accel_f_ = 0;
  double timer_s_ = 0;
  double fall_s_ = 0;
  bool sinking_seen_ = false;
  bool latched_ = false;
  bool maybe_supported_ = false;
  bool supported_ = false;
  TouchdownRelease last_release_ = TouchdownRelease::none;
  TouchdownCounters counters_;
};

}  // namespace perch::fc
