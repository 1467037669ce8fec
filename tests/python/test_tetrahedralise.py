"""tetrahedralise from Python (docs/python.md, "Clumps and export"): the CLI's abaqus export meshes the same
tetrahedra, volumes and moments agree with numpy sums over the elements, bad arrays are ValueErrors and
the GIL is released."""

import json

import numpy as np
import pytest

import grainshape as gs
from conftest import EXAMPLES, box_arrays, run_cli
from gil import counts_during


def signed_volumes(t):
    V, T = np.asarray(t.V), np.asarray(t.T)
    a, b, c, d = (V[T[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6


def test_equals_the_cli_abaqus_export(tmp_path):
    path = EXAMPLES / "grains" / "rock_003.ply"
    r = run_cli("export", path, "--to", "abaqus", "--units", "m", "--density", 2, "--original-pose", "--element-size", 0.1,
                "--out", tmp_path / "t.inp", "--json", tmp_path / "t.json")
    assert r.returncode == 0, r.stderr
    j = json.loads((tmp_path / "t.json").read_text())["particles"][0]
    mesh = gs.read(str(path))[0].mesh
    t = gs.tetrahedralise(mesh, element_size=0.1)
    assert t.num_elements == j["elements"] and t.T.shape == (j["elements"], 4)
    back = gs.export.read_abaqus_inp(str(tmp_path / "t.inp"))
    assert np.array_equal(back.T, t.T)
    assert np.allclose(back.V, t.V, rtol=0, atol=1e-13 * np.abs(t.V).max())  # the file has 14 digits
    mp = gs.export.tetrahedra_mass_properties(t, density=2.0)
    assert mp.volume == pytest.approx(j["volume"], rel=1e-14)
    assert mp.mass == pytest.approx(j["mass"], rel=1e-14)
    assert np.allclose(mp.principal_moments, j["principal_moments"], rtol=1e-13, atol=0)


def test_elements_against_numpy():
    mesh = gs.read(str(EXAMPLES / "grains" / "rock_003.ply"))[0].mesh
    t = gs.tetrahedralise(mesh, element_size=0.1, seed=3)
    vol = signed_volumes(t)
    assert np.all(vol > 0)  # positively oriented (C3D4 order)
    assert gs.export.tetrahedra_volume(t) == pytest.approx(vol.sum(), rel=1e-12)
    # Centroid from the elements' centroids weighted by volume.
    V, T = np.asarray(t.V), np.asarray(t.T)
    centroid = (V[T].mean(axis=1) * vol[:, None]).sum(axis=0) / vol.sum()
    mp = gs.export.tetrahedra_mass_properties(t)
    assert np.allclose(mp.centroid, centroid, rtol=0, atol=1e-12)
    # Mesh_3 approximates the polyhedral domain: within 3 % of the surface's volume at this size.
    assert vol.sum() == pytest.approx(gs.mass_properties(mesh).volume, rel=3e-2)
    # Deterministic for a seed.
    again = gs.tetrahedralise(mesh, element_size=0.1, seed=3)
    assert np.array_equal(again.T, t.T) and np.array_equal(again.V, t.V)


def test_a_box_is_filled_and_quadratic_nodes_are_midpoints():
    V, F = box_arrays(2.0, 1.0, 1.0)
    t = gs.tetrahedralise(gs.Mesh(V, F), element_size=0.3)
    assert gs.export.tetrahedra_volume(t) == pytest.approx(2.0, rel=1e-2)
    Vq, Tq = gs.export.to_quadratic(t)
    Vq, Tq = np.asarray(Vq), np.asarray(Tq)
    assert Tq.shape == (t.num_elements, 10) and np.array_equal(Tq[:, :4], np.asarray(t.T))
    # Abaqus C3D10: midside nodes of edges 12, 23, 31, 14, 24, 34.
    for k, (i, j) in enumerate([(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]):
        assert np.allclose(Vq[Tq[:, 4 + k]], 0.5 * (Vq[Tq[:, i]] + Vq[Tq[:, j]]), rtol=0, atol=1e-15)


def test_bad_input():
    V, F = box_arrays(1.0, 1.0, 1.0)
    T = np.array([[0, 1, 2, 4]])
    t = gs.export.TetrahedralMesh(V, T)
    assert t.num_elements == 1
    with pytest.raises(ValueError, match=r"shape \(n, 4\)"):
        gs.export.TetrahedralMesh(V, F)
    with pytest.raises(ValueError, match="outside"):
        gs.export.TetrahedralMesh(V, [[0, 1, 2, 8]])
    with pytest.raises(ValueError, match="C-contiguous"):
        gs.export.TetrahedralMesh(V, np.asfortranarray(np.array([[0, 1, 2, 4], [1, 2, 3, 5]])))
    with pytest.raises(ValueError, match="integer"):
        gs.export.TetrahedralMesh(V, T.astype(float))
    with pytest.raises(ValueError, match="non-finite"):
        gs.export.TetrahedralMesh(np.where(V == 1, np.nan, V), T)
    open_box = gs.Mesh(V, F[:-1])
    with pytest.raises(gs.Error):
        gs.tetrahedralise(open_box)
    with pytest.raises(gs.InvalidInputError):
        gs.tetrahedralise(gs.Mesh(V, F), element_size=1e-5)  # forces more than max_elements


def test_runs_without_the_gil():
    mesh = gs.read(str(EXAMPLES / "grains" / "rock_003.ply"))[0].mesh
    n, t = counts_during(lambda: gs.tetrahedralise(mesh, element_size=0.05))
    assert n > 10, n
    assert np.array_equal(t.T, gs.tetrahedralise(mesh, element_size=0.05).T)
