// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Byte faults of a serial link, as a pure core (time injected): one
// direction of the relay between the flight controller's MAVLink endpoint
// and the pty master. Each byte pushed is, independently,
//   dropped            with probability drop_rate,
//   corrupted          (one random bit flipped) with probability corrupt_rate,
//   the start of a stall with probability delay_rate: it and every byte
//                      after it wait delay_us more (a UART never reorders).
// Release time of byte i: r_i = max(r_{i-1}, t_push + (stall ? delay_us : 0)).
// Deterministic for a seed.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "perch/sim/rng.hpp"

namespace perch::hil {

struct ByteFaultConfig {
  double corrupt_rate = 0;
  double drop_rate = 0;
  double delay_rate = 0;
  uint64_t delay_us = 20000;
  bool any() const { return corrupt_rate > 0 || drop_rate > 0 || delay_rate > 0; }
};

struct ByteFaultStats {
  uint64_t bytes_in = 0, bytes_out = 0, dropped = 0, corrupted = 0, stalls = 0;
};

class ByteFaultLink {
 public:
  ByteFaultLink(const ByteFaultConfig& cfg, uint64_t seed, uint64_t stream);

  void push(const uint8_t* data, size_t n, uint64_t now_us);
  /// Appends the bytes due at `now_us` to `out`, in order.
  void pop_due(uint64_t now_us, std::vector<uint8_t>& out);
  size_t pending() const { return queue_.size(); }
  const ByteFaultStats& stats() const { return stats_; }

 private:
  ByteFaultConfig cfg_;
  sim::Rng rng_;
  std::deque<std::pair<uint64_t, uint8_t>> queue_;  // release time, byte
  uint64_t last_release_us_ = 0;
  ByteFaultStats stats_;
};

}  // namespace perch::hil
