// SPDX-License-Identifier: BSD-3-Clause
// clang-format off
// The sensor-deployment mission as a pure state machine (paper Fig. 5, plus
// the preflight, failsafe and return states an operator needs).
//
//   Idle -> Preflight -> Arming -> TakingOff -> Transit -> Search -> Approach
//     -> AlignYaw -> PrecisionLand -> Landed (dwell) -> Arming -> TakingOff
//     -> Transit (next location) ... -> ReturnHome -> Done
//   A "register" location: ... -> Approach -> Register (hover, top tag) -> Transit
//
// Failsafes (checked every step before the state's own logic):
//   battery below reserve (airborne)     -> ReturnHome; on a pad -> take off, ReturnHome
//   heartbeat lost (airborne)            -> LinkLost: hold; link back -> resume, else ReturnHome
//   mode changed by someone else         -> Aborted (the pilot or the FC's own failsafe has it)
//   operator abort                       -> ReturnHome (airborne or on a pad), Aborted on home
//
// Per state (time limit / refused command):
//   Idle           start requested             -> Preflight (no failsafes before it)
//   Preflight      checks fail until limit     -> Aborted (never armed)
//   Arming         refused / limit             -> Aborted (on the ground)
//   TakingOff      refused                     -> disarm, Aborted
//                  limit                       -> ReturnHome (Aborted on the ground)
//   Transit        limit / GUIDED refused      -> ReturnHome
//   Search         limit                       -> location failed (next location or ReturnHome)
//   Approach,      limit                       -> location failed
//   AlignYaw       pad lost                    -> Search (same time budget)
//                  (acquisition gate: leaves only after the pad is tracked
//                  for acquisition.tracked_s without a gap > max_gap_s)
//   Register       held for the dwell time     -> registration recorded, next location
//                                                 (ReturnHome after the last)
//   PrecisionLand  pad lost above min height,  -> Reacquire (climb), up to N retries,
//                  the FC's "target lost" above   then location failed
//                  it (gate on), or limit
//                  LAND refused                -> location failed
//   Reacquire      limit                       -> location failed
//                  GUIDED refused              -> ReturnHome
//   Landed         dwell or "measurement done" -> next location / finish
//                                                 (adaptive_layout: -> Replan)
//                  link down                   -> wait
//   Replan         layout order: stay          -> Landed (the next setup's dwell)
//                                move          -> Arming, to the ordered location
//                                finish        -> finish action (pending locations skipped)
//                  replan_s without an order   -> next listed location, as without adaptation
//   LinkLost       link back                   -> the state it interrupted
//                  link_hold_s                 -> ReturnHome (pending locations skipped)
//   ReturnHome     GUIDED to the mission's home at search height, then LAND
//                  GUIDED refused              -> RTL (to the FC's home: where it last armed)
//                  LAND/RTL refused / limit    -> Landing
//   Landing        LAND refused / limit        -> Aborted
//   Done, Aborted  final: step() does nothing more
//
// Within a state, the steps it takes in order (ask for a mode, wait for the
// acknowledgement, fly...) are its typed sub-step (ArmingStep, TakeoffStep,
// TransitStep, SearchStep, ApproachStep, PrecisionLandStep, ReacquireStep,
// LandedStep, LinkLostStep, ReturnHomeStep, LandingStep below), reset to the
// first step on every state entry. The states without one (AlignYaw,
// Register, Replan, Preflight) decide from the inputs alone.
// clang-format on
//
// step() is deterministic: same inputs, same outputs. No clock, no I/O.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "perch/mission/command_tracker.hpp"
#include "perch/mission/config.hpp"
#include "perch/mission/inputs.hpp"
#include "perch/mission/intents.hpp"
#include "perch/mission/path.hpp"

namespace perch::mission {

enum class State {
  kIdle,
  kPreflight,
  kArming,
  kTakingOff,
  kTransit,
  kSearch,
  kApproach,
  kAlignYaw,
  kRegister,
  kPrecisionLand,
  kReacquire,
  kLanded,
  kReplan,
  kLinkLost,
  kReturnHome,
  kLanding,
  kDone,
  kAborted,
};

const char* to_string(State state);

struct Transition {
  std::uint64_t time_us = 0;
  State from = State::kIdle;
  State to = State::kIdle;
  int location_index = -1;
  std::string event;  // why, in words
};

struct LocationOutcome {
  enum class Result { kPending, kLanded, kRegistered, kSkipped };
  Result result = Result::kPending;
  std::string reason;                // why skipped
  std::uint64_t start_time_us = 0;   // left for this location
  std::uint64_t landed_time_us = 0;  // touchdown
  std::uint64_t leave_time_us = 0;   // took off again / skipped
  std::optional<float> battery_start_pct;
  std::optional<float> battery_landed_pct;
  std::optional<Vec3f> touchdown_ned_m;     // vehicle position at touchdown
  std::optional<Vec3f> pad_estimate_ned_m;  // last vision estimate of the landing point
  int landing_attempts = 0;
  int setups = 0;  // adaptive_layout: setups measured on this pad
};

const char* to_string(LocationOutcome::Result result);

struct StepOutput {
  Intents intents;
  std::vector<Transition> transitions;
  // Milestones for other vehicles' `wait_for`: "landed <name>", "left <name>",
  // "registered <name>", "skipped <name>", "measured <name>" (REPLAN), "done", "aborted".
  std::vector<std::string> events;
  // Layout orders the step acted on (adaptive_layout), with what it made of them.
  struct LayoutStep {
    LayoutOrder order;
    std::string location;  // where the vehicle stood
    std::string outcome;   // "stay L1", "move L1 -> L3", "finish", "refused: ...", "timeout: ..."
  };
  std::vector<LayoutStep> layout;
};

class Mission {
 public:
  // `first_location`: where to begin; after a companion restart, the first
  // location not finished before it (the caller keeps that progress, e.g.
  // from the "landed"/"left" events of the previous log). Earlier locations
  // are reported with `finished_as[i]` ("landed", "registered" or "skipped",
  // from ResumePlan), reason "before restart"; one without it as skipped.
  explicit Mission(MissionConfig config, int first_location = 0,
                   const std::vector<std::string>& finished_as = {});

  StepOutput step(std::uint64_t now_us, const StepInput& input);

  State state() const { return state_; }
  // Location being flown to / searched / landed on; -1 before the first and after the last.
  int location_index() const { return location_; }
  const MissionConfig& config() const { return config_; }
  const std::vector<LocationOutcome>& outcomes() const { return outcomes_; }
  bool finished() const { return state_ == State::kDone || state_ == State::kAborted; }
  // Why the mission ended in Aborted (empty otherwise).
  const std::string& abort_reason() const { return abort_reason_; }
  // Latest wanted-pad estimate (NED landing point), if seen at this location.
  const std::optional<PadObservation>& pad_estimate() const { return pad_; }
  // Pad poses dropped because they were not the current location's pad.
  std::uint64_t ignored_observations() const { return ignored_observations_; }

 private:
  enum class AfterTakeoff { kTransit, kReturnHome };

  // Sub-steps of the states that have them, in the order they are taken. A
  // state starts at its first step (enter() resets step_); the others run
  // in one step each.
  enum class ArmingStep {
    kRequestGuided,  // ask for GUIDED unless in it already
    kAwaitGuided,    // the mode request is acknowledged or seen
    kArm,            // in GUIDED: send the arm command (done if armed)
    kAwaitArmed,     // the arm command is acknowledged or seen
  };
  enum class TakeoffStep {
    kRequestTakeoff,  // send NAV_TAKEOFF to the search height above the arming point
    kAwaitTakeoff,    // acknowledged, or the vehicle leaves the ground
    kClimb,           // climbing until the height asked for
  };
  enum class TransitStep {
    kRequestGuided,
    kAwaitGuided,
    kGate,     // hover until the location's wait_for opens, then plan the path
    kFlyPath,  // climb vertically, then level to the search area
  };
  enum class SearchStep {
    kStart,        // hold the setpoint, start the location's search budget
    kPlanPattern,  // lay the search pattern out from the setpoint
    kFlyPattern,   // fly it; laid out again whenever it is flown out
  };
  enum class ApproachStep {
    kStartStream,  // start streaming LANDING_TARGET for this location
    kApproach,     // slew over the pad and settle
  };
  enum class PrecisionLandStep {
    kRequestLand,  // count the attempt, stream the target, ask for LAND
    kAwaitLand,    // LAND acknowledged or seen
    kDescend,      // the FC lands on the target
  };
  enum class ReacquireStep {
    kRequestGuided,
    kAwaitGuided,
    kClimb,  // back up over the pad
  };
  enum class LandedStep {
    kTouchdown,  // record the touchdown, stop the target stream
    kDwell,      // disarm if the FC does not, dwell, then leave
  };
  enum class LinkLostStep {
    kFreeze,  // hold the setpoint where the vehicle is
    kHold,    // wait for the link or link_hold_s
  };
  enum class ReturnHomeStep {
    kStart,        // skip the rest, stop the stream, choose GUIDED or RTL
    kAwaitGuided,  // the GUIDED request acknowledged or seen (refused: RTL)
    kPlanPath,     // climb to the search height, then level to home
    kFlyHome,      // fly it and settle over home
    kAwaitLand,    // LAND acknowledged or seen
    kLand,         // landing at home: done when disarmed on the ground
    kRequestRtl,   // no position or GUIDED refused: ask for RTL
    kAwaitRtl,     // RTL acknowledged or seen
    kRtl,          // the FC flies to where it last armed: done when disarmed
  };
  enum class LandingStep {
    kRequestLand,  // emergency LAND where the vehicle is
    kAwaitLand,    // acknowledged or seen
    kDescend,      // done when disarmed on the ground
  };
  using SubStep = std::variant<std::monostate, ArmingStep, TakeoffStep, TransitStep, SearchStep,
                               ApproachStep, PrecisionLandStep, ReacquireStep, LandedStep,
                               LinkLostStep, ReturnHomeStep, LandingStep>;
  // Whether the current state is at sub-step `s` (its first step when none
  // was set since entry).
  template <class Step>
  bool at(Step s) const {
    const Step* p = std::get_if<Step>(&step_);
    return (p != nullptr ? *p : Step{}) == s;
  }
  template <class Step>
  void go(Step s) {
    step_ = s;
  }

  void enter(State next, const std::string& event);
  void ingest_pads();
  void global_failsafes();
  void run_state();

  void run_preflight();
  void start_airborne();
  void run_arming();
  void enter_taking_off();
  void run_taking_off();
  void run_transit();
  void run_search();
  void run_approach();
  void run_align_yaw();
  void run_register();
  void run_precision_land();
  void run_reacquire();
  void run_landed();
  void run_replan();
  void leave_pad(const std::string& event, int next_from);
  bool on_pad() const { return state_ == State::kLanded || state_ == State::kReplan; }
  void run_link_lost();
  void run_return_home();
  void return_home_guided();
  void return_home_rtl();
  void run_landing();

  // Shared paths.
  // A location's wait_for: open, still waiting, waited too long, or never
  // (the awaited "V landed|left|registered L" cannot come: V skipped L).
  enum class Gate { kOpen, kWait, kTimedOut, kNever };
  Gate gate(int index);
  std::string waited_text(int index) const;
  std::string never_text(int index) const;
  void skip_location(int index, const std::string& why);
  void start_location(int index);
  void location_failed(const std::string& why);
  void retry_landing(const std::string& why);
  void abort(const std::string& why);
  void skip_pending(const std::string& why);
  void send_tracked(const Intent& intent);
  CommandTracker::Status track(bool confirmed);
  // The first two steps of a state that flies in GUIDED (its kRequestGuided
  // and kAwaitGuided): ask for the mode unless the vehicle is in it, then
  // follow the request. kAccepted once in GUIDED (the step is then
  // `in_guided`), kFailed when refused or unanswered, else still waiting.
  // Defined in mission_internal.hpp.
  template <class Step>
  CommandTracker::Status ensure_guided(Step in_guided);
  std::vector<std::string> failing_preflight_checks() const;

  // Setpoints.
  void init_setpoint_if_needed();
  void slew_setpoint_toward(const Vec3f& target_ned_m, float speed_mps, float yaw_rad);
  void follow_path();
  bool path_done() const;
  bool settled(bool inside_tolerance);

  // Views of the current input.
  bool mode_is(CopterMode mode) const;
  bool pad_fresh() const;
  bool pad_confirmed() const;
  // The acquisition gate (config.hpp AcquisitionGate): on for this FC, and
  // how long the pad has been tracked without a gap (0 when the gap is open).
  bool acquisition_gate_on() const;
  float pad_tracked_s() const;
  bool link_ok() const;
  bool airborne_state() const;
  bool has_position() const { return in_->vehicle.pos_ned_m.has_value(); }
  Vec3f position() const;
  float elapsed_s() const;
  float dt_s() const;
  Vec3f hover_point_over_pad() const;
  float height_over_pad_m() const;
  void emit_status(Severity severity, const std::string& text);

  MissionConfig config_;
  State state_ = State::kIdle;
  State interrupted_ = State::kIdle;  // resumed when the link comes back
  std::uint64_t now_us_ = 0;
  std::uint64_t last_step_us_ = 0;
  std::uint64_t state_entry_us_ = 0;
  std::uint64_t entries_ = 0;  // state entries so far (detects re-entry within a step)
  const StepInput* in_ = nullptr;
  StepOutput* out_ = nullptr;
  // The current state's sub-step (see the *Step enums): monostate on entry,
  // which reads as the state's first step.
  SubStep step_;
  CommandTracker tracker_;
  std::optional<CopterMode> awaited_mode_;   // commanded, not yet seen in HEARTBEAT
  std::optional<CopterMode> expected_mode_;  // commanded and seen: a change is an override
  AfterTakeoff after_takeoff_ = AfterTakeoff::kTransit;
  int next_location_ = 0;
  int first_location_ = 0;

  int location_ = -1;
  std::vector<LocationOutcome> outcomes_;
  std::optional<PadObservation> pad_;  // wanted pad, this location
  std::uint64_t pad_last_seen_us_ = 0;
  int pad_consecutive_ = 0;
  std::uint64_t track_start_us_ = 0;  // capture time of the first of the unbroken run
  std::uint64_t track_last_us_ = 0;   // newest capture time of it
  std::uint64_t ignored_observations_ = 0;
  std::uint64_t search_deadline_us_ = 0;  // per location, shared by re-searches
  int land_retries_used_ = 0;

  PathFollower path_;
  std::optional<Vec3f> setpoint_ned_m_;
  Vec3f setpoint_vel_ned_mps_{};
  float setpoint_yaw_rad_ = 0.0F;
  float hold_yaw_rad_ = 0.0F;
  std::uint64_t last_setpoint_sent_us_ = 0;
  bool setpoint_dirty_ = false;
  std::uint64_t settle_since_us_ = 0;
  std::uint64_t armed_on_ground_since_us_ = 0;
  bool disarm_sent_ = false;
  // Where the arm was confirmed: ArduCopter re-homes there, so the take-off
  // altitude (MAV_CMD_NAV_TAKEOFF p7) is measured from it.
  std::optional<Vec3f> arming_pos_ned_m_;
  float takeoff_above_arming_m_ = 0.0F;  // p7 of the last take-off
  bool battery_rtl_ = false;
  std::string abort_reason_;
  std::vector<std::string> seen_events_;
  std::uint64_t gate_wait_since_us_ = 0;
  std::optional<LayoutOrder> pending_order_;  // REPLAN: received, not yet acted on
};

}  // namespace perch::mission
