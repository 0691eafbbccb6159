#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Figures of a perch-hil mission campaign (python3-matplotlib).

usage: perch-hil-mission-plots.py OUT_DIR

OUT_DIR/top_view.png: every run's flight seen from above (site frame, north
up), the structure and the pads. OUT_DIR/landing_scatter.png: per landing
location, the CG's touchdown offsets from the pad's landing point at rest,
with the 5 cm circle.
"""
import csv
import glob
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load_world(out):
    """The world as perch-hil-mission wrote it into summary.json."""
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)["world"]


def draw_world(ax, world):
    s = world["structure"]
    n0, e0, _ = s["origin_ned_m"]
    yaw = math.radians(s["yaw_deg"])
    L, W = s["length_m"], s["width_m"]
    corners = [(0, -W / 2), (L, -W / 2), (L, W / 2), (0, W / 2), (0, -W / 2)]
    pts = [(n0 + x * math.cos(yaw) - y * math.sin(yaw), e0 + x * math.sin(yaw) + y * math.cos(yaw))
           for x, y in corners]
    ax.plot([p[1] for p in pts], [p[0] for p in pts], color="0.4", lw=1.5, label=s["name"])
    for p in world["pads"]:
        n, e, _ = p["pos_ned_m"]
        ax.plot(e, n, "s", ms=7, mfc="none", mec="k")
        ax.annotate(p["name"], (e, n), textcoords="offset points", xytext=(6, 4), fontsize=8)


def main():
    out = sys.argv[1]
    world = load_world(out)
    runs = sorted(glob.glob(os.path.join(out, "run_*")))

    fig, ax = plt.subplots(figsize=(7, 7))
    colours = {}
    for run in runs:
        path = os.path.join(run, "trajectory.csv")
        if not os.path.exists(path):
            continue
        tracks = {}
        with open(path) as f:
            for row in csv.DictReader(f):
                tracks.setdefault(row["vehicle"], ([], []))
                tracks[row["vehicle"]][0].append(float(row["e_m"]))
                tracks[row["vehicle"]][1].append(float(row["n_m"]))
        for name, (e, n) in tracks.items():
            c = colours.setdefault(name, "C%d" % len(colours))
            ax.plot(e, n, color=c, lw=0.6, alpha=0.5,
                    label=name if run == runs[0] else None)
    draw_world(ax, world)
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title("top view, %d run(s)" % len(runs))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "top_view.png"), dpi=120)

    points = {}
    for run in runs:
        path = os.path.join(run, "truth.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            truth = json.load(f)
        for v in truth["vehicles"]:
            for loc in v["locations"]:
                if loc["result"] == "landed" and loc["landing_error_n_m"] is not None:
                    points.setdefault("%s %s" % (v["name"], loc["name"]), []).append(
                        (loc["landing_error_e_m"] * 100, loc["landing_error_n_m"] * 100))
    if points:
        keys = sorted(points)
        fig, axes = plt.subplots(1, len(keys), figsize=(3.2 * len(keys), 3.4), squeeze=False)
        for ax, key in zip(axes[0], keys):
            pts = points[key]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", ms=4)
            t = [i * 2 * math.pi / 100 for i in range(101)]
            ax.plot([5 * math.cos(a) for a in t], [5 * math.sin(a) for a in t], "r--", lw=1)
            lim = max([8.0] + [abs(c) + 1 for p in pts for c in p])
            ax.set_xlim(-lim, lim)
            ax.set_ylim(-lim, lim)
            ax.set_aspect("equal")
            ax.grid(True, alpha=0.3)
            ax.set_title("%s (%d)" % (key, len(pts)), fontsize=9)
            ax.set_xlabel("east [cm]")
        axes[0][0].set_ylabel("north [cm]")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "landing_scatter.png"), dpi=120)


if __name__ == "__main__":
    main()
