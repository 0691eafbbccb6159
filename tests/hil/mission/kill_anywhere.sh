#!/bin/bash
# SPDX-License-Identifier: BSD-3-Clause
# Kill anywhere: fly a lockstep HIL mission, SIGKILL the whole process at a
# random instant, start it again with --resume, and so on until a process
# finishes by itself; then check the union of the vehicle's mission log:
# every location finished ("left", "registered" or "skipped") exactly once,
# none lost, no torn line left. Repeats for TRIALS missions.
#
#   tests/hil/mission/kill_anywhere.sh [TRIALS] [MAX_LIFE_S] [SEED] [MAX_KILLS]
#   env: PERCH_BIN (build/bin), MISSION, WORLD (test-resume.yaml, test-world.yaml)
#
# MAX_KILLS (default 200) bounds the kills per trial: after that many, the
# next process is left to finish, so that a slow machine (where a short life
# may end before the mission makes progress) still ends each trial.
#
# Prints one line per trial and a total "kills K resumes R locations L
# duplicates D lost X torn T"; exit 0 when D = X = T = 0.
set -u
here="$(cd "$(dirname "$0")" && pwd)"
bin="${PERCH_BIN:-$here/../../../build/bin}"
mission="${MISSION:-$here/data/test-resume.yaml}"
world="${WORLD:-$here/data/test-world.yaml}"
trials="${1:-3}"
max_life_s="${2:-20}"
RANDOM="${3:-1}"
max_kills="${4:-200}"
total_kills=0 total_resumes=0 total_locations=0 total_dup=0 total_lost=0 total_torn=0
for trial in $(seq 1 "$trials"); do
  out="$(mktemp -d)"
  kills=0 resumes=0 resume_flag="" status=""
  while :; do
    "$bin/perch-hil" mission --mission "$mission" --world "$world" --out "$out" --no-plots \
      --sim-limit-s 600 $resume_flag >"$out/stdout.$kills" 2>"$out/stderr.$kills" &
    pid=$!
    # A life of 0.1 s .. max_life_s: kills land in every phase (start-up,
    # flight, dwell, while writing a record).
    life_ms=$((100 + (RANDOM * 32768 + RANDOM) % (max_life_s * 1000)))
    [ $kills -lt "$max_kills" ] || life_ms=$((3600 * 1000))
    waited=0
    while [ $waited -lt $life_ms ] && kill -0 $pid 2>/dev/null; do
      sleep 0.05
      waited=$((waited + 50))
    done
    if kill -0 $pid 2>/dev/null; then
      kill -KILL $pid 2>/dev/null
      wait $pid 2>/dev/null
      kills=$((kills + 1))
    else
      wait $pid
      status=$?
      # It ended by itself: finished (0/1) or a file error (2).
      break
    fi
    resume_flag="--resume"
    resumes=$((resumes + 1))
  done
  log="$(ls "$out"/run_000/*.jsonl 2>/dev/null | grep -v -e frames -e modal_positions | head -n 1)"
  torn=0 dup=0 lost=0 n=0
  if [ -z "$log" ] || [ "$status" = "2" ]; then
    echo "trial $trial: no log or a file error (status $status): $(cat "$out"/stderr.* | tail -n 3)"
    lost=1
  else
    # Every line must be JSON (a torn line left in the middle would not be).
    if ! jq -c . "$log" >/dev/null 2>&1; then torn=1; fi
    names="$(jq -r 'select(.type=="summary") | .locations[].name' "$log" | sort -u)"
    n=$(printf '%s\n' "$names" | grep -c .)
    for l in $names; do
      c=$(jq -r 'select(.type=="event") | .event' "$log" |
          grep -cE "^(left|registered|skipped) $l\$")
      [ "$c" -gt 1 ] && dup=$((dup + c - 1))
      [ "$c" -lt 1 ] && lost=$((lost + 1))
    done
  fi
  echo "trial $trial: kills $kills resumes $resumes locations $n duplicates $dup lost $lost" \
       "torn $torn exit $status ($(grep -aho 'resuming at location [^;]*\|all [0-9]* locations finished[^:]*' "$out"/stderr.* | tail -n 1))"
  total_kills=$((total_kills + kills)) total_resumes=$((total_resumes + resumes))
  total_locations=$((total_locations + n)) total_dup=$((total_dup + dup))
  total_lost=$((total_lost + lost)) total_torn=$((total_torn + torn))
  rm -rf "$out"
done
echo "kill-anywhere: trials $trials kills $total_kills resumes $total_resumes" \
     "locations $total_locations duplicates $total_dup lost $total_lost torn $total_torn"
[ $total_dup -eq 0 ] && [ $total_lost -eq 0 ] && [ $total_torn -eq 0 ]
