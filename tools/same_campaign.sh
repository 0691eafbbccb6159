#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Whether two campaign output folders (perch-hil campaign --out) hold the
# same results: runs.csv, every run's CSV, and summary.json without its wall
# time and real-time factor. Exit 0 when identical, 1 (with the differences) otherwise.
#   tools/same_campaign.sh /tmp/before /tmp/after
set -eu
a="$1"
b="$2"
status=0
diff "$a/runs.csv" "$b/runs.csv" || status=1
for f in "$a"/runs/*; do
  cmp "$f" "$b/runs/$(basename "$f")" || status=1
done
[ "$(ls "$a/runs" | wc -l)" = "$(ls "$b/runs" | wc -l)" ] || { echo "run counts differ"; status=1; }
grep -vE '"(wall_time_s|real_time_factor)"' "$a/summary.json" >"${TMPDIR:-/tmp}/same_campaign_a.json"
grep -vE '"(wall_time_s|real_time_factor)"' "$b/summary.json" >"${TMPDIR:-/tmp}/same_campaign_b.json"
diff "${TMPDIR:-/tmp}/same_campaign_a.json" "${TMPDIR:-/tmp}/same_campaign_b.json" || status=1
[ "$status" = 0 ] && echo "same results: $a $b"
exit "$status"
