// SPDX-License-Identifier: BSD-3-Clause
// Instructions per frame of the vision path, by difference: renders the
// 60-frame descent of bench_companion_vision (descent.hpp), then runs
// detect + pose + LANDING_TARGET encode, as perch-companion run does, on the
// first N frames only. Run it with N = 0 and N = 60 under an instruction
// counter (qemu-user with tests/bench/companion/qemu_insn_count.c on arm64,
// callgrind on the host); the difference over 60 is the mean per frame.
//
//   vision_insns N [tracked|decimate2|full] [WIDTHxHEIGHT]
//
// tests/bench/companion/insns_per_frame.sh does both runs on both CPUs.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "descent.hpp"
#include "perch/companion/link_core.hpp"
#include "perch/companion/pad_measurement.hpp"

int main(int argc, char** argv) {
  using namespace perch;
  constexpr int kFrames = 60;
  const int n = argc > 1 ? std::atoi(argv[1]) : kFrames;
  const std::string mode = argc > 2 ? argv[2] : "tracked";
  int width = 640, height = 480;
  if (argc > 3 && std::sscanf(argv[3], "%dx%d", &width, &height) != 2) {
    std::fprintf(stderr, "vision_insns: size '%s' is not WIDTHxHEIGHT\n", argv[3]);
    return 2;
  }
  if (n < 0 || n > kFrames || (mode != "tracked" && mode != "decimate2" && mode != "full")) {
    std::fprintf(stderr, "usage: vision_insns N(0..%d) [tracked|decimate2|full] [WxH]\n", kFrames);
    return 2;
  }
  const bench::Descent d = bench::make_descent(width, height, kFrames);
  companion::PipelineConfig cfg;
  cfg.tracker.enabled = mode == "tracked";
  cfg.tracker.search_decimate = mode == "full" ? 1.0 : 2.0;
  auto p = companion::Pipeline::create(d.calib, d.pad, d.mount, cfg);
  companion::Endpoint endpoint;
  companion::LinkCore link;
  int poses = 0;
  std::size_t bytes = 0;
  for (int i = 0; i < n; ++i) {
    const auto r =
        p->process(d.frames[static_cast<std::size_t>(i)], static_cast<int64_t>(i) * 33333,
                   d.attitudes[static_cast<std::size_t>(i)]);
    link.landing_target(companion::pad_measurement(r, d.pad), 0, endpoint);
    bytes += endpoint.take_output().size();
    poses += r.ok();
  }
  std::printf("frames %d poses %d bytes %zu (%s, %dx%d)\n", n, poses, bytes, mode.c_str(), width,
              height);
  return 0;
}
