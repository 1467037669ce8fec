"""Shared fixtures of the Python tests: the CLI, the bundled grains, analytic solids built with numpy."""

import os
import pathlib
import subprocess

import numpy as np
import pytest

import grainshape as gs

EXAMPLES = pathlib.Path(os.environ.get("GRAINSHAPE_EXAMPLES_DIR", pathlib.Path(__file__).parents[2] / "examples"))
GRAINS = sorted(EXAMPLES.glob("grains/*.ply")) + sorted(EXAMPLES.glob("grains/*.stl"))


def cli():
    path = os.environ.get("GRAINSHAPE_CLI")
    if not path:
        pytest.skip("GRAINSHAPE_CLI not set (run through ctest)")
    return path


def run_cli(*args):
    return subprocess.run([cli(), *map(str, args)], capture_output=True, text=True, check=False)


def box_arrays(lx, ly, lz):
    """An outward box [0,lx]×[0,ly]×[0,lz] as numpy V (8×3) and F (12×3, int64), built here, not by the library."""
    V = np.array([[x, y, z] for z in (0, lz) for y in (0, ly) for x in (0, lx)], dtype=np.float64)
    # Vertex k = x + 2y + 4z (bits); each quad split into two triangles, counter-clockwise from outside.
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    F = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], dtype=np.int64)
    return V, F


@pytest.fixture
def grains():
    return GRAINS
