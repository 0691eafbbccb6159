// SPDX-License-Identifier: BSD-3-Clause
// Instruction counts per tick under callgrind. Runs N ticks of one kind
// inside a non-inlined function, so callgrind can count just that function:
//
//   valgrind --tool=callgrind --callgrind-out-file=/tmp/cg.tick
//     --toggle-collect='perch_bench_ticks' build/bin/firmware_callgrind_driver tick 1000
//   callgrind_annotate /tmp/cg.tick | grep 'PROGRAM TOTALS'    # divide by 1000
//   (same with "worst" for the worst case; "estimator" with
//   --toggle-collect='perch_bench_estimator_ticks' for push_nav + estimate only;
//   "search" with --toggle-collect='perch_bench_search_ticks' for a tick of the
//   acquisition search)
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "scenario.hpp"

extern "C" __attribute__((noipa)) int perch_bench_ticks(perch::fw::bench::Scenario* s, int n,
                                                        bool worst) {
  int fused = 0;
  for (int i = 0; i < n; ++i)
    fused += worst ? s->worst_case_tick().n_fused : s->tick().n_fused;
  return fused;
}

// The estimator's share of a tick: navigation sample in, estimate out.
extern "C" __attribute__((noipa)) float perch_bench_estimator_ticks(
    perch::fw::bench::EstimatorScenario* s, int n) {
  float acc = 0.0f;
  for (int i = 0; i < n; ++i)
    acc += s->estimator_tick().pos_rel_ne_m.x;
  return acc;
}

// A tick of the acquisition search (no observation, SEARCHING, active).
extern "C" __attribute__((noipa)) float perch_bench_search_ticks(
    perch::fw::bench::SearchScenario* s, int n) {
  float acc = 0.0f;
  for (int i = 0; i < n; ++i)
    acc += s->tick().setpoints.vel_ne_mps.x;
  return acc;
}

int main(int argc, char** argv) {
  if (argc < 3 || (std::strcmp(argv[1], "tick") != 0 && std::strcmp(argv[1], "worst") != 0 &&
                   std::strcmp(argv[1], "estimator") != 0 && std::strcmp(argv[1], "search") != 0)) {
    std::fprintf(
        stderr,
        "usage: firmware_callgrind_driver tick|worst|estimator|search N [PLND_NAME=VALUE ...]\n");
    return 2;
  }
  if (std::strcmp(argv[1], "search") == 0) {
    static perch::fw::bench::SearchScenario ss;
    const int n = std::atoi(argv[2]);
    const float acc = perch_bench_search_ticks(&ss, n);
    const perch::fw::Setpoints& sp = ss.precland().output().setpoints;
    std::printf("search: %d ticks (checksum %g)\n", n, static_cast<double>(acc));
    return sp.state == perch::fw::TargetState::kSearching && sp.active ? 0 : 1;
  }
  static perch::fw::bench::EstimatorScenario es;
  if (std::strcmp(argv[1], "estimator") == 0) {
    const int n = std::atoi(argv[2]);
    float acc = 0.0f;
    for (int done = 0; done < n; done += 100) {
      acc += perch_bench_estimator_ticks(&es, n - done < 100 ? n - done : 100);
      es.refresh();
    }
    std::printf("estimator: %d ticks (checksum %g)\n", n, static_cast<double>(acc));
    return es.valid() ? 0 : 1;
  }
  static perch::fw::bench::Scenario s;
  // Parameters after N (e.g. PLND_FOOT_Z=0.18), for the cost of a feature.
  for (int i = 3; i < argc; ++i) {
    char name[32] = {};
    const char* eq = std::strchr(argv[i], '=');
    const size_t len = eq == nullptr ? 0 : static_cast<size_t>(eq - argv[i]);
    if (len == 0 || len >= sizeof name) {
      std::fprintf(stderr, "firmware_callgrind_driver: argument %d '%s' is not NAME=VALUE\n", i,
                   argv[i]);
      return 2;
    }
    std::memcpy(name, argv[i], len);
    const perch::fw::ParamError e = s.set_param(name, std::strtof(eq + 1, nullptr));
    if (e != perch::fw::ParamError::kOk) {
      std::fprintf(stderr, "firmware_callgrind_driver: %s: %s\n", argv[i], perch::fw::to_string(e));
      return 2;
    }
  }
  const bool worst = std::strcmp(argv[1], "worst") == 0;
  const int n = std::atoi(argv[2]);
  int fused = 0;
  if (worst) {
    fused = perch_bench_ticks(&s, n, true);
  } else {
    // Blocks of 100 counted ticks, each after an uncounted ordinary
    // observation, so that every counted tick is tracking: without a fusion
    // the state can only leave tracking, so tracking at the end of a block
    // means tracking throughout.
    for (int done = 0; done < n; done += 100) {
      s.refresh();
      perch_bench_ticks(&s, n - done < 100 ? n - done : 100, false);
      if (!s.precland().output().estimate.valid ||
          s.precland().output().setpoints.state != perch::fw::TargetState::kTracking) {
        std::fprintf(stderr, "the scenario left the tracking state\n");
        return 1;
      }
    }
  }
  std::printf("%s: %d ticks, %d fused\n", argv[1], n, fused);
  return worst && fused != n ? 1 : 0;
}
