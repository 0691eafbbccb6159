#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# The install tree of a build, checked as an integrator and a vehicle would
# use it (ctest packaging_install; tests/unit/packaging/CMakeLists.txt):
#   1. cmake --install into a scratch folder (DESTDIR): every program, data file,
#      unit and the firmware package is where packaging/CMakeLists.txt says
#   2. a tiny project configured against it with find_package(perch_fw),
#      built and run
#   3. the installed programs answer --version with the project's version,
#      and --help with status 0; each has its manual page (man1)
#   4. the installed camera I/O module reads a frame for the installed
#      perch-companion (a pad printed by the installed perch-pad), and the
#      program looks for the module where the install put it
#   5. systemd-analyze verify of the installed units prints nothing
#      (ExecStart pointed at the installed program)
#
#   sh cmake/check-install.sh BUILD_DIR VERSION
set -eu
build=$(cd "$1" && pwd)
version=$2
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/perch-install-test-XXXXXX)
trap 'rm -rf "$work"' EXIT
# DESTDIR, so that nothing lands outside the scratch folder even for a
# build configured with prefix /usr (whose /etc and /lib are absolute).
configured=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$build/CMakeCache.txt")
case "$configured" in /*) ;; *) echo "FAIL: no absolute CMAKE_INSTALL_PREFIX"; exit 1 ;; esac
prefix=$work/root$configured
DESTDIR=$work/root cmake --install "$build" >"$work/install.log"
if [ "$configured" = "/usr" ]; then
  etc=$work/root/etc units=$work/root/lib/systemd/system
else
  etc=$prefix/etc units=$prefix/lib/systemd/system
fi
for f in bin/perch-companion bin/perch-mission bin/perch-mav bin/perch-pad bin/perch-modal \
         bin/perch-replay bin/perch-modal-plot.py \
         share/perch/companion/c270_640x480.yaml share/perch/companion/pad_default.yaml \
         share/perch/companion/mount_default.yaml \
         include/perch/fw/precland.hpp include/perch/fw/params_table.inc \
         share/doc/perch-companion/copyright share/doc/libperch-fw-dev/changelog.gz; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
for f in "$etc/perch/companion.yaml" "$units/perch-companion.service" \
         "$units/perch-companion-mission.service"; do
  [ -e "$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
lib=$(find "$prefix" -name libperch_firmware.a | head -n 1)
[ -n "$lib" ] || { echo "FAIL: libperch_firmware.a not installed"; exit 1; }
config=$(find "$prefix" -name perch_fwConfig.cmake | head -n 1)
[ -n "$config" ] || { echo "FAIL: perch_fwConfig.cmake not installed"; exit 1; }
echo "install: $(find "$work/root" -type f | wc -l) files under $work/root"

# 2. find_package(perch_fw) from the install tree only (no source paths).
cmake -S "$src/tests/unit/packaging/consumer" -B "$work/consumer" -G Ninja \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log"; echo "FAIL: find_package(perch_fw)"; exit 1; }
cmake --build "$work/consumer" >>"$work/consumer.log" 2>&1 ||
  { cat "$work/consumer.log"; echo "FAIL: consumer build"; exit 1; }
"$work/consumer/consumer"
if grep -q "$src/firmware" "$config"; then
  echo "FAIL: perch_fwConfig.cmake names the source tree"; exit 1
fi
# A version the package does not have is refused.
mkdir -p "$work/too-new"
cat >"$work/too-new/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(too_new LANGUAGES CXX)
find_package(perch_fw 99.0 QUIET)
if(perch_fw_FOUND)
  message(FATAL_ERROR "perch_fw 99.0 found")
endif()
CMAKE
cmake -S "$work/too-new" -B "$work/too-new/b" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null

# 3. --version.
for p in perch-companion perch-mission perch-mav perch-pad perch-modal perch-replay; do
  got=$("$prefix/bin/$p" --version)
  [ "$got" = "$p $version" ] || { echo "FAIL: $p --version: '$got'"; exit 1; }
done
echo "--version: 6 programs say $version"
# ... and --help (status 0, on stdout or stderr), which is also their
# installed manual page: the page must hold the help's first line.
for p in perch-companion perch-mission perch-mav perch-pad perch-modal perch-replay; do
  help=$("$prefix/bin/$p" --help 2>&1) || { echo "FAIL: $p --help exited $?"; exit 1; }
  page="$prefix/share/man/man1/$p.1.gz"
  [ -f "$page" ] || { echo "FAIL: no manual page $page"; exit 1; }
  first=$(printf '%s\n' "$help" | head -n 1)
  gzip -dc "$page" | grep -qF -- "$first" ||
    { echo "FAIL: $page lacks '$first'"; exit 1; }
done
echo "--help: 6 programs answer, each with its manual page"

# 4. The camera I/O module from the install tree: the installed perch-pad's
# PNG (perch's own writer), placed in a 640x480 gray frame (PGM), read by the
# installed perch-companion's folder source, which lives in the module. Under
# DESTDIR the module is not where the program will look on the vehicle, so
# PERCH_CAMERA_IO names it; the program must name that place itself.
module=$(find "$prefix" -name perch_camera_io.so | head -n 1)
[ -n "$module" ] || { echo "FAIL: perch_camera_io.so not installed"; exit 1; }
expected_dir=${module#"$work/root"}
expected_dir=${expected_dir%/perch_camera_io.so}
grep -aq "$expected_dir" "$prefix/bin/perch-companion" ||
  { echo "FAIL: perch-companion does not look for the module in $expected_dir"; exit 1; }
mkdir -p "$work/frames"
"$prefix/bin/perch-pad" render --pad "$prefix/share/perch/companion/pad_default.yaml" --dpi 50 \
  -o "$work/pad.png" >/dev/null
python3 - "$work/pad.png" "$work/frames/pad.pgm" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, w, h = 8, b"", 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        w, h, depth, colour = struct.unpack(">IIBB", body[:10])
        assert (depth, colour) == (8, 0), "not 8-bit gray"
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
rows = [raw[r * (w + 1) + 1:(r + 1) * (w + 1)] for r in range(h)]  # filter 0 rows
W, H, k = 640, 480, 0.45
frame = bytearray([255]) * (W * H)
for y in range(min(H, int(h * k))):
    src = rows[int(y / k)]
    for x in range(min(W, int(w * k))):
        frame[y * W + x + 100] = src[int(x / k)]
open(sys.argv[2], "wb").write(b"P5 640 480 255\n" + bytes(frame))
PY
out=$(PERCH_CAMERA_IO="$module" "$prefix/bin/perch-companion" detect --images "$work/frames" \
      --calib "$prefix/share/perch/companion/c270_640x480.yaml" \
      --pad "$prefix/share/perch/companion/pad_default.yaml" 2>&1) ||
  { echo "$out"; echo "FAIL: installed perch-companion detect"; exit 1; }
echo "$out" | grep -q "\"tags\":\[0,1,2,3\]" ||
  { echo "$out"; echo "FAIL: the installed detect did not find the 4 tags of the printed pad"; exit 1; }
echo "camera module: $expected_dir/perch_camera_io.so, 4 tags found in the printed pad"

# 5. The units.
if command -v systemd-analyze >/dev/null 2>&1; then
  mkdir -p "$work/units"
  for u in perch-companion perch-companion-mission; do
    sed "s|/usr/bin/perch-companion|$prefix/bin/perch-companion|" \
      "$units/$u.service" >"$work/units/$u.service"
  done
  out=$(systemd-analyze verify "$work/units/perch-companion.service" \
        "$work/units/perch-companion-mission.service" 2>&1) || true
  if [ -n "$out" ]; then echo "$out"; echo "FAIL: systemd-analyze verify"; exit 1; fi
  echo "systemd-analyze verify: both units clean"
else
  echo "systemd-analyze not installed: units not verified"
fi
echo "install test: ok"
