// SPDX-License-Identifier: BSD-3-Clause
// Per-frame cost of the companion's vision path on rendered descents, next
// to bare libapriltag at its default settings on the same frames.
//
//   build/bin/bench_companion_vision
//
// Each benchmark runs the whole descent per iteration and reports per-frame
// median and p99 (ms of thread CPU time) and the fraction of frames with a pose (or, for bare
// libapriltag, with any pad tag).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <map>

extern "C" {
#include <apriltag.h>
#include <tag36h11.h>
}

#include "descent.hpp"
#include "perch/companion/link_core.hpp"
#include "perch/companion/pad_measurement.hpp"

namespace perch::bench {
namespace {

constexpr int kFrames = 60;

const Descent& descent(int width, int height) {
  static std::map<int, Descent> cache;
  auto it = cache.find(width);
  if (it == cache.end()) it = cache.emplace(width, make_descent(width, height, kFrames)).first;
  return it->second;
}

void report(benchmark::State& state, std::vector<double>& ms, long hits, long frames) {
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[static_cast<std::size_t>(0.99 * (ms.size() - 1))];
  state.counters["found"] = static_cast<double>(hits) / static_cast<double>(frames);
}

// Per-frame times are thread CPU time: the machine is shared, and wall time
// would measure the other processes; the work is single-threaded.
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// detect + pose + LANDING_TARGET encode, as perch-companion run does.
void pipeline_bench(benchmark::State& state, bool tracking, double decimate) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const Descent& d = descent(w, h);
  companion::PipelineConfig cfg;
  cfg.tracker.enabled = tracking;
  cfg.tracker.search_decimate = decimate;
  std::vector<double> ms;
  long hits = 0, frames = 0;
  for (auto _ : state) {
    auto p = companion::Pipeline::create(d.calib, d.pad, d.mount, cfg);
    companion::Endpoint endpoint;
    companion::LinkCore link;
    for (std::size_t i = 0; i < d.frames.size(); ++i) {
      const double t0 = cpu_ms();
      const auto r = p->process(d.frames[i], static_cast<int64_t>(i) * 33333, d.attitudes[i]);
      link.landing_target(companion::pad_measurement(r, d.pad), 0, endpoint);
      const auto bytes = endpoint.take_output();
      benchmark::DoNotOptimize(bytes.data());
      ms.push_back(cpu_ms() - t0);
      hits += r.ok();
      ++frames;
    }
  }
  report(state, ms, hits, frames);
}

void BM_PerchTracked(benchmark::State& s) {
  pipeline_bench(s, true, 2.0);
}
void BM_PerchFixedDecimate2(benchmark::State& s) {
  pipeline_bench(s, false, 2.0);
}
void BM_PerchFixedFullRes(benchmark::State& s) {
  pipeline_bench(s, false, 1.0);
}

// libapriltag as its demo configures it: tag36h11 with 2 bits corrected,
// decimate 2, sigma 0, 1 thread, edge refinement, sharpening 0.25.
void BM_BareApriltagDefault(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const Descent& d = descent(w, h);
  apriltag_family_t* fam = tag36h11_create();
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family(td, fam);
  std::vector<double> ms;
  long hits = 0, frames = 0;
  for (auto _ : state) {
    for (const cv::Mat& f : d.frames) {
      image_u8_t im{f.cols, f.rows, static_cast<int32_t>(f.step[0]), const_cast<uint8_t*>(f.data)};
      const double t0 = cpu_ms();
      zarray_t* dets = apriltag_detector_detect(td, &im);
      ms.push_back(cpu_ms() - t0);
      bool pad_tag = false;
      for (int i = 0; i < zarray_size(dets); ++i) {
        apriltag_detection_t* det;
        zarray_get(dets, i, &det);
        pad_tag = pad_tag || det->id <= 3;
      }
      hits += pad_tag;
      ++frames;
      apriltag_detections_destroy(dets);
    }
  }
  report(state, ms, hits, frames);
  apriltag_detector_destroy(td);
  tag36h11_destroy(fam);
}

#define PERCH_SIZES \
  ->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->Iterations(3)
BENCHMARK(BM_PerchTracked) PERCH_SIZES;
BENCHMARK(BM_PerchFixedDecimate2) PERCH_SIZES;
BENCHMARK(BM_PerchFixedFullRes) PERCH_SIZES;
BENCHMARK(BM_BareApriltagDefault) PERCH_SIZES;

}  // namespace
}  // namespace perch::bench

BENCHMARK_MAIN();
