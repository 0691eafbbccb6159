// SPDX-License-Identifier: BSD-3-Clause
// The whole companion of one vehicle as one pure core: the MAVLink endpoint
// (one parser, one encoder, one outbox) and the handlers of its frames (the
// mission state machine's adapter and log, mission::MissionSession; the link
// core: TIMESYNC, LANDING_TARGET; the vehicle's position/attitude history),
// the vision pipeline of the current location's pad and the registration of
// other vehicles' sensors. No I/O, no threads, no clock
// reads: bytes, frames, events and time go in; bytes and events come out.
// `perch-companion run`/`mission` and the HIL lockstep drive this same code.
//
// Time: every *_us argument is the caller's monotonic clock (companion
// time), the one the capture thread stamps frames with. The flight
// controller's clock is reached through TIMESYNC (LinkCore).
//
// Vision to NED, for a frame captured at t_c (FC time t_f = t_c + offset):
//   p_M,NED = p_vehicle,NED(t_f) + R_NED<-body(t_f) (l_cam + p_M,body)
//   yaw_pad = atan2(R(1,0), R(0,0)),  R = R_NED<-body(t_f) R_body<-pad
// with l_cam the mount's lever arm and p_M,body the pipeline's landing point
// in body axes (NavHistory picks the samples nearest t_f).
//
// Registration (action: register, state REGISTER): in the same frame the
// top tag T of the landed vehicle (the location's one-tag pad) and every
// structure pad F in view are solved; with T_SF the pad's surveyed pose,
//   p_S = T_SF T_CF^-1 T_CT p_T    (mission/registration.hpp)
// per frame, averaged over the hover; logged as a "registration" record and
// in the summary, in the site frame, in the frame of the pad nearest the
// sensor, and along the structure axis.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "perch/companion/link_core.hpp"
#include "perch/companion/mission_companion_config.hpp"
#include "perch/companion/nav_history.hpp"
#include "perch/companion/pipeline.hpp"
#include "perch/companion/plnd_check.hpp"
#include "perch/companion/sensor_registrar.hpp"
#include "perch/mission/mission_session.hpp"

namespace perch::companion {

struct MissionCompanionHealth {
  bool fc_alive = false;
  ClockEstimate clock;
  mission::State state = mission::State::kIdle;
  int location_index = -1;
  long frames_in = 0;          // on_frame calls
  long frames_processed = 0;   // through a pipeline
  long frames_idle = 0;        // arrived while vision was idle
  long poses = 0;              // wanted-pad poses passed to the mission
  long poses_without_nav = 0;  // dropped: no position/attitude for the capture time
  long nav_unsynced = 0;       // converted with the newest sample (no TIMESYNC yet)
  long landing_targets = 0;
  long registrations = 0;     // logged (one per register location)
  PipelineCounters pipeline;  // current location's pipeline
  LinkCounters link;
  SigningHealth signing;  // the endpoint's refusals by reason (all 0 unsigned)
  AutopilotProfile autopilot = AutopilotProfile::kUnknown;
  bool holding = false;  // LANDING_TARGETs held (latency_hold.hpp)
  LatencyHoldCounters hold;
  std::vector<std::string> plnd_wrong;       // PLND_* the FC has wrong (plnd_check.hpp)
  std::vector<std::string> missing_streams;  // wanted from the FC, not coming
};

class MissionCompanion {
 public:
  // `jsonl`: the mission log; `console`: transition lines (may be null).
  // `first_location`, `finished_as`: see mission::Mission (resume after a
  // restart; both from mission::ResumePlan).
  static Expected<MissionCompanion> create(MissionCompanionConfig config, std::ostream& jsonl,
                                           std::ostream* console, int first_location = 0,
                                           const std::vector<std::string>& finished_as = {});

  MissionCompanion(MissionCompanion&&) noexcept;
  MissionCompanion& operator=(MissionCompanion&&) noexcept;
  ~MissionCompanion();

  // Bytes read from the flight controller, received at now_us.
  void on_fc_bytes(const uint8_t* data, std::size_t n, int64_t now_us);
  // False while vision is idle (on the ground, on a pad, finished): the
  // caller may skip capturing or rendering.
  bool wants_frame(int64_t now_us) const;
  // One gray frame stamped at capture. Returns the LANDING_TARGET to write
  // now (empty unless the mission streams and the pad was solved).
  std::vector<uint8_t> on_frame(const cv::Mat& gray, int64_t capture_us, int64_t now_us);
  // Link traffic due now, and a mission step when one is due (every
  // mission_period_us): bytes to write to the flight controller.
  std::vector<uint8_t> tick(int64_t now_us);
  // An event relayed from another vehicle ("uav1 landed L1").
  void on_event(const std::string& event);
  // This vehicle's milestones since the last call, prefixed with its name.
  std::vector<std::string> take_events();
  // One JSON line per frame through a pipeline, to `out` (null: none):
  //   {"t_us":capture,"state":"PRECISION_LAND","loc":2,"status":"ok",
  //    "tags":[31,34],"rms_px":..,"alt_rms_px":..,"choice":"attitude",
  //    "pad_ned_m":[n,e,d],"vehicle_ned_m":[n,e,d]}
  // pad_ned_m and vehicle_ned_m only when solved with position/attitude.
  // For diagnosis (HIL --frame-log, perch-companion --frame-log); the
  // stream outlives this object or is unset first.
  void set_frame_log(std::ostream* out);
  // Operator requests, taken at the next mission step.
  void request_abort();
  void report_measurement_done();
  // adaptive_layout: the next setup's order (REPLAN), logged and acted on at the next step.
  void give_layout_order(mission::LayoutOrder order);

  bool finished() const;
  // Writes the summary (and the table to the console). landing_error_m per
  // location, when the caller knows the truth (HIL).
  mission::MissionSummary finish(int64_t now_us,
                                 const std::vector<std::optional<float>>& landing_error_m = {});

  MissionCompanionHealth health(int64_t now_us) const;
  const mission::Mission& mission() const;
  const MissionCompanionConfig& config() const;
  const Endpoint& endpoint() const;  // the one parser and encoder of this process
  const LinkCore& link() const;
  const PlndCheck& plnd() const;
  const NavHistory& nav() const;
  // Registrations logged so far, in location order.
  const std::vector<SensorRegistration>& registrations() const;

 private:
  struct Impl;
  explicit MissionCompanion(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace perch::companion
