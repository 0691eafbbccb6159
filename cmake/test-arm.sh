#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Cross builds for both Cortex-M presets, then their tests under qemu:
# fixture replay compared with the host, no-heap/no-exception symbol check,
# size report (build-arm-*/firmware_size_*.txt).
set -eu
JOBS="${PERCH_JOBS:-$(nproc)}"
for preset in arm-cortex-m4f arm-cortex-m7; do
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$JOBS"
  ctest --preset "$preset" -j "$JOBS"
done
