#!/usr/bin/env python3
"""Writes synthetic_sample.mhd + .zraw: a labelled 3-D image of 216 synthetic grains (CC0, made by this
script; deterministic). Each grain is a voxelised ellipsoid, randomly oriented, in its own 18-voxel cell
of a 6 x 6 x 6 lattice (so no two touch), with semi-axes a >= b >= c drawn so that the sample spans the
Zingg classes and a range of sizes (a lognormal equivalent diameter): a small micro-CT-like sample for the
README's report and the sample-run tests. Labels 1..216 in lattice order, background 0, uint16, voxel
size 0.05 mm. Usage: make_synthetic_sample.py [OUT_DIR]"""
import math
import random
import sys
import zlib

import numpy as np

out = sys.argv[1] if len(sys.argv) > 1 else "."
cells, cell = 6, 18
n = cells * cell
rng = random.Random(20261221)
image = np.zeros((n, n, n), dtype=np.uint16)  # indexed [z, y, x]
z, y, x = np.mgrid[0:cell, 0:cell, 0:cell].astype(float)
label = 0
for k in range(cells):
    for j in range(cells):
        for i in range(cells):
            label += 1
            d_eq = min(15.5, max(9.5, math.exp(rng.gauss(math.log(12.0), 0.15))))  # voxels
            flat = rng.uniform(0.45, 1.0)   # c / b
            elong = rng.uniform(0.45, 1.0)  # b / a
            a = d_eq / 2 / (flat * elong * elong) ** (1 / 3)
            b, c = a * elong, a * elong * flat
            a = min(a, cell / 2 - 0.8)
            # a random rotation (uniform on SO(3), from a random unit quaternion)
            q = np.array([rng.gauss(0, 1) for _ in range(4)])
            q /= np.linalg.norm(q)
            w, qx, qy, qz = q
            R = np.array([[1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - w * qz), 2 * (qx * qz + w * qy)],
                          [2 * (qx * qy + w * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - w * qx)],
                          [2 * (qx * qz - w * qy), 2 * (qy * qz + w * qx), 1 - 2 * (qx * qx + qy * qy)]])
            centre = (cell - 1) / 2 + np.array([rng.uniform(-0.5, 0.5) for _ in range(3)])
            p = np.stack([x - centre[0], y - centre[1], z - centre[2]], axis=-1) @ R  # body frame
            inside = (p[..., 0] / a) ** 2 + (p[..., 1] / b) ** 2 + (p[..., 2] / c) ** 2 <= 1
            image[k * cell:(k + 1) * cell, j * cell:(j + 1) * cell, i * cell:(i + 1) * cell][inside] = label
raw = zlib.compress(image.astype("<u2").tobytes(), 9)
with open(f"{out}/synthetic_sample.zraw", "wb") as f:
    f.write(raw)
with open(f"{out}/synthetic_sample.mhd", "w") as f:
    f.write("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
            f"CompressedData = True\nCompressedDataSize = {len(raw)}\nElementSpacing = 0.05 0.05 0.05\n"
            f"DimSize = {n} {n} {n}\nElementType = MET_USHORT\nElementDataFile = synthetic_sample.zraw\n")
print(f"{out}/synthetic_sample.mhd: {label} grains, {n}^3 voxels, {len(raw)} bytes compressed")
