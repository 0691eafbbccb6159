#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Makes the folder of Debian 12 arm64 packages that the `arm64` preset builds
# against (cmake/aarch64-linux-gnu.cmake) and that qemu-aarch64 runs the
# tests in (-L). The cross compiler and qemu-user themselves come from
# cmake/setup-debian.sh; this only fills the folder.
#
#   sh cmake/arm64-sysroot.sh          # folder: $PERCH_ARM64_SYSROOT, else
#                                      # ${XDG_CACHE_HOME:-$HOME/.cache}/perch/sysroot-arm64
#
# The development packages of perch's dependencies on a Debian 12 amd64
# host are not co-installable with their arm64 twins (libopencv-dev,
# libserial-dev and libyaml-cpp-dev carry no Multi-Arch field), so nothing is
# installed: apt, with its own empty state under the folder's .apt/ (the
# host's dpkg database, its architectures and its lists are left alone) and
# the host's configured Debian sources, resolves and downloads
#   - the run-time libraries the programs and tests load, with all that they
#     depend on (RUNTIME),
#   - the development packages (headers, CMake and pkg-config files, the
#     static GoogleTest) without their dependencies (DEV),
# and dpkg-deb -x unpacks each into the folder (no maintainer scripts run).
# A few packages that nothing here loads are declared present to apt so that
# it does not fetch them (PRUNE: Mesa's drivers and LLVM behind libGLX,
# data files). The folder is reused as it is when its stamp matches these
# lists; change a list and the next run remakes it.
set -eu

ROOT="${PERCH_ARM64_SYSROOT:-${XDG_CACHE_HOME:-$HOME/.cache}/perch/sysroot-arm64}"

RUNTIME="
  libstdc++6
  libopencv-core406 libopencv-imgproc406 libopencv-calib3d406
  libopencv-imgcodecs406 libopencv-videoio406 libopencv-video406
  libapriltag3 libserial1 libyaml-cpp0.7
"
# OpenCV's CMake package checks that the library of every module it lists
# exists, so the run-time packages of the modules perch does not use come
# too, without their dependencies.
DEV="
  libopencv-dev libopencv-core-dev libopencv-imgproc-dev libopencv-calib3d-dev
  libopencv-features2d-dev libopencv-flann-dev libopencv-imgcodecs-dev
  libopencv-videoio-dev libopencv-video-dev
  libopencv-contrib406 libopencv-dnn406 libopencv-highgui406 libopencv-ml406
  libopencv-objdetect406 libopencv-photo406 libopencv-shape406
  libopencv-stitching406 libopencv-superres406 libopencv-videostab406
  libopencv-viz406
  libapriltag-dev libserial-dev libyaml-cpp-dev libeigen3-dev nlohmann-json3-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev libbenchmark1debian
"
PRUNE="
  libglx-mesa0 libgl1-mesa-dri proj-data iso-codes gdal-data
  fonts-dejavu-core shared-mime-info
"

stamp_text() {
  echo "perch arm64 sysroot 1"
  echo "runtime:" $RUNTIME
  echo "dev:" $DEV
  echo "prune:" $PRUNE
}

if [ -f "$ROOT/.perch-sysroot" ] && [ "$(stamp_text)" = "$(cat "$ROOT/.perch-sysroot")" ]; then
  echo "arm64 sysroot: reusing $ROOT"
  exit 0
fi

start=$(date +%s)
echo "arm64 sysroot: making $ROOT"
rm -rf "$ROOT"
STATE="$ROOT/.apt"
mkdir -p "$STATE/lists/partial" "$STATE/archives/partial" "$STATE/dev"
: >"$STATE/status"
set -- -q \
  -o Dir::State="$STATE" -o Dir::State::Lists="$STATE/lists" \
  -o Dir::State::status="$STATE/status" \
  -o Dir::Cache="$STATE" -o Dir::Cache::archives="$STATE/archives" \
  -o Dir::Cache::pkgcache= -o Dir::Cache::srcpkgcache= \
  -o APT::Architecture=arm64 -o APT::Architectures::=arm64 \
  -o APT::Install-Recommends=false -o APT::Sandbox::User="$(id -un)"

apt-get "$@" update

# Declared present: apt neither fetches these nor what only they need.
for p in $PRUNE; do
  apt-cache "$@" show --no-all-versions "$p" |
    awk -v p="$p" '/^Version:/ {v=$2} /^Architecture:/ {a=$2} /^Multi-Arch:/ {m=$2}
      END {printf "Package: %s\nStatus: install ok installed\nVersion: %s\nArchitecture: %s\n", p, v, a;
           if (m != "") printf "Multi-Arch: %s\n", m; printf "\n"}' >>"$STATE/status"
done

# shellcheck disable=SC2086
apt-get "$@" -y --download-only install $RUNTIME
# shellcheck disable=SC2086
(cd "$STATE/dev" && apt-get "$@" download $DEV)

count=0
for deb in "$STATE"/archives/*.deb "$STATE"/dev/*.deb; do
  dpkg-deb -x "$deb" "$ROOT"
  count=$((count + 1))
done
size_mb=$(du -cm "$STATE"/archives/*.deb "$STATE"/dev/*.deb | tail -n 1 | cut -f1)

# What update-alternatives would have made: the reference BLAS and LAPACK
# that OpenCV's core library links.
lib="$ROOT/usr/lib/aarch64-linux-gnu"
for alt in blas/libblas.so.3 lapack/liblapack.so.3; do
  [ -e "$lib/$alt" ] && ln -sf "$alt" "$lib/$(basename "$alt")"
done

rm -rf "$STATE"
stamp_text >"$ROOT/.perch-sysroot"
echo "arm64 sysroot: $count packages, ${size_mb} MB downloaded, $(du -sm "$ROOT" | cut -f1) MB unpacked," \
  "$(($(date +%s) - start)) s"
