"""characterise and the form indices from Python against boxes with known S ≤ I ≤ L (docs/form.md), and
the typed results of analyse."""

import numpy as np
import pytest

import grainshape as gs
from conftest import GRAINS, box_arrays


def test_box_dimensions_and_indices():
    # A 2×1×4 box rotated off the axes: the minimal box is the box itself, S, I, L = 1, 2, 4.
    V, F = box_arrays(2.0, 1.0, 4.0)
    c, s = np.cos(0.3), np.sin(0.3)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    m = gs.Mesh(np.ascontiguousarray(V @ R.T), F)
    r = gs.characterise(m, dims=["min_volume", "aabb"])
    mv = r.form("min_volume").value
    assert [mv.dimensions.S, mv.dimensions.I, mv.dimensions.L] == pytest.approx([1, 2, 4], rel=1e-9)
    assert mv.zingg.flatness == pytest.approx(0.5, rel=1e-9) and mv.zingg.elongation == pytest.approx(0.5, rel=1e-9)
    assert mv.zingg.shape_class.name == "blade"  # I/L and S/I < 2/3 (Zingg 1935)
    aabb = r.form("aabb").value.dimensions
    assert aabb.L > 4.0  # the axis-aligned box of the rotated box is larger
    assert r.obb("min_volume").value.volume == pytest.approx(8.0, rel=1e-9)
    assert r.mass.volume == pytest.approx(8.0, rel=1e-13) and r.convexity == pytest.approx(1.0, rel=1e-12)
    assert r.inscribed_sphere.value.sphere.radius == pytest.approx(0.5, rel=1e-6)


def test_form_indices_function():
    f = gs.form.form_indices(1.0, 2.0, 4.0)
    assert f.kong_fonseca.flatness == pytest.approx(0.5) and f.kong_fonseca.elongation == pytest.approx(0.5)
    assert f.potticary.compactness == pytest.approx(3 / 7)
    with pytest.raises(gs.InvalidInputError):
        gs.form.form_indices(3.0, 2.0, 1.0)


def test_analysis_attributes_match_its_dict():
    a = gs.analyse(gs.read(str(GRAINS[0]))[0], dims=["min_volume", "lsq"])
    d = a.to_dict()
    assert a.ok and a.check.is_valid_solid
    assert a.mass.volume == d["volume"]
    assert list(a.mass.principal_moments) == d["principal_inertia"]
    wadell = a.roundness.roundness.value.wadell
    assert 0 < wadell <= 1 and wadell == d["roundness"]["wadell"]
    names = [f.name for f in a.form.forms]
    assert names == ["min_volume", "ellipsoid_lsq"]
