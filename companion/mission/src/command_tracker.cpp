// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/command_tracker.hpp"

namespace perch::mission {

void CommandTracker::send(const Intent& intent, std::uint64_t now_us, Intents& out) {
  pending_ = intent;
  command_ = ack_command_of(intent);
  attempts_ = 1;
  deadline_us_ = now_us + ack_timeout_us_;
  last_result_.reset();
  status_ = Status::kWaiting;
  failure_reason_.clear();
  out.push_back(intent);
}

CommandTracker::Status CommandTracker::update(std::uint64_t now_us,
                                              const std::vector<CommandAck>& acks, bool confirmed,
                                              Intents& out) {
  if (status_ != Status::kWaiting) return status_;
  if (confirmed) {
    status_ = Status::kAccepted;
    return status_;
  }
  for (const CommandAck& ack : acks) {
    if (ack.command != command_) continue;
    if (ack.result == AckResult::kAccepted) {
      status_ = Status::kAccepted;
      return status_;
    }
    if (ack.result == AckResult::kInProgress) {
      deadline_us_ = now_us + ack_timeout_us_;
      continue;
    }
    // Refused: this attempt is spent. The re-send waits for the deadline so a
    // flight controller that refuses (e.g. pre-arm not yet passing) gets time.
    last_result_ = ack.result;
  }
  if (now_us < deadline_us_) return status_;
  if (attempts_ >= max_attempts_) {
    status_ = Status::kFailed;
    failure_reason_ = describe(*pending_) +
                      (last_result_ ? std::string(" refused: ") + to_string(*last_result_)
                                    : std::string(" not acknowledged")) +
                      " after " + std::to_string(attempts_) + " attempts";
    return status_;
  }
  ++attempts_;
  deadline_us_ = now_us + ack_timeout_us_;
  out.push_back(*pending_);
  return status_;
}

}  // namespace perch::mission
