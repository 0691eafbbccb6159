// The parameter table and its validating setter.
#include "perch/fw/params.hpp"

#include <cmath>

namespace perch::fw {
namespace {

using T = ParamType;
using I = ParamId;

constexpr ParamInfo kTable[] = {
    // Estimator --------------------------------------------------------------
    {I::kEstMode, "PLND_EST_MODE", "", T::kInt, 0, 0, 2,
     "Estimator variant: 0 fuses each observation at its capture time (LANDING_TARGET.time_usec), "
     "1 at arrival minus PLND_LAG_S, 2 on arrival (no latency compensation; for comparison)."},
    {I::kLagS, "PLND_LAG_S", "s", T::kFloat, 0.08f, 0.0f, 0.25f,
     "Fixed camera-to-controller lag, used when an observation carries no capture time (or when "
     "PLND_EST_MODE=1)."},
    {I::kMaxLatS, "PLND_MAX_LAT_S", "s", T::kFloat, 0.2f, 0.01f, 1.0f,
     "Observations older than this at arrival are rejected as stale."},
    {I::kEstTimeoutS, "PLND_EST_TO_S", "s", T::kFloat, 1.5f, 0.1f, 10.0f,
     "The estimate is invalid when nothing was fused for this long; the next observation "
     "re-initialises the filter."},
    {I::kAccNoise, "PLND_ACC_NSE", "m/s/s/rtHz", T::kFloat, 0.07f, 0.001f, 20.0f,
     "Acceleration noise density of the relative motion (navigation velocity error, target "
     "motion). Continuous: the tuning does not depend on the loop rate. The default is a "
     "GNSS-aided navigation filter's velocity error (0.05 m/s, 1 s correlation: "
     "sqrt(2*0.05^2/1) = 0.071) plus an MPU6000-class accelerometer (0.004); raise it for a "
     "moving pad or a poorer velocity."},
    {I::kInitVelSd, "PLND_VEL_SD", "m/s", T::kFloat, 0.5f, 0.01f, 10.0f,
     "Standard deviation of the relative velocity at initialisation (initialised to minus the "
     "vehicle velocity: the pad is assumed still)."},
    {I::kNoiseFrac, "PLND_NSE_FRAC", "", T::kFloat, 0.02f, 0.0f, 0.5f,
     "Measurement noise standard deviation as a fraction of the camera-to-target distance."},
    {I::kNoiseMinM, "PLND_NSE_MIN", "m", T::kFloat, 0.02f, 0.001f, 2.0f,
     "Floor of the measurement noise standard deviation."},
    {I::kNoiseRateS, "PLND_NSE_RATE", "s", T::kFloat, 0.0f, 0.0f, 0.1f,
     "Extra noise standard deviation per metre of distance per rad/s of body rate (capture "
     "timing jitter); added in quadrature. 0 disables."},
    {I::kGateMode, "PLND_GATE_MODE", "", T::kInt, 0, 0, 1,
     "NIS gate: 0 joint (2 dof, PLND_GATE_JNT), 1 per axis (1 dof each, PLND_GATE_AX)."},
    {I::kGateAxis, "PLND_GATE_AX", "", T::kFloat, 10.83f, 1.0f, 100.0f,
     "Per-axis NIS gate (chi-square, 1 dof; 10.83 = 99.9 %)."},
    {I::kGateJoint, "PLND_GATE_JNT", "", T::kFloat, 13.82f, 1.0f, 100.0f,
     "Joint NIS gate (chi-square, 2 dof; 13.82 = 99.9 %)."},
    {I::kOutlierReset, "PLND_OUT_RESET", "", T::kInt, 5, 0, 50,
     "Re-initialise on the newest observation after this many consecutive gate rejections that "
     "agree with each other (the target moved or the filter diverged). 0 never."},
    {I::kCamPosX, "PLND_CAM_POS_X", "m", T::kFloat, 0.0f, -2.0f, 2.0f,
     "Camera position in body FRD, forward (lever arm from the centre of gravity)."},
    {I::kCamPosY, "PLND_CAM_POS_Y", "m", T::kFloat, 0.0f, -2.0f, 2.0f,
     "Camera position in body FRD, right."},
    {I::kCamPosZ, "PLND_CAM_POS_Z", "m", T::kFloat, 0.0f, -2.0f, 2.0f,
     "Camera position in body FRD, down."},
    // Horizontal controller ---------------------------------------------------
    {I::kPidP, "PLND_PID_P", "1/s", T::kFloat, 1.0f, 0.0f, 10.0f,
     "Proportional gain: velocity setpoint per metre of horizontal offset."},
    {I::kPidI, "PLND_PID_I", "1/s/s", T::kFloat, 0.1f, 0.0f, 5.0f, "Integral gain."},
    {I::kPidD, "PLND_PID_D", "", T::kFloat, 0.05f, 0.0f, 2.0f,
     "Derivative gain (on the filtered rate of the offset)."},
    {I::kPidIMax, "PLND_PID_IMAX", "m/s", T::kFloat, 0.5f, 0.0f, 5.0f,
     "Limit of the integral term's contribution."},
    {I::kPidIZone, "PLND_PID_IZONE", "m", T::kFloat, 0.3f, 0.0f, 5.0f,
     "The integral only accumulates while the offset is below this (no wind-up during the "
     "approach; it is for steady disturbances such as wind)."},
    {I::kPidDHz, "PLND_PID_DHZ", "Hz", T::kFloat, 5.0f, 0.1f, 50.0f,
     "Cut-off of the first-order low-pass on the derivative term."},
    {I::kVelMax, "PLND_VEL_MAX", "m/s", T::kFloat, 1.5f, 0.1f, 10.0f,
     "Limit of the horizontal velocity setpoint (norm)."},
    {I::kAccMax, "PLND_ACC_MAX", "m/s/s", T::kFloat, 2.0f, 0.1f, 20.0f,
     "Limit of the horizontal setpoint's rate of change; the change is the acceleration "
     "feed-forward."},
    // Descent schedule ----------------------------------------------------------
    {I::kConeDeg, "PLND_CONE_DEG", "deg", T::kFloat, 20.0f, 1.0f, 80.0f,
     "Half-angle of the descent cone above the target: outside it the vehicle holds altitude."},
    {I::kConeMinM, "PLND_CONE_MIN", "m", T::kFloat, 0.15f, 0.0f, 5.0f,
     "Radius of the descent cone at the target's height."},
    {I::kDescSpd, "PLND_DESC_SPD", "m/s", T::kFloat, 0.6f, 0.05f, 5.0f,
     "Descent speed inside the cone above PLND_SLOW_ALT."},
    {I::kSlowAlt, "PLND_SLOW_ALT", "m", T::kFloat, 2.0f, 0.0f, 20.0f,
     "Below this height above the pad the descent speed falls linearly to PLND_FINAL_SPD."},
    {I::kFinalSpd, "PLND_FINAL_SPD", "m/s", T::kFloat, 0.2f, 0.05f, 2.0f,
     "Final descent speed at touchdown, also for blind and failsafe vertical landings."},
    // Yaw alignment -------------------------------------------------------------
    {I::kYawAlign, "PLND_YAW_ALIGN", "", T::kBool, 1, 0, 1,
     "Align the vehicle's yaw with the pad (needs the observation's orientation)."},
    {I::kYawOfsDeg, "PLND_YAW_OFS", "deg", T::kFloat, 0.0f, -180.0f, 180.0f,
     "Vehicle yaw relative to the pad's x axis when aligned."},
    // Target-lost policy ----------------------------------------------------------
    {I::kLostS, "PLND_LOST_S", "s", T::kFloat, 0.4f, 0.05f, 5.0f,
     "The target counts as lost when nothing was fused for this long."},
    {I::kContinueS, "PLND_CONT_S", "s", T::kFloat, 1.0f, 0.0f, 10.0f,
     "After a loss, keep going on the propagated estimate until this long since the last fusion."},
    {I::kClimbSpd, "PLND_CLIMB_SPD", "m/s", T::kFloat, 0.5f, 0.05f, 5.0f,
     "Climb speed of a reacquisition attempt."},
    {I::kClimbM, "PLND_CLIMB_M", "m", T::kFloat, 1.5f, 0.0f, 10.0f,
     "Height gained by each reacquisition attempt."},
    {I::kRetryWaitS, "PLND_RET_WAIT", "s", T::kFloat, 2.0f, 0.0f, 30.0f,
     "Time to wait for the target at the top of each climb."},
    {I::kRetryMax, "PLND_RET_MAX", "", T::kInt, 2, 0, 10,
     "Number of reacquisition attempts before the failsafe."},
    {I::kFailsafe, "PLND_FAILSAFE", "", T::kInt, 0, 0, 1,
     "Failsafe after the last attempt: 0 hold position, 1 land vertically."},
    {I::kAltMin, "PLND_ALT_MIN", "m", T::kFloat, 0.5f, 0.0f, 5.0f,
     "Below this height a lost target is not searched for: the landing continues vertically at "
     "PLND_FINAL_SPD (the pad is too close to be seen)."},
};

constexpr size_t name_length(const char* s) {
  size_t n = 0;
  while (s[n] != '\0')
    ++n;
  return n;
}

constexpr bool table_is_consistent() {
  if (sizeof(kTable) / sizeof(kTable[0]) != kParamCount) return false;
  for (size_t i = 0; i < kParamCount; ++i) {
    const ParamInfo& p = kTable[i];
    if (static_cast<size_t>(p.id) != i) return false;
    const size_t len = name_length(p.name);
    if (len == 0 || len > kParamNameMax) return false;
    if (!(p.min_value <= p.default_value && p.default_value <= p.max_value)) return false;
  }
  return true;
}
static_assert(table_is_consistent(),
              "parameter table: order must follow ParamId, names 1..16 characters, defaults in "
              "range");

}  // namespace

const char* to_string(ParamError e) {
  switch (e) {
    case ParamError::kOk:
      return "ok";
    case ParamError::kUnknownName:
      return "unknown parameter name";
    case ParamError::kBadIndex:
      return "parameter index out of range";
    case ParamError::kNotFinite:
      return "value is not finite";
    case ParamError::kBelowMin:
      return "value below minimum";
    case ParamError::kAboveMax:
      return "value above maximum";
    case ParamError::kNotWhole:
      return "integer parameter needs a whole number";
  }
  return "?";
}

const ParamInfo& param_info(ParamId id) {
  return kTable[static_cast<size_t>(id)];
}

const ParamInfo* param_info_at(size_t index) {
  return index < kParamCount ? &kTable[index] : nullptr;
}

bool find_param(const char* name, ParamId* out) {
  for (size_t i = 0; i < kParamCount; ++i) {
    const char* a = kTable[i].name;
    size_t k = 0;
    while (k < kParamNameMax && a[k] != '\0' && a[k] == name[k])
      ++k;
    const bool table_ended = k == kParamNameMax || a[k] == '\0';
    const bool name_ended = k == kParamNameMax || name[k] == '\0';
    if (table_ended && name_ended) {
      *out = kTable[i].id;
      return true;
    }
  }
  return false;
}

ParamSet::ParamSet() {
  for (size_t i = 0; i < kParamCount; ++i)
    values_[i] = kTable[i].default_value;
}

ParamError ParamSet::validate(ParamId id, float value) {
  const ParamInfo& p = param_info(id);
  if (!std::isfinite(value)) return ParamError::kNotFinite;
  if (value < p.min_value) return ParamError::kBelowMin;
  if (value > p.max_value) return ParamError::kAboveMax;
  if (p.type != ParamType::kFloat && std::floor(value) != value) return ParamError::kNotWhole;
  return ParamError::kOk;
}

ParamError ParamSet::set(ParamId id, float value) {
  const ParamError e = validate(id, value);
  if (e == ParamError::kOk) values_[static_cast<size_t>(id)] = value;
  return e;
}

ParamError ParamSet::set(const char* name, float value) {
  ParamId id{};
  if (!find_param(name, &id)) return ParamError::kUnknownName;
  return set(id, value);
}

ParamError ParamSet::set_at(size_t index, float value) {
  if (index >= kParamCount) return ParamError::kBadIndex;
  return set(static_cast<ParamId>(index), value);
}

}  // namespace perch::fw
