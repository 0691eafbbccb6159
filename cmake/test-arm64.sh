#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# arm64 Linux (the companion computers): cross build with Debian's
# aarch64-linux-gnu gcc against Debian 12's arm64 libraries (the folder that
# cmake/arm64-sysroot.sh makes; `./perch-dev test` makes it in its install
# step), then the unit tests of mavlink_defs, firmware, common/geometry,
# companion (config, vision, camera, link, the programs) and the mission
# under qemu-user. Only on an amd64 host: on an arm64 one the host tests
# are these.
set -eu
JOBS="${PERCH_JOBS:-$(nproc)}"
arch="$(dpkg --print-architecture)"
if [ "$arch" != amd64 ]; then
  echo "test-arm64: skipped on a $arch host (the cross build is set up for amd64 hosts)"
  exit 0
fi
cmake --preset arm64 >/dev/null
cmake --build --preset arm64 -j "$JOBS"
ctest --preset arm64 -j "$JOBS"
