// SPDX-License-Identifier: BSD-3-Clause
// False tags over clutter frames (issue 14): no pad in view, only textured
// ground, tags of other families, foreign tag36h11 ids and painted shapes
// (clutter.hpp), through the clean, webcam and harsh imaging chains in
// turn, the attitude given. Every pad tag the pipeline lets through to the
// pose is a false tag.
//
//   build/bin/bench_vision_clutter [frames=3000] [seed=2]
#include <cstdio>
#include <cstdlib>

#include "clutter.hpp"
#include "perch/companion/pipeline.hpp"

using namespace perch;

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 3000;
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 2;
  testing::DefaultPad& s = testing::default_pad();
  const testing::Degradation profiles[3] = {testing::clean_profile(), testing::webcam_profile(),
                                            testing::harsh_profile()};
  std::vector<companion::Pipeline> pipelines;
  for (const auto& d : profiles) {
    companion::PipelineConfig cfg;
    cfg.detector.response_gamma = d.gamma;
    auto p = companion::Pipeline::create(s.calib, s.pad, s.mount, cfg);
    if (!p) {
      std::fprintf(stderr, "bench_vision_clutter: %s\n", p.error().c_str());
      return 2;
    }
    pipelines.push_back(std::move(p.value()));
  }
  std::mt19937_64 rng(seed);
  long false_frames = 0, false_tags = 0, sent = 0;
  for (int i = 0; i < frames; ++i) {
    const int k = i % 3;
    const auto f = testing::make_clutter_frame(s, profiles[k], rng);
    const auto r = pipelines[k].process(f.image, i, Eigen::Quaterniond(f.world_from_body.linear()));
    false_frames += !r.detections.empty();
    false_tags += static_cast<long>(r.detections.size());
    sent += r.ok();
    if (!r.detections.empty() && std::getenv("PERCH_ACCURACY_VERBOSE")) {
      std::printf("frame %d (%s): false tag id %d hamming %d\n", i, profiles[k].name.c_str(),
                  r.detections[0].id, r.detections[0].hamming);
    }
  }
  long corrected_rejected = 0, foreign = 0;
  for (const auto& p : pipelines) {
    corrected_rejected += p.counters().corrected_rejected;
    foreign += p.detector().rejected_foreign_ids();
  }
  std::printf(
      "# %d clutter frames (seed %llu, clean/webcam/harsh in turn): %ld false pad tags in "
      "%ld frames, %ld poses sent; bit-corrected pad-id candidates dropped by the gate "
      "%ld; foreign ids decoded and dropped %ld\n",
      frames, static_cast<unsigned long long>(seed), false_tags, false_frames, sent,
      corrected_rejected, foreign);
  return false_tags == 0 ? 0 : 1;
}
