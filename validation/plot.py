#!/usr/bin/python3
"""Draw the validation charts from the CSV files in validation/results/ (Debian's python3-matplotlib)."""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "grainshape"  # stable element ids: re-plotting gives the same SVG
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
RES = os.path.join(HERE, "results")


def save(fig, stem):
    fig.savefig(os.path.join(RES, stem + ".png"), dpi=110)
    fig.savefig(os.path.join(RES, stem + ".svg"), metadata={"Date": None})


def rows(name):
    with open(os.path.join(RES, name)) as f:
        return list(csv.DictReader(f))


def mass_properties():
    r = rows("mass_properties_accuracy.csv")
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for placement, style in (("origin", "-"), ("far", "--")):
        for method, colour in (("double", "C0"), ("exact", "C1")):
            sel = [x for x in r if x["placement"] == placement and x["method"] == method]
            faces = [int(x["faces"]) for x in sel]
            a.loglog(faces, [float(x["seconds"]) for x in sel], style, color=colour, marker="o",
                     label=f"{method}, {placement}")
        sel = [x for x in r if x["placement"] == placement and x["method"] == "double"]
        faces = [int(x["faces"]) for x in sel]
        b.loglog(faces, [max(float(x["volume_rel_err"]), 1e-18) for x in sel], style, marker="o",
                 label=f"volume, {placement}")
        b.loglog(faces, [max(float(x["inertia_rel_err"]), 1e-18) for x in sel], style, marker="s",
                 label=f"inertia, {placement}")
    a.set_xlabel("faces"); a.set_ylabel("time [s]"); a.legend(); a.set_title("mass properties: time")
    b.axhline(1e-12, color="k", lw=0.8); b.set_xlabel("faces"); b.set_ylabel("relative error vs exact (0 drawn at 1e-18)")
    b.legend(); b.set_title("double vs exact (GMP); far = +(1e6,-2e6,3e6)")
    fig.tight_layout(); save(fig, "mass_properties_accuracy")


def convex_hull():
    r = rows("convex_hull_cost.csv")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    kernels = (("grainshape quickhull", "C2"), ("grainshape cgal", "C3"), ("Epick", "C0"), ("Epeck", "C1"))
    for a, shape in zip(axes, ("icosphere", "torus", "gaussian")):
        for kernel, colour in kernels:
            sel = [x for x in r if x["kernel"] == kernel and x["shape"] == shape]
            if sel:
                a.loglog([int(x["points"]) for x in sel], [float(x["seconds"]) for x in sel], "-", color=colour,
                         marker="o", label=kernel)
        a.set_xlabel("points"); a.set_title(shape + {"icosphere": " (all on the hull)", "torus": " (about half inside)",
                                                      "gaussian": " (almost all inside)"}[shape])
    axes[0].set_ylabel("time [s], best of 3"); axes[0].legend()
    fig.tight_layout(); save(fig, "convex_hull_cost")


def obb_benchmark():
    r = rows("obb_benchmark.csv")
    methods = ["min_volume", "cgal", "inertia", "pca", "aabb", "min_area", "min_edge_sum", "min_volume_unlimited"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    for i, m in enumerate(methods):
        sel = [x for x in r if x["method"] == m and int(x["hull_vertices"]) > 0]
        a.loglog([int(x["hull_vertices"]) for x in sel], [max(float(x["seconds"]), 1e-7) for x in sel],
                 "o", color=f"C{i}", label=m, ms=4)
    a.set_xlabel("convex hull vertices"); a.set_ylabel("time [s]"); a.legend(fontsize=8)
    a.set_title("OBB: time per method (includes the hull)")
    labelled = [x for x in r if x["method"] == "min_volume"]
    names = [f'{x["corpus"]}/{x["name"]}' for x in labelled]
    # min_volume's own excess is non-zero only where its work budget ran out (against the unlimited run).
    width = 0.8 / 6
    for i, m in enumerate(["min_volume", "cgal", "inertia", "pca", "aabb", "min_area"]):
        ex = []
        for x in labelled:
            hit = [y for y in r if y["method"] == m and y["corpus"] == x["corpus"] and y["name"] == x["name"]]
            ex.append(100 * max(float(hit[0]["excess"]), 0) if hit and hit[0]["excess"] else float("nan"))
        b.bar([k + (i - 2.5) * width for k in range(len(names))], ex, width, color=f"C{i}", label=m)
    b.set_yscale("symlog", linthresh=0.01)
    b.set_xticks(range(len(names))); b.set_xticklabels(names, rotation=90, fontsize=5)
    b.set_ylabel("volume excess over the proven minimum [%]"); b.legend(fontsize=8)
    b.set_title("OBB volume excess over the exact minimum")
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(RES, f"obb_benchmark.{ext}"), dpi=110)


def ellipsoid_benchmark():
    """Fitted ellipsoids: time vs hull size, box-volume excess over min_volume vs time, axis error."""
    r = rows("ellipsoid_benchmark.csv")
    methods = ["lsq", "inertia", "mvee"]
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(16, 4.8))
    for i, m in enumerate(methods):
        ok = [x for x in r if x["method"] == m and not x["error"] and int(x["hull_vertices"]) > 0]
        a.loglog([int(x["hull_vertices"]) for x in ok], [max(float(x["cpu_seconds"]), 1e-7) for x in ok], "o",
                 color=f"C{i}", label=m, ms=4)
        ex = [x for x in ok if x["box_excess"]]
        b.semilogx([max(float(x["cpu_seconds"]), 1e-7) for x in ex], [100 * float(x["box_excess"]) for x in ex], "o",
                   color=f"C{i}", label=m, ms=4)
        failed = [x for x in r if x["method"] == m and x["error"]]
        if failed:
            b.plot([], [], " ", label=f"{m}: refused {len(failed)} inputs")
    a.set_xlabel("convex hull vertices"); a.set_ylabel("CPU time [s] (hull included)"); a.legend(fontsize=8)
    a.set_title("ellipsoid fits: time")
    b.set_yscale("symlog", linthresh=0.1)
    b.set_xlabel("CPU time [s]"); b.set_ylabel("axes box vs min_volume box: excess [%]")
    b.legend(fontsize=7); b.set_title("accuracy vs time as a dimension source")
    known = [x for x in r if x["axis_error"]]
    names = list(dict.fromkeys(f'{x["corpus"]}/{x["name"]}' for x in known))
    width = 0.8 / len(methods)
    for i, m in enumerate(methods):
        vals = []
        for nm in names:
            hit = [x for x in known if f'{x["corpus"]}/{x["name"]}' == nm and x["method"] == m]
            vals.append(max(float(hit[0]["axis_error"]), 1e-16) if hit else float("nan"))
        c.bar([k + (i - 1) * width for k in range(len(names))], vals, width, color=f"C{i}", label=m)
    c.set_yscale("log"); c.set_xticks(range(len(names))); c.set_xticklabels(names, rotation=90, fontsize=6)
    c.set_ylabel("max relative error of a, b, c"); c.legend(fontsize=8)
    c.set_title("tessellated known ellipsoids: semi-axis error")
    fig.tight_layout(); save(fig, "ellipsoid_benchmark")


def roughness_filter_speed():
    """Areal Gaussian filter (ISO 16610-61, separable FFTW / convolution) and areal parameters: CPU time vs map size."""
    r = rows("roughness_filter_speed.csv")
    t = "cpu_seconds" if r and "cpu_seconds" in r[0] else "seconds"
    fig, a = plt.subplots(figsize=(6.5, 4.8))
    for edge, style in (("renormalise", "-"), ("periodic", "--")):
        for lc, colour in (("25", "C0"), ("250", "C1")):
            sel = [x for x in r if x["what"] == "filter" and x["edge"] == edge and x["lambda_c_over_dx"] == lc]
            a.loglog([int(x["points"]) for x in sel], [float(x[t]) for x in sel], style, color=colour,
                     marker="o", label=f"filter, {edge}, λc = {lc} dx")
    sel = [x for x in r if x["what"] == "filter_convolution" and x["edge"] == "renormalise" and x["lambda_c_over_dx"] == "250"]
    a.loglog([int(x["points"]) for x in sel], [float(x[t]) for x in sel], "-.", color="C4", marker="x",
             label="convolution forced, renormalise, λc = 250 dx")
    sel = [x for x in r if x.get("what") == "filter_threads" and x["edge"] == "renormalise" and x["lambda_c_over_dx"] == "250"]
    if sel:
        a.loglog([int(x["points"]) for x in sel], [float(x["seconds"]) for x in sel], ":", color="C5", marker="^",
                 label=f"wall clock, {sel[0]['threads']} threads (same bits), renormalise, λc = 250 dx")
    for what, colour in (("parameters", "C2"), ("parameters_with_acf", "C3")):
        sel = [x for x in r if x["what"] == what]
        a.loglog([int(x["points"]) for x in sel], [float(x[t]) for x in sel], ":", color=colour, marker="s",
                 label=what.replace("_", " "))
    a.axhline(1.0, color="k", lw=0.6)
    a.set_xlabel("points (256² … 4096²)"); a.set_ylabel("CPU time [s] (std::clock, all threads)"); a.legend(fontsize=6.5)
    a.set_title("roughness: Gaussian filter and parameters (shared 2-core machine)", fontsize=9)
    fig.tight_layout(); save(fig, "roughness_filter_speed")


def robust_filter_speed():
    """Robust Gaussian regression filter (ISO 16610-71) of orders 0-2: CPU time per pass and per call, 256² and 512²."""
    r = rows("robust_filter_speed.csv")
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for size, style in (("256", "--"), ("512", "-")):
        for lc, colour in (("25", "C0"), ("50", "C1"), ("128", "C2")):
            sel = [x for x in r if x["size"] == size and x["lambda_c_over_dx"] == lc and x["what"] == "robust"]
            a.plot([int(x["order"]) for x in sel], [float(x["cpu_seconds_per_pass"]) for x in sel], style, color=colour,
                   marker="o", label=f"{size}², λc = {lc} dx")
            b.plot([int(x["order"]) for x in sel], [float(x["cpu_seconds"]) for x in sel], style, color=colour,
                   marker="o", label=f"{size}², λc = {lc} dx (iterations: {', '.join(x['iterations'] for x in sel)})")
    a.set_yscale("log"); b.set_yscale("log")
    for ax in (a, b):
        ax.set_xticks([0, 1, 2]); ax.set_xlabel("regression order")
    a.set_ylabel("CPU s per regression pass (one thread)"); a.legend(fontsize=7)
    b.set_ylabel("CPU s per robust filter call (to convergence)"); b.legend(fontsize=6.5)
    a.set_title("per pass (cpu / (iterations + 1))", fontsize=9); b.set_title("whole robust filter", fontsize=9)
    fig.tight_layout(); save(fig, "robust_filter_speed")


def form_stability():
    """Form indices per dimension source: spread under rotation, drift under noise, convergence; and
    every index under rotation, noise, decimation and refinement (form_stability_indices)."""
    r = rows("form_stability.csv")
    sources = list(dict.fromkeys(x["source"] for x in r if x["source"] != "surface"))
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(16, 4.8))
    shapes = list(dict.fromkeys(x["shape"] for x in r if x["experiment"] == "rotation"))
    width = 0.8 / len(sources)

    def get(exp, sh, src, index, param=None):
        return [float(y["delta"]) for y in r if y["experiment"] == exp and y["shape"] == sh and y["source"] == src
                and y["index"] == index and (param is None or float(y["parameter"]) == param)]

    for k, src in enumerate(sources):
        vals = []
        for sh in shapes:
            x = get("rotation", sh, src, "angelidakis_flatness") + get("rotation", sh, src, "angelidakis_elongation")
            x = [v for v in x if v == v]
            vals.append(max(max(x), 1e-16) if x else float("nan"))
        a.bar([i + k * width for i in range(len(shapes))], vals, width, label=src)
    a.set_yscale("log"); a.set_xticks([i + 0.4 for i in range(len(shapes))]); a.set_xticklabels(shapes, rotation=30, fontsize=7)
    a.set_ylabel("max spread of Angelidakis fl, el over 12 rotations"); a.legend(fontsize=6, ncol=2)
    a.set_title("rotation: where PCA/inertia/aabb are ill-posed (cube, sphere)")
    levels = sorted({float(x["parameter"]) for x in r if x["experiment"] == "noise"})
    for src in sources:
        ys = []
        for lv in levels:
            x = [get("noise", sh, src, "angelidakis_flatness", lv)[0] + get("noise", sh, src, "angelidakis_elongation", lv)[0]
                 for sh in shapes if sh not in ("cube", "sphere") and get("noise", sh, src, "angelidakis_flatness", lv)]
            x = [v for v in x if v == v]
            ys.append(sum(x) / len(x) if x else float("nan"))
        b.loglog([100 * lv for lv in levels], ys, marker="o", label=src)
    b.set_xlabel("vertex noise [% of diagonal]"); b.set_ylabel("mean |Δfl| + |Δel| (cube, sphere excluded)")
    b.legend(fontsize=6); b.set_title("noise")
    for src in sources:
        x = [y for y in r if y["experiment"] == "refine" and y["source"] == src and y["index"] == "dimensions"]
        c.loglog([float(y["seconds"]) for y in x], [max(float(y["delta"]), 1e-16) for y in x], marker="o", label=src)
    c.set_xlabel("time [s]"); c.set_ylabel("max rel. error of S, I, L vs ideal 2, 4, 6")
    c.legend(fontsize=6); c.set_title("ellipsoid 3x2x1, 80–20k faces: accuracy vs time")
    fig.tight_layout(); save(fig, "form_stability")

    # Every index x every source: four heat maps.
    allsrc = sources + ["surface"]
    indices = list(dict.fromkeys(x["index"] for x in r if x["index"] != "dimensions"))
    ill = ("cube", "sphere")  # every orientation is principal: PCA/inertia/AABB frames are arbitrary there

    def summary(exp, src, index, param=None, shapes_used=None, how=max):
        x = [float(y["delta"]) for y in r if y["experiment"] == exp and y["source"] == src and y["index"] == index
             and (param is None or abs(float(y["parameter"]) - param) < 1e-12)
             and (shapes_used is None or y["shape"] in shapes_used)]
        x = [v for v in x if v == v]
        return how(x) if x else float("nan")

    def mean(x):
        return sum(x) / len(x)

    regular = [sh for sh in shapes if sh not in ill]

    def decimated(src, index):
        # Per shape the level nearest a quarter of its faces (the levels are F/2, F/4, ...).
        x = []
        for sh in regular:
            p = sorted({float(y["parameter"]) for y in r if y["experiment"] == "decimate" and y["shape"] == sh})
            if len(p) >= 2:
                x.append(summary("decimate", src, index, p[-2], [sh]))
        x = [v for v in x if v == v]
        return mean(x) if x else float("nan")

    panels = (
        ("rotation: max spread over 12 poses (all shapes)", lambda s, i: summary("rotation", s, i)),
        ("noise 1 % of diagonal: mean |Δ| (cube, sphere excluded)", lambda s, i: summary("noise", s, i, 0.01, regular, mean)),
        ("decimation to 1/4 of the faces: mean |Δ| (cube, sphere excl.)", lambda s, i: decimated(s, i)),
        ("refinement: |error| vs the ideal ellipsoid at 1,280 faces", lambda s, i: summary("refine", s, i, 1280.0)),
    )
    import math
    fig, axes = plt.subplots(1, 4, figsize=(22, 8), sharey=True, constrained_layout=True)
    for ax, (title, f) in zip(axes, panels):
        M = [[f(s, i) for s in allsrc] for i in indices]
        L = [[math.log10(max(v, 1e-16)) if v == v else float("nan") for v in row] for row in M]
        im = ax.imshow(L, cmap="viridis", vmin=-16, vmax=0, aspect="auto")
        ax.set_xticks(range(len(allsrc))); ax.set_xticklabels(allsrc, rotation=60, fontsize=7)
        ax.set_yticks(range(len(indices))); ax.set_yticklabels(indices, fontsize=8)
        for yi, row in enumerate(M):
            for xi, v in enumerate(row):
                if v == v:
                    ax.text(xi, yi, f"{v:.0e}" if v > 0 else "0", ha="center", va="center", fontsize=5,
                            color="w" if L[yi][xi] < -6 else "k")
                else:
                    ax.text(xi, yi, "–", ha="center", va="center", fontsize=6)
        ax.set_title(title, fontsize=9)
    fig.colorbar(im, ax=axes, shrink=0.8, pad=0.01, label="log10 of the change (classes: fraction of trials that change class)")
    save(fig, "form_stability_indices")


def clump_accuracy():
    """Clump generators: |volume error| and worst principal-moment error vs sphere count, and time."""
    r = rows("clump_accuracy.csv")
    particles = sorted({x["particle"] for x in r}, key=lambda p: (p != "ellipsoid_3x2x1", p))
    series = (("favier", "min", "C0", "o"), ("fm", "seed1", "C1", "s"), ("fm", "seed2", "C1", "^"),
              ("edt", "div50", "C2", "o"), ("edt", "div10", "C2", "x"), ("optimised", "default", "C3", "D"))
    fig, axes = plt.subplots(len(particles), 3, figsize=(14, 3.4 * len(particles)), squeeze=False)
    for row_axes, p in zip(axes, particles):
        a, b, c = row_axes
        for method, variant, colour, marker in series:
            sel = [x for x in r if x["particle"] == p and x["method"] == method and x["variant"] == variant]
            if not sel:
                continue
            n = [int(x["spheres"]) for x in sel]
            lab = f"{method} {variant}"
            ls = "--" if variant in ("seed2", "div10") else "-"
            a.loglog(n, [max(abs(float(x["volume_error"])), 1e-5) for x in sel], ls, color=colour, marker=marker, label=lab)
            b.loglog(n, [max(float(x["moment_error_max"]), 1e-5) for x in sel], ls, color=colour, marker=marker, label=lab)
            c.loglog(n, [float(x["seconds"]) for x in sel], ls, color=colour, marker=marker, label=lab)
        if p == "ellipsoid_3x2x1":
            a.plot([10], [0.33], "k*", ms=12, label="CLUMP EDT, 10 spheres (-33%)")
        a.axhline(0.05, color="k", lw=0.6); b.axhline(0.10, color="k", lw=0.6)
        a.set_title(f"{p}: |volume error| (exact union)"); b.set_title(f"{p}: max principal-moment error")
        c.set_title(f"{p}: generation time [s]")
        for ax in row_axes:
            ax.set_xlabel("spheres")
        a.legend(fontsize=7)
    fig.tight_layout(); save(fig, "clump_accuracy")


def clump_union_estimators():
    """Grid and Monte-Carlo union estimates: error vs time against the exact power-cell method."""
    r = rows("clump_union_estimators.csv")
    fig, a = plt.subplots(figsize=(6, 4.2))
    for clump, style in (("clump_B", "-"), ("random_200", "--")):
        ex = [x for x in r if x["clump"] == clump and x["method"] == "exact"]
        for method, colour in (("grid", "C0"), ("monte_carlo", "C1")):
            sel = [x for x in r if x["clump"] == clump and x["method"] == method]
            a.loglog([float(x["seconds"]) for x in sel], [max(float(x["volume_error"]), 1e-9) for x in sel], style,
                     color=colour, marker="o", label=f"{method}, {clump}")
        if ex:
            a.axvline(float(ex[0]["seconds"]), color="k", ls=style, lw=0.8, label=f"exact, {clump} (error ~1e-14)")
    a.set_xlabel("time [s]"); a.set_ylabel("relative volume error"); a.legend(fontsize=7)
    a.set_title("union of spheres: estimators vs exact")
    fig.tight_layout(); save(fig, "clump_union_estimators")


def curvature_accuracy():
    """Curvature estimators: error vs time and resolution (torus, ellipsoid), noise, rounded-box roundness."""
    r = rows("curvature_accuracy.csv")
    fig, axes = plt.subplots(1, 4, figsize=(20, 4.6))
    a, b, c, d = axes
    styles = {"meyer": ("C0", "o"), "jet": ("C1", "s")}
    for est, (colour, marker) in styles.items():
        for study, ls in (("torus", "-"), ("ellipsoid", "--")):
            sel = [x for x in r if x["study"] == study and x["estimator"] == est]
            a.loglog([int(x["faces"]) for x in sel], [float(x["rms_H"]) for x in sel], ls, color=colour,
                     marker=marker, label=f"{est} {study} H")
            a.loglog([int(x["faces"]) for x in sel], [float(x["rms_K"]) for x in sel], ls, color=colour,
                     marker=marker, alpha=0.4, label=f"{est} {study} K")
            b.loglog([float(x["seconds"]) for x in sel], [float(x["rms_H"]) for x in sel], ls, color=colour,
                     marker=marker, label=f"{est} {study}")
    a.set_xlabel("faces"); a.set_ylabel("rms relative error"); a.legend(fontsize=6)
    a.set_title("torus R=3 r=1 (thesis: 60k faces), ellipsoid 2x1.5x1")
    b.set_xlabel("time [s]"); b.set_ylabel("rms relative error of H"); b.legend(fontsize=6)
    b.set_title("accuracy vs time")
    for est, (colour, marker) in styles.items():
        sel = [x for x in r if x["study"] == "noise" and x["estimator"] == est and float(x["parameter"]) > 0]
        c.loglog([100 * float(x["parameter"]) for x in sel], [float(x["rms_H"]) for x in sel], color=colour,
                 marker=marker, label=f"{est} H")
        c.loglog([100 * float(x["parameter"]) for x in sel], [float(x["rms_K"]) for x in sel], "--", color=colour,
                 marker=marker, label=f"{est} K")
    c.set_xlabel("vertex noise [% of mean edge]"); c.set_ylabel("rms relative error"); c.legend(fontsize=6)
    c.set_title("noise, ellipsoid 5,120 faces")
    meshes = list(dict.fromkeys(x["mesh"] for x in r if x["study"] == "wadell"))
    for k, mesh in enumerate(meshes):
        for est, ls in (("jet", "-"), ("meyer", ":")):
            sel = [x for x in r if x["study"] == "wadell" and x["estimator"] == est and x["mesh"] == mesh]
            d.plot([float(x["parameter"]) for x in sel], [float(x["value"]) for x in sel], ls, color=f"C{k}",
                   marker="o", ms=3, label=f"{est} {mesh.replace('rounded_box_', '')}")
    d.plot([0, 1], [0, 1], "k", lw=0.6, label="exact 2ρ/c")
    d.set_xlabel("ρ (c = 2, R_in = 1)"); d.set_ylabel("Wadell roundness"); d.legend(fontsize=6, ncol=2)
    d.set_title("rounded boxes 2.4x2.2x2, n per side")
    fig.tight_layout(); save(fig, "curvature_accuracy")


def image_noise_blur(name="image_noise_blur", order="noise added after the blur"):
    """Thesis example 3: form of a voxelised, blurred, noisy, re-thresholded ellipsoid vs the analytic one."""
    r = rows(name + ".csv")
    quantities = (("convexity", "convexity V/V_hull"), ("krumbein_sphericity", "Krumbein sphericity"),
                  ("kf_flatness", "Kong–Fonseca flatness"), ("kf_elongation", "Kong–Fonseca elongation"))
    sources = (("min_volume", "-", "o", "min-volume box"), ("ellipsoid_lsq", "--", "s", "LSQ ellipsoid"),
               ("ellipsoid_mvee", ":", "^", "MVEE"))
    blurs = sorted({float(x["blur_sigma"]) for x in r if float(x["blur_sigma"]) > 0})
    thesis = {1.0: 0.075, 3.0: 0.15, 5.0: 0.20}
    fig, axes = plt.subplots(1, 4, figsize=(19, 4.6))
    for ax, (q, title) in zip(axes, quantities):
        for k, sb in enumerate(blurs):
            colour = f"C{k}"
            for src, ls, marker, label in sources:
                if q == "convexity" and src != "min_volume":
                    continue
                want = "-" if q == "convexity" else src
                sel = [x for x in r if x["quantity"] == q and x["source"] == want and float(x["blur_sigma"]) == sb]
                if not sel:
                    continue
                lab = f"σ_blur {sb:g}" + ("" if q == "convexity" else f", {label}")
                ax.semilogy([float(x["noise_sigma"]) for x in sel], [max(float(x["abs_error"]), 1e-6) for x in sel], ls,
                            color=colour, marker=marker, ms=4, label=lab)
            ax.axhline(thesis[sb], color=colour, lw=0.7, ls="-.")
        clean = [x for x in r if x["quantity"] == q and float(x["blur_sigma"]) == 0 and x["source"] in ("-", "min_volume")]
        if clean:
            ax.axhline(max(float(clean[0]["abs_error"]), 1e-6), color="k", lw=0.7, ls=":", label="no blur, no noise")
        ax.set_xlabel("σ_noise (fraction of the intensity range)")
        ax.set_ylabel("|error| vs analytic ellipsoid (1e-6 drawn for 0)")
        ax.set_title(title + " (dash-dot: thesis bound per σ_blur)", fontsize=9)
        ax.legend(fontsize=5.5, ncol=1 if q == "convexity" else 2)
    fig.suptitle(f"ellipsoid 300×150×210 voxels, rotated, Gaussian blur and noise ({order}), threshold 0.5, largest component"
                 + ("" if "staircase" in order else "; smooth surface"),
                 fontsize=10)
    fig.tight_layout(); save(fig, name)


def image_noise_blur_before():
    """The same study with the noise added to the binary image before the blur."""
    image_noise_blur("image_noise_blur_before", "noise added before the blur")


def image_noise_blur_staircase():
    """The study on the staircase surface (SurfaceMethod::Staircase), as measured before the smooth one."""
    image_noise_blur("image_noise_blur_staircase", "noise added after the blur; staircase surface")


def image_noise_blur_before_staircase():
    image_noise_blur("image_noise_blur_before_staircase", "noise added before the blur; staircase surface")


def roughness_agreement():
    """Roughness parameters vs Gwyddion (recorded and live), SurfaceTopography, SHAPE and closed forms."""
    r = rows("roughness_agreement.csv")
    tol = "tolerance" if "tolerance" in r[0] else "printed_precision"
    ok = "within_tolerance" if "within_tolerance" in r[0] else "within_printed"
    fig, a = plt.subplots(figsize=(8.5, 0.2 * len(r) + 1.6))
    y = list(range(len(r)))[::-1]
    diffs = [max(abs(float(x["relative_difference"])), 1e-17) for x in r]
    precs = [max(float(x[tol]), 1e-17) for x in r]
    colours = ["C0" if x[ok] == "yes" else "C3" for x in r]
    a.barh(y, diffs, color=colours, height=0.6, label="|ours − reference| / |reference| (0 drawn at 1e-17)")
    a.plot(precs, y, "k|", ms=8, mew=1.5, label="tolerance: ½ unit of the printed last digit; 1e-12 closed form / live")
    a.set_xscale("log")
    a.set_yticks(y)
    a.set_yticklabels([f'{x["surface"]} · {x["source"]} · {x["parameter"]}' for x in r], fontsize=5.5)
    a.set_xlabel("relative difference")
    a.legend(fontsize=7, loc="lower right")
    a.set_title("roughness: agreement with published and live values\n(blue: within tolerance)", fontsize=8)
    fig.tight_layout(); save(fig, "roughness_agreement")


def _ternary_cells(n):
    """Triangles (3 x (x, y)) of the n² ternary cells in the numbering of shape_distribution.h."""
    import math
    def xy(f, e, c):
        return (e + c / 2, math.sqrt(3) / 2 * c)
    cells = []
    for k in range(n):
        for pos in range(2 * (n - k) - 1):
            j = pos // 2
            if pos % 2 == 0:
                i = n - 1 - k - j
                v = [(i + 1, j, k), (i, j + 1, k), (i, j, k + 1)]
            else:
                i = n - 2 - k - j
                v = [(i + 1, j + 1, k), (i + 1, j, k + 1), (i, j + 1, k + 1)]
            cells.append([xy(a / n, b / n, c / n) for a, b, c in v])
    return cells


def shape_distribution_matching():
    """Thesis ch. 6: ternary histograms of originals, simplified and matched samples; TV and EMD per case."""
    import math
    from matplotlib.patches import Polygon
    from matplotlib.collections import PatchCollection
    bins = rows("shape_distribution_matching_bins.csv")
    parts = rows("shape_distribution_matching_particles.csv")
    summ = rows("shape_distribution_matching.csv")
    n = round(math.sqrt(len([x for x in bins if x["set"] == "original"])))
    cells = _ternary_cells(n)
    fig, axes = plt.subplots(2, 4, figsize=(19, 8.6), constrained_layout=True)

    def xy(x):
        f, e, c = float(x["F"]), float(x["E"]), float(x["C"])
        return e + c / 2, math.sqrt(3) / 2 * c

    def heat(a, name, title, level=None, arrows=False):
        sel = [x for x in bins if x["set"] == name]
        total = sum(int(x["count"]) for x in sel)
        freq = [int(x["count"]) / total for x in sel]
        import numpy as np
        cmap = plt.get_cmap("viridis").copy(); cmap.set_bad("0.93")
        pc = PatchCollection([Polygon(t, closed=True) for t in cells], cmap=cmap, edgecolor="w", lw=0.6)
        pc.set_array(np.ma.masked_equal(np.array(freq), 0)); pc.set_clim(0, 0.25)
        a.add_collection(pc)
        for t, q in zip(cells, freq):
            if q > 0:
                cx = sum(p[0] for p in t) / 3; cy = sum(p[1] for p in t) / 3
                a.text(cx, cy, f"{round(q * total)}", ha="center", va="center", fontsize=6,
                       color="w" if q < 0.15 else "k")
        if level:
            orig = {x["grain"]: xy(x) for x in parts if x["level"] == "original"}
            sim = [x for x in parts if x["level"] == level]
            for x in sim:
                px, py = xy(x)
                used = int(x["times_selected"])
                if arrows:
                    ox, oy = orig[x["grain"]]
                    a.annotate("", (px, py), (ox, oy), arrowprops=dict(arrowstyle="->", color="r", lw=0.5))
                else:
                    a.plot(px, py, "o", ms=1.5 + 1.2 * used, mfc="none" if used == 0 else "r", mec="r", mew=0.5,
                           alpha=0.75)
        a.plot([0, 1, 0.5, 0], [0, 0, math.sqrt(3) / 2, 0], "k", lw=0.8)
        a.text(-0.03, -0.04, "F = 1\n(flat)", fontsize=7, ha="right", va="top")
        a.text(1.03, -0.04, "E = 1\n(elongated)", fontsize=7, ha="left", va="top")
        a.text(0.5, math.sqrt(3) / 2 + 0.02, "C = 1 (compact)", fontsize=7, ha="center")
        a.set_xlim(-0.15, 1.15); a.set_ylim(-0.12, 0.95); a.set_aspect("equal"); a.axis("off")
        a.set_title(title, fontsize=9)
        return pc

    pc = heat(axes[0][0], "original", "60 synthetic grains (5,120 faces): counts per cell, n = 5")
    heat(axes[1][0], "original", "originals → 25 faces (arrows: each grain's move)", "faces_25", arrows=True)
    for row, lv in ((0, 50), (1, 25)):
        s = [x for x in summ if x["experiment"] == "synthetic_grains" and x["candidates"] == f"faces_{lv}"
             and x["bins_per_side"] == "5" and x["size_classes"] == "1" and x["replacement"] == "1"][0]
        heat(axes[row][1], f"faces_{lv}", f"all grains at {lv} faces: TV {float(s['tv_before']):.3f}, "
             f"EMD {float(s['emd_before']):.4f}")
        heat(axes[row][2], f"matched_{lv}", f"matched ({s['distinct']} distinct of 60; dot size = uses, ring = unused):\n"
             f"TV {float(s['tv_after']):.3f}, EMD {float(s['emd_after']):.4f}", f"faces_{lv}")
    fig.colorbar(pc, ax=list(axes[:, 0]), shrink=0.5, label="frequency (numbers: counts; grey: empty)", location="left")

    def label(x):
        if x["experiment"] == "sand_atlas":
            return f"{x['originals'].split('-')[0]} ← {x['candidates'].split('-')[0]}"
        tag = f"{x['candidates'].replace('faces_', '')}f n={x['bins_per_side']}"
        if x["size_classes"] != "1":
            tag += f" {x['size_classes']}cl"
        if x["replacement"] == "0":
            tag += f" noRep M={x['sample']}"
        return tag
    labels = [label(x) for x in summ]
    for a, key, title in ((axes[0][3], "tv", "total variation (joint bins)"), (axes[1][3], "emd", "earth mover's distance (ternary)")):
        w = 0.27
        ks = range(len(summ))
        a.barh([k - w for k in ks], [float(x[f"{key}_before"]) for x in summ], w, label="before (all candidates)", color="C3")
        a.barh(list(ks), [float(x[f"{key}_target"]) for x in summ], w, label="rounded targets (best possible)", color="C7")
        a.barh([k + w for k in ks], [float(x[f"{key}_after"]) for x in summ], w, label="after matching", color="C2")
        a.set_yticks(list(ks)); a.set_yticklabels(labels, fontsize=6.5); a.invert_yaxis()
        a.set_title(title + "; originals ← candidates", fontsize=9); a.legend(fontsize=7)
    fig.suptitle("Sample selection matching the Angelidakis et al. 2022 shape distribution (thesis ch. 6); "
                 "sand rows: one Sand Atlas sand's distribution matched from another's grains", fontsize=10)
    save(fig, "shape_distribution_matching")


def decimation_accuracy():
    """Decimation policies: |volume change|, Hausdorff distance and time vs face count (MeshLab/Open3D marked)."""
    r = rows("decimation_accuracy.csv")
    shapes = list(dict.fromkeys(x["shape"] for x in r))
    policies = list(dict.fromkeys(x["policy"] for x in r))
    fig, axes = plt.subplots(len(shapes), 3, figsize=(14, 3.4 * len(shapes)), squeeze=False)
    for row_axes, s in zip(axes, shapes):
        a, b, c = row_axes
        for k, p in enumerate(policies):
            sel = sorted((x for x in r if x["shape"] == s and x["policy"] == p), key=lambda x: int(x["faces"]))
            n = [int(x["faces"]) for x in sel]
            a.loglog(n, [max(abs(float(x["volume_change"])), 1e-12) for x in sel], "-o", color=f"C{k}", label=p)
            b.loglog(n, [float(x["hausdorff_rel"]) for x in sel], "-o", color=f"C{k}", label=p)
            c.loglog(n, [float(x["seconds"]) for x in sel], "-o", color=f"C{k}", label=p)
        if s.startswith("ellipsoid"):
            a.plot([1000], [0.0043], "k*", ms=11, label="MeshLab quadric (-0.43%)")
            a.plot([1000], [0.0177], "kX", ms=9, label="Open3D quadric (-1.77%)")
        inp = sel[0]["input_faces"] if sel else "?"
        a.set_title(f"{s} ({inp} F): |dV/V| (1e-12: none)", fontsize=10)
        b.set_title(f"{s}: Hausdorff / eq. diameter", fontsize=10)
        c.set_title(f"{s}: time [s] (shared machine)", fontsize=10)
        for ax in row_axes:
            ax.set_xlabel("faces")
        a.legend(fontsize=7)
    fig.tight_layout(); save(fig, "decimation_accuracy")


def fidelity_sweep():
    """Thesis Table 3.3 / figs 3.5-3.8: mean |error| of form indices vs faces, OBB vs ellipsoid dimensions."""
    r = [x for x in rows("fidelity_sweep.csv") if x["set"] == "sand"]
    grains = len({x["particle"] for x in r})
    metrics = ["angelidakis.flatness", "angelidakis.elongation", "angelidakis.compactness", "zingg.flatness",
               "zingg.elongation", "krumbein_sphericity"]
    mesh_metrics = ["volume", "sphericity", "convexity", "inertia.1"]
    fig, axes = plt.subplots(2, 5, figsize=(18, 7))
    def mean_abs(sel):
        d = {}
        for x in sel:
            d.setdefault(int(x["faces"]), []).append(abs(float(x["error"])))
        levels = sorted(k for k in d if k > 0)
        return levels, [sum(d[k]) / len(d[k]) for k in levels], (sum(d[-1]) / len(d[-1]) if -1 in d else None)
    for ax, m in zip(axes.flat, metrics + mesh_metrics):
        for source, style in (("obb", "-o"), ("ellipsoid", "--s"), ("mesh", "-^")):
            sel = [x for x in r if x["metric"] == m and x["source"] == source]
            if not sel:
                continue
            n, e, hull = mean_abs(sel)
            line, = ax.semilogx(n, e, style, label={"obb": "min-volume box", "ellipsoid": "LSQ ellipsoid", "mesh": "mesh"}[source])
            if hull is not None:
                ax.axhline(hull, color=line.get_color(), lw=0.8, ls=":")
        unit = "relative" if m in ("volume", "inertia.1") else "absolute"
        ax.set_title(f"{m}: mean {unit} |error|", fontsize=10)
        ax.set_xlabel("faces (dotted: convex hull)")
        ax.legend(fontsize=7)
    fig.suptitle(f"{grains} synthetic sand grains (5,120 faces), decimated with the default policy")
    fig.tight_layout(); save(fig, "fidelity_sweep")


def fidelity_sweep_real():
    """The sweep on the real scans and reference meshes: |error| vs faces per shape, box vs ellipsoid."""
    r = rows("fidelity_sweep_real.csv")
    shapes = list(dict.fromkeys(x["particle"] for x in r))
    metrics = [("angelidakis.flatness", ("obb", "ellipsoid")), ("angelidakis.elongation", ("obb", "ellipsoid")),
               ("inertia.1", ("mesh",)), ("convexity", ("mesh",))]
    fig, axes = plt.subplots(1, len(metrics), figsize=(18, 4.2))
    for ax, (m, sources) in zip(axes, metrics):
        for k, shape in enumerate(shapes):
            for source in sources:
                sel = sorted((x for x in r if x["particle"] == shape and x["metric"] == m and x["source"] == source
                              and int(x["faces"]) > 0), key=lambda x: int(x["faces"]))
                n = [int(x["faces"]) for x in sel]
                e = [abs(float(x["error"])) if x["error"] not in ("nan", "") else float("nan") for x in sel]
                ax.loglog(n, [max(v, 1e-6) for v in e], "--s" if source == "ellipsoid" else "-o", color=f"C{k}",
                          label=f"{shape} ({'ellipsoid' if source == 'ellipsoid' else 'box' if source == 'obb' else 'mesh'})")
        ax.set_title(f"{m}: |error| (gaps: LSQ ellipsoid fit failed)", fontsize=9)
        ax.set_xlabel("faces")
    axes[0].legend(fontsize=6)
    fig.tight_layout(); save(fig, "fidelity_sweep_real")


def fidelity_selection():
    """Fewest faces within two tolerance sets vs the thesis's fixed levels: histogram and DEM cost."""
    allr = [x for x in rows("fidelity_selection.csv") if x["set"] == "sand"]
    sets = list(dict.fromkeys(x["tolerances"] for x in allr))
    fig, axes = plt.subplots(len(sets), 2, figsize=(12, 4.2 * len(sets)), squeeze=False)
    for (a, b), t in zip(axes, sets):
        r = [x for x in allr if x["tolerances"] == t]
        chosen = [int(x["selected_faces"]) for x in r if int(x["selected_faces"]) > 0]
        a.hist(chosen, bins=[2 ** (k / 2) for k in range(6, 27)], color="C0")
        a.set_xscale("log"); a.set_xlabel("selected faces"); a.set_ylabel("grains")
        for level in (500, 250, 125, 50):
            a.axvline(level, color="k", lw=0.7, ls="--")
        a.set_title(f"{len(r)} sand grains, {t} tolerances: fewest faces")
        fixed = (500, 250, 125, 50)
        passes = [sum(int(x[f"passes_{f}"]) for x in r) / len(r) for f in fixed]
        costs = [f * len(r) for f in fixed]
        b.bar([str(f) for f in fixed] + ["selected"], costs + [sum(chosen)], color=["C7"] * 4 + ["C0"])
        for k, (c, p) in enumerate(zip(costs, passes)):
            b.text(k, c, f"{100 * p:.0f}% pass", ha="center", va="bottom", fontsize=9)
        b.text(4, sum(chosen), f"{100 * len(chosen) / len(r):.0f}% pass", ha="center", va="bottom", fontsize=9)
        b.set_ylabel("total faces of the sample (DEM cost)"); b.set_xlabel("fixed level (faces) or per-grain selection")
        b.set_title(f"{t}: DEM cost vs the thesis's fixed levels")
    fig.tight_layout(); save(fig, "fidelity_selection")


def far_from_origin():
    r = rows("far_from_origin.csv")
    names = list(dict.fromkeys(x["quantity"] for x in r))
    fig, a = plt.subplots(figsize=(10, 5.5))
    markers = {"core": "o", "form": "s", "roundness": "^", "clump": "D", "fidelity": "v"}
    for i, q in enumerate(names):
        sel = [x for x in r if x["quantity"] == q and not x["error"]]
        a.loglog([float(x["offset_sizes"]) for x in sel], [max(float(x["relative_difference"]), 1e-17) for x in sel],
                 "-", marker=markers.get(sel[0]["module"], "o"), ms=4, color=plt.cm.tab20(i % 20),
                 label=f'{sel[0]["module"]}: {q}')
    k = [10.0 ** e for e in range(13)]
    a.loglog(k, [2.22e-16 * x for x in k], "k--", lw=1, label="ε·k (rounding of a position k sizes out)")
    a.set_xlabel("offset from the origin [particle sizes]")
    a.set_ylabel("|f(far) − f(origin)| / |f(origin)|  (0 drawn at 1e-17)")
    a.set_title("translation invariance: the same stored shape at the origin and k sizes away (rotated)")
    a.legend(fontsize=7, ncol=2, loc="upper left")
    fig.tight_layout(); save(fig, "far_from_origin")


def extreme_shapes():
    r = rows("extreme_shapes.csv")
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(15, 4.8))
    styles = {"needle": "-", "flake": "--"}

    def series(shape, vertices, method):
        sel = [x for x in r if x["shape"] == shape and x["vertices"] == vertices and x["method"] == method]
        ok = [x for x in sel if not x["error"]]
        bad = [float(x["aspect"]) for x in sel if x["error"]]
        return [float(x["aspect"]) for x in ok], [float(x["value"]) for x in ok], bad

    for i, v in enumerate(("162", "642", "2562")):
        for shape in ("needle", "flake"):
            x, y, _ = series(shape, v, "jet")
            a.loglog(x, y, styles[shape], marker="o", ms=3, color=f"C{i}", label=f"jet, {shape}, {v} vertices")
    x, y, _ = series("needle", "2562", "meyer")
    a.loglog(x, y, "k:", marker="s", ms=3, label="meyer (every mesh)")
    a.set_xlabel("aspect ratio a (needle a:1:1, flake a:1:a)"); a.set_ylabel("Σ K A / 4π (Gauss–Bonnet: 1)")
    a.set_title("curvature: jet on coarse anisotropic meshes"); a.legend(fontsize=7)
    for i, m in enumerate(("favier", "fm", "edt", "optimised")):
        for shape in ("needle", "flake"):
            x, y, bad = series(shape, "642", m)
            b.loglog(x, y, styles[shape], marker="o", ms=3, color=f"C{i}", label=f"{m}, {shape}")
            if bad:
                b.loglog(bad, [3e4 * 0.3 ** i] * len(bad), "x", color=f"C{i}", ms=7)
    b.axhline(1, color="k", lw=0.8)
    b.set_xlabel("aspect ratio a (642 vertices)"); b.set_ylabel("clump union volume / particle volume")
    b.set_title("clumps, 10 spheres (x at the top: refused with an error)"); b.legend(fontsize=7, ncol=2)
    for i, m in enumerate(("lsq", "mvee")):
        for shape in ("needle", "flake"):
            x, y, bad = series(shape, "642", m)
            c.semilogx(x, y, styles[shape], marker="o", ms=3, color=f"C{i}", label=f"{m}, {shape}")
            if bad:
                c.semilogx(bad, [0.9] * len(bad), "x", color=f"C{i}", ms=8, label=f"{m}, {shape}: SolverError")
    c.set_ylim(0.85, 1.05); c.set_xlabel("aspect ratio a (642 vertices)"); c.set_ylabel("fitted longest semi-axis / a")
    c.set_title("ellipsoid fits (x: refused)"); c.legend(fontsize=7)
    fig.tight_layout(); save(fig, "extreme_shapes")


def image_surfaces():
    """Label surfaces of voxelised ellipsoids against the analytic solid: every method and peer."""
    r = rows("image_surfaces.csv")
    methods = (("staircase", "C7", "x", "staircase (before)"), ("smooth", "C0", "o", "smooth (default, σ = 0.55√R in [1, 2])"),
               ("smooth_sigma1", "C9", ".", "smooth σ 1"), ("smooth_sigma1.5", "C8", ".", "smooth σ 1.5"),
               ("smooth_sigma2", "C4", ".", "smooth σ 2"), ("smooth_sigma3", "C6", ".", "smooth σ 3"),
               ("thin_plate", "C1", "s", "thin plate (Lempitsky)"), ("skimage_raw", "C3", "v", "skimage MC raw (= VTK flying edges)"),
               ("skimage_gauss1", "C5", "^", "skimage MC Gaussian σ 1"), ("vtk_flying_edges", "C2", "d", "VTK discrete flying edges"))
    panels = (("area_err", "area error", True, (0.015, 0.005)), ("volume_err", "volume error", True, (0.005,)),
              ("sphericity_err", "Wadell sphericity error", True, (0.01, 0.003)),
              ("convexity", "1 − convexity", "conv", (0.01, 0.005)), ("total_H_err", "∫H dA error (jet)", True, (0.05,)),
              ("roundness_err", "Wadell roundness error vs fine mesh", True, (0.05,)),
              ("seconds", "CPU seconds per label (ours)", "time", ()))
    fig, axes = plt.subplots(2, 4, figsize=(20, 9))
    for ax, (key, title, mode, bounds) in zip(axes.flat, panels):
        for m, colour, marker, label in methods:
            sel = [x for x in r if x["method"] == m and x[key] not in ("", "nan")]
            if not sel:
                continue
            c = [float(x["c"]) for x in sel]
            if mode == "conv":
                y = [max(1 - float(x["convexity"]), 1e-5) for x in sel]
            elif mode == "time":
                y = [float(x["seconds"]) for x in sel]
            else:
                y = [max(abs(float(x[key])), 1e-5) for x in sel]
            ax.loglog(c, y, marker, color=colour, ms=4, alpha=0.8, label=label)
        for b in bounds:
            ax.axhline(b, color="k", lw=0.7, ls="-.")
        ax.axvline(8, color="k", lw=0.5, ls=":")
        ax.axvline(20, color="k", lw=0.5, ls=":")
        ax.set_xlabel("smallest semi-axis c [voxels] (a = 2–2.5c)")
        ax.set_title(title + (" (dash-dot: targets)" if bounds else ""), fontsize=9)
    axes.flat[0].legend(fontsize=7)
    axes.flat[-1].axis("off")
    fig.suptitle("voxelised ellipsoids 5:3:2, 4:3:2 and 5:3:2 on 1×1×1.5 voxels, random orientation and offset, 2 per size: "
                 "|error| against the analytic solid (1e-5 drawn for 0)", fontsize=10)
    fig.tight_layout(); save(fig, "image_surfaces")


def inscribed_sphere_speed():
    r = rows("inscribed_sphere_speed.csv")
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    for method, colour, label in (("distance_field", "C0", "distance field (before)"),
                                  ("delaunay_bound", "C2", "Delaunay bound")):
        sel = [x for x in r if x["method"] == method and x["rotation"] == "0"]
        a.loglog([int(x["faces"]) for x in sel], [float(x["seconds"]) for x in sel], "o", ms=3, color=colour,
                 label=label)
    a.set_xlabel("faces"); a.set_ylabel("CPU seconds per grain"); a.legend(); a.set_title("time")
    key = lambda x: (x["source"], x["name"], x["rotation"])
    df = {key(x): float(x["radius"]) for x in r if x["method"] == "distance_field"}
    gains, gaps = [], []
    for x in r:
        if x["method"] != "delaunay_bound" or key(x) not in df:
            continue
        rad = float(x["radius"])
        gains.append((rad - df[key(x)]) / rad)
        gaps.append((float(x["upper_bound"]) - rad) / rad)
    order = range(len(gaps))
    b.semilogy(order, [max(g, 1e-16) for g in gaps], ".", color="C3", label="certified gap (upper − radius)/radius")
    b.semilogy(order, [max(abs(g), 1e-16) for g in gains], ".", color="C1",
               label="|radius − distance field's| / radius")
    b.set_xlabel("grain × pose"); b.set_title("accuracy"); b.legend(fontsize=8)
    fig.tight_layout(); save(fig, "inscribed_sphere_speed")


CHARTS = (
    ("mass_properties_accuracy.csv", mass_properties),
    ("convex_hull_cost.csv", convex_hull),
    ("obb_benchmark.csv", obb_benchmark),
    ("ellipsoid_benchmark.csv", ellipsoid_benchmark),
    ("roughness_filter_speed.csv", roughness_filter_speed),
    ("robust_filter_speed.csv", robust_filter_speed),
    ("form_stability.csv", form_stability),
    ("clump_accuracy.csv", clump_accuracy),
    ("clump_union_estimators.csv", clump_union_estimators),
    ("curvature_accuracy.csv", curvature_accuracy),
    ("shape_distribution_matching.csv", shape_distribution_matching),
    ("image_surfaces.csv", image_surfaces),
    ("image_noise_blur.csv", image_noise_blur),
    ("image_noise_blur_before.csv", image_noise_blur_before),
    ("image_noise_blur_staircase.csv", image_noise_blur_staircase),
    ("image_noise_blur_before_staircase.csv", image_noise_blur_before_staircase),
    ("roughness_agreement.csv", roughness_agreement),
    ("decimation_accuracy.csv", decimation_accuracy),
    ("fidelity_sweep.csv", fidelity_sweep),
    ("fidelity_sweep_real.csv", fidelity_sweep_real),
    ("fidelity_selection.csv", fidelity_selection),
    ("far_from_origin.csv", far_from_origin),
    ("extreme_shapes.csv", extreme_shapes),
    ("inscribed_sphere_speed.csv", inscribed_sphere_speed),
)

if __name__ == "__main__":
    # plot.py [CSV ...]: only the charts of those CSV files (default: every chart).
    wanted = set(sys.argv[1:])
    for name, fn in CHARTS:
        if wanted and name not in wanted:
            continue
        if os.path.exists(os.path.join(RES, name)):
            fn()
        else:
            print(f"plot.py: {name} missing; run validation/run.sh first", file=sys.stderr)
