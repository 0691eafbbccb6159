#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Plots of a perch-modal report, like Fig. 17 of Zhou, Lynch & Zekkos (doi:10.1002/stc.2942).

usage: perch-modal-plot.py --report DIR/modal.json --out DIR

Writes DIR/accelerations.png (raw records, one panel per setup), DIR/singular_values.png
(first and second singular values per setup, their mean, the picked peaks) and
DIR/mode_shapes.png (stitched shapes over the simply supported beam's theoretical curves,
at the positions used for the comparison). Called by perch-modal; reads only local files.
"""
import argparse
import json
import math
import textwrap
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_record(path):
    time_s, channels, names, labels = [], [], [], []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("# sensor:"):
                fields = dict(kv.split("=", 1) for kv in line[len("# sensor:"):].split())
                labels.append("%s at location %s (%s m)" % (
                    fields.get("name", "?"), fields.get("location", "?"),
                    fields.get("pos_along_beam_m", "?")))
                continue
            if not line or line.startswith("#"):
                continue
            cells = line.split(",")
            if cells[0] == "time_s":
                names = cells[1:]
                channels = [[] for _ in names]
                continue
            time_s.append(float(cells[0]))
            for c, v in zip(channels, cells[1:]):
                c.append(float(v))
    return time_s, labels if len(labels) == len(names) else names, channels


def plot_accelerations(report, out_dir):
    paths = report["records"]
    fig, axes = plt.subplots(len(paths), 1, figsize=(9, 2.6 * len(paths)), squeeze=False)
    for ax, path in zip(axes[:, 0], paths):
        t, names, channels = read_record(path)
        for name, ch in zip(names, channels):
            ax.plot(t, [v / 9.80665 for v in ch], lw=0.4, label=name)
        ax.set_title(os.path.basename(path))
        ax.set_ylabel("acceleration [g]")
        ax.legend(loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "accelerations.png"), dpi=120)
    plt.close(fig)


def plot_singular_values(report, out_dir):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for s in report["spectra"]:
        f = s["frequency_hz"]
        for i, sv in enumerate(s["singular_values"][:2]):
            ax.semilogy(f, sv, lw=0.8 if i == 0 else 0.5,
                        label="setup %d s%d" % (s["setup"], i + 1))
    f = report["spectra"][0]["frequency_hz"]
    ax.semilogy(f, report["s1_mean"], "k", lw=1.0, label="mean s1")
    for m in report["modes"]:
        ax.axvline(m["frequency_hz"], color="r", ls="--", lw=0.8)
        ax.annotate("%.2f Hz" % m["frequency_hz"], (m["frequency_hz"], max(report["s1_mean"])),
                    color="r", rotation=90, va="top", ha="right")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("singular value [(m/s^2)^2/Hz]")
    ax.set_title("FDD: singular values of the CSD matrix")
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "singular_values.png"), dpi=120)
    plt.close(fig)


def plot_mode_shapes(report, out_dir):
    length_m = report["options"]["beam_length_m"]
    modes = report["modes"]
    fig, axes = plt.subplots(1, len(modes), figsize=(4.5 * len(modes), 3.8), squeeze=False)
    xs = [length_m * i / 200.0 for i in range(201)]
    for ax, m in zip(axes[0], modes):
        th = m["theory"]
        n, scale = th["mode"], th["curve_scale"]
        ax.plot(xs, [scale * math.sin(n * math.pi * x / length_m) for x in xs], "k-",
                lw=1, label="theory, mode %d (%.2f Hz)" % (n, th["frequency_hz"]))
        pos = [row["pos_along_beam_m"] for row in m["table"]]
        if m.get("stitching", "determined") == "determined":
            exp = [row["experiment"] for row in m["table"]]
            ax.plot([0.0] + pos + [length_m], [0.0] + exp + [0.0], "o--", color="tab:red",
                    label="FDD %.2f Hz, MAC %.3f" % (m["frequency_hz"], th["mac"]))
        else:
            # No curve through an undetermined entry: the determined points alone, and each
            # choice of the unobservable signs as a grey line with its consequence.
            for opt, style in zip(m.get("sign_options", []), ["--", ":", "-.", (0, (1, 3))]):
                name = ("setup %s flipped" % ",".join(str(k) for k in opt["flipped_setups"])
                        if opt["flipped_setups"] else "as stitched")
                ax.plot([0.0] + pos + [length_m], [0.0] + opt["shape"] + [0.0], ls=style,
                        color="0.55", lw=1, label="option %s: MAC %.3f" % (name, opt["mac_vs_theory"]))
            det = [(row["pos_along_beam_m"], row["experiment"]) for row in m["table"]
                   if row["experiment"] is not None]
            ax.plot([p for p, _ in det], [v for _, v in det], "o", color="tab:red",
                    label="FDD %.2f Hz, determined entries" % m["frequency_hz"])
            ax.text(0.02, 0.02, textwrap.fill("stitching undetermined: " +
                                              m["undetermined_reason"], 70),
                    transform=ax.transAxes, fontsize=5.5, va="bottom")
        for row in m["table"]:
            if row["experiment"] is not None:
                ax.annotate("%d" % row["location"], (row["pos_along_beam_m"], row["experiment"]),
                            textcoords="offset points", xytext=(4, 4))
        ax.axhline(0.0, color="0.7", lw=0.5)
        ax.set_xlabel("position along the beam [m]")
        ax.set_title("mode %d" % m["mode"])
        ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "mode_shapes.png"), dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--report", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    with open(args.report) as f:
        report = json.load(f)
    plot_accelerations(report, args.out)
    plot_singular_values(report, args.out)
    plot_mode_shapes(report, args.out)
    print("wrote %s/{accelerations,singular_values,mode_shapes}.png" % args.out)


if __name__ == "__main__":
    main()
