#!/usr/bin/python3
"""Pareto charts of validation/results/clump_pareto.csv (Debian's python3-matplotlib): per particle, the
surface error (clump_quality's symmetric difference / V) against the mass-property error
max(|volume error|, worst principal-moment error), one line per method through its sphere counts."""
import csv
import os

import matplotlib
matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "grainshape"
import matplotlib.pyplot as plt

RES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")
STYLE = {"optimised": ("C3", "o", "optimised (surface refinement, default)"),
         "optimised_legacy": ("C0", "s", "optimised, mass-first only (before)"),
         "fm": ("C2", "^", "Ferellec-McDowell"), "favier": ("C1", "v", "Favier"), "edt": ("C4", "D", "EDT")}


def main():
    with open(os.path.join(RES, "clump_pareto.csv")) as f:
        r = list(csv.DictReader(f))
    particles = list(dict.fromkeys(x["particle"] for x in r))
    fig, axes = plt.subplots(1, len(particles), figsize=(4.6 * len(particles), 4.4), squeeze=False)
    for a, p in zip(axes[0], particles):
        for m, (colour, marker, label) in STYLE.items():
            sel = sorted((x for x in r if x["particle"] == p and x["method"] == m), key=lambda x: int(x["spheres_asked"]))
            if not sel:
                continue
            xs = [max(float(x["mass_error"]), 1e-5) for x in sel]
            ys = [float(x["symmetric_difference"]) for x in sel]
            a.loglog(xs, ys, "-", color=colour, marker=marker, label=label)
            for x, y, s in zip(xs, ys, sel):
                a.annotate(s["spheres_asked"], (x, y), fontsize=6, xytext=(2, 2), textcoords="offset points")
        a.axhline(0.05, color="k", lw=0.6, ls="--")
        a.axvline(0.01, color="k", lw=0.6, ls=":")
        a.set_title(p, fontsize=9)
        a.set_xlabel("mass-property error max(|dV|/V, max dI/I)")
    axes[0][0].set_ylabel("symmetric difference / V (grid 128)")
    axes[0][0].legend(fontsize=6)
    fig.suptitle("clump generators: surface fit vs mass properties (labels: sphere count; dashed 0.05, dotted 1 %)", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(RES, "clump_pareto.png"), dpi=110)
    fig.savefig(os.path.join(RES, "clump_pareto.svg"), metadata={"Date": None})


if __name__ == "__main__":
    main()
