// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers shared by the mavlink_defs unit tests.
#include <cstdint>
#include <random>
#include <vector>

#include "perch/mavlink/messages.hpp"

namespace perch::mav::test {

using Bytes = std::vector<uint8_t>;

/// One message as a v2 frame.
template <class M>
Bytes frame_of(const M& msg, Encoder& encoder) {
  Bytes out(kMaxUnsignedFrameLength);
  out.resize(encoder.encode(msg, out.data(), out.size()));
  return out;
}

/// A received frame, copied out of the parser.
struct Received {
  Frame frame;
  Bytes payload;  // the full zero-filled payload (max length)
};

/// Every frame the parser delivers for bytes, pushed one at a time.
inline std::vector<Received> parse_all(Parser& parser, const Bytes& bytes) {
  std::vector<Received> out;
  parser.feed(bytes.data(), bytes.size(), [&](const Frame& f) {
    out.push_back({f, Bytes(f.payload, f.payload + f.info->max_length)});
  });
  return out;
}

inline std::vector<Received> parse_all(const Bytes& bytes) {
  Parser parser;
  return parse_all(parser, bytes);
}

/// A payload of M with every byte random: every field gets an arbitrary bit
/// pattern (floats included, NaNs and infinities among them).
template <class M>
M random_message(std::mt19937& rng) {
  uint8_t payload[M::kMaxLength];
  std::uniform_int_distribution<int> byte(0, 255);
  for (uint8_t& b : payload)
    b = static_cast<uint8_t>(byte(rng));
  return M::unpack(payload);
}

template <class M>
Bytes packed(const M& msg) {
  Bytes out(M::kMaxLength);
  msg.pack(out.data());
  return out;
}

}  // namespace perch::mav::test
