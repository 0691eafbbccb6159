// SPDX-License-Identifier: BSD-3-Clause
// perch-replay: replays JSON lines (navigation ticks and LANDING_TARGET
// observations) through the firmware library and prints one JSON line per
// tick. See firmware/README.md for the formats.
//
//   perch-replay [--estimator full|fixed-lag|on-arrival] [--param NAME=VALUE]...
//                [--setpoints] < input.jsonl > output.jsonl
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "perch/fw/precland.hpp"
#include "replay_core.hpp"
#include "replay_json.hpp"

namespace {

using perch::fw::ParamError;
using perch::fw::PrecLand;

int usage(const char* msg) {
  if (msg != nullptr) std::fprintf(stderr, "perch-replay: %s\n", msg);
  std::fprintf(stderr,
               "usage: perch-replay [--estimator full|fixed-lag|on-arrival] "
               "[--param NAME=VALUE]... [--setpoints] < input.jsonl\n");
  return 2;
}

bool parse_float(const std::string& s, float* out) {
  char* end = nullptr;
  const float v = std::strtof(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) return false;
  *out = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  static PrecLand<> pl;
  bool with_setpoints = false;
  const char* estimator = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(nullptr), 0;
    if (a == "--setpoints") {
      with_setpoints = true;
    } else if (a == "--estimator" && i + 1 < argc) {
      estimator = argv[++i];
    } else if (a == "--param" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const size_t eq = kv.find('=');
      float value = 0.0f;
      if (eq == std::string::npos || !parse_float(kv.substr(eq + 1), &value)) {
        return usage(("--param " + kv + ": expected NAME=VALUE with a number").c_str());
      }
      const std::string name = kv.substr(0, eq);
      if (const char* now = perch::fw::renamed_param(name.c_str())) {
        return usage(("--param " + kv + ": renamed to " + now).c_str());
      }
      const ParamError e = pl.set_param(name.c_str(), value);
      if (e != ParamError::kOk) {
        return usage(("--param " + kv + ": " + perch::fw::to_string(e)).c_str());
      }
    } else {
      return usage(("unknown argument '" + a + "'").c_str());
    }
  }
  if (estimator != nullptr) {
    const std::string e = estimator;
    const float mode = e == "full"         ? 0.0f
                       : e == "fixed-lag"  ? 1.0f
                       : e == "on-arrival" ? 2.0f
                                           : -1.0f;
    if (mode < 0.0f) {
      return usage(("--estimator " + e + ": expected full, fixed-lag or on-arrival").c_str());
    }
    pl.set_param(perch::fw::ParamId::kEstMode, mode);
  }

  perch::fw::replay::Replayer replayer(pl);
  perch::fw::replay::Line line;
  char buf[512];
  std::string text;
  size_t line_no = 0;
  auto emit = [&](const perch::fw::replay::Line& l) {
    const size_t n = perch::fw::replay::format_line(l, with_setpoints, buf, sizeof buf);
    std::fwrite(buf, 1, n, stdout);
  };
  while (std::getline(std::cin, text)) {
    ++line_no;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    perch::fw::replay::Record r;
    std::string error;
    if (!perch::fw::replay::parse_record(text, &r, &error)) {
      std::fprintf(stderr, "perch-replay: stdin:%zu: %s\n", line_no, error.c_str());
      return 1;
    }
    bool completed = false;
    const perch::fw::replay::FeedError fe = replayer.feed(r, &completed, &line);
    if (fe != perch::fw::replay::FeedError::kOk) {
      std::fprintf(stderr, "perch-replay: stdin:%zu: %s\n", line_no,
                   perch::fw::replay::to_string(fe));
      return 1;
    }
    if (completed) emit(line);
  }
  if (replayer.finish(&line)) emit(line);
  return 0;
}
