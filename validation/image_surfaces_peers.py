#!/usr/bin/python3
"""Peers of grainshape's label surfaces on the images validation/image_surfaces wrote (--write-images DIR).

For every DIR/<case>.mhd (binary: 1 = grain) this writes, when the peer is installed here:
  <case>.skimage_raw.ply       skimage.measure.marching_cubes of the 0/1 image at level 0.5
  <case>.skimage_gauss1.ply    the same after scipy.ndimage.gaussian_filter(sigma = 1 voxel)
  <case>.vtk_flying_edges.ply  VTK 9.1 vtkDiscreteFlyingEdges3D (label 1), as ParaView's contour of labels
(vtkSurfaceNets3D came with VTK 9.3: Debian 12's 9.1 does not have it.) Vertices are in the image's
physical coordinates (origin + index * spacing), faces outward; CPU seconds of each peer per case go
to DIR/peer_times.csv. Debian packages: python3-skimage (with scipy), python3-vtk9.
Usage: image_surfaces_peers.py DIR
"""
import os
import sys
import time

import numpy as np


def read_mhd(path):
    head = {}
    with open(path) as f:
        for line in f:
            if "=" in line:
                k, v = line.split("=", 1)
                head[k.strip()] = v.strip()
    dims = [int(x) for x in head["DimSize"].split()]
    spacing = [float(x) for x in head.get("ElementSpacing", "1 1 1").split()]
    origin = [float(x) for x in head.get("Offset", "0 0 0").split()]
    types = {"MET_UCHAR": np.uint8, "MET_USHORT": np.uint16, "MET_UINT": np.uint32}
    raw = os.path.join(os.path.dirname(path), head["ElementDataFile"])
    data = np.fromfile(raw, dtype=types[head["ElementType"]]).reshape(dims[2], dims[1], dims[0])
    return data.transpose(2, 1, 0).astype(np.float64), np.array(spacing), np.array(origin)  # index [x, y, z]


def write_ply(path, V, F):
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
                 "property double z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (len(V), len(F))).encode())
        f.write(np.ascontiguousarray(V, dtype="<f8").tobytes())
        rec = np.zeros(len(F), dtype=[("n", "u1"), ("i", "<i4", 3)])
        rec["n"] = 3
        rec["i"] = F
        f.write(rec.tobytes())


def signed_volume(V, F):
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6


def outward(V, F):
    return F if signed_volume(V, F) > 0 else F[:, ::-1]


def skimage_peers(img, spacing, origin):
    from skimage import measure
    from scipy import ndimage
    out = {}
    t = time.process_time()
    V, F, _, _ = measure.marching_cubes(np.pad(img, 1), 0.5, spacing=tuple(spacing))
    out["skimage_raw"] = (V - spacing + origin, F, time.process_time() - t)
    t = time.process_time()
    g = ndimage.gaussian_filter(np.pad(img, 4), sigma=1.0 / (spacing / spacing.min()))
    V, F, _, _ = measure.marching_cubes(g, 0.5, spacing=tuple(spacing))
    out["skimage_gauss1"] = (V - 4 * spacing + origin, F, time.process_time() - t)
    return out


def vtk_peer(img, spacing, origin):
    import vtk
    from vtk.util import numpy_support
    t = time.process_time()
    padded = np.pad(img, 1)
    data = vtk.vtkImageData()
    data.SetDimensions(*padded.shape)
    data.SetSpacing(*spacing)
    data.SetOrigin(*(origin - spacing))
    arr = numpy_support.numpy_to_vtk(padded.transpose(2, 1, 0).ravel().astype(np.uint8), deep=True)
    data.GetPointData().SetScalars(arr)
    fe = vtk.vtkDiscreteFlyingEdges3D()
    fe.SetInputData(data)
    fe.SetValue(0, 1)
    fe.ComputeNormalsOff()
    fe.ComputeGradientsOff()
    fe.ComputeScalarsOff()
    tri = vtk.vtkTriangleFilter()
    tri.SetInputConnection(fe.GetOutputPort())
    clean = vtk.vtkCleanPolyData()  # merges the duplicate points flying edges leaves between its strips
    clean.SetInputConnection(tri.GetOutputPort())
    clean.Update()
    poly = clean.GetOutput()
    V = numpy_support.vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    F = numpy_support.vtk_to_numpy(poly.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
    return {"vtk_flying_edges": (V, F, time.process_time() - t)}


def main():
    d = sys.argv[1]
    rows = ["case,peer,seconds"]
    for name in sorted(os.listdir(d)):
        if not name.endswith(".mhd"):
            continue
        case = name[:-4]
        img, spacing, origin = read_mhd(os.path.join(d, name))
        results = {}
        for peer in (skimage_peers, vtk_peer):
            try:
                results.update(peer(img, spacing, origin))
            except ImportError as e:
                print("skipped %s: %s" % (peer.__name__, e), file=sys.stderr)
        for peer, (V, F, sec) in results.items():
            write_ply(os.path.join(d, "%s.%s.ply" % (case, peer)), V, outward(V, np.asarray(F, dtype=np.int64)))
            rows.append("%s,%s,%.6g" % (case, peer, sec))
        print(case, file=sys.stderr)
    with open(os.path.join(d, "peer_times.csv"), "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
