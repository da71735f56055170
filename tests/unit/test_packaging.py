"""The package's layout in pyproject.toml: every subpackage listed, the templates mapped and found.

pyproject.toml lists the packages (a package-dir mapping cannot come from
``packages.find``): a new ``mastercurve/<name>/__init__.py`` missing from the
list would be left out of the wheel.  The wheel itself is built and run in
``tests/e2e/test_wheel.py``.
"""

import pytest

from conftest import REPO
from mastercurve.io.resources import TEMPLATES_PACKAGE, templates_dir

tomllib = pytest.importorskip("tomllib")  # Python >= 3.11 (the package allows 3.10)
SETUPTOOLS = tomllib.loads((REPO / "pyproject.toml").read_text())["tool"]["setuptools"]


def test_every_subpackage_is_listed():
    found = {".".join(p.parent.relative_to(REPO).parts) for p in (REPO / "mastercurve").rglob("__init__.py")}
    assert set(SETUPTOOLS["packages"]) == found | {TEMPLATES_PACKAGE}


def test_templates_are_the_top_level_directory():
    assert SETUPTOOLS["package-dir"] == {TEMPLATES_PACKAGE: "liggghts_templates"}
    # the editable install of make install: the repository's own directory, not a copy
    assert templates_dir() == REPO / "liggghts_templates"


def test_package_data_holds_every_template():
    """Every file of liggghts_templates/ but its __init__.py matches a package-data glob."""
    globs = SETUPTOOLS["package-data"][TEMPLATES_PACKAGE]
    files = [p for p in (REPO / "liggghts_templates").iterdir() if p.is_file() and p.name != "__init__.py"]
    assert files
    assert [p.name for p in files if not any(p.match(g) for g in globs)] == []
