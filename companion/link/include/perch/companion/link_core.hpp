// SPDX-License-Identifier: BSD-3-Clause
// The companion's link logic, a handler of the process's one Endpoint
// (pure, time injected).
//
// Decoded frames from the flight controller go in with their receive time;
// what it sends goes into the Endpoint's outbox. It answers and sends
// TIMESYNC, sends HEARTBEAT at 1 Hz as an onboard controller (component 191,
// MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID) unless another handler
// owns the heartbeat (the mission adapter does in `mission`), takes the FC's
// clock from its timestamped messages (ATTITUDE, ATTITUDE_QUATERNION) until
// TIMESYNC answers, and encodes LANDING_TARGET stamped in the FC clock. The
// FC's attitude at a capture time is NavHistory's (companion/service). The
// serial adapter and the HIL lockstep both drive this same object.
//
// Identity: the flight controller is one system/component, configured or,
// when not, learned from the first HEARTBEAT of an autopilot (autopilot !=
// MAV_AUTOPILOT_INVALID). TIMESYNC (requests and replies) and the FC's
// timestamped messages are taken from it alone; another sender's are
// counted and dropped, so a second system on the link cannot move the
// clock. TIMESYNC requests are addressed to it and not sent before it is
// known. A reboot or clock jump the estimator detects (timesync.hpp) is
// counted and announced with a STATUSTEXT; on_frame reports it so the
// caller resets what is indexed by FC time (NavHistory).
//
// Telemetry: once the FC is known, the StreamRequester asks for every
// stream in `LinkConfig::streams` (SET_MESSAGE_INTERVAL, REQUEST_DATA_STREAM
// as the fallback), checks the rates that come, names the missing ones and
// asks again after a reboot; it also tells the autopilot profile.
//
// Latency: for an autopilot that fuses LANDING_TARGET on arrival (stock
// ArduPilot: the profile does not honour time_usec) each one is held until
// its capture time + `hold.total_latency_us` (latency_hold.hpp) and sent by
// poll(), so that PLND_LAG = plnd_lag_s(L, baud) fuses it at its capture.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "perch/companion/endpoint.hpp"
#include "perch/companion/landing_target.hpp"
#include "perch/companion/latency_hold.hpp"
#include "perch/companion/streams.hpp"
#include "perch/companion/timesync.hpp"
#include "perch/mavlink/messages.hpp"

namespace perch::companion {

// When LANDING_TARGETs are held (latency_hold.hpp): kAuto when the
// autopilot's profile does not honour time_usec (ArduPilot, and an FC not yet
// identified: holding costs a perch FC nothing but latency).
enum class HoldMode { kAuto, kOn, kOff };
const char* to_string(HoldMode mode);

struct LinkConfig {
  uint8_t system_id = 1;  // the vehicle's system id (the Endpoint's)
  uint8_t component_id = static_cast<uint8_t>(mav::MavComponent::kOnboardComputer);
  // The flight controller; 0/0: the first autopilot HEARTBEAT's sender.
  uint8_t fc_system_id = 0;
  uint8_t fc_component_id = 0;
  bool heartbeat = true;  // false when another handler sends this component's HEARTBEAT
  int64_t heartbeat_period_us = 1000000;
  int64_t fc_silent_after_us = 3000000;  // no FC heartbeat this long: link down
  TimesyncConfig timesync;
  LandingTargetConfig landing_target;
  // Telemetry to ask the FC for once it is known (streams.hpp); none by
  // default. `run` and `mission` ask for what they use.
  StreamConfig streams;
  HoldMode hold_mode = HoldMode::kOff;  // `run` and `mission` default to kAuto
  LatencyHoldConfig hold;
};

struct LinkCounters {
  long frames_in = 0;
  long heartbeats_out = 0;
  long landing_targets_out = 0;
  long landing_targets_unsynced = 0;  // sent with time_usec from no estimate
  long attitudes_in = 0;
  long foreign_timesync = 0;  // TIMESYNC not from the FC, or a reply not addressed to us
  long foreign_nav = 0;       // ATTITUDE/LOCAL_POSITION_NED/... not from the FC
  long clock_resets = 0;      // FC reboot or clock jump (timesync().counters() says which)
};

// What a frame was, for the other handlers.
struct FrameVerdict {
  bool from_fc = false;      // sent by the flight controller
  bool clock_reset = false;  // the FC clock restarted or jumped: drop FC-time history
};

struct FcIdentity {
  uint8_t system_id = 0;
  uint8_t component_id = 0;
  uint8_t autopilot = 0;  // MAV_AUTOPILOT of its last HEARTBEAT
  uint8_t type = 0;       // MAV_TYPE
  bool learned = false;   // from a HEARTBEAT rather than configured
};

class LinkCore {
 public:
  explicit LinkCore(LinkConfig config = {});

  // One decoded frame, received at now_us; replies (and a STATUSTEXT on a
  // clock reset) go to `out`.
  FrameVerdict on_frame(const mav::Frame& frame, int64_t now_us, Endpoint& out);
  // Heartbeat and TIMESYNC traffic due now, into `out`.
  void poll(int64_t now_us, Endpoint& out);
  // A LANDING_TARGET for a measurement into `out` (see pad_measurement.hpp),
  // or into the latency hold, which poll() empties when each is due; false
  // (nothing sent or held) for none. Without a clock estimate time_usec is 0
  // and landing_targets_unsynced counts it.
  bool landing_target(const std::optional<geometry::PadMeasurement>& measurement, int64_t now_us,
                      Endpoint& out);

  bool fc_alive(int64_t now_us) const;
  // The flight controller, once configured or learned.
  const std::optional<FcIdentity>& fc() const { return fc_; }
  bool from_fc(const mav::Frame& frame) const;
  const TimesyncEstimator& timesync() const { return timesync_; }
  const StreamRequester& streams() const { return streams_; }
  // Whether LANDING_TARGETs are held now, and the hold's counters.
  bool holding() const;
  const LatencyHold& hold() const { return hold_; }
  // Stream changes to tell the operator ("stream ATTITUDE missing: ...").
  std::vector<std::string> take_stream_reports() { return streams_.take_reports(); }
  const LinkCounters& counters() const { return counters_; }

 private:
  LinkConfig config_;
  TimesyncEstimator timesync_;
  StreamRequester streams_;
  LatencyHold hold_;
  std::optional<int64_t> next_heartbeat_us_;
  void on_clock_event(const ClockEvent& event, Endpoint& out);

  std::optional<int64_t> last_fc_heartbeat_us_;
  std::optional<FcIdentity> fc_;
  LinkCounters counters_;
};

}  // namespace perch::companion
