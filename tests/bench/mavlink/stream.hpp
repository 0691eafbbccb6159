// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A clean stream of mixed MAVLink v2 frames (every message type in turn,
// random field values), shared by the benchmark and the callgrind program.
#include <cstdint>
#include <random>
#include <vector>

#include "perch/mavlink/messages.hpp"

namespace perch::mav::bench {

inline std::vector<uint8_t> mixed_stream(size_t min_bytes, size_t* frames = nullptr) {
  std::mt19937 rng(1);
  Encoder encoder(1, 1);
  std::vector<uint8_t> out;
  size_t n = 0;
  while (out.size() < min_bytes) {
    for_each_message_type([&](auto tag) {
      using M = decltype(tag);
      uint8_t payload[M::kMaxLength];
      for (uint8_t& b : payload)
        b = static_cast<uint8_t>(rng());
      uint8_t frame[kMaxUnsignedFrameLength];
      const size_t len = encoder.encode(M::unpack(payload), frame, sizeof(frame));
      out.insert(out.end(), frame, frame + len);
      ++n;
    });
  }
  if (frames) *frames = n;
  return out;
}

}  // namespace perch::mav::bench
