// SPDX-License-Identifier: BSD-3-Clause
// The mission core's boundary to MAVLink: telemetry and COMMAND_ACKs in,
// intents out. No I/O and no codec state of its own: it handles frames the
// process's one parser decoded (companion/link Endpoint) and encodes with the
// process's one encoder, so its frames and the link's share one sequence.
//
// In (from the flight controller, system/component in Config):
//   HEARTBEAT           link.last_heartbeat_us, vehicle.armed (base_mode bit 7),
//                       vehicle.custom_mode; ready = system_status STANDBY or
//                       ACTIVE and, when SYS_STATUS reports the pre-arm check,
//                       that check healthy. Heartbeats of other components
//                       (a GCS, another companion) are counted and ignored.
//   SYS_STATUS          vehicle.battery_remaining_pct (-1 = unknown)
//   LOCAL_POSITION_NED  vehicle.pos_ned_m (dropped when older than position_timeout_us)
//   ATTITUDE            vehicle.yaw_rad
//   EXTENDED_SYS_STATE  vehicle.on_ground (landed_state ON_GROUND); until one
//                       arrives, on_ground = !armed
//   COMMAND_ACK         acks (for this system/component or broadcast)
//   STATUSTEXT          fc_precland_lost: "PrecLand: Init Failed..." or
//                       "PrecLand: Target Lost" (the FC's precision landing
//                       gave up on the target)
// Out: see intents.hpp; COMMAND_LONG.confirmation counts re-sends of a
// command; STATUSTEXT longer than 50 characters goes in MAVLink 2 chunks
// (id, chunk_seq; counted); our own HEARTBEAT
// (MAV_TYPE_ONBOARD_CONTROLLER, MAV_AUTOPILOT_INVALID) once a second so the
// flight controller can tell when the companion is gone.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "perch/mavlink/messages.hpp"
#include "perch/mission/inputs.hpp"
#include "perch/mission/intents.hpp"

namespace perch::mission {

struct MavlinkAdapterConfig {
  std::uint8_t own_system = 1;
  std::uint8_t own_component = 191;  // MAV_COMP_ID_ONBOARD_COMPUTER
  std::uint8_t target_system = 1;
  std::uint8_t target_component = 1;  // MAV_COMP_ID_AUTOPILOT1
  std::uint64_t heartbeat_period_us = 1'000'000;
  std::uint64_t position_timeout_us = 1'000'000;
};

struct MavlinkAdapterStats {
  std::uint32_t heartbeats = 0;          // from the flight controller
  std::uint32_t foreign_heartbeats = 0;  // from anyone else
  std::uint32_t acks = 0;
  std::uint32_t foreign_acks = 0;  // addressed to another system
  std::uint32_t commands_sent = 0;
  std::uint32_t resends = 0;
  std::uint32_t position_targets_sent = 0;
  std::uint32_t status_texts_chunked = 0;  // longer than 50 characters: sent in chunks
  std::uint32_t unmapped_results = 0;      // MAV_RESULT values the core does not know (-> FAILED)
  std::uint32_t precland_lost = 0;         // the FC's "PrecLand: Init Failed / Target Lost"
};

class MavlinkAdapter {
 public:
  explicit MavlinkAdapter(MavlinkAdapterConfig config = {});

  // One decoded frame from the link, taken at now_us.
  void on_frame(const mav::Frame& frame, std::uint64_t now_us);

  // Link and vehicle state for the next Mission::step, with every ack since
  // the last call. The caller adds pads, camera freshness, TIMESYNC state and
  // operator events.
  StepInput take_input(std::uint64_t now_us);

  // Frames to write for `intents` (LandingTargetStreamIntent is not a message
  // and is skipped: the vision pipeline acts on it), plus our heartbeat when
  // due, encoded with `encoder` (the endpoint's: system/component and
  // sequence are its).
  std::vector<std::uint8_t> encode(const Intents& intents, std::uint64_t now_us,
                                   mav::Encoder& encoder);

  const MavlinkAdapterStats& stats() const { return stats_; }

 private:
  template <class M>
  void put(const M& msg, mav::Encoder& encoder, std::vector<std::uint8_t>& out);
  void command(std::uint16_t cmd, float p1, float p2, float p7, mav::Encoder& encoder,
               std::vector<std::uint8_t>& out);

  MavlinkAdapterConfig config_;
  MavlinkAdapterStats stats_;

  std::uint64_t last_heartbeat_us_ = 0;
  std::uint64_t last_own_heartbeat_us_ = 0;
  bool sent_own_heartbeat_ = false;
  bool armed_ = false;
  std::uint32_t custom_mode_ = 0;
  std::uint8_t system_status_ = 0;
  bool prearm_reported_ = false;
  bool prearm_healthy_ = false;
  std::optional<bool> on_ground_;
  std::optional<std::array<float, 3>> pos_ned_m_;
  std::uint64_t pos_time_us_ = 0;
  float yaw_rad_ = 0.0F;
  std::optional<float> battery_pct_;
  std::vector<CommandAck> acks_;
  std::optional<std::string> precland_lost_;  // since the last take_input
  std::map<std::uint16_t, int> confirmation_;
  std::uint16_t text_id_ =
      0;  // of the last chunked STATUSTEXT  // re-send count per pending command
};

}  // namespace perch::mission
