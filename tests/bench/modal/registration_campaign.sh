#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Nominal vs registered vs true positions over many simulated missions (issue 7).
#
#   sh tests/bench/modal/registration_campaign.sh [BUILD_DIR] [SEEDS] [SETUPS] [FIRST_SEED]
#
# For each seed: perch-hil-beam simulates the two setups (10 min each, +/-5 cm landing error,
# 1 cm registration error), perch-modal identifies them three times, comparing with theory at
# the nominal pad positions, at the registered positions and at the true positions. Prints
# the worst and RMS error per mode and location for each, the frequency errors against the
# model and the MAC. Defaults: build, 20 seeds, the paper's setups 1,2/3,2, seeds from 1.
# Another structure: BEAM_ARGS (extra perch-hil-beam options, e.g. --length-m 4
# --locations-m ...) and MODAL_ARGS (extra perch-modal options, e.g. --beam ...,4 --modes 3).
set -eu
build="${1:-build}"
seeds="${2:-20}"
setups="${3:-1,2/3,2}"
first="${4:-1}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
s="$first"
while [ "$s" -lt $((first + seeds)) ]; do
  d="$work/seed$s"
  "$build/bin/perch-hil-beam" --out "$d" --seed "$s" --landing-error-m 0.05 \
    --registration-error-m 0.01 --setups "$setups" ${BEAM_ARGS:-} >/dev/null
  "$build/bin/perch-modal" "$d"/setup*.csv --out "$d/nominal" --no-plots ${MODAL_ARGS:-} >/dev/null
  "$build/bin/perch-modal" "$d"/setup*.csv --positions "$d/registered_positions.json" \
    --out "$d/registered" --no-plots ${MODAL_ARGS:-} >/dev/null
  "$build/bin/perch-modal" "$d"/setup*.csv --positions "$d/true_positions.json" \
    --out "$d/true" --no-plots ${MODAL_ARGS:-} >/dev/null
  s=$((s + 1))
done
/usr/bin/python3 - "$work" "$seeds" "$first" <<'PY'
import json, math, sys
work, seeds, first = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
err = {}       # (source, mode, location) -> [errors]
ferr = {}      # mode -> [relative frequency error vs the model]
zeta = {}      # mode -> [identified damping ratio]
mac = {}       # (source, mode) -> [MAC]
weak = 0
modes_seen = 0
undetermined = []
for s in range(first, first + seeds):
    truth = json.load(open("%s/seed%d/truth.json" % (work, s)))
    for source in ("nominal", "registered", "true"):
        rep = json.load(open("%s/seed%d/%s/modal.json" % (work, s, source)))
        for m in rep["modes"]:
            if any(x["sign_undetermined"] for x in m["setups"]):
                if source == "true":
                    undetermined.append((s, m["mode"]))
                continue  # flagged by perch-modal: not a shape estimate
            for row in m["table"]:
                err.setdefault((source, m["mode"], row["location"]), []).append(row["error"])
            mac.setdefault((source, m["mode"]), []).append(m["theory"]["mac"])
            if source == "true":
                f_model = truth["setups"][0]["modes"][m["mode"] - 1]["frequency_hz"]
                ferr.setdefault(m["mode"], []).append(m["frequency_hz"] / f_model - 1.0)
                zeta.setdefault(m["mode"], []).append(m.get("damping_ratio", float("nan")))
                weak += any(x["weak_reference"] for x in m["setups"])
                modes_seen += 1
print("seeds: %d from %d; error = identified - theory (unit max magnitude)" % (seeds, first))
print("| mode | location | nominal max / rms | registered max / rms | true max / rms |")
print("|---|---|---|---|---|")
for mode in sorted({k[1] for k in err}):
    for loc in sorted({k[2] for k in err if k[1] == mode}):
        cells = []
        for source in ("nominal", "registered", "true"):
            e = err[(source, mode, loc)]
            cells.append("%.3f / %.3f" % (max(abs(x) for x in e), math.sqrt(sum(x * x for x in e) / len(e))))
        print("| %d | %d | %s |" % (mode, loc, " | ".join(cells)))
for mode, fe in sorted(ferr.items()):
    print("mode %d: frequency error vs model: max %.3f %%, mean %+.3f %%" %
          (mode, 100 * max(abs(x) for x in fe), 100 * sum(fe) / len(fe)))
for mode, z in sorted(zeta.items()):
    print("mode %d: damping ratio (model %.3f): min %.4f, max %.4f, mean %.4f" %
          (mode, truth["damping_ratio"], min(z), max(z), sum(z) / len(z)))
for (source, mode), v in sorted(mac.items()):
    print("MAC mode %d, %s positions: min %.4f" % (mode, source, min(v)))
print("modes stitched through a reference near a node (strength < 0.1): %d of %d" % (weak, modes_seen))
print("modes flagged sign-undetermined and left out of the table (seed, mode): %s" % undetermined)
PY
