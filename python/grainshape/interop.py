"""Meshes to and from trimesh and Open3D (docs/python.md, "Interoperability"). Neither is a dependency:
to_trimesh and to_open3d import their library when called and raise ImportError naming it when it is not
installed (Debian 12 packages python3-open3d, not trimesh). from_trimesh and from_open3d read only the
arrays (``.vertices``/``.faces``, ``.vertices``/``.triangles``), so any object holding them converts;
the arrays are checked as grainshape.Mesh checks them (ValueError for a wrong shape, NaN, an index out
of range)."""

import numpy as np

from ._grainshape import core as _core


def _require(module, function):
    try:
        return __import__(module)
    except ImportError as e:
        raise ImportError(f"grainshape.{function} needs the '{module}' package, which is not importable here ({e})") from e


def _arrays(mesh, vertices, faces, function):
    missing = [n for n in (vertices, faces) if not hasattr(mesh, n)]
    if missing:
        raise TypeError(f"grainshape.{function}: expected an object with .{vertices} and .{faces}, "
                        f"got {type(mesh).__name__} without .{', .'.join(missing)}")
    return np.ascontiguousarray(np.asarray(getattr(mesh, vertices)), dtype=np.float64), \
        np.ascontiguousarray(np.asarray(getattr(mesh, faces)))


def from_trimesh(mesh):
    """A grainshape.Mesh from a trimesh.Trimesh (vertices and faces copied as they are)."""
    return _core.Mesh(*_arrays(mesh, "vertices", "faces", "from_trimesh"))


def to_trimesh(mesh):
    """A trimesh.Trimesh of a grainshape.Mesh, without trimesh's processing (no merging or reordering)."""
    trimesh = _require("trimesh", "to_trimesh")
    return trimesh.Trimesh(vertices=np.array(mesh.V), faces=np.array(mesh.F), process=False)


def from_open3d(mesh):
    """A grainshape.Mesh from an open3d.geometry.TriangleMesh."""
    return _core.Mesh(*_arrays(mesh, "vertices", "triangles", "from_open3d"))


def to_open3d(mesh):
    """An open3d.geometry.TriangleMesh of a grainshape.Mesh."""
    open3d = _require("open3d", "to_open3d")
    out = open3d.geometry.TriangleMesh()
    out.vertices = open3d.utility.Vector3dVector(np.array(mesh.V))
    out.triangles = open3d.utility.Vector3iVector(np.array(mesh.F))
    return out
