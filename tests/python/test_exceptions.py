"""The C++ exception hierarchy in Python (core/exceptions.h; docs/python.md, "Errors"), with the C++
messages."""

import pytest

import grainshape as gs
from conftest import box_arrays


def test_hierarchy():
    for e in (gs.InvalidInputError, gs.IOError, gs.TopologyError, gs.SolverError):
        assert issubclass(e, gs.Error)
    assert issubclass(gs.Error, Exception) and not issubclass(gs.Error, ValueError)
    assert issubclass(gs.InvalidInputError, ValueError)
    assert issubclass(gs.IOError, OSError) and gs.IOError is not OSError
    assert not issubclass(gs.TopologyError, ValueError) and not issubclass(gs.SolverError, OSError)


def test_io_error_names_the_file(tmp_path):
    missing = tmp_path / "missing.stl"
    with pytest.raises(OSError) as e:
        gs.read_mesh(missing)
    assert type(e.value) is gs.IOError
    assert str(e.value).startswith(str(missing))
    empty = tmp_path / "empty.ply"
    empty.write_bytes(b"")
    with pytest.raises(gs.IOError, match=str(empty)):
        gs.read(empty)


def test_topology_error_for_an_open_solid():
    V, F = box_arrays(1.0, 1.0, 1.0)
    with pytest.raises(gs.TopologyError):
        gs.mass_properties(gs.Mesh(V, F[:-1]))
    with pytest.raises(gs.TopologyError):
        gs.characterise(gs.Mesh(V, F[:-1]), from_vertices=False)


def test_invalid_input_errors_from_options():
    m = gs.Mesh(*box_arrays(1.0, 1.0, 1.0))
    with pytest.raises(gs.InvalidInputError, match="obb: ObbMethod: unknown name 'smallest' .*min_volume"):
        gs.analyse(m, obb=["smallest"])
    with pytest.raises(gs.InvalidInputError, match="curvature: CurvatureEstimator: unknown name 'taubin'"):
        gs.analyse(m, curvature="taubin")
    with pytest.raises(ValueError, match="lsqq"):
        gs.analyse(m, dims=["lsqq"])
    with pytest.raises(gs.InvalidInputError, match="unknown name 'spheres'"):
        gs.generate_clump(m, "spheres")
    with pytest.raises(gs.InvalidInputError, match="density"):
        gs.write_export("vtk", "/tmp/never_written.vtk", [m], input_unit="mm", density=float("nan"))
    with pytest.raises(gs.InvalidInputError, match="yade-clumps"):
        gs.write_export("no-such-engine", "/tmp/never_written.txt", [m], input_unit="mm", density=1.0)
    with pytest.raises(TypeError, match="'div' is not an option of method optimised"):
        gs.generate_clump(m, "optimised", div=3)
    with pytest.raises(TypeError):
        gs.analyse(m, no_such_option=True)


def test_particle_problems_do_not_raise():
    # analyse records a particle's failure instead of raising (docs/analysis.md, "Errors").
    V, F = box_arrays(1.0, 1.0, 1.0)
    a = gs.analyse(gs.Mesh(V, F[:-1]), strict=True)
    d = a.to_dict()
    assert a.check.boundary_edges == 3 and "volume" not in d and d["valid_solid"] is False
