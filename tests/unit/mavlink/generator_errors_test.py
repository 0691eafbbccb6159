#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Runs the generator on every bad XML fixture and checks that it fails
with "mavgen: error: <fixture>:<line>: <problem>", the line and problem
being those the fixture's first-line comment expects:
    <!-- expect LINE: PROBLEM -->

    generator_errors_test.py MAVGEN.py FIXTURE_DIR
"""
import os
import re
import subprocess
import sys
import tempfile

EXPECT = re.compile(r"<!-- expect (\d+): (.*?) -->")


def main(mavgen, fixtures):
    failures = 0
    names = sorted(n for n in os.listdir(fixtures) if n.endswith(".xml"))
    with tempfile.TemporaryDirectory() as out:
        for name in names:
            path = os.path.join(fixtures, name)
            with open(path, encoding="utf-8") as f:
                match = EXPECT.search(f.readline())
            if not match:
                print(f"FAIL {name}: no '<!-- expect LINE: PROBLEM -->' on line 1")
                failures += 1
                continue
            want = f"mavgen: error: {path}:{match.group(1)}: {match.group(2)}"
            run = subprocess.run([sys.executable, mavgen, "--out", out, path],
                                 capture_output=True, text=True, check=False)
            if run.returncode != 1 or want not in run.stderr:
                print(f"FAIL {name}: exit {run.returncode}, stderr:\n  {run.stderr.strip()}\n"
                      f"  wanted: {want}")
                failures += 1
            elif os.path.exists(os.path.join(out, "perch", "mavlink", "messages.hpp")):
                print(f"FAIL {name}: wrote output despite the error")
                failures += 1
            else:
                print(f"ok   {name}: {run.stderr.strip()}")
    if len(names) < 8:
        print(f"FAIL only {len(names)} fixtures")
        failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
