#!/usr/bin/python3
"""YADE's own numbers for the level-set convergence chart: for a few grains and spacings, write the case
with grainshape_export_engine_fixture (levelset_<grain>_c<cells>), load it in YADE 2023.02a (yade -n -x),
and record YADE's volume and inertia errors against the mesh next to our reproduction of its voxel rule.
usage: levelset_yade.py FIXTURE_BINARY [OUT_CSV]   (default validation/results/levelset_yade.csv)
Needs yade on PATH; the shared-sample grain is skipped when the sample is absent."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "export", "engines"))
import run_engine  # noqa: E402  (the engine tests' YADE snippet and helpers)


def main():
    fixture = os.path.abspath(sys.argv[1])
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "results", "levelset_yade.csv")
    if shutil.which("yade") is None:
        print("yade is not installed")
        return 4
    rows = []
    for grain in ("rock", "ellipsoid", "sh"):
        for cells in (5, 10, 20, 40):
            work = tempfile.mkdtemp(prefix="levelset_yade_")
            case = "levelset_%s_c%d" % (grain, cells)
            rc, text = run_engine.run([fixture, case, work], work)
            if rc == run_engine.SKIP:
                break
            if rc != 0:
                print(text)
                return 1
            want = run_engine.expected(work)
            with open(os.path.join(work, "load.py"), "w") as f:
                f.write(run_engine.YADE_LEVELSET % {"rho": 2650.0} + "\nimport sys\nsys.stdout.flush()\n")
            rc, text = run_engine.run(["yade", "-n", "-x", "load.py"], work, timeout=300)
            ls = run_engine.parse_values(text, "LS")
            if rc != 0 or len(ls) != 1:
                print(text[-3000:])
                return 1
            r = ls[0]
            h, d = want["spacing"], want["d_eq"]
            moment_err = max(abs(r[4 + i] - want["moment%d" % (i + 1)]) / want["moment%d" % (i + 1)] for i in range(3))
            rows.append({"grain": grain, "cells_per_d_eq": cells, "h_over_d_eq": "%.6g" % (h / d),
                         "yade_volume_rel_err": "%.6e" % ((r[0] - want["volume"]) / want["volume"]),
                         "yade_moment_max_rel_err": "%.6e" % moment_err,
                         "yade_minus_ours_volume": "%.3e" % ((r[0] - want["grid_volume"]) / want["grid_volume"]),
                         "yade_centroid_over_h": "%.6f" % ((r[1] ** 2 + r[2] ** 2 + r[3] ** 2) ** 0.5 / h),
                         "surface_nodes": int(r[7])})
            shutil.rmtree(work, ignore_errors=True)
            print(rows[-1])
    with open(out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
