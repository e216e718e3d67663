#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Charts of an axisymmetric column collapse, drawn from what sphpost wrote.

Reads OUTDIR/front.csv and OUTDIR/profile.csv and writes OUTDIR/front.png (front radius
against time, the Lube et al. 2004 runout as a horizontal line) and OUTDIR/profile.png (the
final deposit profile, the reference height and runout marked). The reference values come
from the options, or from OUTDIR/report.json when an option is left out, so the script also
runs by hand:  /usr/bin/python3 plot_column_collapse.py OUTDIR

Exit status 3 when matplotlib cannot be imported (sphpost turns that into a warning).
"""
import argparse
import csv
import json
import math
import os
import sys

NO_MATPLOTLIB = 3


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(row[key]) for row in rows] for key in (rows[0].keys() if rows else [])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("outdir")
    parser.add_argument("--case", default=None)
    for name in ("initial-radius", "initial-height", "runout-reference", "height-reference",
                 "stop-time-reference"):
        parser.add_argument("--" + name, type=float, default=None)
    args = parser.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")  # no display needed
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_column_collapse.py: matplotlib is not installed", file=sys.stderr)
        return NO_MATPLOTLIB

    report = {}
    report_path = os.path.join(args.outdir, "report.json")
    if os.path.exists(report_path):
        with open(report_path) as f:
            report = json.load(f)

    def value(option, key):
        v = option if option is not None else report.get(key)
        return None if v is None or (isinstance(v, float) and math.isnan(v)) else v

    case = args.case if args.case is not None else report.get("case_name", "")
    r_i = value(args.initial_radius, "initial_radius_m")
    h_i = value(args.initial_height, "initial_height_m")
    r_ref = value(args.runout_reference, "runout_reference_m")
    h_ref = value(args.height_reference, "deposit_height_reference_m")
    t_ref = value(args.stop_time_reference, "stop_time_reference_s")

    front = read_csv(os.path.join(args.outdir, "front.csv"))
    profile = read_csv(os.path.join(args.outdir, "profile.csv"))
    source = "Lube et al. 2004"

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(front["time_s"], front["front_radius_m"], "o-", ms=3, label="front (99.5 % mass)")
    if r_ref is not None:
        ax.axhline(r_ref, color="k", ls="--", label=f"runout, {source}: {r_ref:.4f} m")
    if r_i is not None:
        ax.axhline(r_i, color="0.6", ls=":", label=f"initial radius {r_i:.4f} m")
    if t_ref is not None:
        ax.axvline(t_ref, color="C3", ls=":", label=f"stop, 3 (H_i/g)^(1/2) = {t_ref:.3f} s")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("front radius (m)")
    ax.set_title(f"Column collapse {case}: front radius")
    ax.legend(loc="lower right", fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(args.outdir, "front.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    # The rows are annuli of equal width centred on radius_m: draw each as a flat step.
    radius, height = profile["radius_m"], profile["height_m"]
    width = 2 * radius[0] if radius else 0
    edges = [i * width for i in range(len(radius) + 1)]
    ax.stairs(height, edges, fill=True, alpha=0.4, color="C0")
    ax.stairs(height, edges, color="C0", label="final deposit")
    if r_i is not None and h_i is not None:
        ax.plot([0, r_i, r_i], [h_i, h_i, 0], color="0.6", ls=":", label="initial column")
    if h_ref is not None:
        ax.axhline(h_ref, color="C3", ls="--", label=f"height, {source}: {h_ref:.4f} m")
    if r_ref is not None:
        ax.axvline(r_ref, color="k", ls="--", label=f"runout, {source}: {r_ref:.4f} m")
    ax.set_xlabel("radius (m)")
    ax.set_ylabel("height (m)")
    ax.set_xlim(left=0)
    tallest = max([h for h in (h_i, h_ref) if h is not None] + height + [1e-9])
    ax.set_ylim(0, 1.6 * tallest)  # head room for the legend
    ax.set_aspect("equal", adjustable="box")
    ax.set_title(f"Column collapse {case}: deposit profile")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.outdir, "profile.png"), dpi=120)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
