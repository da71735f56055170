"""Where the package's data files are: the LIGGGHTS templates (decks and the meshes they read).

There is one copy of each template, in ``liggghts_templates/`` at the top of
the repository (the Snakefile and users find them there).  ``pyproject.toml``
maps that directory into the package as ``mastercurve.templates``: a wheel
carries the files as package data, an editable install (``make install``)
reads the repository's directory.  Both are found here, through
:mod:`importlib.resources`, never by a path relative to this file (which in a
wheel is ``site-packages/``).
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

TEMPLATES_PACKAGE = "mastercurve.templates"


def templates_dir():
    """The directory of the LIGGGHTS templates, as a :class:`pathlib.Path`.

    A real directory: LIGGGHTS reads a deck's meshes and included decks from
    the file system, and pip installs a wheel unpacked.  An installation that
    cannot give one (the package imported from a zip file) raises
    ``RuntimeError`` naming what it got; a checkout imported without being
    installed (``PYTHONPATH=.``) has no ``mastercurve.templates`` and raises
    ``ModuleNotFoundError`` saying how to install it.
    """
    try:
        root = resources.files(TEMPLATES_PACKAGE)
    except ModuleNotFoundError:
        raise ModuleNotFoundError(f"no {TEMPLATES_PACKAGE} (the LIGGGHTS templates): install mastercurve with pip "
                                  "(make install, or pip install .); pyproject.toml maps liggghts_templates/ "
                                  "into the package", name=TEMPLATES_PACKAGE) from None
    if not isinstance(root, Path):
        raise RuntimeError(f"{TEMPLATES_PACKAGE} is at {root!r}, not in a directory: install mastercurve with pip "
                           "(an unpacked wheel or `pip install -e .`), not as a zip file")
    return root

