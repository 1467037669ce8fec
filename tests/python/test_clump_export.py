"""Clumps and export from Python: generate, exact union properties, CSV round trip, and write_export read
back by the module's own readers (docs/python.md, "Clumps and export")."""

import math

import numpy as np
import pytest

import grainshape as gs
from conftest import GRAINS


def test_union_of_two_spheres_is_exact():
    # Two unit spheres with centres 1 apart: V = 2·(4/3)π − lens, lens = π(4r + d)(2r − d)²/12.
    c = gs.Clump([[0, 0, 0], [1, 0, 0]], [1.0, 1.0])
    u = gs.union_properties(c, density=2.0)
    lens = math.pi * (4 + 1) * (2 - 1) ** 2 / 12
    assert u.volume == pytest.approx(8 * math.pi / 3 - lens, rel=1e-12)
    assert u.mass == pytest.approx(2 * u.volume, rel=1e-14)
    assert np.allclose(u.centroid, [0.5, 0, 0], atol=1e-12)
    assert u.sphere_volume_sum == pytest.approx(8 * math.pi / 3, rel=1e-14)


def test_generate_clump_methods_and_options():
    m = gs.read(str(GRAINS[1]))[0].mesh
    for method in ("favier", "fm", "edt", "optimised"):
        c = gs.generate_clump(m, method, spheres=6)
        assert 1 <= len(c) <= 6 and c.method == method
        assert c.centres.shape == (len(c), 3) and np.all(c.radii > 0)
    a = gs.generate_clump(m, "optimised", spheres=4, seed=1, restarts=0)
    b = gs.generate_clump(m, "optimised", spheres=4, seed=1, restarts=0)
    assert np.array_equal(a.centres, b.centres) and np.array_equal(a.radii, b.radii)
    # The same as the C++ options struct passed through the submodule.
    o = gs.clump.ClumpGeneratorOptions().set_spheres(4)
    o.optimised.restarts = 0
    c = gs.clump.generate_clump(m, gs.clump.ClumpMethod.optimised, o)
    assert np.array_equal(c.centres, a.centres)


def test_clump_csv_round_trip(tmp_path):
    m = gs.core.box(4.0, 1.0, 1.0, 8)  # subdivided: each of Favier's segments holds vertices
    c = gs.generate_clump(m, "favier", spheres=4)
    assert len(c) == 4
    gs.write_clump(c, tmp_path / "c.csv")
    back = gs.read_clump(tmp_path / "c.csv")
    assert np.array_equal(back.centres, c.centres) and np.array_equal(back.radii, c.radii)
    assert back.method == "favier"


def test_export_yade_clumps_round_trip(tmp_path):
    m = gs.read(str(GRAINS[0]))[0].mesh
    clumps = [gs.generate_clump(m, "favier", spheres=5), gs.Clump([[0, 0, 0], [1, 0, 0]], [1.0, 1.0])]
    path = tmp_path / "clumps.txt"
    rho = 2650.0
    r = gs.write_export("yade-clumps", path, clumps=clumps, input_unit="mm", density=rho)
    assert r.files == [str(path)] and len(r.particles) == 2
    back = gs.export.read_yade_text_clumps(str(path))
    assert len(back) == 2
    for c, b, p in zip(clumps, back, r.particles):
        u = gs.union_properties(c)
        # mm in, m out: volumes scale by 1e-9, the exact union volume, not the sum of the spheres.
        assert p.volume == pytest.approx(u.volume * 1e-9, rel=1e-12)
        assert p.mass == pytest.approx(rho * p.volume, rel=1e-14)
        assert np.allclose(p.principal_moments, u.principal_moments * rho * 1e-15, rtol=1e-9)
        assert np.allclose(np.sort(b.radii), np.sort(c.radii) * 1e-3, rtol=1e-12)
        # The clump read back is the same union in its principal frame.
        assert gs.union_properties(b).volume == pytest.approx(p.volume, rel=1e-9)
        # pose maps the written spheres back onto the original ones (x_orig = R x + t, metres).
        x = (p.pose.rotation @ b.centres.T).T + p.pose.translation
        assert np.allclose(np.sort(x, axis=0), np.sort(c.centres * 1e-3, axis=0), atol=1e-12)


def test_export_meshes_to_vtk_and_polyhedra(tmp_path):
    particles = gs.read(str(GRAINS[5]))  # the dodecahedron (convex)
    r = gs.write_export("vtk", tmp_path / "p.vtk", particles, input_unit="m", density=1000.0)
    back = gs.export.read_vtk_polydata(str(tmp_path / "p.vtk"))
    assert back.num_faces == particles[0].mesh.num_faces
    assert gs.mass_properties(back).volume == pytest.approx(r.particles[0].volume, rel=1e-12)
    r = gs.write_export("yade-polyhedra", tmp_path / "poly.txt", particles, input_unit="m", density=1000.0)
    poly = gs.export.read_yade_polyhedra(str(tmp_path / "poly.txt"))
    # Polyhedra are convex: the file holds the hull (planar faces merged), in its principal frame.
    assert gs.mass_properties(poly[0].mesh).volume == pytest.approx(gs.convex_hull(particles[0]).volume, rel=1e-12)


def test_every_target_is_listed():
    names = [t.name for t in gs.export_targets()]
    assert names[:2] == ["yade-clumps", "yade-polyhedra"] and "vtk" in names and "yade-levelset" in names
    assert len(names) == 15 and len(set(names)) == 15


def test_potential_shapes_are_the_exported_script(tmp_path):
    # grainshape.yade builds PotentialParticle bodies from export.potential_shapes (no file): the same numbers
    # as the yade-potential-particle script of the same particles, read back.
    particles = [gs.read(str(GRAINS[k]))[0] for k in (2, 3)]  # rock_002, rock_003 (mm)
    shape = gs.export.PotentialShapeOptions()
    shape.r_fraction, shape.R_factor, shape.k = 0.4, 1.5, 0.2
    o = gs.export.ExportOptions()
    o.input_unit, o.density = gs.export.LengthUnit.mm, 2650.0
    got, warnings = gs.export.potential_shapes(particles, o, shape)
    to = gs.export.ExportTargetOptions()
    to.potential = shape
    r = gs.write_export("yade-potential-particle", tmp_path / "pp.py", particles, input_unit="mm", density=2650.0,
                        target_options=to)
    back = gs.export.read_yade_potential_script(str(tmp_path / "pp.py"))
    assert len(got) == len(back) == 2 and warnings == r.warnings
    for (s, info), b, p, part in zip(got, back, r.particles, particles):
        assert (s.a, s.b, s.c, s.d, s.r, s.R, s.k) == (b.a, b.b, b.c, b.d, b.r, b.R, b.k)
        assert (s.volume, s.mass) == (b.volume, b.mass) and np.array_equal(s.principal_moments, b.principal_moments)
        assert np.array_equal(info.pose.rotation, p.pose.rotation) and np.array_equal(info.pose.translation, p.pose.translation)
        # Independent: unit normals, R = 1.5 × the circumradius, r = 0.4 × the smallest plane distance, the hull's mass.
        n = np.array([s.a, s.b, s.c]).T
        assert np.allclose(np.linalg.norm(n, axis=1), 1, rtol=0, atol=1e-14)
        hull = gs.convex_hull(gs.core.scaled(part.mesh, 1e-3)).mesh
        local = (np.asarray(hull.V) - info.pose.translation) @ np.asarray(info.pose.rotation)
        assert s.R == pytest.approx(1.5 * np.linalg.norm(local, axis=1).max(), rel=1e-12)
        assert s.r == pytest.approx(0.4 * (np.array(s.d) + s.r).min(), rel=1e-12)
        assert s.mass == pytest.approx(gs.mass_properties(hull, density=2650.0).mass, rel=1e-12)
    shape.r_fraction = 1.0
    with pytest.raises(gs.InvalidInputError, match="r_fraction"):
        gs.export.potential_shapes(particles, o, shape)
