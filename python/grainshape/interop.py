"""Meshes to and from trimesh and Open3D (docs/python.md, "Interoperability"). Neither is a dependency:
each function imports its library when called and raises ImportError when it is not installed."""

import numpy as np

from ._grainshape import core as _core


def from_trimesh(mesh):
    """A grainshape.Mesh from a trimesh.Trimesh (vertices and faces copied as they are)."""
    return _core.Mesh(np.ascontiguousarray(mesh.vertices, dtype=np.float64), np.ascontiguousarray(mesh.faces))


def to_trimesh(mesh):
    """A trimesh.Trimesh of a grainshape.Mesh, without trimesh's processing (no merging or reordering)."""
    import trimesh

    return trimesh.Trimesh(vertices=np.array(mesh.V), faces=np.array(mesh.F), process=False)


def from_open3d(mesh):
    """A grainshape.Mesh from an open3d.geometry.TriangleMesh."""
    return _core.Mesh(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.triangles))


def to_open3d(mesh):
    """An open3d.geometry.TriangleMesh of a grainshape.Mesh."""
    import open3d

    out = open3d.geometry.TriangleMesh()
    out.vertices = open3d.utility.Vector3dVector(np.array(mesh.V))
    out.triangles = open3d.utility.Vector3iVector(np.array(mesh.F))
    return out
