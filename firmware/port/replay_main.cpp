// SPDX-License-Identifier: BSD-3-Clause
// The Cortex-M test image: replays the committed fixture through the library
// (the same replay driver as perch-replay) and prints one JSON line per tick
// over semihosting, for comparison with the host's output.
#include "perch/fw/precland.hpp"
#include "replay_core.hpp"
#include "semihost.h"

namespace {

using perch::fw::replay::FlatRecord;

const FlatRecord kFixture[] = {
#include "replay_fixture.inc"
};

perch::fw::PrecLand<> g_precland;

static_assert(sizeof(perch::fw::PrecLand<>) <= 8192, "RAM target: 8 KiB with the default buffer");

}  // namespace

int main() {
  perch::fw::replay::Replayer replayer(g_precland);
  perch::fw::replay::Line line;
  char buf[320];
  bool completed = false;
  for (const FlatRecord& f : kFixture) {
    if (replayer.feed(perch::fw::replay::from_flat(f), &completed, &line) !=
        perch::fw::replay::FeedError::kOk) {
      semihost_write0("replay: bad fixture\n");
      return 1;
    }
    if (completed && perch::fw::replay::format_line(line, false, buf, sizeof buf) > 0) {
      semihost_write0(buf);
    }
  }
  if (replayer.finish(&line) && perch::fw::replay::format_line(line, false, buf, sizeof buf) > 0) {
    semihost_write0(buf);
  }
  return 0;
}
