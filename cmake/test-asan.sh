#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Every unit test again under AddressSanitizer + UBSan.
set -eu
JOBS="${PERCH_JOBS:-$(nproc)}"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$JOBS"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --preset asan -L unit -j "$JOBS"
