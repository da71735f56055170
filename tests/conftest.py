"""Shared by the tests: the repository's paths and the real LIGGGHTS.

pyproject.toml puts ``tests/`` on ``sys.path`` (``pythonpath = ["tests"]``), so
a test module imports the paths as constants (``from conftest import REPO``:
module-level names such as a schema loaded at import need them before any
fixture runs).  The fixture ``liggghts`` comes from pytest by name; the markers
(``liggghts``, ``slurm``) are declared in pyproject.toml.
"""

import shutil
from pathlib import Path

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
