// SPDX-License-Identifier: BSD-3-Clause
// One vehicle's mission wired to MAVLink and the log: what the companion
// service (and the HIL's real-time mode) runs at its mission rate. Still no
// I/O of its own: bytes, pad poses and time come in, bytes go out.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <vector>

#include "perch/mission/mavlink_adapter.hpp"
#include "perch/mission/mission.hpp"
#include "perch/mission/mission_log.hpp"

namespace perch::mission {

// What the rest of the companion knows at this tick.
struct CompanionState {
  std::vector<PadObservation> pads;           // poses solved since the last tick (NED)
  std::uint64_t last_frame_us = 0;            // newest camera frame
  bool time_synced = false;                   // TIMESYNC converged
  Autopilot autopilot = Autopilot::kUnknown;  // the FC, as identified
  bool start_requested = false;
  bool abort_requested = false;
  bool measurement_done = false;
  std::vector<std::string> events;          // from other vehicles
  std::optional<LayoutOrder> layout_order;  // adaptive_layout: the next setup's order
};

struct TickResult {
  std::vector<std::uint8_t> bytes;                               // write to the flight controller
  std::vector<LandingTargetStreamIntent> landing_target_stream;  // for the vision pipeline
  std::vector<std::string> events;                               // this vehicle's milestones
  bool finished = false;
};

class MissionSession {
 public:
  MissionSession(MissionConfig config, MavlinkAdapterConfig link, std::ostream& jsonl,
                 std::ostream* console, int first_location = 0,
                 const std::vector<std::string>& finished_as = {})
      : mission_(std::move(config), first_location, finished_as),
        adapter_(link),
        log_(jsonl, console) {}

  // `rx` = frames decoded from the flight controller since the last tick
  // (by the process's one parser); the result's bytes are encoded with
  // `encoder` (the process's one encoder).
  TickResult tick(std::uint64_t now_us, const std::vector<mav::Frame>& rx,
                  const CompanionState& companion, mav::Encoder& encoder);
  MissionSummary finish(std::uint64_t now_us,
                        const std::vector<std::optional<float>>& landing_error_m = {}) {
    return log_.finish(now_us, mission_, landing_error_m);
  }

  const Mission& mission() const { return mission_; }
  const MavlinkAdapter& adapter() const { return adapter_; }
  // For records the session does not make itself (registrations).
  MissionLog& log() { return log_; }

 private:
  Mission mission_;
  MavlinkAdapter adapter_;
  MissionLog log_;
};

}  // namespace perch::mission
