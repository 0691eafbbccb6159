// SPDX-License-Identifier: BSD-3-Clause
// perch-fw-params-md: writes the parameter reference of firmware/README.md
// from the parameter table (the README section between the PARAMS markers
// must equal this output; a unit test checks it).
#include <cstdio>
#include <string>

#include "perch/fw/params.hpp"

namespace {

std::string fmt(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", static_cast<double>(v));
  return b;
}

}  // namespace

int main() {
  using perch::fw::ParamType;
  for (size_t i = 0; i < perch::fw::kParamCount; ++i) {
    const perch::fw::ParamInfo& p = *perch::fw::param_info_at(i);
    std::printf("### %s\n\n%s\n\n", p.name, p.description);
    std::printf("| Index | Unit | Type | Default | Range |\n|---|---|---|---|---|\n");
    const char* type = p.type == ParamType::kFloat ? "float"
                       : p.type == ParamType::kInt ? "integer"
                                                   : "boolean";
    std::printf("| %zu | %s | %s | %s | %s .. %s |\n\n", i, p.unit[0] ? p.unit : "-", type,
                fmt(p.default_value).c_str(), fmt(p.min_value).c_str(), fmt(p.max_value).c_str());
  }
  return 0;
}
