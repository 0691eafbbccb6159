#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Checks that the byte arrays committed in the C++ tests are exactly what
the derivation scripts (derive_reference_frames.py, derive_signed_frames.py)
compute from the MAVLink specification, so that the tests cannot drift
from their independent derivation.

    check_derived_frames.py TEST_DIR
"""
import os
import re
import sys

ARRAY = re.compile(r"constexpr uint8_t (k\w+)\[\d*\] = \{([^}]*)\}")


def arrays(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return {m.group(1): bytes(int(b, 16) for b in m.group(2).replace("\n", " ").split(",") if b.strip())
            for m in ARRAY.finditer(text)}


def main(test_dir):
    sys.path.insert(0, test_dir)
    sys.dont_write_bytecode = True
    import derive_reference_frames
    import derive_signed_frames
    checks = [
        ("reference_frames_test.cpp", derive_reference_frames.FRAMES),
        ("signed_reference_frames.hpp", dict(derive_signed_frames.FRAMES,
                                             kKey=derive_signed_frames.KEY)),
    ]
    failures = 0
    for name, derived in checks:
        committed = arrays(os.path.join(test_dir, name))
        for key, value in derived.items():
            if committed.get(key) != value:
                print(f"FAIL {name}: {key} differs from its derivation")
                failures += 1
            else:
                print(f"ok   {name}: {key} ({len(value)} bytes)")
    with open(os.path.join(test_dir, "signed_reference_frames.hpp"), encoding="utf-8") as f:
        if f"kT0 = {derive_signed_frames.T0};" not in f.read():
            print("FAIL signed_reference_frames.hpp: kT0 differs")
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
