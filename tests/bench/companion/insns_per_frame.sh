#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Instructions per frame of the vision path (detect + pose + LANDING_TARGET
# encode, region tracking, 640x480, the 60-frame rendered descent), by
# difference of vision_insns 60 and vision_insns 0:
#   arm64: qemu-aarch64 with the counting plugin qemu_insn_count.c (guest
#          instructions, all threads);
#   host:  valgrind --tool=callgrind (Ir), if build/bin/vision_insns exists.
# Needs build-arm64/bin/vision_insns: `cmake --preset arm64 -DPERCH_BUILD_BENCH=ON`
# then `cmake --build build-arm64 --target vision_insns`. Run from the source dir.
#
#   sh tests/bench/companion/insns_per_frame.sh [tracked|decimate2|full]
set -eu
MODE="${1:-tracked}"
ROOT="${PERCH_ARM64_SYSROOT:-${XDG_CACHE_HOME:-$HOME/.cache}/perch/sysroot-arm64}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

cc -shared -fPIC -O2 -o "$TMP/libqemu_insn_count.so" tests/bench/companion/qemu_insn_count.c
count_arm64() {
  qemu-aarch64 -L "$ROOT" -plugin "$TMP/libqemu_insn_count.so" -d plugin -D "$TMP/q.log" \
    build-arm64/bin/vision_insns "$1" "$MODE" >/dev/null
  sed -n 's/^insns //p' "$TMP/q.log"
}
a0=$(count_arm64 0)
a60=$(count_arm64 60)
echo "arm64 ($MODE): $(( (a60 - a0) / 60 )) instructions per frame ($a60 - $a0 over 60 frames)"

if [ -x build/bin/vision_insns ] && command -v valgrind >/dev/null; then
  count_host() {
    valgrind --tool=callgrind --callgrind-out-file="$TMP/cg.out" build/bin/vision_insns "$1" "$MODE" \
      >/dev/null 2>"$TMP/cg.err"
    sed -n 's/^summary: //p' "$TMP/cg.out"
  }
  h0=$(count_host 0)
  h60=$(count_host 60)
  echo "x86-64 ($MODE): $(( (h60 - h0) / 60 )) instructions per frame ($h60 - $h0 over 60 frames)"
fi
