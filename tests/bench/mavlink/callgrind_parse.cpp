// SPDX-License-Identifier: BSD-3-Clause
// Parses a clean mixed stream once, for instruction counting under
// callgrind: with feed() by default, one push() per byte with --push. Only
// parse_stream() is measured (--toggle-collect), so building the stream does
// not count. See tests/bench/mavlink/instructions_per_byte.sh.
#include <cstdio>
#include <cstring>

#include "stream.hpp"

namespace {

__attribute__((noinline)) size_t parse_stream(perch::mav::Parser& parser, const uint8_t* data,
                                              size_t n, bool per_byte) {
  size_t payload_bytes = 0;
  if (per_byte) {
    for (size_t i = 0; i < n; ++i) {
      for (auto* f = parser.push(data[i]); f != nullptr; f = parser.poll()) {
        payload_bytes += f->payload_length;
      }
    }
  } else {
    parser.feed(data, n, [&](const perch::mav::Frame& f) { payload_bytes += f.payload_length; });
  }
  return payload_bytes;
}

}  // namespace

int main(int argc, char** argv) {
  const bool per_byte = argc > 1 && std::strcmp(argv[1], "--push") == 0;
  size_t frames = 0;
  const std::vector<uint8_t> stream = perch::mav::bench::mixed_stream(1 << 20, &frames);
  perch::mav::Parser parser;
  const size_t payload = parse_stream(parser, stream.data(), stream.size(), per_byte);
  std::printf("parsed %zu bytes with %s: %u of %zu frames, %zu payload bytes\n", stream.size(),
              per_byte ? "push()" : "feed()", parser.stats().frames(), frames, payload);
  return parser.stats().frames() == frames ? 0 : 1;
}
