// SPDX-License-Identifier: BSD-3-Clause
// Google Benchmark: parser throughput on a clean mixed stream, and the cost
// of encoding and decoding a LANDING_TARGET. Run:
//   build/bin/mavlink_bench --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <algorithm>

#include "perch/mavlink/sha256.hpp"
#include "stream.hpp"

namespace {

using namespace perch::mav;

double max_of(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end());
}

void BM_ParseCleanStream(benchmark::State& state) {
  size_t frames = 0;
  const std::vector<uint8_t> stream = bench::mixed_stream(1 << 16, &frames);
  for (auto _ : state) {
    Parser parser;
    size_t got = 0;
    parser.feed(stream.data(), stream.size(), [&](const Frame& f) { got += f.payload_length; });
    benchmark::DoNotOptimize(got);
    if (parser.stats().frames() != frames) state.SkipWithError("lost frames");
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * stream.size()));
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_ParseCleanStream)->ComputeStatistics("max", max_of);

void BM_EncodeLandingTarget(benchmark::State& state) {
  Encoder encoder(1, 191);
  LandingTarget lt;
  lt.time_usec = 123456789;
  lt.frame = enum_value(MavFrame::kBodyFrd);
  lt.angle_x = 0.01F;
  lt.angle_y = -0.02F;
  lt.distance = 3.2F;
  lt.x = 0.1F;
  lt.y = -0.2F;
  lt.z = 3.2F;
  lt.q = {1.0F, 0.0F, 0.0F, 0.0F};
  lt.type = enum_value(LandingTargetType::kVisionFiducial);
  lt.position_valid = 1;
  uint8_t out[kMaxUnsignedFrameLength];
  for (auto _ : state) {
    benchmark::DoNotOptimize(lt);
    benchmark::DoNotOptimize(encoder.encode(lt, out, sizeof(out)));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeLandingTarget)->ComputeStatistics("max", max_of);

void BM_DecodeLandingTarget(benchmark::State& state) {
  Encoder encoder(1, 191);
  LandingTarget lt;
  lt.position_valid = 1;
  uint8_t out[kMaxUnsignedFrameLength];
  const size_t n = encoder.encode(lt, out, sizeof(out));
  Parser parser;
  const Frame* frame = nullptr;
  for (size_t i = 0; i < n; ++i)
    frame = parser.push(out[i]);
  for (auto _ : state) {
    benchmark::DoNotOptimize(frame);
    benchmark::DoNotOptimize(decode<LandingTarget>(*frame));
  }
}
BENCHMARK(BM_DecodeLandingTarget)->ComputeStatistics("max", max_of);

// MAVLink 2 signing: one signed LANDING_TARGET (SHA-256 over 32 + 79
// bytes), and parsing signed frames with verification.
void BM_EncodeSignedLandingTarget(benchmark::State& state) {
  SigningConfig config;
  config.key.bytes[0] = 1;
  Signing signing(config, 1);
  Encoder encoder(1, 191);
  encoder.set_signing(&signing);
  LandingTarget lt;
  lt.time_usec = 123456789;
  lt.z = 3.2F;
  lt.q = {1.0F, 0.0F, 0.0F, 0.0F};
  lt.position_valid = 1;
  uint8_t out[kMaxFrameLength];
  for (auto _ : state) {
    benchmark::DoNotOptimize(lt);
    benchmark::DoNotOptimize(encoder.encode(lt, out, sizeof(out)));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeSignedLandingTarget)->ComputeStatistics("max", max_of);

void BM_ParseSignedLandingTargets(benchmark::State& state) {
  SigningConfig config;
  config.key.bytes[0] = 1;
  Signing tx(config, 1);
  Encoder encoder(1, 191);
  encoder.set_signing(&tx);
  LandingTarget lt;
  lt.position_valid = 1;
  std::vector<uint8_t> stream;
  for (int i = 0; i < 1000; ++i) {
    lt.time_usec = static_cast<uint64_t>(i);
    uint8_t out[kMaxFrameLength];
    const size_t n = encoder.encode(lt, out, sizeof(out));
    stream.insert(stream.end(), out, out + n);
  }
  for (auto _ : state) {
    Signing rx(config, 0);  // fresh streams: every frame verifies
    Parser parser;
    parser.set_signing(&rx);
    size_t got = 0;
    parser.feed(stream.data(), stream.size(), [&](const Frame& f) { got += f.authenticated; });
    if (got != 1000) state.SkipWithError("frames refused");
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * 1000));
}
BENCHMARK(BM_ParseSignedLandingTargets)->ComputeStatistics("max", max_of);

// The SHA-256 alone that signs (or verifies) one LANDING_TARGET: key (32)
// + header (10) + payload (60) + checksum (2) + link id (1) + timestamp (6)
// = 111 bytes, two 64-byte blocks after padding.
void BM_Sha256OfSignedLandingTarget(benchmark::State& state) {
  uint8_t input[111];
  for (size_t i = 0; i < sizeof input; ++i)
    input[i] = static_cast<uint8_t>(i * 13 + 5);
  uint8_t digest[kSha256DigestLength];
  for (auto _ : state) {
    benchmark::DoNotOptimize(input);
    sha256(input, sizeof input, digest);
    benchmark::DoNotOptimize(digest);
  }
}
BENCHMARK(BM_Sha256OfSignedLandingTarget)->ComputeStatistics("max", max_of);

}  // namespace

BENCHMARK_MAIN();
