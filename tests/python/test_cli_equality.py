"""analyse(...).to_dict() equals the particle entry `grainshape characterise` / `info` writes for the same
input and options (docs/python.md, "analyse"). Only the keys the CLI adds are left out: the input's
info key (images, tet meshes, point clouds) and the curvature "file" keys of --curvature-out."""

import json
import pathlib

import pytest

import grainshape as gs
from conftest import GRAINS, run_cli

CLI_ONLY_KEYS = {"image", "tet_mesh", "point_cloud"}


def cli_particles(tmp_path, command, files, *flags):
    out = tmp_path / "out.json"
    r = run_cli(command, *files, "--json", out, *flags)
    assert r.returncode == 0, r.stderr
    return json.loads(out.read_text())["particles"]


def python_particles(files, **options):
    return [gs.analyse(p, **options).to_dict() for f in files for p in gs.read(str(f))]


def strip(entry):
    return {k: v for k, v in entry.items() if k not in CLI_ONLY_KEYS}


def test_grains_are_bundled():
    assert len(GRAINS) == 7


def test_characterise_defaults(tmp_path):
    expected = cli_particles(tmp_path, "characterise", GRAINS)
    got = python_particles(GRAINS)
    assert len(got) == len(expected) == 7
    for g, e in zip(got, expected):
        assert g == strip(e), g["source"]
    # The documents hold the numbers, not only the keys: a solid's volume is there and positive.
    assert all(g["volume"] > 0 for g in got)


@pytest.mark.parametrize(
    "flags,options",
    [
        (["--dims", "min_volume,lsq,aabb", "--obb", "pca", "--ellipsoid", "mvee"],
         dict(dims=["min_volume", "lsq", "aabb"], obb=["pca"], ellipsoids="mvee")),
        (["--curvature", "meyer", "--angularity-ellipsoid", "lsq", "--density", "2650"],
         dict(curvature="meyer", angularity_ellipsoid="lsq", density=2650)),
        (["--no-roundness", "--no-inscribed-sphere", "--exact", "--no-self-intersections"],
         dict(roundness=False, inscribed_sphere=False, exact=True, self_intersections=False)),
        (["--roughness-patch", "0.3"], dict(roughness_patch=0.3)),
    ],
    ids=["methods", "meyer_density", "switches", "roughness"],
)
def test_characterise_options(tmp_path, flags, options):
    files = GRAINS[:2] + GRAINS[-1:]
    expected = cli_particles(tmp_path, "characterise", files, *flags)
    got = python_particles(files, **options)
    assert [g == strip(e) for g, e in zip(got, expected)] == [True] * len(files)


def test_info_is_form_false(tmp_path):
    expected = cli_particles(tmp_path, "info", GRAINS[:3])
    got = python_particles(GRAINS[:3], form=False)
    assert got == [strip(e) for e in expected]
    assert "form" not in got[0] and "volume" in got[0]


def test_open_mesh_from_vertices(tmp_path):
    # An open box (one face removed): no solid, the form of its vertices (docs/form.md).
    from conftest import box_arrays

    V, F = box_arrays(2.0, 1.0, 3.0)
    path = tmp_path / "open.obj"
    gs.write_mesh(path, gs.Mesh(V, F[:-1]))
    expected = cli_particles(tmp_path, "characterise", [path])
    got = python_particles([path])
    assert got == [strip(e) for e in expected]
    assert got[0]["from_vertices"] is True and got[0]["boundary_edges"] == 3


def test_repair_components(tmp_path):
    # Two cubes in one mesh: repaired into two components, each analysed as "<name> component k".
    data = pathlib.Path(__file__).parents[1] / "data" / "cli"
    files = [data / "two_cubes.obj", data / "open_cube.obj"]
    expected = cli_particles(tmp_path, "characterise", files, "--repair")
    got = [a.to_dict() for f in files for p in gs.read(str(f)) for a in gs.analyse(p, repair=True)]
    assert len(got) == len(expected) >= 3
    assert got == [strip(e) for e in expected]
    assert all("repair" in g for g in got)
