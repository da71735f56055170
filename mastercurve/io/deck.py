"""Render LIGGGHTS decks from the templates in ``liggghts_templates/``.

A template is a LIGGGHTS deck whose free values sit in ``variable`` lines at
its top as ``{{name}}``.  Rendering fills each of them with a validated value
and nothing else: a finite number, an integer, ``on``/``off`` or a table of
numbers.  No text from a config can reach a deck, so neither a newline nor a
``shell``, ``include`` or ``${...}`` can be smuggled in.
"""

from __future__ import annotations

import math
import numbers
import re
from pathlib import Path

import numpy as np

TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "liggghts_templates"
SEGMENT_TEMPLATE = "drop_linear.in"
BATCH_TEMPLATE = "batch.in"
PLACEHOLDER = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")
_FILE_NAME = re.compile(r"^[A-Za-z0-9_]+\.[A-Za-z0-9]+$")
SPACING_PER_DIAMETER = 3.0  # sphere centres this many diameters apart: they never meet
SKIN_PER_DIAMETER = 0.5  # wall neighbour-list skin


class DeckError(ValueError):
    """A value that may not go into a deck, or a template/value mismatch."""


class Table(tuple):
    """A table of numbers for a ``peratomtypepair`` property (row-major)."""


class FileName(str):
    """A plain file name (letters, digits, underscore, one extension) for a deck."""


def format_value(name, value):
    """Deck text of one validated value; raises :class:`DeckError` for anything else."""
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, FileName):
        if not _FILE_NAME.match(value):
            raise DeckError(f"{name} = {value!r}: a file name in a deck must match {_FILE_NAME.pattern}")
        return str(value)
    if isinstance(value, Table):
        return " ".join(format_value(f"{name}[{i}]", v) for i, v in enumerate(value))
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if not math.isfinite(x):
            raise DeckError(f"{name} = {x!r}: a deck value must be a finite number")
        return repr(x)
    raise DeckError(f"{name} = {value!r}: only numbers, on/off, tables of numbers and file names go into a deck")


def render(template_text, values):
    """Fill every ``{{name}}`` of ``template_text`` from ``values``.

    Every placeholder must have a value and every value a placeholder, so a
    renamed variable cannot silently keep a default.
    """
    wanted = set(PLACEHOLDER.findall(template_text))
    missing = sorted(wanted - set(values))
    unused = sorted(set(values) - wanted)
    if missing or unused:
        raise DeckError(f"template and values disagree: missing {missing}, unused {unused}")
    text = {name: format_value(name, v) for name, v in values.items()}
    return PLACEHOLDER.sub(lambda m: text[m.group(1)], template_text)


def read_template(name, template_dir=TEMPLATE_DIR):
    """Text of template ``name`` from ``template_dir``."""
    return (Path(template_dir) / name).read_text()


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
    return Table(float(v) for v in table.ravel())


def segment_values(segment_cases, dump_file):
    """Template values of one segment from its plan rows (all share material, dt and scene)."""
    first = segment_cases.iloc[0]
    n = len(segment_cases)
    n_types = n + 1
    spheres = segment_cases["sphere"].to_numpy()
    if not np.array_equal(np.sort(spheres), np.arange(1, n + 1)):
        raise DeckError(f"segment {first['segment']}: sphere numbers must be 1..{n}, got {sorted(spheres)}")
    order = np.argsort(spheres)
    eta = segment_cases["eta"].to_numpy()[order]
    diameter = float(first["diameter"])
    travel = abs(float(first["vz0"])) * float(first["t_run"]) + math.sqrt(2.0 * first["gravity"] * first["h0"]) * float(
        first["t_run"])
    return {
        "n_spheres": n,
        "n_types": n_types,
        "diameter": diameter,
        "radius": float(first["radius"]),
        "density": float(first["rho"]),
        "z0": float(first["z0"]),
        "vz0": float(first["vz0"]),
        "gravity": float(first["gravity"]),
        "dt": float(first["dt"]),
        "n_steps": int(first["n_steps"]),
        "spacing": SPACING_PER_DIAMETER * diameter,
        "box_x": SPACING_PER_DIAMETER * diameter * n,
        "box_y": SPACING_PER_DIAMETER * diameter,
        "box_zlo": -(2.0 * diameter + 2.0 * travel),
        "box_zhi": float(first["z0"]) + 2.0 * diameter + 2.0 * travel,
        "skin": SKIN_PER_DIAMETER * diameter,
        "limit_force": bool(first["limit_force"]),
        "kn_table": pair_table(n_types, np.full(n, float(first["kappa"]))),
        "gamman_abs_table": pair_table(n_types, eta),
        "zero_table": Table([0.0] * (n_types * n_types)),
        "dump_file": FileName(dump_file),
    }


def segment_file_names(n_segments):
    """Deck and dump names of the segments, padded as LIGGGHTS' ``loop ... pad`` pads them."""
    width = len(str(n_segments))
    return [(f"segment_{k:0{width}d}.in", f"segment_{k:0{width}d}.dump") for k in range(1, n_segments + 1)]


def render_batch(batch_cases, workdir, template_dir=TEMPLATE_DIR):
    """Write the decks of one batch into ``workdir``; return ``(driver deck, [(segment id, dump path)])``.

    The driver runs ``segment_<k>.in`` for k = 1..n in one LIGGGHTS process.
    """
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    segment_template = read_template(SEGMENT_TEMPLATE, template_dir)
    segments = sorted(batch_cases["segment"].unique())
    names = segment_file_names(len(segments))
    dumps = []
    for segment, (deck_name, dump_name) in zip(segments, names):
        rows = batch_cases[batch_cases["segment"] == segment]
        deck = render(segment_template, segment_values(rows, dump_name))
        (workdir / deck_name).write_text(deck)
        dumps.append((int(segment), workdir / dump_name))
    driver = workdir / "batch.in"
    driver.write_text(render(read_template(BATCH_TEMPLATE, template_dir), {"n_segments": len(segments)}))
    return driver, dumps
