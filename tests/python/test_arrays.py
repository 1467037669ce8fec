"""Meshes in and out as numpy arrays, and bad arrays refused with a ValueError (docs/python.md, "Arrays")."""

import numpy as np
import pytest

import grainshape as gs
from conftest import box_arrays


def test_round_trip_keeps_every_value():
    V, F = box_arrays(2.0, 1.0, 3.0)
    V = V + np.array([0.1, 1e-7, 12345.678901234567])  # not representable in float32
    m = gs.Mesh(V, F)
    assert m.num_vertices == 8 and m.num_faces == 12
    assert m.V.dtype == np.float64 and m.F.dtype == np.int32
    assert np.array_equal(m.V, V) and np.array_equal(m.F, F)
    assert m.N is None


def test_int32_faces_and_normals():
    V, F = box_arrays(1.0, 1.0, 1.0)
    N = V - 0.5
    m = gs.Mesh(V, F.astype(np.int32), N)
    assert np.array_equal(m.F, F) and np.array_equal(m.N, N)


def test_views_are_read_only_and_outlive_the_mesh():
    V, F = box_arrays(1.0, 2.0, 3.0)
    view = gs.Mesh(V, F).V
    with pytest.raises(ValueError):
        view[0, 0] = 5.0
    assert np.array_equal(view, V)  # the view keeps its mesh alive


def test_mass_properties_of_a_numpy_box():
    # Box a×b×c of density ρ: m = ρabc, I_xx = m(b² + c²)/12 about the centroid.
    a, b, c, rho = 2.0, 1.0, 3.0, 2.5
    p = gs.mass_properties(gs.Mesh(*box_arrays(a, b, c)), density=rho)
    m = rho * a * b * c
    assert p.volume == pytest.approx(a * b * c, rel=1e-14)
    assert p.mass == pytest.approx(m, rel=1e-14)
    assert np.allclose(p.centroid, [a / 2, b / 2, c / 2], rtol=0, atol=1e-14)
    expected = np.diag([m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12])
    assert np.allclose(p.inertia, expected, rtol=1e-13, atol=1e-13)
    assert p.surface_area == pytest.approx(2 * (a * b + b * c + c * a), rel=1e-14)
    assert gs.mass_properties((box_arrays(a, b, c)), exact=True).volume == a * b * c


def test_convex_hull_of_points():
    rng = np.random.default_rng(1)
    inner = rng.uniform(0.1, 0.9, size=(200, 3))
    V, _ = box_arrays(1.0, 1.0, 1.0)
    h = gs.convex_hull(np.vstack([inner, V]))
    assert h.volume == pytest.approx(1.0, rel=1e-14)
    assert h.mesh.num_vertices == 8  # only the corners are on the hull


def test_check_counts_an_open_box():
    V, F = box_arrays(1.0, 1.0, 1.0)
    c = gs.check_mesh(gs.Mesh(V, F[:-2]))  # one square face missing
    assert not c.closed and c.boundary_edges == 4 and c.faces == 10


def test_write_and_read_back_exactly(tmp_path):
    V, F = box_arrays(2.0, 1.0, 3.0)
    V = V * np.pi
    for ext in ("ply", "obj", "off"):
        gs.write_mesh(tmp_path / f"b.{ext}", gs.Mesh(V, F))
        back = gs.read_mesh(tmp_path / f"b.{ext}")
        assert np.array_equal(back.V, V) and np.array_equal(back.F, F), ext
    p = gs.read(tmp_path / "b.ply")
    assert len(p) == 1 and p[0].source == str(tmp_path / "b.ply") and np.array_equal(p[0].mesh.V, V)


def test_lists_are_arrays_too():
    m = gs.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    assert gs.mass_properties(m).volume == pytest.approx(1 / 6, rel=1e-15)


V0, F0 = box_arrays(1.0, 1.0, 1.0)


@pytest.mark.parametrize(
    "V,F,message",
    [
        (V0[:, :2], F0, r"V: expected shape \(n, 3\), got \(8, 2\)"),
        (V0.ravel(), F0, r"V: expected shape \(n, 3\), got \(24,\)"),
        (np.where(np.arange(24).reshape(8, 3) == 7, np.nan, V0), F0, "V: row 2 holds a non-finite value"),
        (np.where(np.arange(24).reshape(8, 3) == 0, np.inf, V0), F0, "V: row 0 holds a non-finite value"),
        (V0, np.where(F0 == 7, 8, F0), r"F: face \d+ has vertex index 8, outside \[0, 8\)"),
        (V0, -F0, r"F: face \d+ has vertex index -\d, outside"),
        (V0, F0.astype(np.float64), "F: expected integer vertex indices"),
        (V0, F0.astype(np.uint64) + np.uint64(2**63), "F: face 0 has vertex index 9223372036854775808"),
        (V0, F0[:, :2], r"F: expected shape \(m, 3\)"),
        (np.asfortranarray(V0), F0, "V: array is not C-contiguous"),
        (np.hstack([V0, V0])[:, ::2], F0, "V: array is not C-contiguous"),
        (V0, np.asfortranarray(F0), "F: array is not C-contiguous"),
        (V0.astype(complex), F0, "V: expected real numbers"),
        (V0.astype(bool), F0, "V: expected real numbers"),
        ("vertices", F0, "V: expected a numeric array, got str"),
        ([[0, 0, 0], [1, 0]], F0, "V: expected a numeric array"),
    ],
    ids=["2cols", "flat", "nan", "inf", "index_high", "index_negative", "float_faces", "uint64_huge", "F_2cols",
         "fortran", "strided", "F_fortran", "complex", "bool", "string", "ragged"],
)
def test_bad_arrays_are_value_errors(V, F, message):
    with pytest.raises(ValueError, match=message) as e:
        gs.Mesh(V, F)
    assert isinstance(e.value, gs.InvalidInputError)


def test_bad_normals_and_clump_arrays():
    with pytest.raises(ValueError, match="N: expected one normal per vertex"):
        gs.Mesh(V0, F0, V0[:4].copy())
    with pytest.raises(ValueError, match="radii: expected 2 values, got 3"):
        gs.Clump([[0, 0, 0], [1, 0, 0]], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="radii: value 1 is not finite"):
        gs.Clump([[0, 0, 0], [1, 0, 0]], [1.0, np.nan])
    with pytest.raises(ValueError, match="radius"):
        gs.Clump([[0, 0, 0]], [-1.0])


def test_empty_mesh_is_refused_by_the_library_not_a_crash():
    m = gs.Mesh(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int32))
    with pytest.raises(gs.InvalidInputError, match="mass_properties: mesh has no vertices"):
        gs.mass_properties(m)
    d = gs.analyse(m).to_dict()  # no solid, no form: the reason, not an exception (docs/analysis.md)
    assert d["vertices"] == 0 and "volume" not in d and "empty" in d["form_error"]
