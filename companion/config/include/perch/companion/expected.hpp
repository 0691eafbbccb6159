// SPDX-License-Identifier: BSD-3-Clause
// The companion's names for perch::util's errors as values
// (companion/util/include/perch/util/expected.hpp): one Expected<T> and one
// Error{file, line, key, problem} for every host-side component, where
// value() on an error prints it and aborts (never undefined behaviour).
#pragma once

#include "perch/util/expected.hpp"

namespace perch::companion {

using util::Done;
using util::Error;
using util::Expected;
using util::make_error;
using util::ok_status;
using util::Status;

}  // namespace perch::companion
