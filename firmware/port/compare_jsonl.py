#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Compares two perch-replay outputs line by line: same keys, booleans and
strings equal, numbers within abs 1e-4 + rel 1e-4 (target vs host floats).
Prints the largest difference; exit 1 on the first mismatch."""
import json
import sys


def main(actual_path, expected_path):
    with open(actual_path) as f:
        actual = [l for l in f.read().splitlines() if l.strip()]
    with open(expected_path) as f:
        expected = [l for l in f.read().splitlines() if l.strip()]
    if len(actual) != len(expected):
        print(f"{actual_path}: {len(actual)} lines, {expected_path}: {len(expected)}")
        return 1
    worst = (0.0, 0, "")
    for n, (la, le) in enumerate(zip(actual, expected), 1):
        try:
            a, e = json.loads(la), json.loads(le)
        except json.JSONDecodeError as err:
            print(f"{actual_path}:{n}: not JSON ({err}): {la[:80]}")
            return 1
        if a.keys() != e.keys():
            print(f"{actual_path}:{n}: keys {sorted(a)} != {sorted(e)}")
            return 1
        for k in e:
            va, ve = a[k], e[k]
            pairs = list(zip(va, ve)) if isinstance(ve, list) else [(va, ve)]
            for x, y in pairs:
                if isinstance(y, bool) or not isinstance(y, (int, float)) or isinstance(y, int) and k == "t_us":
                    if x != y:
                        print(f"{actual_path}:{n}: {k}: {va} != {ve}")
                        return 1
                    continue
                d = abs(x - y)
                if d > worst[0]:
                    worst = (d, n, k)
                if d > 1e-4 + 1e-4 * abs(y):
                    print(f"{actual_path}:{n}: {k}: {va} vs {ve} (diff {d:g})")
                    return 1
    print(f"{len(actual)} lines match; largest difference {worst[0]:g} (line {worst[1]}, {worst[2]})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
