// SPDX-License-Identifier: BSD-3-Clause
// Renderer speed for the HIL (target >= 30 frames/s at 640x480, one core).
//   build/bin/bench_render
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>

#include "descent.hpp"
#include "perch/companion/pipeline.hpp"

namespace {

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

void report(benchmark::State& state, std::vector<double>& ms, const char* prefix) {
  std::sort(ms.begin(), ms.end());
  state.counters[std::string(prefix) + "median_ms"] = ms[ms.size() / 2];
  state.counters[std::string(prefix) + "p99_ms"] =
      ms[static_cast<std::size_t>(0.99 * (ms.size() - 1))];
}

// The HIL's per-frame camera cost on a rendered 60-frame descent (12 m to
// 0.3 m, as bench_companion_vision): render, then Pipeline::process with
// the attitude, one thread, CPU time per frame. range(0) = 1 also runs the
// pipeline; range(1) is the supersampling (1: the HIL lockstep's).
void BM_DescentFrame(benchmark::State& state) {
  static const perch::bench::Descent d = perch::bench::make_descent(640, 480, 60);
  perch::render::RendererOptions opt;
  opt.supersample = static_cast<int>(state.range(1));
  const perch::render::Renderer renderer(d.calib, opt);
  const bool process = state.range(0) != 0;
  std::vector<double> render_ms, process_ms, total_ms;
  for (auto _ : state) {
    auto p = perch::companion::Pipeline::create(d.calib, d.pad, d.mount, {});
    for (std::size_t i = 0; i < d.cameras.size(); ++i) {
      const double t0 = cpu_ms();
      const cv::Mat f = renderer.render(perch::testing::pad_scene(d.pad), d.cameras[i],
                                        perch::render::Imaging{}, i);
      const double t1 = cpu_ms();
      if (process) {
        const auto r = p->process(f, static_cast<int64_t>(i) * 33333, d.attitudes[i]);
        benchmark::DoNotOptimize(r.status);
      }
      const double t2 = cpu_ms();
      render_ms.push_back(t1 - t0);
      process_ms.push_back(t2 - t1);
      total_ms.push_back(t2 - t0);
    }
  }
  report(state, render_ms, "render_");
  if (process) {
    report(state, process_ms, "process_");
    report(state, total_ms, "total_");
  }
}
BENCHMARK(BM_DescentFrame)
    ->Args({0, 2})
    ->Args({1, 2})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

void BM_RenderPad(benchmark::State& state) {
  const auto calib =
      *perch::companion::load_calibration(perch::companion::default_calibration_path());
  const auto pad = *perch::companion::load_pad(perch::companion::default_pad_path());
  perch::render::RendererOptions opt;
  opt.supersample = static_cast<int>(state.range(1));
  const perch::render::Renderer renderer(calib, opt);
  perch::render::Scene scene = perch::testing::pad_scene(pad);
  scene.shadow = perch::render::Shadow{};
  const double h = static_cast<double>(state.range(0)) / 10.0;
  const Eigen::Isometry3d cam =
      perch::render::camera_pose(perch::render::body_pose({0.1, 0.05, -h}, 0.05, 0.08, 0.4),
                                 perch::companion::default_mount());
  uint64_t seed = 0;
  for (auto _ : state) {
    cv::Mat f = renderer.render(scene, cam, perch::render::Imaging{}, ++seed);
    benchmark::DoNotOptimize(f.data);
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
// Camera height in decimetres (pad small / pad filling the view), supersample.
BENCHMARK(BM_RenderPad)
    ->Args({120, 2})
    ->Args({5, 2})
    ->Args({120, 1})
    ->Args({50, 1})
    ->Args({5, 1})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
