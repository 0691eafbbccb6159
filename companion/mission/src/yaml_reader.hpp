// SPDX-License-Identifier: BSD-3-Clause
// Internal: the project's one YAML reader (companion/util), under the names
// the mission loader has always used.
#pragma once

#include "perch/util/yaml_reader.hpp"

namespace perch::mission::detail {

using util::non_negative;
using util::positive;
using util::show;
using util::YamlReader;

}  // namespace perch::mission::detail
