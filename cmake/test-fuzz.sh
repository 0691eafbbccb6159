#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Fuzzes, with libFuzzer under ASan + UBSan, for a bounded time each:
#   - the MAVLink parser, signed and unsigned frames (PERCH_FUZZ_SECONDS,
#     default 60) and perch-mav's JSON codec (PERCH_FUZZ_JSON_SECONDS,
#     default 30; tests/fuzz/mavlink);
#   - each input-file loader and the image folder reader (tests/fuzz/loaders:
#     calibration, pad, mount, mission/fleet, mission log, image folder) and
#     the other input formats (tests/fuzz/formats: HIL world and scenario,
#     perch-modal's CSV/JSON inputs, perch-replay's JSON lines, the frame
#     channel header), for PERCH_FUZZ_LOADER_SECONDS each (default 10), with
#     allocations capped at 2 GB;
# and fails on any crash, sanitizer report, allocation over the cap or
# property violation. A failing input is kept in build-fuzz/fuzz-artifacts/.
# The mutation seed is fixed (PERCH_FUZZ_SEED, default 1) so that a run is
# repeatable: the same build explores the same inputs. Longer or other-seed
# runs, to look for new findings, set PERCH_FUZZ_SEED and the time variables;
# each finding becomes a regression input in the target's corpus.
set -eu
cd "$(dirname "$0")/.."
JOBS="${PERCH_JOBS:-$(nproc)}"
SECONDS_TO_RUN="${PERCH_FUZZ_SECONDS:-60}"
JSON_SECONDS="${PERCH_FUZZ_JSON_SECONDS:-30}"
LOADER_SECONDS="${PERCH_FUZZ_LOADER_SECONDS:-10}"
SEED="${PERCH_FUZZ_SEED:-1}"
LOADERS="calibration pad mount mission mission_log image_folder"
FORMATS="world scenario modal replay frames"
targets="mavlink_parser_fuzz mavlink_json_fuzz"
for l in $LOADERS $FORMATS; do targets="$targets ${l}_fuzz"; done
cmake --preset fuzz >/dev/null
# shellcheck disable=SC2086
cmake --build --preset fuzz -j "$JOBS" --target $targets
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p build-fuzz/fuzz-artifacts

# fuzz TARGET SECONDS CORPUS_DIR [libFuzzer options...]
fuzz() {
  target="$1" seconds="$2" corpus="$3"
  shift 3
  mkdir -p "$work/$target"
  cp "$corpus"/* "$work/$target/"
  status=0
  ASAN_OPTIONS=abort_on_error=1:detect_leaks=1:allocator_may_return_null=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "build-fuzz/bin/$target" -max_total_time="$seconds" -seed="$SEED" -print_final_stats=1 \
    -artifact_prefix="build-fuzz/fuzz-artifacts/$target-" "$@" "$work/$target" \
    >"$work/$target.log" 2>&1 || status=$?
  if [ "$status" -ne 0 ]; then
    tail -n 60 "$work/$target.log"
    echo "test-fuzz: $target FAILED (exit $status); input in build-fuzz/fuzz-artifacts/"
    exit 1
  fi
  runs=$(grep -E "stat::number_of_executed_units" "$work/$target.log" | awk '{print $2}')
  echo "test-fuzz: $target survived ${seconds} s of fuzzing (${runs:-?} inputs)"
}

fuzz mavlink_parser_fuzz "$SECONDS_TO_RUN" tests/fuzz/mavlink/corpus -max_len=4096 \
  -dict=tests/fuzz/mavlink/mavlink.dict
fuzz mavlink_json_fuzz "$JSON_SECONDS" tests/fuzz/mavlink/json_corpus -max_len=2048 \
  -dict=tests/fuzz/mavlink/json.dict
for l in $LOADERS; do
  corpus_dir="tests/fuzz/loaders/corpus/$l"
  [ "$l" = image_folder ] && corpus_dir="tests/fuzz/loaders/corpus/image"
  fuzz "${l}_fuzz" "$LOADER_SECONDS" "$corpus_dir" -max_len=65536 -rss_limit_mb=2048 \
    -malloc_limit_mb=2048
done
for f in $FORMATS; do
  fuzz "${f}_fuzz" "$LOADER_SECONDS" "tests/fuzz/formats/corpus/$f" -max_len=65536 -rss_limit_mb=2048 \
    -malloc_limit_mb=2048
done
