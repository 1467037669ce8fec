#!/usr/bin/python3
"""Chart of validation/results/throughput.csv (validation/throughput.cpp + throughput_peers.py): time per
stage against faces, log-log, grainshape beside CGAL, Open3D and skimage, and the peer / grainshape ratios
(printed, and in each panel's title as the median over inputs of 10k faces or more)."""
import csv
import os
import statistics

import matplotlib
matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "grainshape"  # stable element ids: re-plotting gives the same SVG
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
RES = os.path.join(HERE, "results")

with open(os.path.join(RES, "throughput.csv")) as f:
    rows = list(csv.DictReader(f))


def family(name):
    return "icosphere" if name.startswith("icosphere") else "torus" if name.startswith("torus") else name


colours = {"grainshape": "C0", "cgal": "C3", "open3d": "C2", "skimage": "C1"}
panels = [("read", "read (binary STL, welded); image: surface per label"), ("check", "topology checks"),
          ("self_intersections", "self-intersections"), ("mass_properties", "mass properties (CGAL: volume only)"),
          ("hull", "convex hull"), ("info", "`info` per particle (read, checks, mass, hull)")]
fig, axes = plt.subplots(2, 3, figsize=(15, 8.5))
for ax, (stage, title) in zip(axes.flat, panels):
    ratios = {}
    for tool, colour in colours.items():
        for fam, style in (("icosphere", "-"), ("torus", "--")):
            sel = sorted((int(r["faces"]), float(r["seconds"])) for r in rows
                         if r["stage"] == stage and r["tool"] == tool and family(r["input"]) == fam)
            if sel:
                ax.loglog(*zip(*sel), style, color=colour, marker="o", ms=3, label=f"{tool}, {fam}")
        real = [(int(r["faces"]), float(r["seconds"])) for r in rows
                if r["stage"] == stage and r["tool"] == tool and r["kind"] == "real"]
        if real:
            ax.loglog(*zip(*real), "s", color=colour, ms=6, mfc="none", label=f"{tool}, real grains")
        image_stage = {"read": "image_mesh", "info": "image_info"}.get(stage)
        img = [(int(r["faces"]), float(r["seconds"])) for r in rows
               if image_stage and r["stage"] == image_stage and r["tool"] == tool]
        if img:
            ax.loglog(*zip(*img), "*", color=colour, ms=11, label=f"{tool}, image (per label)")
        if tool != "grainshape":
            ours = {(r["input"]): float(r["seconds"]) for r in rows
                    if r["stage"] == stage and r["tool"] == "grainshape" and int(r["faces"]) >= 10000}
            theirs = [(r["input"], float(r["seconds"])) for r in rows
                      if r["stage"] == stage and r["tool"] == tool and r["input"] in ours]
            if theirs:
                ratios[tool] = statistics.median(t / ours[i] for i, t in theirs)
    ax.set_title(title + ("\n" + ", ".join(f"{t}/grainshape {v:.1f}x" for t, v in ratios.items()) if ratios else ""),
                 fontsize=9)
    ax.set_xlabel("faces")
    ax.set_ylabel("time [s]")
    ax.grid(True, which="major", lw=0.3)
axes.flat[0].legend(fontsize=7)
axes.flat[5].legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(RES, "throughput.png"), dpi=110)
fig.savefig(os.path.join(RES, "throughput.svg"), metadata={"Date": None})

# The ratios per input, for docs/core.md.
for stage, _ in panels + [("image_mesh", "")]:
    for tool in ("cgal", "open3d", "skimage"):
        ours = {r["input"]: float(r["seconds"]) for r in rows if r["stage"] == stage and r["tool"] == "grainshape"}
        for r in rows:
            if r["stage"] == stage and r["tool"] == tool and r["input"] in ours:
                print(f"{stage:20s} {tool:8s} {r['input']:26s} {int(r['faces']):9d} faces  "
                      f"{float(r['seconds']) / ours[r['input']]:7.2f}x")
