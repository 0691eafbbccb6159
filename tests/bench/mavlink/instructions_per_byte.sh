#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Callgrind instructions per parsed byte of a clean mixed stream (target
# <= 30), with feed() and with one push() per byte.
# Usage: tests/bench/mavlink/instructions_per_byte.sh [BUILD_DIR]
set -eu
build="${1:-build}"
out="$(mktemp)"
trap 'rm -f "$out"' EXIT
for mode in "" --push; do
  log="$(valgrind --tool=callgrind --callgrind-out-file="$out" \
    --toggle-collect='*parse_stream*' "$build/bin/mavlink_callgrind_parse" $mode 2>&1)"
  bytes="$(echo "$log" | sed -n 's/^parsed \([0-9]*\) bytes.*/\1/p')"
  ir="$(callgrind_annotate "$out" 2>/dev/null | sed -n 's/^ *\([0-9,]*\) .*PROGRAM TOTALS.*/\1/p' | tr -d ,)"
  echo "$log" | grep '^parsed'
  echo "  instructions: $ir, instructions per byte: $(awk "BEGIN { printf \"%.2f\", $ir / $bytes }")"
done
