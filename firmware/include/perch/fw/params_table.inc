// SPDX-License-Identifier: BSD-3-Clause
// The firmware's parameter table, once (an X-macro list): each line is
//   PERCH_FW_PARAM(id, name, unit, type, default, min, max, description)
// and params.hpp expands it into ParamId, params.cpp into the ParamInfo table
// (name <= 16 characters, default within [min, max]: checked at compile time).
// Included with PERCH_FW_PARAM defined; no include guard on purpose.
// clang-format off
// Estimator
PERCH_FW_PARAM(kEstMode, "PLND_EST_MODE", "", kInt, 0, 0, 2,
    "Estimator variant: 0 fuses each observation at its capture time (LANDING_TARGET.time_usec), "
    "1 at arrival minus PLND_FIXED_LAG_S, 2 on arrival (no latency compensation; for comparison).")
PERCH_FW_PARAM(kFixedLagS, "PLND_FIXED_LAG_S", "s", kFloat, 0.08f, 0.0f, 0.25f,
    "Assumed camera-to-controller lag of the fixed-lag baseline (PLND_EST_MODE=1) and of "
    "observations without a capture time.")
PERCH_FW_PARAM(kMaxLatS, "PLND_MAX_LAT_S", "s", kFloat, 0.2f, 0.01f, 1.0f,
    "Observations older than this at arrival are rejected as stale.")
PERCH_FW_PARAM(kEstTimeoutS, "PLND_EST_TO_S", "s", kFloat, 1.5f, 0.1f, 10.0f,
    "The estimate is invalid when nothing was fused for this long; the next observation "
    "re-initialises the filter.")
PERCH_FW_PARAM(kAccNoise, "PLND_ACC_NSE", "m/s/s/rtHz", kFloat, 0.07f, 0.001f, 20.0f,
    "Acceleration noise density of the relative motion (navigation velocity error, target "
    "motion). Continuous: the tuning does not depend on the loop rate. The default is a "
    "GNSS-aided navigation filter's velocity error (0.05 m/s, 1 s correlation: "
    "sqrt(2*0.05^2/1) = 0.071) plus an MPU6000-class accelerometer (0.004); raise it for a "
    "moving pad or a poorer velocity.")
PERCH_FW_PARAM(kInitVelSd, "PLND_VEL_SD", "m/s", kFloat, 0.5f, 0.01f, 10.0f,
    "Standard deviation of the relative velocity at initialisation (initialised to minus the "
    "vehicle velocity: the pad is assumed still).")
PERCH_FW_PARAM(kNoiseFrac, "PLND_NSE_FRAC", "", kFloat, 0.02f, 0.0f, 0.5f,
    "Measurement noise standard deviation as a fraction of the camera-to-target distance.")
PERCH_FW_PARAM(kNoiseMinM, "PLND_NSE_MIN", "m", kFloat, 0.02f, 0.001f, 2.0f,
    "Floor of the measurement noise standard deviation.")
PERCH_FW_PARAM(kNoiseRateS, "PLND_NSE_RATE", "s", kFloat, 0.0f, 0.0f, 0.1f,
    "Extra noise standard deviation per metre of distance per rad/s of body rate (capture "
    "timing jitter); added in quadrature. 0 disables.")
PERCH_FW_PARAM(kGateMode, "PLND_GATE_MODE", "", kInt, 0, 0, 1,
    "NIS gate: 0 joint (2 dof, PLND_GATE_JNT), 1 per axis (1 dof each, PLND_GATE_AX).")
PERCH_FW_PARAM(kGateAxis, "PLND_GATE_AX", "", kFloat, 10.83f, 1.0f, 100.0f,
    "Per-axis NIS gate (chi-square, 1 dof; 10.83 = 99.9 %).")
PERCH_FW_PARAM(kGateJoint, "PLND_GATE_JNT", "", kFloat, 13.82f, 1.0f, 100.0f,
    "Joint NIS gate (chi-square, 2 dof; 13.82 = 99.9 %).")
PERCH_FW_PARAM(kOutlierReset, "PLND_OUT_RESET", "", kInt, 5, 0, 50,
    "Re-initialise on the newest observation after this many consecutive gate rejections that "
    "agree with each other (the target moved or the filter diverged). 0 never.")
PERCH_FW_PARAM(kCamPosX, "PLND_CAM_POS_X", "m", kFloat, 0.0f, -2.0f, 2.0f,
    "Camera position in body FRD, forward (lever arm from the centre of gravity).")
PERCH_FW_PARAM(kCamPosY, "PLND_CAM_POS_Y", "m", kFloat, 0.0f, -2.0f, 2.0f,
    "Camera position in body FRD, right.")
PERCH_FW_PARAM(kCamPosZ, "PLND_CAM_POS_Z", "m", kFloat, 0.0f, -2.0f, 2.0f,
    "Camera position in body FRD, down.")

// Horizontal controller
PERCH_FW_PARAM(kPidP, "PLND_PID_P", "1/s", kFloat, 1.0f, 0.0f, 10.0f,
    "Proportional gain: velocity setpoint per metre of horizontal offset.")
PERCH_FW_PARAM(kPidI, "PLND_PID_I", "1/s/s", kFloat, 0.1f, 0.0f, 5.0f,
    "Integral gain.")
PERCH_FW_PARAM(kPidD, "PLND_PID_D", "", kFloat, 0.05f, 0.0f, 2.0f,
    "Derivative gain (on the filtered rate of the offset).")
PERCH_FW_PARAM(kPidIMax, "PLND_PID_IMAX", "m/s", kFloat, 0.5f, 0.0f, 5.0f,
    "Limit of the integral term's contribution.")
PERCH_FW_PARAM(kPidIZone, "PLND_PID_IZONE", "m", kFloat, 0.3f, 0.0f, 5.0f,
    "The integral only accumulates while the offset is below this (no wind-up during the "
    "approach; it is for steady disturbances such as wind).")
PERCH_FW_PARAM(kPidDHz, "PLND_PID_DHZ", "Hz", kFloat, 5.0f, 0.1f, 50.0f,
    "Cut-off of the first-order low-pass on the derivative term.")
PERCH_FW_PARAM(kVelMax, "PLND_VEL_MAX", "m/s", kFloat, 1.5f, 0.1f, 10.0f,
    "Limit of the horizontal velocity setpoint (norm).")
PERCH_FW_PARAM(kAccMax, "PLND_ACC_MAX", "m/s/s", kFloat, 2.0f, 0.1f, 20.0f,
    "Limit of the horizontal setpoint's rate of change; the change is the acceleration "
    "feed-forward.")

PERCH_FW_PARAM(kFootZ, "PLND_FOOT_Z", "m", kFloat, 0.0f, 0.0f, 2.0f,
    "Height of the centre of gravity above the landing gear's footprint (body FRD, down). The "
    "footprint, not the centre of gravity, is steered over the pad: a vehicle leaning into the "
    "wind has its feet downwind of its centre of gravity by this times the sine of the lean, and "
    "comes to rest with its centre of gravity over them. 0 steers the centre of gravity.")

// Descent schedule
PERCH_FW_PARAM(kConeDeg, "PLND_CONE_DEG", "deg", kFloat, 20.0f, 1.0f, 80.0f,
    "Half-angle of the descent cone above the target: outside it the vehicle holds altitude.")
PERCH_FW_PARAM(kConeMinM, "PLND_CONE_MIN", "m", kFloat, 0.15f, 0.0f, 5.0f,
    "Radius of the descent cone at the target's height.")
PERCH_FW_PARAM(kDescSpd, "PLND_DESC_SPD", "m/s", kFloat, 0.6f, 0.05f, 5.0f,
    "Descent speed inside the cone above PLND_SLOW_ALT.")
PERCH_FW_PARAM(kSlowAlt, "PLND_SLOW_ALT", "m", kFloat, 2.0f, 0.0f, 20.0f,
    "Below this height above the pad the descent speed falls linearly to PLND_FINAL_SPD.")
PERCH_FW_PARAM(kFinalSpd, "PLND_FINAL_SPD", "m/s", kFloat, 0.2f, 0.05f, 2.0f,
    "Final descent speed at touchdown, also for blind and failsafe vertical landings.")

// Yaw alignment
PERCH_FW_PARAM(kYawToPad, "PLND_YAW_TO_PAD", "", kBool, 1, 0, 1,
    "Align the vehicle's yaw with the pad (needs the observation's orientation).")
PERCH_FW_PARAM(kYawOfsDeg, "PLND_YAW_OFS", "deg", kFloat, 0.0f, -180.0f, 180.0f,
    "Vehicle yaw relative to the pad's x axis when aligned.")

// Target-lost policy
PERCH_FW_PARAM(kLostS, "PLND_LOST_S", "s", kFloat, 0.4f, 0.05f, 5.0f,
    "The target counts as lost when nothing was fused for this long.")
PERCH_FW_PARAM(kContinueS, "PLND_CONT_S", "s", kFloat, 1.0f, 0.0f, 10.0f,
    "After a loss, keep going on the propagated estimate until this long since the last fusion.")
PERCH_FW_PARAM(kClimbSpd, "PLND_CLIMB_SPD", "m/s", kFloat, 0.5f, 0.05f, 5.0f,
    "Climb speed of a reacquisition attempt.")
PERCH_FW_PARAM(kClimbM, "PLND_CLIMB_M", "m", kFloat, 1.5f, 0.0f, 10.0f,
    "Height gained by each reacquisition attempt.")
PERCH_FW_PARAM(kRetryWaitS, "PLND_RET_WAIT", "s", kFloat, 2.0f, 0.0f, 30.0f,
    "Time to wait for the target at the top of each climb.")
PERCH_FW_PARAM(kRetryMax, "PLND_RET_MAX", "", kInt, 2, 0, 10,
    "Number of reacquisition attempts before the failsafe.")
PERCH_FW_PARAM(kFailsafe, "PLND_FAILSAFE", "", kInt, 0, 0, 1,
    "Failsafe after the last attempt: 0 hold position, 1 land vertically.")
PERCH_FW_PARAM(kAltMin, "PLND_ALT_MIN", "m", kFloat, 0.5f, 0.0f, 5.0f,
    "Below this height a lost target is not searched for: the landing continues vertically at "
    "PLND_FINAL_SPD (the pad is too close to be seen).")

// Acquisition (acquisition.hpp): LAND started, the pad never seen
PERCH_FW_PARAM(kAcqTimeS, "PLND_ACQ_TIME_S", "s", kFloat, 60.0f, 0.0f, 300.0f,
    "Time limit of the acquisition search (LAND started and the pad never seen), after which "
    "PLND_ACQ_FAIL applies. 0 disables the search: the setpoints stay inactive until the first "
    "fusion and the host lands on its own.")
PERCH_FW_PARAM(kAcqWaitS, "PLND_ACQ_WAIT_S", "s", kFloat, 1.0f, 0.0f, 10.0f,
    "The search first holds the start point this long (a pad in view is seen within a frame or "
    "two), then flies the expanding square and climbs.")
PERCH_FW_PARAM(kAcqRadM, "PLND_ACQ_RAD_M", "m", kFloat, 4.0f, 0.0f, 20.0f,
    "Radius around the start point that the expanding square covers and never leaves.")
PERCH_FW_PARAM(kAcqStepM, "PLND_ACQ_STEP_M", "m", kFloat, 2.0f, 0.2f, 10.0f,
    "Spacing of the expanding square's legs (1, 1, 2, 2, 3, ... steps); at most the width of "
    "the camera's footprint on the ground at the search height, so that no gap is left. The "
    "default: a C270 (43 x 33 deg) at 6 m sees 4.7 x 3.5 m, less the tag and a lean into wind.")
PERCH_FW_PARAM(kAcqSpd, "PLND_ACQ_SPD", "m/s", kFloat, 1.0f, 0.1f, 5.0f,
    "Speed of the search along the square (slow keeps the tilt, and the footprint's shift, "
    "small). The defaults cover the whole disc once in PLND_ACQ_TIME_S.")
PERCH_FW_PARAM(kAcqClimbM, "PLND_ACQ_CLIMB_M", "m", kFloat, 1.0f, 0.0f, 20.0f,
    "Height the search climbs above the start (at PLND_CLIMB_SPD) to widen the camera's "
    "footprint; the highest point of the search.")
PERCH_FW_PARAM(kAcqFail, "PLND_ACQ_FAIL", "", kInt, 1, 0, 2,
    "After PLND_ACQ_TIME_S without the pad: 0 land normally (setpoints inactive, the host's own "
    "landing, as ArduCopter does), 1 hold the start point at the search height and keep "
    "looking, 2 hold and report failure (final until the next landing; a mission decides).")
// clang-format on
