"""The LIGGGHTS templates as package data: ``mastercurve.templates`` (pyproject.toml maps this directory).

Not code: the decks (``*.in``) and meshes (``*.stl``) here are rendered by
``mastercurve.io.deck``, which finds them through ``mastercurve.io.resources``.
"""
