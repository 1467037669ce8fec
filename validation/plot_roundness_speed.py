#!/usr/bin/python3
"""Chart of validation/results/roundness_speed.csv (Debian's python3-matplotlib): per grain, the CPU time of
the Harkness-Zervos overlap by corefinement and by signed cones (one thread), the jet curvature (one thread)
and the rest of the roundness stage; and the difference of the two overlaps relative to V(E)."""
import csv
import math
import os

import matplotlib
matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "grainshape"
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
RES = os.path.join(HERE, "results")


def main():
    with open(os.path.join(RES, "roundness_speed.csv")) as f:
        rows = list(csv.DictReader(f))
    names = [f"{r['grain']}\n{int(r['faces']):,} faces" for r in rows]
    x = range(len(rows))
    fig, (a, b) = plt.subplots(2, 1, figsize=(11, 7.5), gridspec_kw={"height_ratios": [3, 1.2]}, sharex=True)
    w = 0.2
    series = [("hz_corefine_cpu", "Harkness-Zervos, corefinement", "C3"),
              ("hz_cones_cpu_1t", "Harkness-Zervos, signed cones", "C2"),
              ("jet_cpu_1t", "jet curvature", "C0"),
              ("roundness_kf_cpu", "corners, Wadell, Kong-Fonseca", "C7")]
    for k, (key, label, colour) in enumerate(series):
        vals = [float(r[key]) for r in rows]
        pos = [i + (k - 1.5) * w for i in x]
        a.bar(pos, [v if math.isfinite(v) and v > 0 else float("nan") for v in vals], w, label=label, color=colour)
    for i, r in enumerate(rows):
        ratio = float(r["corefine_over_cones_1t"])
        if math.isfinite(ratio):
            a.annotate(f"{ratio:.0f}x", (i - 1.5 * w, float(r["hz_corefine_cpu"])), ha="center", va="bottom", fontsize=8)
        else:
            a.annotate("corefinement\nrefuses\n(self-intersecting)", (i - 1.5 * w, float(r["hz_cones_cpu_1t"])),
                       ha="center", va="bottom", fontsize=7)
    a.set_yscale("log")
    a.set_ylabel("CPU time, one thread (s)")
    a.set_title("Roundness stage per grain: corefinement vs signed cones for the ellipsoid overlap (best of 3)")
    a.legend(fontsize=8, loc="upper right")
    a.grid(True, axis="y", which="both", alpha=0.3)
    diffs = [abs(float(r["overlap_diff_over_ve"])) if r["overlap_diff_over_ve"] not in ("nan", "") else float("nan")
             for r in rows]
    b.bar(list(x), [max(d, 1e-18) if math.isfinite(d) else float("nan") for d in diffs], 0.5, color="C2")
    b.axhline(1e-11, color="k", ls="--", lw=0.8)
    b.text(len(rows) - 0.5, 1.3e-11, "tested tolerance 1e-11", ha="right", fontsize=8)
    b.set_yscale("log")
    b.set_ylim(1e-18, 1e-9)
    b.set_ylabel("|cones − corefinement| / V(E)\n(no bar: the same bits)", fontsize=8)
    b.set_xticks(list(x))
    b.set_xticklabels(names, fontsize=7, rotation=30, ha="right")
    fig.tight_layout()
    fig.savefig(os.path.join(RES, "roundness_speed.png"), dpi=110)
    fig.savefig(os.path.join(RES, "roundness_speed.svg"), metadata={"Date": None})


if __name__ == "__main__":
    main()
