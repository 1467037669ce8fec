"""Fidelity selection from Python (docs/python.md, "Fidelity"): select_faces/select_spheres equal the CLI's
`fidelity --select` JSON for the same input, each evaluation re-checked from its level's errors, the cost
summary by hand, bad tolerances as errors, and the GIL released."""

import json
import math

import numpy as np
import pytest

import grainshape as gs
from conftest import EXAMPLES, run_cli
from gil import counts_during

TOL = "volume=0.02,angelidakis.flatness=0.03"


def evaluations(s):
    return [{"target": e.target, "count": e.count, "passes": e.passes, "worst_metric": e.worst_metric,
             "worst_ratio": e.worst_ratio} for e in s.evaluations]


def test_equals_the_cli_selection(tmp_path):
    path = EXAMPLES / "grains" / "rock_003.ply"
    r = run_cli("fidelity", path, "--faces", 50, "--select", "--tol", TOL, "--select-spheres", "--method", "favier",
                "--max-spheres", 12, "--json", tmp_path / "f.json")
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / "f.json").read_text())
    sel = doc["particles"][0]["selection"]
    mesh = gs.read(str(path))[0].mesh
    faces = gs.select_faces(mesh, TOL)
    assert faces.found == sel["faces"]["found"] and faces.found
    assert faces.target == sel["faces"]["target"] and faces.level.count == sel["faces"]["count"]
    assert faces.non_monotone == sel["faces"]["non_monotone"]
    assert evaluations(faces) == sel["faces"]["evaluations"]
    spheres = gs.select_spheres(mesh, "favier", TOL, max_spheres=12)
    assert spheres.found == sel["spheres"]["favier"]["found"]
    assert evaluations(spheres) == sel["spheres"]["favier"]["evaluations"]
    # The tolerances parse as the CLI's --tol.
    names = gs.fidelity.fidelity_metric_names()
    assert {t.metric: t.max_error for t in gs.fidelity.parse_tolerances(TOL, names)} == doc["tolerances"]
    # The cost against the 50-face baseline.
    cost = gs.fidelity.selection_cost([faces.level.count], 50)
    c = doc["cost"]["faces"]
    assert (cost.particles, cost.selected_total, cost.fixed_total, cost.uniform_level) == (
        c["particles"], c["selected_total"], c["fixed_total"], c["uniform_level"])
    assert cost.saved == pytest.approx(c["saved"], rel=1e-15)


def test_choice_rechecked_from_the_errors():
    mesh = gs.read(str(EXAMPLES / "grains" / "rock_003.ply"))[0].mesh
    tol = {"volume": 0.02, "angelidakis.flatness": 0.03}
    s = gs.select_faces(mesh, tol)
    assert s.found and s.level.kind.name == "faces" and s.level.mesh.num_faces == s.level.count
    names = gs.fidelity.fidelity_metric_names()
    # Independent of the selection's bookkeeping: the chosen level's errors, and the errors recomputed from the
    # descriptors of its mesh against the original's.
    original = np.array(gs.fidelity.fidelity_metrics(mesh))
    values = np.array(gs.fidelity.fidelity_metrics(s.level.mesh))
    for metric, limit in tol.items():
        i = names.index(metric)
        err = (values[i] - original[i]) / abs(original[i]) if metric == "volume" else values[i] - original[i]
        assert err == pytest.approx(s.level.errors[i], rel=1e-9, abs=1e-15)
        assert abs(err) <= limit
    passing = [e.count for e in s.evaluations if e.passes]
    assert s.level.count == min(passing)
    for e in s.evaluations:
        assert e.passes == (e.worst_ratio <= 1)
    # With the original's metrics handed in, the same choice.
    again = gs.select_faces(mesh, tol, original=list(original))
    assert again.target == s.target and evaluations(again) == evaluations(s)


def test_selection_cost_by_hand():
    c = gs.fidelity.selection_cost([24, 40, 12], 50)
    assert (c.particles, c.selected_total, c.fixed_total, c.uniform_level, c.uniform_total) == (3, 76, 150, 40, 120)
    assert c.saved == pytest.approx(1 - 76 / 150, rel=1e-15)
    assert math.isnan(gs.fidelity.selection_cost([], 50).saved)
    with pytest.raises(gs.InvalidInputError):
        gs.fidelity.selection_cost([-1], 50)


def test_bad_tolerances():
    mesh = gs.core.box(2.0, 1.0, 1.0, 2)
    with pytest.raises(gs.InvalidInputError, match="volumee"):
        gs.select_faces(mesh, "volumee=0.02")
    with pytest.raises(gs.InvalidInputError):
        gs.select_faces(mesh, "volume=-1")
    with pytest.raises(gs.InvalidInputError):
        gs.select_faces(mesh, [])
    with pytest.raises(gs.InvalidInputError):
        gs.select_spheres(mesh, "nope", "volume=0.02")


def test_runs_without_the_gil():
    mesh = gs.read(str(EXAMPLES / "grains" / "Tetrahedron.stl"))[0].mesh
    n, s = counts_during(lambda: gs.select_faces(mesh, TOL))
    assert n > 10, n
    assert evaluations(s) == evaluations(gs.select_faces(mesh, TOL))
