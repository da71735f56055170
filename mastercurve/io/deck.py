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
import pandas as pd

TEMPLATE_DIR = Path(__file__).resolve().parents[2] / "liggghts_templates"
SEGMENT_TEMPLATE = "drop_linear.in"
# the segment deck of each contact model (the plan's `model` column)
SEGMENT_TEMPLATES = {"hooke_stiffness": SEGMENT_TEMPLATE, "hertz": "drop_hertz.in",
                     "hertz_stiffness": "drop_hertz_stiffness.in"}
BATCH_TEMPLATE = "batch.in"
INCLUDED_DECKS = ("place_spheres.in",)  # copied beside the rendered decks as they are
PLACEHOLDER = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")
_FILE_NAME = re.compile(r"^[A-Za-z0-9_]+\.[A-Za-z0-9]+$")
SPACING_PER_DIAMETER = 3.0  # sphere centres this many diameters apart: they never meet
SKIN_PER_DIAMETER = 0.5  # wall neighbour-list skin


class DeckError(ValueError):
    """A value that may not go into a deck, or a template/value mismatch."""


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


def format_value(name, value):
    """Deck text of one validated value; raises :class:`DeckError` for anything else."""
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, FileName):
        if not _FILE_NAME.match(value):
            raise DeckError(f"{name} = {value!r}: a file name in a deck must match {_FILE_NAME.pattern}")
        return str(value)
    if isinstance(value, Table):
        # a table holds few distinct values (mostly zeros): format each once
        numbers_ = value.values
        if not np.isfinite(numbers_).all():
            raise DeckError(f"{name}: a deck table must hold finite numbers only")
        distinct, where = np.unique(numbers_, return_inverse=True)
        text = np.array([repr(float(v)) for v in distinct], dtype=object)
        return " ".join(text[where.ravel()])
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
    return Table(table)


_NUMERIC_COLUMNS = ("rho", "diameter", "h0", "gravity", "dt", "z0", "vz0", "n_steps")
# the contact-law columns each model's template is filled from
_MODEL_COLUMNS = {"hooke_stiffness": ("kappa", "eta"),
                  "hertz": ("youngs_modulus", "poisson_ratio", "youngs_modulus_wall", "poisson_ratio_wall",
                            "e_requested"),
                  "hertz_stiffness": ("kn_hertz", "gamman_hertz")}


def _flag(name, value):
    """A true boolean (a plan read back from CSV gives numpy bools), never a truthy string."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise DeckError(f"{name} = {value!r}: must be true or false")


def segment_values(segment_cases, dump_file):
    """Template values of one segment from its plan rows (they share dt, run length and scene).

    Sphere ``k`` (atom type ``k``) gets the ``k``-th diameter, density, start
    height, stiffness and damping, in the order of the plan's ``sphere`` column.
    """
    rows = segment_cases.sort_values("sphere")
    first = rows.iloc[0]
    n = len(rows)
    if not np.array_equal(rows["sphere"].to_numpy(), np.arange(1, n + 1)):
        raise DeckError(f"segment {first['segment']}: sphere numbers must be 1..{n}, got {rows['sphere'].tolist()}")
    for column in ("dt", "n_steps", "vz0", "gravity", "h0", "limit_force"):
        if rows[column].nunique(dropna=False) != 1:
            raise DeckError(f"segment {first['segment']}: spheres of a segment must share {column}")
    model = segment_model(rows)
    for column in _NUMERIC_COLUMNS + _MODEL_COLUMNS[model]:  # every row, not only the first: a plan may come from a CSV
        values = rows[column]
        if (not pd.api.types.is_numeric_dtype(values) or pd.api.types.is_bool_dtype(values)
                or not np.isfinite(values.to_numpy(dtype=float)).all()):
            raise DeckError(f"segment {first['segment']}: plan column {column} must hold finite numbers, got "
                            f"{values.tolist()[:3]}")
    for value in rows["limit_force"]:
        _flag("limit_force", value)
    n_types = n + 1
    diameter = rows["diameter"].to_numpy(dtype=float)
    z0 = rows["z0"].to_numpy(dtype=float)
    d_max = float(diameter.max())
    t_run = float(first["n_steps"]) * float(first["dt"])
    # furthest any sphere can travel: at most its impact speed (or the speed of a
    # fall from h0), and again as much for a sphere pushed through the wall
    speed = abs(float(first["vz0"])) + math.sqrt(2.0 * float(first["gravity"]) * float(first["h0"]))
    travel = speed * t_run
    common = {
        "n_spheres": n,
        "n_types": n_types,
        "sphere_diameters": Table(diameter),
        "sphere_densities": Table(rows["rho"].to_numpy(dtype=float)),
        "sphere_z0s": Table(z0),
        "vz0": float(first["vz0"]),
        "gravity": float(first["gravity"]),
        "dt": float(first["dt"]),
        "n_steps": int(first["n_steps"]),
        "spacing": SPACING_PER_DIAMETER * d_max,
        "box_x": SPACING_PER_DIAMETER * d_max * n,
        "box_y": SPACING_PER_DIAMETER * d_max,
        "box_zlo": -(2.0 * d_max + 2.0 * travel),
        "box_zhi": float(z0.max()) + 2.0 * d_max + 2.0 * travel,
        "skin": SKIN_PER_DIAMETER * float(diameter.min()),
        "limit_force": _flag("limit_force", first["limit_force"]),
        "zero_table": Table(np.zeros(n_types * n_types)),
        "dump_file": FileName(dump_file),
    }
    return dict(common, **_model_values(rows, model, n_types))


def segment_model(rows):
    """The contact model of a segment's plan rows (``hooke_stiffness`` if the plan has no ``model``)."""
    models = rows["model"].fillna("hooke_stiffness").unique() if "model" in rows else ["hooke_stiffness"]
    if len(models) != 1:
        raise DeckError(f"segment {rows.iloc[0]['segment']}: spheres of a segment must share the model, got {list(models)}")
    if models[0] not in SEGMENT_TEMPLATES:
        raise DeckError(f"segment {rows.iloc[0]['segment']}: model {models[0]!r}: valid are {list(SEGMENT_TEMPLATES)}")
    return str(models[0])


def _model_values(rows, model, n_types):
    """The contact-law values of a segment's template (per-type and per-type-pair tables)."""
    def column(name):
        return rows[name].to_numpy(dtype=float)

    if model == "hooke_stiffness":
        return {"kn_table": pair_table(n_types, column("kappa")),
                "gamman_abs_table": pair_table(n_types, column("eta"))}
    if model == "hertz":
        wall_y, wall_nu = np.unique(column("youngs_modulus_wall")), np.unique(column("poisson_ratio_wall"))
        if wall_y.size != 1 or wall_nu.size != 1:
            raise DeckError(f"segment {rows.iloc[0]['segment']}: spheres of a segment must share the wall material")
        # sphere-sphere pairs never touch; 1.0 keeps LIGGGHTS' check 0.05 < e <= 1 happy
        return {"youngs_moduli": Table(list(column("youngs_modulus")) + [float(wall_y[0])]),
                "poisson_ratios": Table(list(column("poisson_ratio")) + [float(wall_nu[0])]),
                "restitution_table": pair_table(n_types, column("e_requested"), default=1.0)}
    return {"kn_table": pair_table(n_types, column("kn_hertz")),
            "gamman_table": pair_table(n_types, column("gamman_hertz"))}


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
    segments = sorted(batch_cases["segment"].unique())
    names = segment_file_names(len(segments))
    dumps = []
    by_segment = dict(tuple(batch_cases.groupby("segment")))
    for segment, (deck_name, dump_name) in zip(segments, names):
        rows = by_segment[segment]
        template = read_template(SEGMENT_TEMPLATES[segment_model(rows)], template_dir)
        deck = render(template, segment_values(rows, dump_name))
        (workdir / deck_name).write_text(deck)
        dumps.append((int(segment), workdir / dump_name))
    for name in INCLUDED_DECKS:
        (workdir / name).write_text(read_template(name, template_dir))
    driver = workdir / "batch.in"
    driver.write_text(render(read_template(BATCH_TEMPLATE, template_dir), {"n_segments": len(segments)}))
    return driver, dumps
