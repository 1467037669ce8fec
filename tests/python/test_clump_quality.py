"""clump_quality from Python (docs/python.md, "Clumps and export"): equal to the CLI's clump JSON for the same
input, analytic values for a sphere in a cube, bad input, and the GIL released."""

import json
import math

import numpy as np
import pytest

import grainshape as gs
from conftest import EXAMPLES, box_arrays, run_cli
from gil import counts_during

KEYS = ["particle_volume", "volume_error", "sphere_sum_volume_error", "centroid_offset", "volume_outside",
        "volume_uncovered", "symmetric_difference", "hausdorff", "hausdorff_particle_to_clump",
        "hausdorff_clump_to_particle", "equivalent_diameter"]


@pytest.mark.parametrize("name,method", [("rock_003.ply", "edt"), ("Tetrahedron.stl", "favier")])
def test_equals_the_cli_json(tmp_path, name, method):
    path = EXAMPLES / "grains" / name
    r = run_cli("clump", path, "--method", method, "--spheres", 8, "--out", tmp_path / "c.csv", "--json", tmp_path / "q.json")
    assert r.returncode == 0, r.stderr
    j = json.loads((tmp_path / "q.json").read_text())["clump"]
    mesh = gs.read(str(path))[0].mesh
    c = gs.generate_clump(mesh, method, spheres=8)
    csv = gs.read_clump(tmp_path / "c.csv")  # the CLI's clump is this one
    assert np.array_equal(csv.centres, c.centres) and np.array_equal(csv.radii, c.radii)
    q = gs.clump_quality(c, mesh)
    for k in KEYS:
        assert getattr(q, k) == pytest.approx(j[k], rel=1e-13, abs=1e-300), k
    assert np.allclose(q.moment_errors, j["inertia_errors"], rtol=1e-13, atol=0)
    assert np.allclose(q.particle_dimensions, j["particle_dimensions"], rtol=1e-13, atol=0)
    assert np.allclose(q.clump_dimensions, j["clump_dimensions"], rtol=1e-13, atol=0)
    for side in ("particle_form", "clump_form"):
        f = getattr(q, side)
        assert [f.flatness, f.elongation, f.compactness] == pytest.approx(
            [j[side]["flatness"], j[side]["elongation"], j[side]["compactness"]], rel=1e-13)
        assert f.shape_class.name == j[side]["class"]
    # Independent: the exact union and the mesh's divergence-theorem volume.
    u = gs.union_properties(c)
    v = gs.mass_properties(mesh).volume
    assert q.clump_volume == pytest.approx(u.volume, rel=1e-14)
    assert q.volume_error == pytest.approx((u.volume - v) / v, rel=1e-12)
    assert q.sphere_sum_volume_error == pytest.approx((np.sum(4 / 3 * np.pi * c.radii ** 3) - v) / v, rel=1e-12)
    assert q.equivalent_diameter == pytest.approx((6 * v / math.pi) ** (1 / 3), rel=1e-14)
    assert q.hausdorff == max(q.hausdorff_particle_to_clump, q.hausdorff_clump_to_particle)


def test_sphere_in_a_cube_is_analytic():
    # The unit sphere inscribed in the cube [-1, 1]^3: no clump volume outside, 8 - 4π/3 uncovered; the
    # cube's corners are √3 - 1 from the sphere, and the sphere's points on the diagonals 1 - 1/√3 from the faces.
    V, F = box_arrays(2.0, 2.0, 2.0)
    cube = gs.Mesh(V - 1.0, F)
    c = gs.Clump([[0.0, 0.0, 0.0]], [1.0])
    q = gs.clump_quality(c, cube, grid_resolution=128, surface_resolution=64)
    sphere = 4 * math.pi / 3
    assert q.spheres == 1
    assert q.volume_error == pytest.approx((sphere - 8) / 8, rel=1e-12)
    assert q.centroid_offset == pytest.approx(0, abs=1e-12)
    assert q.volume_outside == pytest.approx(0, abs=1e-2)  # grid estimate, midpoint rule at 128 voxels
    assert q.volume_uncovered == pytest.approx(8 - sphere, rel=1e-2)
    assert q.hausdorff_particle_to_clump == pytest.approx(math.sqrt(3) - 1, abs=1e-2)
    assert q.hausdorff_clump_to_particle == pytest.approx(1 - 1 / math.sqrt(3), abs=1e-2)
    assert np.allclose(q.particle_dimensions, [2, 2, 2], rtol=1e-12)
    assert np.allclose(q.clump_dimensions, [2, 2, 2], rtol=2e-2)
    assert q.clump_surface_area == pytest.approx(4 * math.pi, rel=1e-12)  # exact union area
    assert q.particle_surface_area == pytest.approx(24, rel=1e-14)


def test_bad_input():
    V, F = box_arrays(1.0, 1.0, 1.0)
    cube = gs.Mesh(V, F)
    with pytest.raises(gs.InvalidInputError, match="grid_resolution"):
        gs.clump_quality(gs.Clump([[0.5, 0.5, 0.5]], [0.5]), cube, grid_resolution=2)
    with pytest.raises(ValueError):
        gs.Clump([[0.0, 0.0, np.nan]], [1.0])
    with pytest.raises(ValueError):
        gs.Clump([[0.0, 0.0, 0.0]], [1.0, 2.0])
    with pytest.raises(TypeError):
        gs.clump_quality(gs.Clump([[0.5, 0.5, 0.5]], [0.5]), "not a mesh")


def test_runs_without_the_gil():
    mesh = gs.read(str(EXAMPLES / "grains" / "rock_003.ply"))[0].mesh
    c = gs.generate_clump(mesh, "edt", spheres=8)
    serial = gs.clump_quality(c, mesh, grid_resolution=256)
    n, q = counts_during(lambda: gs.clump_quality(c, mesh, grid_resolution=256))
    assert n > 10, n
    # The check can fail: a call that keeps the GIL (sorting in C) lets the main thread no turn at all.
    assert counts_during(lambda: sorted(range(1_000_000)))[0] <= 1
    assert q.symmetric_difference == serial.symmetric_difference and q.hausdorff == serial.hausdorff
