#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Figures of a perch-hil campaign directory (called by perch-hil-campaign).

  perch-hil-plots.py DIR

Reads DIR/runs.csv and DIR/runs/run_*.csv, writes DIR/trajectories.png
(top view of the landings with 10 and 25 cm circles), DIR/landing_scatter.png
(touchdown points with 5, 10 and 15 cm circles), DIR/estimate_vs_truth.png
(run 0: estimated and true pad offset over the landing) and
DIR/estimation_error_vs_distance.png.
"""
import csv
import glob
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def circles(ax, radii):
    for r in radii:
        t = [2 * math.pi * i / 200 for i in range(201)]
        ax.plot([r * math.cos(a) for a in t], [r * math.sin(a) for a in t], "k--", lw=0.8)
        ax.annotate(f"{int(round(r * 100))} cm", (r * 0.71, r * 0.71), fontsize=8)


def main(out):
    runs = read(os.path.join(out, "runs.csv"))
    logs = sorted(glob.glob(os.path.join(out, "runs", "run_*.csv")))

    fig, ax = plt.subplots(figsize=(6, 6))
    for path in logs:
        rows = [r for r in read(path) if r["phase"] == "2"]
        # Vehicle relative to the pad: minus the pad offset. East right, north up.
        ax.plot([-float(r["pad_rel_truth_e_m"]) for r in rows],
                [-float(r["pad_rel_truth_n_m"]) for r in rows], lw=0.6)
    circles(ax, [0.10, 0.25])
    ax.set_aspect("equal")
    ax.set_xlabel("east of pad [m]")
    ax.set_ylabel("north of pad [m]")
    ax.set_title("Landing trajectories (LAND phase, top view)")
    ax.set_xlim(-1.2, 1.2)
    ax.set_ylim(-1.2, 1.2)
    fig.savefig(os.path.join(out, "trajectories.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(6, 6))
    landed = [r for r in runs if r["landed"] == "1"]
    ax.scatter([float(r["error_e_m"]) for r in landed], [float(r["error_n_m"]) for r in landed],
               s=14)
    circles(ax, [0.05, 0.10, 0.15])
    ax.set_aspect("equal")
    ax.set_xlim(-0.2, 0.2)
    ax.set_ylim(-0.2, 0.2)
    ax.set_xlabel("east error [m]")
    ax.set_ylabel("north error [m]")
    ax.set_title(f"Touchdown points ({len(landed)} of {len(runs)} landed)")
    fig.savefig(os.path.join(out, "landing_scatter.png"), dpi=120)

    if logs:
        rows = [r for r in read(logs[0]) if r["phase"] == "2"]
        t = [float(r["time_s"]) for r in rows]
        fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
        for ax, axis in zip(axes, ["n", "e"]):
            ax.plot(t, [float(r[f"pad_rel_truth_{axis}_m"]) for r in rows], label="truth")
            ax.plot(t, [float(r[f"est_rel_{axis}_m"]) if r["est_valid"] == "1" else float("nan")
                        for r in rows], label="estimate")
            ax.set_ylabel(f"pad offset {axis.upper()} [m]")
            ax.legend()
        axes[1].set_xlabel("time [s]")
        axes[0].set_title("Estimate against truth over a landing (run 0)")
        fig.savefig(os.path.join(out, "estimate_vs_truth.png"), dpi=120)

    fig, ax = plt.subplots(figsize=(7, 5))
    h, e = [], []
    for path in logs:
        for r in read(path):
            if r["phase"] == "2" and r["est_valid"] == "1":
                dn = float(r["est_rel_n_m"]) - float(r["pad_rel_truth_n_m"])
                de = float(r["est_rel_e_m"]) - float(r["pad_rel_truth_e_m"])
                h.append(-float(r["truth_d_m"]))
                e.append(math.hypot(dn, de))
    ax.scatter(h, e, s=1, alpha=0.3)
    ax.set_xlabel("height of the CG [m]")
    ax.set_ylabel("horizontal estimation error [m]")
    ax.set_title("Estimation error against distance")
    fig.savefig(os.path.join(out, "estimation_error_vs_distance.png"), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: perch-hil-plots.py DIR")
    main(sys.argv[1])
