// SPDX-License-Identifier: BSD-3-Clause
// Asking the flight controller for the telemetry the companion uses, and
// checking that it comes (pure, time injected).
//
// A stock ArduCopter sends nothing but HEARTBEAT on a companion port (every
// SRn_* / MAVn_* stream rate defaults to 0) and perch used never to ask, so
// without hand-set rates no ATTITUDE came and nothing worked. Here, once the
// flight controller is known (LinkCore), each wanted message is requested
// at its rate:
//
//   1. COMMAND_LONG MAV_CMD_SET_MESSAGE_INTERVAL (511), param1 = message
//      id, param2 = 1e6 / rate_hz [us], one stream at a time (COMMAND_ACK
//      names the command, not the message, so two outstanding requests
//      could not be told apart); re-sent with confirmation + 1 after
//      `ack_timeout_us`, `attempts` times.
//   2. Refused (any result but ACCEPTED) or never acknowledged: the fallback
//      REQUEST_DATA_STREAM (66) for the ArduPilot stream group that carries
//      the message (EXTRA1: ATTITUDE; POSITION: LOCAL_POSITION_NED; ...) at
//      the fastest rate wanted in that group (the rate is the group's),
//      which older ArduPilot and other autopilots honour.
//   3. Confirmed by counting: each wanted message's frames from the FC are
//      counted over `window_us`; a stream below `min_fraction` of its rate
//      `settle_us` after its request is reported missing by name (and asked
//      again every `rerequest_us`), and reported again when it comes.
//   4. restart() (the FC rebooted and forgot every rate) starts over.
//
// The autopilot profile comes from the FC's HEARTBEAT (MAV_AUTOPILOT) and,
// for perch's own HIL flight controller, which reports itself as ArduPilot,
// from AUTOPILOT_VERSION.flight_custom_version = "perchhil" (asked with
// MAV_CMD_REQUEST_MESSAGE 512). It decides whether the FC honours
// LANDING_TARGET.time_usec (PX4, perch) or fuses on arrival (ArduPilot).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "perch/companion/endpoint.hpp"
#include "perch/mavlink/messages.hpp"

namespace perch::companion {

enum class AutopilotProfile { kUnknown, kArduPilot, kPx4, kPerch };
const char* to_string(AutopilotProfile profile);
// Whether LANDING_TARGET.time_usec is used to fuse at the capture time.
bool honours_time_usec(AutopilotProfile profile);

// MAV_DATA_STREAM groups (REQUEST_DATA_STREAM.req_stream_id).
enum class DataStream : uint8_t {
  kExtendedStatus = 2,  // SYS_STATUS ...
  kPosition = 6,        // GLOBAL_POSITION_INT, LOCAL_POSITION_NED
  kExtra1 = 10,         // ATTITUDE
  kExtra3 = 12,         // BATTERY_STATUS, SYSTEM_TIME ...
};

struct WantedStream {
  uint32_t msgid = 0;
  std::string name;  // for reports: "ATTITUDE"
  double rate_hz = 0;
  DataStream group = DataStream::kExtra1;
};

// What `run` needs (attitude for the pose hint and latency compensation,
// velocity for latency compensation) and what `mission` needs on top.
std::vector<WantedStream> run_streams();
std::vector<WantedStream> mission_streams();

struct StreamConfig {
  std::vector<WantedStream> wanted;
  int64_t ack_timeout_us = 1'000'000;
  int attempts = 3;
  int64_t settle_us = 3'000'000;
  int64_t window_us = 2'000'000;
  double min_fraction = 0.5;
  int64_t rerequest_us = 5'000'000;
};

enum class StreamMethod { kNone, kMessageInterval, kDataStream };
const char* to_string(StreamMethod method);

struct StreamStatus {
  WantedStream wanted;
  StreamMethod method = StreamMethod::kNone;  // how it was last asked for
  bool acknowledged = false;                  // SET_MESSAGE_INTERVAL accepted
  double measured_hz = 0;                     // over the last full window
  bool missing = false;                       // below min_fraction after settling
  long requests = 0;                          // messages sent for it
};

struct StreamCounters {
  long interval_requests = 0;  // SET_MESSAGE_INTERVAL sent (re-sends included)
  long data_stream_requests = 0;
  long refused = 0;   // SET_MESSAGE_INTERVAL answered other than ACCEPTED
  long timeouts = 0;  // ... not answered in time
  long restarts = 0;
};

class StreamRequester {
 public:
  explicit StreamRequester(StreamConfig config = {});

  // A frame from the flight controller (the caller keeps others out).
  void on_frame(const mav::Frame& frame, int64_t now_us);
  // Requests due now, addressed to the FC, into `out`.
  void poll(int64_t now_us, uint8_t fc_system, uint8_t fc_component, Endpoint& out);
  // The FC rebooted: every rate is back to its default.
  void restart();

  AutopilotProfile profile() const { return profile_; }
  const std::vector<StreamStatus>& status() const { return status_; }
  // Names of the streams missing now ("ATTITUDE"), in wanted order.
  std::vector<std::string> missing() const;
  // Changes since the last call, one line each ("stream ATTITUDE missing:
  // 0.0 Hz of 50 Hz wanted (asked with SET_MESSAGE_INTERVAL)", "stream
  // ATTITUDE: 49.9 Hz"), for the operator.
  std::vector<std::string> take_reports();
  const StreamCounters& counters() const { return counters_; }

 private:
  void send_interval(std::size_t i, int64_t now_us, Endpoint& out);
  void send_data_stream(std::size_t i, int64_t now_us, Endpoint& out);
  void measure(int64_t now_us);

  StreamConfig config_;
  std::vector<StreamStatus> status_;
  std::vector<long> counts_;            // frames in the current window, per stream
  std::vector<int64_t> asked_at_us_;    // last request, per stream
  std::vector<bool> asked_;             // requested since the last restart
  std::vector<bool> reported_missing_;  // what the operator was last told
  int pending_ = -1;                    // stream whose SET_MESSAGE_INTERVAL awaits its ack
  int pending_attempts_ = 0;
  int64_t pending_deadline_us_ = 0;
  std::optional<int> ack_result_;  // the ack that arrived for the pending request
  int64_t window_start_us_ = -1;
  uint8_t fc_system_ = 0;
  uint8_t fc_component_ = 0;
  bool version_asked_ = false;
  uint8_t fc_autopilot_ = 0;
  bool perch_version_ = false;
  AutopilotProfile profile_ = AutopilotProfile::kUnknown;
  std::vector<std::string> reports_;
  StreamCounters counters_;
};

}  // namespace perch::companion
