// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer targets for the input formats that are not YAML loaders of the
// companion (one binary per format, chosen by PERCH_FUZZ_FORMAT at compile
// time):
//   1 world      hil/mission world file (parse_world, YAML)
//   2 scenario   hil/scenarios scenario file (load_scenario_string, YAML)
//   3 modal      perch-modal's inputs: the first byte picks the beam record
//                CSV, the positions JSON, a mission log (JSON lines) or the
//                mode-prior CSV
//   4 replay     perch-replay's JSON lines, each fed to the firmware filter
//   5 frames     the HIL frame channel header (decode_frame_header)
// Each must return an error or a value for any bytes: no crash, no sanitizer
// report, no uncaught exception, no unbounded allocation. Properties checked
// beyond "does not crash": an error names its source; a value is finite.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

#if PERCH_FUZZ_FORMAT == 1
#include "perch/hil/mission_world_config.hpp"
#elif PERCH_FUZZ_FORMAT == 2
#include "perch/hil/scenario.hpp"
#elif PERCH_FUZZ_FORMAT == 3
#include "perch/modal/mission_log.hpp"
#include "perch/modal/planner.hpp"
#include "perch/modal/positions.hpp"
#include "perch/modal/record.hpp"
#elif PERCH_FUZZ_FORMAT == 4
#include "perch/fw/precland.hpp"
#include "replay_core.hpp"
#include "replay_json.hpp"
#elif PERCH_FUZZ_FORMAT == 5
#include "perch/companion/frame_channel.hpp"
#endif

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "formats_fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

[[maybe_unused]] void check_error(const std::string& message, const std::string& source) {
  if (message.find(source) == std::string::npos) fail("error does not name its source", message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
#if PERCH_FUZZ_FORMAT == 1
  // Pad files resolve against a folder that does not exist.
  const auto w = perch::hil::parse_world(text, "fuzz.yaml", "/nonexistent-perch-fuzz");
  if (!w) check_error(w.error(), "fuzz.yaml");
#elif PERCH_FUZZ_FORMAT == 2
  const perch::hil::ScenarioLoad s = perch::hil::load_scenario_string(text, "fuzz.yaml");
  if (!s.ok()) {
    if (s.errors.empty()) fail("no scenario and no error", "");
  }
#elif PERCH_FUZZ_FORMAT == 3
  if (size < 1) return 0;
  std::istringstream in(text.substr(1));
  switch (data[0] % 4) {
    case 0: {
      const auto r = perch::modal::parse_record(in, "fuzz.csv");
      if (!r.ok()) {
        check_error(r.error(), "fuzz.csv");
      } else if (!r.value().acc_mps2.allFinite() || !(r.value().sample_rate_hz > 0)) {
        fail("record not finite", r.value().source);
      }
      break;
    }
    case 1: {
      const auto r = perch::modal::parse_positions(in, "fuzz.json");
      if (!r.ok()) {
        check_error(r.error(), "fuzz.json");
      } else {
        for (const auto& [loc, pos] : r.value())
          if (!std::isfinite(pos)) fail("position not finite", std::to_string(loc));
      }
      break;
    }
    case 2: {
      const auto r = perch::modal::parse_mission_log(in, "fuzz.jsonl");
      if (!r.ok()) check_error(r.error(), "fuzz.jsonl");
      break;
    }
    default: {
      const auto r = perch::modal::parse_prior(in, "fuzz.csv");
      if (!r.ok()) {
        check_error(r.error(), "fuzz.csv");
      } else if (!r.value().prior.allFinite()) {
        fail("prior not finite", "");
      }
      break;
    }
  }
#elif PERCH_FUZZ_FORMAT == 4
  // Line by line, as perch-replay reads stdin, into a fresh filter.
  static perch::fw::PrecLand<> pl;
  pl.reset();
  perch::fw::replay::Replayer replayer(pl);
  perch::fw::replay::Line line;
  std::istringstream in(text);
  std::string one;
  char buf[512];
  while (std::getline(in, one)) {
    perch::fw::replay::Record r;
    std::string error;
    if (!perch::fw::replay::parse_record(one, &r, &error)) {
      if (error.empty()) fail("refused without a reason", one);
      break;
    }
    bool completed = false;
    if (replayer.feed(r, &completed, &line) != perch::fw::replay::FeedError::kOk) break;
    if (completed) (void)perch::fw::replay::format_line(line, true, buf, sizeof buf);
  }
  if (replayer.finish(&line)) (void)perch::fw::replay::format_line(line, true, buf, sizeof buf);
#elif PERCH_FUZZ_FORMAT == 5
  if (size < perch::companion::kFrameHeaderBytes) return 0;
  const auto h = perch::companion::decode_frame_header(data);
  if (h) {
    if (h->width == 0 || h->height == 0 || h->width > perch::companion::kFrameMaxSide ||
        h->height > perch::companion::kFrameMaxSide || h->stride < h->width) {
      fail("header out of range", std::to_string(h->width) + "x" + std::to_string(h->height));
    }
    // The header encodes back to the same bytes.
    const auto again = perch::companion::encode_frame_header(*h);
    if (std::memcmp(again.data(), data, 20) != 0 ||
        std::memcmp(again.data() + 24, data + 24, 16) != 0)
      fail("header does not round-trip", "");
  } else if (h.error().empty()) {
    fail("refused without a reason", "");
  }
#else
#error "PERCH_FUZZ_FORMAT must name a format"
#endif
  return 0;
}
