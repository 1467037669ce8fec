"""Flatness–elongation chart (Angelidakis et al. 2022 indices) of the bundled grains with matplotlib,
written to form_chart.png (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_form.py
"""

import pathlib

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402

import grainshape as gs  # noqa: E402

grains = pathlib.Path(__file__).resolve().parent.parent / "grains"
fig, ax = plt.subplots(figsize=(5, 4.5))
for path in sorted(grains.glob("*.ply")) + sorted(grains.glob("*.stl")):
    for p in gs.read(path):
        a = gs.analyse(p, roundness=False)
        idx = a.form.form("min_volume").value.angelidakis
        ax.scatter(idx.flatness, idx.elongation)
        ax.annotate(p.name, (idx.flatness, idx.elongation), fontsize=7, xytext=(3, 3), textcoords="offset points")
ax.axhline(0.2, color="grey", lw=0.5)  # class limits of Angelidakis et al. 2022
ax.axvline(0.2, color="grey", lw=0.5)
ax.set_xlabel("flatness")
ax.set_ylabel("elongation")
ax.set_xlim(0, 0.6)
ax.set_ylim(0, 0.6)
ax.set_title("Form of the bundled grains (minimal-volume box)")
fig.tight_layout()
fig.savefig("form_chart.png", dpi=120)
print("wrote form_chart.png")
