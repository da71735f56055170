"""Shared by the tests: the repository's paths and the real LIGGGHTS.

pyproject.toml puts ``tests/`` on ``sys.path`` (``pythonpath = ["tests"]``), so
a test module imports the paths as constants (``from conftest import REPO``:
module-level names such as a schema loaded at import need them before any
fixture runs).  The fixture ``liggghts`` comes from pytest by name; the markers
(``liggghts``, ``slurm``) are declared in pyproject.toml.  :func:`assert_same_states` is the bit-for-bit
comparison of two replica states.
"""

import shutil
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[1]  # the repository (this file is tests/conftest.py)
FIXTURES = REPO / "tests" / "fixtures"
DECKS = FIXTURES / "decks"  # test decks and the meshes they read (meshes/)
LIGGGHTS_MISSING = "LIGGGHTS is not installed: end-to-end tests need the real binary (make install)"


@pytest.fixture(scope="session")
def liggghts():
    """The path of the real LIGGGHTS binary on ``PATH``; fails (never skips) the test without it."""
    path = shutil.which("liggghts")
    if path is None:
        pytest.fail(LIGGGHTS_MISSING)
    return path


def assert_same_states(a, b):
    """Every field of two replica states (NamedTuples of arrays, e.g. ``verlet3d.ImpactState``) equal, NaN where
    NaN, with the same sign bits (tolerance 0: the replicas' jumps and lanes must give the step loop's doubles)."""
    for name, x, y in zip(a._fields, a, b):
        if x is None and y is None:
            continue
        x, y = np.asarray(x), np.asarray(y)
        assert x.dtype == y.dtype and x.shape == y.shape, name
        assert np.array_equal(x, y, equal_nan=x.dtype.kind == "f"), name
        if x.dtype.kind == "f":
            assert np.array_equal(np.signbit(x), np.signbit(y)), name
