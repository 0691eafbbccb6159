#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Adds an SPDX licence line to every source file of the tree that has none
# (run once on 2026-12-20; run it again for new files; idempotent):
#
#   sh cmake/add-spdx.sh            add the lines
#   sh cmake/add-spdx.sh --check    list the files without one, exit 1 if any
#                                   (ctest packaging_spdx_lines); 77 outside git
#
# C and C++ (.c .h .cpp .hpp .inc .cc): "// SPDX-License-Identifier: BSD-3-Clause"
# as the first line. CMake, shell and Python: "# SPDX-..." as the first
# line, after a "#!" line when there is one. Only files git tracks, so build
# trees and generated code are never touched. Data is left as it is (LICENSE
# and NOTICE cover it): XML, Markdown, YAML and JSON (configuration, pads,
# calibrations, scenarios, test inputs whose line numbers the tests' error
# messages name), and firmware/port/replay_fixture.inc, which is
# perch-fw-fixture-to-c's output, compared byte for byte by a test.
set -eu
cd "$(dirname "$0")/.."
tag="SPDX-License-Identifier: BSD-3-Clause"
check=0
[ "${1:-}" = "--check" ] && check=1
missing=0

add_line() {  # file comment-prefix
  f=$1
  line="$2 $tag"
  if head -n 3 "$f" | grep -q "SPDX-License-Identifier"; then return 0; fi
  missing=$((missing + 1))
  if [ "$check" -eq 1 ]; then echo "$f"; return 0; fi
  tmp=$(mktemp)
  if head -n 1 "$f" | grep -q '^#!'; then
    { head -n 1 "$f"; echo "$line"; tail -n +2 "$f"; } >"$tmp"
  else
    { echo "$line"; cat "$f"; } >"$tmp"
  fi
  chmod --reference="$f" "$tmp"
  mv "$tmp" "$f"
}

if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "add-spdx: not a git checkout (the tracked files are what it reads)" >&2
  exit 77
fi
list=$(mktemp)
trap 'rm -f "$list"' EXIT
git ls-files -z | tr '\0' '\n' >"$list"
while IFS= read -r f; do
  [ -f "$f" ] || continue
  case "$f" in
    firmware/port/replay_fixture.inc) ;;
    *.c|*.h|*.cc|*.cpp|*.hpp|*.inc|*.hpp.in) add_line "$f" "//" ;;
    *.cmake|*CMakeLists.txt|*.sh|*.py|perch-dev|.ci/run) add_line "$f" "#" ;;
  esac
done <"$list"
if [ "$check" -eq 1 ] && [ "$missing" -gt 0 ]; then
  echo "$missing files without an SPDX line" >&2
  exit 1
fi
[ "$check" -eq 1 ] || echo "SPDX line added to $missing files"
