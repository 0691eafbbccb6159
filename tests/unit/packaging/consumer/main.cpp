// SPDX-License-Identifier: BSD-3-Clause
// Hosts the installed library as a flight controller would: sets a
// parameter by name, refuses an unknown one, runs ticks without a target.
#include <cstdio>

#include "perch/fw/precland.hpp"

int main() {
  static perch::fw::PrecLand<> pl;
  if (pl.set_param("PLND_CAM_POS_X", 0.08f) != perch::fw::ParamError::kOk) return 1;
  if (pl.set_param("PLND_NO_SUCH", 1.0f) != perch::fw::ParamError::kUnknownName) return 1;
  perch::fw::NavSample nav;
  for (int i = 0; i < 400; ++i) {
    nav.time_us = static_cast<uint64_t>(i) * 2500u;
    const perch::fw::PrecLandOutput& out = pl.step(nav);
    if (out.n_fused != 0) return 1;
  }
  std::printf("perch_fw consumer: 400 ticks, no target\n");
  return 0;
}
