// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/descent.hpp"

#include <cmath>

#include "perch/fw/vec.hpp"

namespace perch::fw {

DescentConfig descent_config(const ParamSet& p) {
  DescentConfig c;
  c.cone_tan = std::tan(p.get(ParamId::kConeDeg) * (kPi / 180.0f));
  c.cone_min_m = p.get(ParamId::kConeMinM);
  c.desc_mps = p.get(ParamId::kDescSpd);
  c.slow_alt_m = p.get(ParamId::kSlowAlt);
  c.final_mps = p.get(ParamId::kFinalSpd);
  return c;
}

}  // namespace perch::fw
