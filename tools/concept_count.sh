#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# How many of each concept issue 13 wants one of, in the tracked sources
# (tests excluded): YAML parsers and reader classes, error types and
# value-or-error templates, and aliases onto them. Run from the repository root.
set -eu
src="common companion firmware hil mavlink_defs"
files() { git ls-files -- $src | grep -E '\.(cpp|hpp|h|inc)$'; }
show() {
  printf '%s: %s\n' "$1" "$(printf '%s\n' "$2" | grep -c . || true)"
  printf '%s\n' "$2" | sed '/^$/d; s/^/    /'
}
show "files that parse YAML text (YAML::Load)" "$(files | xargs grep -l 'YAML::Load' || true)"
show "YAML reader classes" "$(files | xargs grep -nE '^\s*class \w*(Reader|Section)\b' || true)"
# CameraError (hil/mission) is a calibration-error model, not an error value.
show "error types (struct/class *Error)" "$(files | xargs grep -nE '^\s*(struct|class) \w*Error\b' | grep -v CameraError || true)"
show "value-or-error templates" "$(files | xargs grep -nE '^\s*class (Expected|Result)\b' || true)"
show "aliases onto them" "$(files | xargs grep -nE 'using \w*(Error|Expected|Result)\w* = ' || true)"
