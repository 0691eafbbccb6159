// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The simulated flight controller's MAVLink endpoint: a pure core between
// bytes and the FlightController, answering as ArduCopter does.
//
// In: bytes from the link (receive), parsed by the real perch::mav parser.
//   HEARTBEAT (counted), COMMAND_LONG (NAV_TAKEOFF, NAV_LAND, DO_SET_MODE,
//   COMPONENT_ARM_DISARM; others get UNSUPPORTED) → COMMAND_ACK each;
//   SET_MODE → COMMAND_ACK with command = 11 (the SET_MODE message id, as
//   ArduPilot acknowledges it); SET_POSITION_TARGET_LOCAL_NED in GUIDED
//   (LOCAL_NED, LOCAL_OFFSET_NED, BODY_NED, BODY_OFFSET_NED; no ack, as
//   ArduPilot); PARAM_REQUEST_LIST / PARAM_REQUEST_READ / PARAM_SET →
//   PARAM_VALUE; TIMESYNC requests (tc1 = 0) → reply tc1 = now (ns);
//   LANDING_TARGET → queued with its arrival time for the precision-landing
//   host. Stream control as ArduPilot: COMMAND_LONG
//   MAV_CMD_SET_MESSAGE_INTERVAL (511: param1 message id, param2 interval
//   in us, -1 off, 0 default) and MAV_CMD_GET_MESSAGE_INTERVAL (510 →
//   MESSAGE_INTERVAL) for the streamed messages below; REQUEST_DATA_STREAM
//   (66, no ack) by group: EXTENDED_STATUS (2) SYS_STATUS, POSITION (6)
//   LOCAL_POSITION_NED + GLOBAL_POSITION_INT, EXTRA1 (10) ATTITUDE, EXTRA3
//   (12) BATTERY_STATUS + EXTENDED_SYS_STATE, ALL (0) every one;
//   MAV_CMD_REQUEST_MESSAGE (512) for AUTOPILOT_VERSION (148), whose
//   flight_custom_version "perchhil" tells the companion this FC fuses at
//   LANDING_TARGET.time_usec.
// Out (tick): HEARTBEAT 1 Hz (always), STATUSTEXT as the controller emits
//   it, and the streams SYS_STATUS, BATTERY_STATUS, EXTENDED_SYS_STATE (also
//   on a landed-state change while it streams), ATTITUDE, LOCAL_POSITION_NED
//   and GLOBAL_POSITION_INT at their current rates: the configured ones
//   until a request changes them. ArduCopter's default on a companion port
//   is every stream off (EndpointConfig::stock_companion_port()). Everything
//   comes from the navigation solution and the power module, never from
//   truth.
//
// Signing (EndpointConfig::signing, perch-hil-land --fc-signing-key): as
// ArduPilot behaves once a key is stored (libraries/GCS_MAVLink/
// GCS_Signing.cpp, load_signing_key and accept_unsigned_callback): every
// frame it sends is signed (link id = its MAVLink channel number), every
// frame it receives must pass the signature and timestamp check, and on a
// serial port other than MAVLink channel 0 (USB on most boards, which
// accepts everything) unsigned or badly signed frames are accepted only for
// RADIO_STATUS (109) and RADIO (166), which radios cannot sign. A companion
// on TELEM2 is such a port, so this endpoint models it: a refused frame is
// never handled (an unsigned HEARTBEAT does not count, an unsigned
// LANDING_TARGET is not fused) and is counted in parser_stats().
#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perch/fc/flight_controller.hpp"
#include "perch/fc/params.hpp"
#include "perch/mavlink/messages.hpp"
#include "perch/mavlink/signing.hpp"

namespace perch::fc {

struct EndpointConfig {
  uint8_t system_id = 1;
  uint8_t component_id = 1;       // MAV_COMP_ID_AUTOPILOT1
  uint8_t mav_type = 2;           // MAV_TYPE_QUADROTOR (14 for the octocopter)
  double home_lat_deg = 42.2936;  // origin of local NED
  double home_lon_deg = -83.7166;
  double home_alt_amsl_m = 270.0;
  // Initial stream rates [Hz]; 0 = not sent until requested.
  double attitude_hz = 50;
  double local_position_hz = 20;
  double global_position_hz = 10;
  double sys_status_hz = 1;
  double battery_status_hz = 1;
  double extended_sys_state_hz = 1;
  int battery_cells = 4;
  double battery_capacity_mah = 5000;
  /// false: MAV_CMD_SET_MESSAGE_INTERVAL / GET_MESSAGE_INTERVAL answered
  /// UNSUPPORTED, as by autopilots that only know REQUEST_DATA_STREAM.
  bool message_interval_supported = true;
  /// false (`--fc ardupilot`): AUTOPILOT_VERSION without "perchhil", so the
  /// companion takes this FC for a stock ArduPilot that fuses on arrival.
  bool perch_version = true;

  /// MAVLink 2 signing as ArduPilot with a stored key (see above).
  struct Signing {
    mav::SigningKey key;
    /// ArduPilot's MAVLink channel number: TELEM2 is channel 2 when SERIAL0
    /// (USB) and SERIAL1 speak MAVLink too, as by default.
    uint8_t link_id = 2;
    /// Local timestamp at boot [10 us since 2015-01-01]: ArduPilot starts at
    /// its stored timestamp + 1 min and follows GPS time; the HIL passes
    /// the wall clock (an FC with GPS time).
    uint64_t start_timestamp = 0;
  };
  std::optional<Signing> signing;  ///< nullopt: unsigned, everything accepted

  /// Every stream off, as a stock ArduCopter's companion port starts
  /// (SRn_* / MAVn_* all 0): only HEARTBEAT until the companion asks.
  EndpointConfig& stock_companion_port() {
    attitude_hz = local_position_hz = global_position_hz = 0;
    sys_status_hz = battery_status_hz = extended_sys_state_hz = 0;
    return *this;
  }
};

/// What the power module reads.
struct PowerInput {
  double voltage_v = 0;
  double current_a = -1;
  double consumed_mah = -1;
  double remaining = -1;  // fraction; < 0 unknown
};

struct ReceivedLandingTarget {
  uint64_t arrival_us;  // flight-controller time at arrival
  mav::LandingTarget msg;
  uint8_t system_id, component_id;
};

struct EndpointStats {
  uint32_t heartbeats_in = 0;
  uint32_t commands_in = 0;
  uint32_t commands_unsupported = 0;
  uint32_t set_mode_in = 0;
  uint32_t position_targets_in = 0;
  uint32_t position_targets_rejected = 0;
  uint32_t param_sets_in = 0;
  uint32_t param_sets_rejected = 0;
  uint32_t param_reads_in = 0;  // PARAM_REQUEST_READ for us (answered or not)
  uint32_t timesync_replies = 0;
  uint32_t stream_requests_in = 0;   // SET_MESSAGE_INTERVAL + REQUEST_DATA_STREAM
  uint32_t message_requests_in = 0;  // REQUEST_MESSAGE
  uint32_t landing_targets_in = 0;
  uint32_t ignored_messages = 0;  // for another system, or not handled
  uint64_t bytes_out = 0;
};

class MavlinkEndpoint {
 public:
  MavlinkEndpoint(FlightController& fc, ParamStore& params, const EndpointConfig& cfg);

  /// Parses link bytes at flight-controller time `now_us` and handles every
  /// complete message.
  void receive(const uint8_t* data, size_t n, uint64_t now_us);
  /// Emits the telemetry that is due at `now_us` (call every loop tick).
  void tick(uint64_t now_us, const PowerInput& power);
  /// Bytes to write to the link since the last call.
  std::vector<uint8_t> take_output();
  /// LANDING_TARGET messages received since the last call.
  std::vector<ReceivedLandingTarget> take_landing_targets();

  const EndpointStats& stats() const { return stats_; }
  mav::ParserStats parser_stats() const { return parser_.stats(); }
  /// Time of the last HEARTBEAT from the companion (0: none yet).
  uint64_t last_heartbeat_us() const { return last_heartbeat_us_; }
  /// Current interval of a streamed message [us] (0: off; nullopt: not
  /// a streamed message).
  std::optional<uint64_t> stream_interval_us(uint32_t msgid) const;

 private:
  template <class M>
  void send(const M& m);
  void handle(const mav::Frame& f, uint64_t now_us);
  void handle_command(const mav::CommandLong& c, const mav::Frame& f);
  void handle_position_target(const mav::SetPositionTargetLocalNed& t);
  void send_param(size_t index);
  void send_ack(uint16_t command, CommandResult r, const mav::Frame& f);
  CommandResult set_message_interval(uint32_t msgid, float interval_us);
  void handle_data_stream(const mav::RequestDataStream& r);
  void send_autopilot_version();

  // One streamed message: its default and current period, next send time.
  struct Stream {
    uint32_t msgid;
    uint64_t default_period_us;  // from the config; 0 off
    uint64_t period_us;          // now; 0 off
    uint64_t next_us;
  };
  enum StreamIndex : size_t {
    kSysStatus,
    kBattery,
    kExtSysState,
    kAttitude,
    kLocal,
    kGlobal,
    kStreams
  };
  bool due(Stream& s, uint64_t now_us);
  Stream* stream(uint32_t msgid);

  FlightController& fc_;
  ParamStore& params_;
  EndpointConfig cfg_;
  mav::Parser parser_;
  mav::Encoder encoder_;
  std::unique_ptr<mav::Signing> signing_;  // shared by parser_ and encoder_
  std::vector<uint8_t> out_;
  std::vector<ReceivedLandingTarget> targets_;
  EndpointStats stats_;
  uint64_t last_heartbeat_us_ = 0;
  uint64_t next_heartbeat_us_ = 0;
  std::array<Stream, kStreams> streams_{};
  uint8_t last_landed_state_ = 255;
};

}  // namespace perch::fc
