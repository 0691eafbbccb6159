// SPDX-License-Identifier: BSD-3-Clause
// Errors as values for the modal-analysis library: perch::util's (one
// Expected<T> and one Error for every host-side component; value() on an
// error prints it and aborts). A Result<T> holds a value or an Error whose
// message says what was wrong and where ("file:line: reason").
#pragma once

#include "perch/util/expected.hpp"

namespace perch::modal {

using util::Error;
using util::make_error;
template <class T>
using Result = util::Expected<T>;

}  // namespace perch::modal
