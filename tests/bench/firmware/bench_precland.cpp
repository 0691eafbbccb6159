// SPDX-License-Identifier: BSD-3-Clause
// Google Benchmark of a PrecLand tick: without an observation, and the worst
// case (observation fused at the oldest slot of a full history).
//   build/bin/firmware_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "scenario.hpp"

namespace {

using perch::fw::bench::Scenario;

void BM_TickNoObservation(benchmark::State& state) {
  static Scenario s;
  s.refresh();  // each benchmark run starts freshly tracking
  int n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.tick());
    if (++n == 100) {
      state.PauseTiming();
      s.refresh();
      state.ResumeTiming();
      n = 0;
    }
  }
  if (!s.precland().output().estimate.valid ||
      s.precland().output().setpoints.state != perch::fw::TargetState::kTracking) {
    state.SkipWithError("the scenario left the tracking state");
  }
}
BENCHMARK(BM_TickNoObservation);

void BM_TickWorstCaseObservation(benchmark::State& state) {
  static Scenario s;
  for (auto _ : state) {
    const perch::fw::PrecLandOutput& out = s.worst_case_tick();
    benchmark::DoNotOptimize(out);
  }
  if (s.precland().health().rejected[static_cast<size_t>(perch::fw::RejectReason::kOutlier)] != 0 ||
      s.precland().output().n_fused != 1) {
    state.SkipWithError("worst-case observation was not fused");
  }
}
BENCHMARK(BM_TickWorstCaseObservation);

}  // namespace

BENCHMARK_MAIN();
