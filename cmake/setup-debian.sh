#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Installs every Debian 12 package perch needs to build, test and run.
# Idempotent: when everything is already installed it only checks and exits,
# and it runs `apt-get update` only when something is missing.
set -eu

PACKAGES="
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libopencv-dev libapriltag-dev libserial-dev
  nlohmann-json3-dev libyaml-cpp-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
  qemu-system-arm
  clang libclang-rt-14-dev valgrind
  python3 python3-matplotlib python3-numpy jq
"
# The arm64 cross build (cmake/test-arm64.sh) on an amd64 host: Debian's cross
# compiler and qemu-user. Its arm64 libraries are not installed but unpacked
# into a folder by cmake/arm64-sysroot.sh (`./perch-dev test` runs it).
if [ "$(dpkg --print-architecture)" = amd64 ]; then
  PACKAGES="$PACKAGES crossbuild-essential-arm64 qemu-user"
fi

missing=""
for p in $PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  echo "setup: all $(echo $PACKAGES | wc -w) packages present"
  exit 0
fi

echo "setup: installing:$missing"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
