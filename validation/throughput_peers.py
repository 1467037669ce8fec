#!/usr/bin/python3
"""Peers of validation/throughput.cpp on the same files, in the same run (Debian's python3-open3d and
python3-skimage; a missing one is skipped with a note on stderr). Appends rows to the CSV that throughput
wrote (input,kind,faces,stage,tool,seconds):
  open3d  read = o3d.io.read_triangle_mesh + remove_duplicated_vertices (the weld our reader does),
          hull = TriangleMesh.compute_convex_hull (Qhull); wall time, best of 3 (1 above 300k faces);
  skimage image_mesh = skimage.measure.marching_cubes of each label's box (padded by one voxel), per label.
Usage: throughput_peers.py CSV WORK_DIR [--shared DIR] [--image IMAGE.mhd]"""
import os
import sys
import time

import numpy as np

csv_path, work = sys.argv[1], sys.argv[2]
args = dict(zip(sys.argv[3::2], sys.argv[4::2]))


def best_of(runs, f):
    best = float("inf")
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


rows = []


def row(name, kind, faces, stage, tool, seconds):
    rows.append(f"{name},{kind},{faces},{stage},{tool},{seconds:.6g}\n")
    print(f"{name:24s} {faces:9d} faces  {stage:22s} {tool:10s} {seconds:.4f} s", file=sys.stderr)


try:
    import open3d as o3d
except ImportError:
    o3d = None
    print("throughput_peers: no open3d (Debian python3-open3d): its rows are skipped", file=sys.stderr)

if o3d is not None:
    files = [(os.path.join(work, f), f[:-4], "synthetic") for f in sorted(os.listdir(work)) if f.endswith(".stl")]
    shared = args.get("--shared")
    if shared:
        for rel in ("grains/stone_flake_1.ply", "clump/Human_femur.stl", "synthetic_grains/rock_000.ply"):
            p = os.path.join(shared, rel)
            if os.path.exists(p):
                files.append((p, os.path.splitext(os.path.basename(p))[0], "real"))
    for path, name, kind in files:
        def load():
            m = o3d.io.read_triangle_mesh(path)
            m.remove_duplicated_vertices()
            return m
        mesh = load()
        faces = len(mesh.triangles)
        runs = 1 if faces > 300000 else 3
        row(name, kind, faces, "read", "open3d", best_of(runs, load))
        row(name, kind, faces, "hull", "open3d", best_of(runs, lambda: mesh.compute_convex_hull()))

image = args.get("--image")
if image:
    try:
        from skimage.measure import marching_cubes
        from scipy.ndimage import find_objects
    except ImportError:
        marching_cubes = None
        print("throughput_peers: no skimage/scipy: the image rows are skipped", file=sys.stderr)
    if marching_cubes is not None:
        header = {}
        with open(image) as f:
            for line in f:
                if "=" in line:
                    k, v = line.split("=", 1)
                    header[k.strip()] = v.strip()
        dims = [int(x) for x in header["DimSize"].split()]
        dtype = {"MET_UCHAR": "<u1", "MET_USHORT": "<u2", "MET_UINT": "<u4"}[header["ElementType"]]
        raw = os.path.join(os.path.dirname(image), header["ElementDataFile"])
        labels = np.fromfile(raw, dtype=dtype).reshape(dims[2], dims[1], dims[0])
        boxes = find_objects(labels)
        faces, t0 = 0, time.perf_counter()
        count = 0
        for index, box in enumerate(boxes):
            if box is None:
                continue
            box = tuple(slice(max(s.start - 1, 0), s.stop + 1) for s in box)
            mask = np.pad(labels[box] == index + 1, 1).astype(np.float32)
            verts, tris, _, _ = marching_cubes(mask, 0.5)
            faces += len(tris)
            count += 1
        seconds = time.perf_counter() - t0
        name = f"{os.path.splitext(os.path.basename(image))[0]} ({count} labels)"
        row(name, "image", faces // count, "image_mesh", "skimage", seconds / count)

with open(csv_path, "a") as f:
    f.writelines(rows)
