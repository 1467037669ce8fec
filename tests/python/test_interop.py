"""trimesh and Open3D interop (docs/python.md, "Interoperability"). trimesh is not packaged for Debian 12:
its absence is an ImportError naming it, and the conversion is checked with stand-ins holding the arrays
(a fake `trimesh` module for to_trimesh). Open3D (python3-open3d) round trips, and the analysis of a mesh
read by Open3D equals that of the same file read by grainshape."""

import sys
import types

import numpy as np
import pytest

import grainshape as gs
from conftest import EXAMPLES, box_arrays


class StandIn:
    """What trimesh.Trimesh(vertices=..., faces=..., process=False) keeps: the arrays as given."""

    def __init__(self, vertices, faces, process=True):
        self.vertices, self.faces, self.process = np.asarray(vertices), np.asarray(faces), process


@pytest.fixture
def no_trimesh(monkeypatch):
    monkeypatch.setitem(sys.modules, "trimesh", None)  # `import trimesh` raises ImportError


@pytest.fixture
def fake_trimesh(monkeypatch):
    monkeypatch.setitem(sys.modules, "trimesh", types.SimpleNamespace(Trimesh=StandIn))


def test_trimesh_absent_is_a_clear_import_error(no_trimesh):
    V, F = box_arrays(1.0, 2.0, 3.0)
    with pytest.raises(ImportError, match="to_trimesh needs the 'trimesh' package"):
        gs.to_trimesh(gs.Mesh(V, F))
    # Reading needs only the arrays: an object holding them converts without trimesh.
    m = gs.from_trimesh(StandIn(V, F))
    assert np.array_equal(m.V, V) and np.array_equal(m.F, F)


def test_trimesh_round_trip(fake_trimesh):
    V, F = box_arrays(1.0, 2.0, 3.0)
    t = gs.to_trimesh(gs.Mesh(V, F))
    assert isinstance(t, StandIn) and t.process is False  # no merging or reordering asked for
    assert np.array_equal(t.vertices, V) and np.array_equal(t.faces, F)
    assert t.vertices.dtype == np.float64
    back = gs.from_trimesh(t)
    assert np.array_equal(back.V, V) and np.array_equal(back.F, F)
    assert gs.mass_properties(back).volume == pytest.approx(6.0, rel=1e-14)
    # trimesh's int64 faces and a float32 copy of the vertices are taken too.
    f32 = gs.from_trimesh(StandIn(V.astype(np.float32), F.astype(np.int64)))
    assert np.array_equal(f32.V, V)


def test_bad_arrays_from_stand_ins():
    V, F = box_arrays(1.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="outside"):
        gs.from_trimesh(StandIn(V, F + 1))
    with pytest.raises(ValueError, match="non-finite"):
        gs.from_trimesh(StandIn(np.where(V == 1, np.nan, V), F))
    with pytest.raises(ValueError, match="shape"):
        gs.from_trimesh(StandIn(V[:, :2], F))
    with pytest.raises(TypeError, match=r"\.faces"):
        gs.from_trimesh(types.SimpleNamespace(vertices=V))
    with pytest.raises(TypeError, match=r"\.triangles"):
        gs.from_open3d(types.SimpleNamespace(vertices=V, faces=F))


def test_open3d_round_trip():
    open3d = pytest.importorskip("open3d")  # Debian python3-open3d
    V, F = box_arrays(1.0, 2.0, 3.0)
    o = gs.to_open3d(gs.Mesh(V, F))
    assert isinstance(o, open3d.geometry.TriangleMesh)
    assert np.array_equal(np.asarray(o.vertices), V) and np.array_equal(np.asarray(o.triangles), F)
    # Open3D's own volume of the closed box.
    assert o.is_watertight() and o.get_volume() == pytest.approx(6.0, rel=1e-14)
    back = gs.from_open3d(o)
    assert np.array_equal(back.V, V) and np.array_equal(back.F, F)


def test_open3d_mesh_analyses_as_the_file(tmp_path):
    open3d = pytest.importorskip("open3d")
    path = EXAMPLES / "grains" / "rock_003.ply"
    o = open3d.io.read_triangle_mesh(str(path))
    mine = gs.read(str(path))[0]
    m = gs.from_open3d(o)
    assert np.array_equal(m.V, mine.mesh.V) and np.array_equal(m.F, mine.mesh.F)
    a = gs.analyse(gs.Particle(m, mine.name, mine.source)).to_dict()
    b = gs.analyse(mine).to_dict()
    assert a == b
    assert gs.characterise(m).mass.volume == gs.characterise(mine.mesh).mass.volume
    # And back: a grainshape mesh written by Open3D reads as the same solid.
    assert open3d.io.write_triangle_mesh(str(tmp_path / "o.ply"), gs.to_open3d(mine.mesh))
    again = gs.read(str(tmp_path / "o.ply"))[0].mesh
    assert gs.mass_properties(again).volume == pytest.approx(gs.mass_properties(mine.mesh).volume, rel=1e-12)
