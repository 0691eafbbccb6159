// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer targets for the loaders of every input file (one binary per
// loader, chosen by PERCH_FUZZ_LOADER at compile time). Each must return an
// error or a value for any bytes: no crash, no sanitizer report, no
// exception, no unbounded allocation (libFuzzer's -rss_limit_mb).
// Properties checked beyond "does not crash":
//   - an error message names the source (file:...);
//   - a loaded value is within the loader's physical ranges.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#if PERCH_FUZZ_LOADER == 1 || PERCH_FUZZ_LOADER == 2 || PERCH_FUZZ_LOADER == 3
#include "perch/companion/calibration.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#elif PERCH_FUZZ_LOADER == 4
#include "perch/mission/mission_yaml.hpp"
#include "perch/util/yaml_reader.hpp"
#elif PERCH_FUZZ_LOADER == 5
#include "perch/mission/durable_log.hpp"
#endif

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "loader_fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

void check_error(const std::string& message, const std::string& source) {
  if (message.rfind(source, 0) != 0) fail("error does not name its source", message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
#if PERCH_FUZZ_LOADER == 1
  const auto c = perch::companion::parse_calibration(text, "fuzz.yaml");
  if (!c.ok()) {
    check_error(c.error(), "fuzz.yaml");
  } else if (!(c->fx_px > 0 && c->fx_px <= 1e6 && c->fy_px > 0 && c->fy_px <= 1e6 &&
               std::isfinite(c->cx_px) && std::isfinite(c->cy_px) && c->width_px >= 1 &&
               c->height_px >= 1)) {
    fail("calibration out of range", std::to_string(c->fx_px));
  }
#elif PERCH_FUZZ_LOADER == 2
  const auto p = perch::companion::parse_pad(text, "fuzz.yaml");
  if (!p.ok()) {
    check_error(p.error(), "fuzz.yaml");
  } else {
    for (const auto& t : p->tags)
      if (!(t.side_m > 0 && t.side_m <= 10 && t.centre_pad_m.allFinite()))
        fail("pad tag out of range", std::to_string(t.side_m));
  }
#elif PERCH_FUZZ_LOADER == 3
  const auto m = perch::companion::parse_mount(text, "fuzz.yaml");
  if (!m.ok()) {
    check_error(m.error(), "fuzz.yaml");
  } else if (!m->lever_arm_body_m.allFinite() || !(m->landed_height_m > 0)) {
    fail("mount out of range", "");
  }
#elif PERCH_FUZZ_LOADER == 4
  // Pad files resolve against a folder that does not exist: every pad is
  // an error, which is enough to reach every other key.
  const auto r = perch::mission::parse_fleet(text, "fuzz.yaml", "/nonexistent-perch-fuzz");
  if (const auto* errs = std::get_if<std::vector<perch::mission::ConfigError> >(&r)) {
    if (errs->empty()) fail("no value and no error", "");
    if (errs->size() > perch::util::kMaxErrors + 1) fail("errors not capped", "");
    for (const auto& e : *errs)
      if (e.file != "fuzz.yaml") fail("error without its file", e.message());
  } else {
    for (const auto& v : std::get<std::vector<perch::mission::VehicleMission> >(r))
      for (const auto& l : v.config.locations)
        for (float x : l.approx_pos_ned_m)
          if (!std::isfinite(x)) fail("non-finite location", l.name);
  }
#elif PERCH_FUZZ_LOADER == 5
  // The mission log read back for a resume (JSON lines, torn last line).
  perch::mission::MissionConfig c;
  for (const char* n : {"L1", "L2", "R1"}) {
    perch::mission::Location l;
    l.name = n;
    c.locations.push_back(l);
  }
  const auto r = perch::mission::plan_resume(text, c);
  if (const auto* p = std::get_if<perch::mission::ResumePlan>(&r)) {
    if (p->first_location < 0 || p->first_location > 3 || p->complete_bytes > size)
      fail("resume plan out of range", std::to_string(p->first_location));
    (void)perch::mission::describe(*p, c);
  }
#else
#error "PERCH_FUZZ_LOADER must name a loader"
#endif
  return 0;
}
