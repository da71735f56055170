"""The typed values that may go into a LIGGGHTS deck (see :mod:`mastercurve.io.deck`).

Only numbers, ``on``/``off``, :class:`Table` and :class:`FileName` reach a deck;
a contact law builds its tables with :func:`pair_table`.
"""

from __future__ import annotations

import numpy as np


class Table:
    """A table (or list) of numbers for a deck, e.g. a ``peratomtypepair`` property (row-major)."""

    def __init__(self, values):
        self.values = np.asarray(values, dtype=float).ravel()

    def __iter__(self):
        return iter(self.values.tolist())

    def __len__(self):
        return self.values.size

    def __getitem__(self, index):
        return self.values[index]


class FileName(str):
    """A plain file name (letters, digits, underscore, one extension) for a deck."""


def pair_table(n_types, wall_values, default=0.0):
    """Symmetric ``n_types x n_types`` table holding ``wall_values[k]`` at (sphere k, wall).

    The wall is the last type; sphere-sphere entries (never used: the spheres
    never meet) hold ``default``.
    """
    table = np.full((n_types, n_types), float(default))
    k = np.arange(len(wall_values))
    table[k, n_types - 1] = wall_values
    table[n_types - 1, k] = wall_values
    table[n_types - 1, n_types - 1] = default
    return Table(table)


def per_type_list(sphere_values, wall_value):
    """A ``peratomtype`` list: one value per sphere type, then the wall's."""
    return Table(list(np.asarray(sphere_values, dtype=float)) + [float(wall_value)])


SERIES_SUFFIX = "_series"  # a segment's time-series dump sits beside its final dump: segment_<k>_series.dump


def series_file_name(dump_file):
    """The time-series dump's file name beside the final dump ``dump_file`` (a name or a path's name)."""
    name = str(dump_file)
    stem, dot, ext = name.rpartition(".")
    return f"{stem}{SERIES_SUFFIX}{dot}{ext}" if dot else f"{name}{SERIES_SUFFIX}"
