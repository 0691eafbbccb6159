#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Plots the CSVs of perch-hil-step-responses: plot_steps.py DIR -> DIR/*.png"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(d):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for v in ("x8", "qav210"):
        r = read(os.path.join(d, f"{v}_roll_step.csv"))
        axes[0].plot([float(x["time_s"]) for x in r], [float(x["roll_deg"]) for x in r], label=v)
        for ax, name, col in ((axes[1], "north_step", "truth_m"), (axes[2], "alt_step", "nav_m")):
            r = read(os.path.join(d, f"{v}_{name}.csv"))
            sign = -1.0 if name == "alt_step" else 1.0
            ax.plot([float(x["time_s"]) for x in r], [sign * float(x[col]) for x in r], label=v)
    r = read(os.path.join(d, "x8_roll_step.csv"))
    axes[0].plot([float(x["time_s"]) for x in r], [float(x["target_deg"]) for x in r], "k--",
                 label="target")
    axes[0].set_title("roll 10° (STABILIZE)")
    axes[0].set_ylabel("deg")
    axes[1].set_title("north 2 m (GUIDED)")
    axes[1].set_ylabel("m")
    axes[2].set_title("climb 1 m (GUIDED)")
    axes[2].set_ylabel("m")
    for ax in axes:
        ax.set_xlabel("time [s]")
        ax.grid(True)
        ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(d, "step_responses.png"), dpi=110)

    fig, ax = plt.subplots(figsize=(7, 7))
    for v in ("x8", "qav210"):
        r = read(os.path.join(d, f"{v}_hover_wind.csv"))
        ax.plot([float(x["err_e_m"]) for x in r], [float(x["err_n_m"]) for x in r], lw=0.5,
                label=f"{v}, wind 5.4 gusting 6.7 m/s")
    ax.set_aspect("equal")
    ax.set_xlabel("east error [m]")
    ax.set_ylabel("north error [m]")
    ax.set_title("Hover at 5 m for 60 s (navigation error removed)")
    ax.legend()
    ax.grid(True)
    fig.savefig(os.path.join(d, "hover_wind.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
