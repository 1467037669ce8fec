"""Inputs other than surface meshes through grainshape.read/load (imaging/load_particles.h), compared
with the CLI and with the voxels counted here; and the fidelity functions on analytic solids."""

import json

import numpy as np
import pytest

import grainshape as gs
from conftest import run_cli


def two_grain_image(tmp_path):
    """Two voxelised ellipsoids (labels 1 and 2) as a MetaImage written here with numpy."""
    k, j, i = np.mgrid[0:16, 0:20, 0:40]
    y, z = (j - 9.5) / 8, (k - 7.5) / 6
    labels = np.zeros((16, 20, 40), dtype=np.uint8)
    labels[((i - 10.3) / 9) ** 2 + y * y + z * z <= 1] = 1
    labels[((i - 29.7) / 9) ** 2 + y * y + z * z <= 1] = 2
    (tmp_path / "grains.raw").write_bytes(labels.tobytes())  # x fastest, as MetaImage stores it
    (tmp_path / "grains.mhd").write_text(
        "ObjectType = Image\nNDims = 3\nDimSize = 40 20 16\nElementSpacing = 0.5 0.5 0.5\n"
        "ElementType = MET_UCHAR\nBinaryData = True\nBinaryDataByteOrderMSB = False\nElementDataFile = grains.raw\n")
    return tmp_path / "grains.mhd", labels


def test_labelled_image_equals_cli_and_voxel_counts(tmp_path):
    path, labels = two_grain_image(tmp_path)
    inp = gs.load(path)
    assert inp.kind == gs.imaging.InputKind.image and [p.name for p in inp.particles] == ["label 1", "label 2"]
    for info, label in zip(inp.info, (1, 2)):
        assert info.image.statistics.voxel_count == int(np.count_nonzero(labels == label))
        assert info.image.voxel_volume == pytest.approx(np.count_nonzero(labels == label) * 0.125, rel=1e-15)
    out = tmp_path / "out.json"
    r = run_cli("characterise", path, "--json", out, "--no-roundness")  # roundness: test_cli_equality
    assert r.returncode == 0, r.stderr
    cli = json.loads(out.read_text())["particles"]
    got = [gs.analyse(p, roundness=False).to_dict() for p in inp.particles]
    assert "image" in cli[0] and "image" not in got[0]  # the one key the CLI adds for images
    assert got == [{k: v for k, v in e.items() if k != "image"} for e in cli]


def test_numpy_label_array_equals_the_file(tmp_path):
    path, labels = two_grain_image(tmp_path)
    from_file = gs.read(path)
    from_array = gs.image_particles(labels, 0.5, source=str(path))
    assert [p.name for p in from_array] == ["label 1", "label 2"]
    for a, b in zip(from_array, from_file):
        assert np.array_equal(a.mesh.V, b.mesh.V) and np.array_equal(a.mesh.F, b.mesh.F)
    only = gs.image_particles(labels, [0.5, 0.5, 0.5], only=[2])
    assert [p.name for p in only] == ["label 2"]
    with pytest.raises(ValueError, match=r"labels: expected a 3-D array of integer labels indexed \[z, y, x\]"):
        gs.image_particles(labels[0], 0.5)
    with pytest.raises(ValueError, match="labels: value -1 at flat index 0"):
        gs.image_particles(np.full((2, 2, 2), -1), 0.5)


def test_point_cloud_is_reconstructed(tmp_path):
    # Points on a sphere of radius 2: the reconstructed surface encloses nearly its volume.
    rng = np.random.default_rng(3)
    p = rng.normal(size=(800, 3))
    p = 2 * p / np.linalg.norm(p, axis=1)[:, None]
    np.savetxt(tmp_path / "ball.xyz", p)
    inp = gs.load(tmp_path / "ball.xyz")
    assert inp.kind == gs.imaging.InputKind.point_cloud and inp.info[0].cloud.points == 800
    v = gs.mass_properties(inp.particles[0].mesh).volume
    assert v == pytest.approx(4 / 3 * np.pi * 8, rel=0.05)


def test_decimate_and_hausdorff():
    sphere = gs.core.icosphere(1.0, 4)  # 5120 faces
    d = gs.decimate(sphere, faces=500)
    assert d.faces_before == 5120 and d.faces <= 501 and d.target_reached
    assert gs.mass_properties(d.mesh).volume == pytest.approx(d.volume, rel=1e-12)
    h = gs.hausdorff_distance(sphere, d.mesh)
    assert h.symmetric == pytest.approx(d.hausdorff, abs=2 * max(h.error_bound, 1e-3 * 2 * np.sqrt(3)))
    assert gs.hausdorff_distance(sphere, sphere).symmetric <= gs.hausdorff_distance(sphere, sphere).error_bound


def test_trimesh_round_trip():
    trimesh = pytest.importorskip("trimesh")
    m = gs.core.box(2.0, 1.0, 3.0)
    t = gs.to_trimesh(m)
    assert isinstance(t, trimesh.Trimesh) and t.volume == pytest.approx(6.0)
    back = gs.from_trimesh(t)
    assert np.array_equal(back.V, m.V) and np.array_equal(back.F, m.F)
