#!/usr/bin/python3
"""Chart of validation/results/levelset_convergence.csv (Debian's python3-matplotlib): YADE's voxel
integration of a level-set grid against the mesh, by grid spacing h / d_eq."""
import csv
import os

import matplotlib
matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "grainshape"
import matplotlib.pyplot as plt

RES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")


def main():
    with open(os.path.join(RES, "levelset_convergence.csv")) as f:
        r = list(csv.DictReader(f))
    grains = sorted({x["grain"] for x in r})
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    q = sorted({float(x["h_over_d_eq"]) for x in r})
    for g in grains:
        sel = [x for x in r if x["grain"] == g]
        h = [float(x["h_over_d_eq"]) for x in sel]
        style = "-" if g.startswith("sh_") else ("--" if g.startswith("rock") else ":")
        axes[0].loglog(h, [max(abs(float(x["volume_rel_err"])), 1e-7) for x in sel], style, marker=".", label=g)
        axes[1].loglog(h, [float(x["moment_max_rel_err"]) for x in sel], style, marker=".", label=g)
        axes[2].loglog(h, [float(x["seconds"]) for x in sel], style, marker=".", label=g)
    yade = os.path.join(RES, "levelset_yade.csv")
    if os.path.exists(yade):  # YADE's own numbers (validation/levelset_yade.py) on top of our reproduction
        with open(yade) as f:
            y = list(csv.DictReader(f))
        h = [float(x["h_over_d_eq"]) for x in y]
        axes[0].loglog(h, [max(abs(float(x["yade_volume_rel_err"])), 1e-7) for x in y], "kx", ms=8, mew=1.5,
                       label="YADE 2023.02a itself (rock, ellipsoid, sh)")
        axes[1].loglog(h, [float(x["yade_moment_max_rel_err"]) for x in y], "kx", ms=8, mew=1.5,
                       label="YADE 2023.02a itself (rock, ellipsoid, sh)")
    axes[0].loglog(q, [2 * v * v for v in q], "k-", lw=2, label="engine-test tolerance 2 (h/d_eq)²")
    axes[1].loglog(q, [4 * v * v for v in q], "k-", lw=2, label="engine-test tolerance 4 (h/d_eq)²")
    axes[0].set_title("|V_grid − V_mesh| / V_mesh")
    axes[1].set_title("max over axes |I_grid − I_mesh| / I_mesh")
    axes[2].set_title("signed_distance_grid time [s]")
    for a in axes:
        a.set_xlabel("h / d_eq")
        a.invert_xaxis()
    axes[0].legend(fontsize=6)
    axes[1].legend(fontsize=6)
    fig.suptitle("YADE LevelSet (2023.02 voxel rule, smearCoeff 1.5) vs mesh; centroid is (h/2)(1,1,1) off by construction", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(RES, "levelset_convergence.png"), dpi=110)
    fig.savefig(os.path.join(RES, "levelset_convergence.svg"), metadata={"Date": None})


if __name__ == "__main__":
    main()
