#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Charts of a design study from sphstudy's study.json (called by sphstudy collect).

    plot_study.py STUDY_JSON OUT_DIR

Writes OUT_DIR/METRIC.png for each headline metric (one panel per parameter: each design's
median with its band over the uncertain samples as an error bar, the samples as light dots)
and OUT_DIR/pareto.png (efficiency against peak load and against structure volume, the
Pareto front marked). Prints "wrote FILE" per chart. Needs Debian's matplotlib.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HEADLINE = ("efficiency_percent", "runout_m", "stop_time_s", "peak_force_N",
            "peak_pressure_Pa", "structure_volume_m3")


def headline(name):
    if name in HEADLINE:
        return True
    return (name.endswith("_mass_kg") and "." not in name
            and name not in ("total_sand_mass_kg", "sand_mass_removed_kg"))


def axis_values(study, param):
    """x positions of each design for a parameter: numbers as they are, words as categories."""
    values = [d["parameters"][param] for d in study["designs"]]
    if all(isinstance(v, (int, float)) for v in values):
        return values, None
    labels = []
    for v in values:
        if v not in labels:
            labels.append(v)
    return [labels.index(v) for v in values], labels


def style(d):
    """Marker, colour and fill of a design: the Pareto front red diamonds, a design whose
    geometry the dp does not resolve (study.json geometry_resolved false) hollow grey."""
    if d.get("geometry_resolved") is False:
        return {"fmt": "o", "color": "0.55", "mfc": "white"}
    if d["pareto"]:
        return {"fmt": "D", "color": "C3"}
    return {"fmt": "o", "color": "C0"}


def label(p):
    return p["name"] + (f" [{p['unit']}]" if p["unit"] else "")


def metric_chart(study, metric, out_dir):
    params = study["parameters"]
    fig, axes = plt.subplots(1, max(1, len(params)), figsize=(4.2 * max(1, len(params)), 3.6),
                             squeeze=False)
    runs_by_design = {}
    for r in study["runs"]:
        v = r["metrics"].get(metric)
        if isinstance(v, (int, float)):
            runs_by_design.setdefault(r["design"], []).append(v)
    for ax, p in zip(axes[0], params):
        xs, labels = axis_values(study, p["name"])
        # Designs at the same value of this parameter (differing in the others) side by side.
        span = (max(xs) - min(xs)) or 1.0
        same = {}
        for i, (d, x) in enumerate(zip(study["designs"], xs)):
            if d["metrics"].get(metric):
                same.setdefault(x, []).append(i)
        shift = {}
        for x, members in same.items():
            for rank, i in enumerate(members):
                shift[i] = (rank - (len(members) - 1) / 2) * 0.012 * span
        for i, (d, x) in enumerate(zip(study["designs"], xs)):
            x = x + shift.get(i, 0.0)
            band = d["metrics"].get(metric)
            if not band:
                continue
            ax.errorbar([x], [band["median"]],
                        yerr=[[band["median"] - band["low"]], [band["high"] - band["median"]]],
                        capsize=3, ms=5, **style(d))
            samples = runs_by_design.get(d["design"], [])
            ax.plot([x] * len(samples), samples, ".", color="0.6", ms=3, zorder=0)
        if labels:
            ax.set_xticks(range(len(labels)))
            ax.set_xticklabels(labels)
        ax.set_xlabel(label(p))
        ax.set_ylabel(metric)
        ax.grid(alpha=0.3)
    fig.suptitle(f"{study['study']}: {metric}\nmedian, band over the samples (bars), samples "
                 "(grey dots), Pareto front (red), geometry not resolved at the dp (hollow grey)",
                 fontsize=8)
    fig.tight_layout()
    name = f"{metric}.png"
    fig.savefig(os.path.join(out_dir, name), dpi=110)
    plt.close(fig)
    print("wrote", name)


def pareto_chart(study, out_dir):
    objectives = study["pareto"]["objectives"]
    if len(objectives) < 2:
        return
    # Up the chart: the efficiency (maximised) where the study has it, else the first objective.
    y_name = "efficiency_percent" if "efficiency_percent" in objectives else objectives[0]
    others = [o for o in objectives if o != y_name]
    fig, axes = plt.subplots(1, len(others), figsize=(5.2 * len(others), 4.2), squeeze=False)
    front = set(study["pareto"]["designs"])
    for ax, o in zip(axes[0], others):
        for d in study["designs"]:
            e, x = d["metrics"].get(y_name), d["metrics"].get(o)
            if not e or not x:
                continue
            ax.errorbar([x["median"]], [e["median"]],
                        xerr=[[x["median"] - x["low"]], [x["high"] - x["median"]]],
                        yerr=[[e["median"] - e["low"]], [e["high"] - e["median"]]],
                        capsize=2, ms=5, **style(d))
            ax.annotate(f"d{d['design']}", (x["median"], e["median"]), fontsize=7,
                        xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel(o + " (lower is better)")
        ax.set_ylabel(y_name + (" (higher is better)" if y_name == "efficiency_percent"
                                else " (lower is better)"))
        ax.grid(alpha=0.3)
    fig.suptitle(f"{study['study']}: Pareto front (red) of the medians of the resolved designs\n"
                 f"objectives {', '.join(objectives)}; bars: bands; hollow grey: geometry not "
                 "resolved at the dp", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "pareto.png"), dpi=110)
    plt.close(fig)
    print("wrote", "pareto.png")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        study = json.load(f)
    out_dir = sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    for m in study["metrics"]:
        if headline(m["name"]) and any(d["metrics"].get(m["name"]) for d in study["designs"]):
            metric_chart(study, m["name"], out_dir)
    pareto_chart(study, out_dir)


if __name__ == "__main__":
    main()
