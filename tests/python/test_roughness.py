"""The roughness chain on numpy height maps and profiles (docs/python.md, "Roughness"), against the
analytic parameters of a sinusoid."""

import math

import numpy as np
import pytest

import grainshape as gs


def sinusoid_map(A=1e-6, wavelength=1e-4, dx=1e-6, n=400):
    # z = A sin(2πx/λ) with a whole number of periods: Sq = A/√2, Sa = 2A/π, Sp = Sv = A.
    x = np.arange(n) * dx
    return np.tile(A * np.sin(2 * math.pi * x / wavelength), (50, 1)), dx


def test_areal_parameters_of_a_sinusoid():
    z, dx = sinusoid_map()
    r = gs.roughness_chain(z, dx, form="none")
    p = r.parameters
    assert p.Sq == pytest.approx(1e-6 / math.sqrt(2), rel=1e-9)
    assert p.Sa == pytest.approx(2e-6 / math.pi, rel=2e-3)
    assert p.Sp == pytest.approx(1e-6, rel=1e-3) and p.Sv == pytest.approx(1e-6, rel=1e-3)
    assert p.points == z.size
    assert r.roughness.z.shape == z.shape


def test_plane_removed_and_nan_is_missing():
    z, dx = sinusoid_map()
    yy, xx = np.mgrid[0 : z.shape[0], 0 : z.shape[1]]
    tilted = z + 1e-3 * xx * dx + 2e-3 * yy * dx  # a tilt the plane form removes
    tilted[3, 7] = np.nan
    r = gs.roughness_chain(tilted, dx, form="plane")
    assert r.parameters.points == z.size - 1
    # Independent: the least-squares plane of the valid points by numpy, and the rms of what is left.
    ok = np.isfinite(tilted)
    A = np.column_stack([np.ones(ok.sum()), xx[ok] * dx, yy[ok] * dx])
    coef, *_ = np.linalg.lstsq(A, tilted[ok], rcond=None)
    sq = math.sqrt(np.mean((tilted[ok] - A @ coef) ** 2))
    assert r.parameters.Sq == pytest.approx(sq, rel=1e-9)
    assert r.form.residual.valid is not None and not r.form.residual.valid[3, 7]


def test_profile_and_filter():
    z, dx = sinusoid_map()
    p = gs.roughness_chain(z[0], dx, form="none")
    assert p.parameters.Rq == pytest.approx(1e-6 / math.sqrt(2), rel=1e-9)
    # ISO 16610-21 Gaussian mean line: amplitude transmission exp(-π (a λc/λ)²), a = √(ln 2/π); the
    # roughness keeps 1 − that. Periodic edges on whole periods: no end effects.
    f = gs.roughness_chain(z[0], dx, form="none", lambda_c=1e-4 / 3, edge="periodic")
    a = math.sqrt(math.log(2) / math.pi)
    transmission = math.exp(-math.pi * (a / 3) ** 2)
    assert f.parameters.Rq == pytest.approx((1 - transmission) * 1e-6 / math.sqrt(2), rel=1e-3)


def test_height_map_errors():
    with pytest.raises(ValueError, match="z: expected a 1-D profile or a 2-D height map"):
        gs.roughness_chain(np.zeros((2, 2, 2)))
    with pytest.raises(gs.InvalidInputError):
        gs.roughness_chain(np.zeros((10, 10)), dx=-1.0)
    with pytest.raises(gs.InvalidInputError, match="FormType: unknown name 'quartic'"):
        gs.roughness_chain(np.zeros((10, 10)), form="quartic")


def test_instrument_file_with_metadata():
    # Gwyddion's text export (tests/data/roughness/formats): 3 x 4 heights over 12.34 µm x 5678.9 nm, its
    # channel name kept (the values SurfaceTopography's tests state); a channel the file lacks is an IOError.
    import os
    path = os.path.join(os.path.dirname(__file__), "..", "data", "roughness", "formats", "gwyddion-export-english.txt")
    m = gs.roughness.read_surface(path)
    assert m.z.shape == (4, 3)
    assert m.dx * 3 == pytest.approx(12.34e-6, rel=1e-12)
    assert m.dy * 4 == pytest.approx(5678.9e-9, rel=1e-12)
    assert m.z[1, 2] == -6
    assert m.metadata.channel == "My Channel Name"
    assert m.metadata.format == "Gwyddion text export"
    with pytest.raises(OSError):
        gs.roughness.read_surface(path, channel="no such channel")
