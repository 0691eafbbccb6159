// SPDX-License-Identifier: BSD-3-Clause
// One outstanding flight-controller command, its COMMAND_ACK and its retries.
//
// A command is accepted by a matching COMMAND_ACK with MAV_RESULT_ACCEPTED, or
// by telemetry showing its effect (the caller says so: the mode in HEARTBEAT,
// the armed flag), so a lost ack costs nothing. MAV_RESULT_IN_PROGRESS extends
// the wait. Any other result, or no ack within the timeout, uses one attempt;
// the command is re-sent until `max_attempts` are spent, then the tracker
// reports kFailed with the reason. It never waits forever.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "perch/mission/inputs.hpp"
#include "perch/mission/intents.hpp"

namespace perch::mission {

class CommandTracker {
 public:
  enum class Status { kIdle, kWaiting, kAccepted, kFailed };

  CommandTracker(std::uint64_t ack_timeout_us, int max_attempts)
      : ack_timeout_us_(ack_timeout_us), max_attempts_(max_attempts) {}

  // Start tracking `intent` (an ack-able one) and append its first send to `out`.
  void send(const Intent& intent, std::uint64_t now_us, Intents& out);

  // Feed acks and telemetry confirmation; re-sends into `out` when needed.
  Status update(std::uint64_t now_us, const std::vector<CommandAck>& acks, bool confirmed,
                Intents& out);

  void clear() {
    pending_.reset();
    status_ = Status::kIdle;
  }
  Status status() const { return status_; }
  const std::string& failure_reason() const { return failure_reason_; }
  int attempts() const { return attempts_; }

 private:
  std::uint64_t ack_timeout_us_;
  int max_attempts_;
  std::optional<Intent> pending_;
  std::uint16_t command_ = 0;
  std::uint64_t deadline_us_ = 0;
  int attempts_ = 0;
  std::optional<AckResult> last_result_;
  Status status_ = Status::kIdle;
  std::string failure_reason_;
};

}  // namespace perch::mission
