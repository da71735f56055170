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

from ..models import LAWS, SCENES, LawInputError
from ..models.slots import model_of
from ..models.deckvalues import FileName, Table, pair_table  # noqa: F401 (the value types of a deck)
from .resources import templates_dir

TEMPLATE_DIR = templates_dir()  # liggghts_templates/ of the repository or the wheel's copy (io.resources)
BATCH_TEMPLATE = "batch.in"
PLACEHOLDER = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)\s*\}\}")
_FILE_NAME = re.compile(r"^[A-Za-z0-9_]+\.[A-Za-z0-9]+$")
SPACING_PER_DIAMETER = 3.0  # sphere centres this many diameters apart: they never meet
SKIN_PER_DIAMETER = 0.5  # wall neighbour-list skin


class DeckError(ValueError):
    """A value that may not go into a deck, or a template/value mismatch."""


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


_NUMERIC_COLUMNS = ("rho", "diameter", "impact_speed", "gravity", "dt", "z0", "vz0", "n_steps")


def _flag(name, value):
    """A true boolean (a plan read back from CSV gives numpy bools), never a truthy string."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise DeckError(f"{name} = {value!r}: must be true or false")


def check_segments(cases):
    """Refuse plan rows that may not become decks; ``cases``: the rows of one or many segments.

    Every segment: one scene and one law of the registry, sphere numbers 1..n, one
    value of each of its scene's ``segment_shared`` columns and of its law's
    ``segment_columns`` (the wall's material), and a true boolean ``limit_force``.
    The segments of the scenes rendered from plan columns (no ``deck_values`` of
    their own, :func:`segment_values`) also: finite numbers in every column that
    becomes a deck value, true booleans in every row's ``limit_force``.  Whole
    columns are checked at once (a batch holds ~4,000 rows).

    Raises
    ------
    DeckError
        Naming the segment, the column and what would be valid.
    """
    cases = cases.sort_values(["segment", "sphere"], kind="stable")
    if ("model" not in cases or not cases["model"].isin(list(LAWS)).all()
            or not cases["scene"].isin(list(SCENES)).all()):
        for _, rows in cases.groupby("segment", sort=True):
            segment_law(rows), segment_scene(rows)  # raises, naming the first segment off the registry
    laws = {name: LAWS[name] for name in cases["model"].unique()}
    law_shared = sorted({c for law in laws.values() for c in law.segment_columns})
    _check_shared(cases, ["model", "scene"] + law_shared)
    sphere = cases["sphere"].to_numpy()
    expected = cases.groupby("segment", sort=True).cumcount().to_numpy() + 1
    if not np.array_equal(sphere, expected):
        segment = cases["segment"].to_numpy()[np.flatnonzero(sphere != expected)[0]]
        numbers = cases.loc[cases["segment"] == segment, "sphere"].tolist()
        raise DeckError(f"segment {segment}: sphere numbers must be 1..{len(numbers)}, got {numbers}")
    scenes = cases["scene"].unique()
    for name in scenes:
        _check_shared(cases[cases["scene"] == name] if len(scenes) > 1 else cases, list(SCENES[name].segment_shared))
    for value in cases.groupby("segment", sort=True).head(1)["limit_force"]:  # each segment's first row
        _flag("limit_force", value)
    own = {name for name in scenes if SCENES[name].deck_values is None}
    cases = cases[cases["scene"].isin(own)] if len(own) < len(scenes) else cases
    if cases.empty:
        return
    for name in cases["model"].unique():
        law = LAWS[name]
        rows = cases[cases["model"] == name] if len(laws) > 1 else cases
        for column in _NUMERIC_COLUMNS + tuple(law.columns) + tuple(law.force_columns):
            bad = _not_finite_numbers(rows[column])  # every row, not only the first: a plan may come from a CSV
            if bad is not None:
                segment = rows["segment"].to_numpy()[bad]
                values = rows.loc[rows["segment"] == segment, column]
                raise DeckError(f"segment {segment}: plan column {column} must hold finite numbers, got "
                                f"{values.tolist()[:3]}")
    if not pd.api.types.is_bool_dtype(cases["limit_force"]):
        for value in cases["limit_force"]:
            _flag("limit_force", value)


def _not_finite_numbers(values):
    """Position of the first value that is not a finite number (a boolean is not one), or None.

    A column of any dtype but a numeric one is refused whole (a plan read back from
    CSV with text in it); its first non-number is named, else its first row.
    """
    if pd.api.types.is_numeric_dtype(values) and not pd.api.types.is_bool_dtype(values):
        bad = np.flatnonzero(~np.isfinite(values.to_numpy(dtype=float)))
        return int(bad[0]) if bad.size else None
    for k, value in enumerate(values.tolist()):
        if (isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real)
                or not math.isfinite(float(value))):
            return k
    return 0


def _check_shared(cases, columns):
    """Refuse a segment whose spheres hold more than one value of any of ``columns``."""
    counts = cases.groupby("segment", sort=True)[columns].nunique(dropna=False)
    for column in columns:
        several = (counts[column] != 1).to_numpy()
        if several.any():
            raise DeckError(f"segment {counts.index[several][0]}: spheres of a segment must share {column}")


def segment_values(segment_cases, dump_file, contact_deck):
    """Template values of one segment from its plan rows (they share dt, run length, scene and law).

    Sphere ``k`` (atom type ``k``) gets the ``k``-th diameter, density and start
    height, in the order of the plan's ``sphere`` column; ``contact_deck`` is
    the file name of the segment's contact deck (:func:`contact_values`).
    Checked by :func:`check_segments`.
    """
    rows = segment_cases.sort_values("sphere")
    check_segments(rows)
    return _segment_values(rows, dump_file, contact_deck)


def _segment_values(rows, dump_file, contact_deck):
    """:func:`segment_values` of checked rows, sorted by sphere."""
    n = len(rows)
    n_types = n + 1
    diameter = rows["diameter"].to_numpy(dtype=float)
    z0 = rows["z0"].to_numpy(dtype=float)
    d_max = float(diameter.max())
    dt, n_steps = float(rows["dt"].iat[0]), int(rows["n_steps"].iat[0])
    vz0, impact_speed = float(rows["vz0"].iat[0]), float(rows["impact_speed"].iat[0])
    t_run = n_steps * dt
    # furthest any sphere can travel: at most its impact speed (or the speed of a
    # fall from h0), and again as much for a sphere pushed through the wall
    speed = abs(vz0) + impact_speed
    travel = speed * t_run
    common = {
        "n_spheres": n,
        "n_types": n_types,
        "sphere_diameters": Table(diameter),
        "sphere_densities": Table(rows["rho"].to_numpy(dtype=float)),
        "sphere_z0s": Table(z0),
        "vz0": vz0,
        "gravity": float(rows["gravity"].iat[0]),
        "dt": dt,
        "n_steps": n_steps,
        "spacing": SPACING_PER_DIAMETER * d_max,
        "box_x": SPACING_PER_DIAMETER * d_max * n,
        "box_y": SPACING_PER_DIAMETER * d_max,
        "box_zlo": -(2.0 * d_max + 2.0 * travel),
        "box_zhi": float(z0.max()) + 2.0 * d_max + 2.0 * travel,
        "skin": SKIN_PER_DIAMETER * float(diameter.min()),
        "zero_table": Table(np.zeros(n_types * n_types)),
        "dump_file": FileName(dump_file),
        "contact_deck": FileName(contact_deck),
    }
    return common


def contact_values(segment_cases):
    """Values of a segment's contact deck (the law's fragment): its tables and ``limit_force``.

    Checked by :func:`check_segments`.
    """
    rows = segment_cases.sort_values("sphere")
    check_segments(rows)
    return _contact_values(rows, LAWS[rows["model"].iat[0]])


def _contact_values(rows, law):
    """:func:`contact_values` of checked rows of ``law``, sorted by sphere."""
    return dict(law.deck_values(rows, len(rows) + 1), limit_force=bool(rows["limit_force"].iat[0]))


def segment_law(rows):
    """The contact law of a segment's plan rows (from the registry)."""
    models = rows["model"].unique() if "model" in rows else []
    if len(models) != 1:
        raise DeckError(f"segment {rows.iloc[0]['segment']}: spheres of a segment must share the model, got "
                        f"{list(models)}")
    if models[0] not in LAWS:
        raise DeckError(f"segment {rows.iloc[0]['segment']}: model {models[0]!r}: valid are {list(LAWS)}")
    return LAWS[models[0]]


def segment_scene(rows):
    """The scene of a segment's plan rows (from the registry)."""
    scenes = rows["scene"].unique()
    if len(scenes) != 1 or scenes[0] not in SCENES:
        raise DeckError(f"segment {rows.iloc[0]['segment']}: one scene of {list(SCENES)} per segment, got "
                        f"{list(scenes)}")
    return SCENES[scenes[0]]


def segment_model(rows, slot_name):
    """The model of slot ``slot_name`` that a segment's plan rows name (its slot column), validated on them."""
    try:
        model = model_of(rows, slot_name)
    except LawInputError as err:
        raise DeckError(f"segment {rows.iloc[0]['segment']}: {err}") from None
    model.validate(rows)
    return model


def segment_file_names(n_segments):
    """Deck and dump names of the segments, padded as LIGGGHTS' ``loop ... pad`` pads them."""
    width = len(str(n_segments))
    return [(f"segment_{k:0{width}d}.in", f"segment_{k:0{width}d}.dump", f"segment_{k:0{width}d}_contact.in")
            for k in range(1, n_segments + 1)]


def render_batch(batch_cases, workdir, template_dir=TEMPLATE_DIR):
    """Write the decks of one batch into ``workdir``; return ``(driver deck, [(segment id, dump path)])``.

    Each segment is its scene's skeleton ``segment_<k>.in`` and its normal law's
    contact deck ``segment_<k>_contact.in``, which the skeleton includes, and
    the fragment ``segment_<k>_<slot>.in`` of the model of each further slot the
    scene's skeleton includes (``Scene.slots``: ``tangential`` for the oblique
    scenes).
    The driver runs ``segment_<k>.in`` for k = 1..n in one LIGGGHTS process.
    """
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    batch_cases = batch_cases.sort_values(["segment", "sphere"], kind="stable")
    check_segments(batch_cases)  # every segment before any deck is written
    by_segment = batch_cases.groupby("segment", sort=True)
    names = segment_file_names(by_segment.ngroups)
    dumps = []
    included = set()
    templates = {}  # each template read once

    def template(name):
        if name not in templates:
            templates[name] = read_template(name, template_dir)
        return templates[name]

    for (segment, rows), (deck_name, dump_name, contact_name) in zip(by_segment, names):
        law, scene = LAWS[rows["model"].iat[0]], SCENES[rows["scene"].iat[0]]
        slot_models = {name: segment_model(rows, name) for name in scene.slots}  # validated first
        contact = render(template(law.template), _contact_values(rows, law))
        if scene.deck_values is None:
            values = _segment_values(rows, dump_name, contact_name)
        else:
            fragments = {}
            for name, model in slot_models.items():
                fragments[name] = contact_name.replace("_contact.in", f"_{name}.in")
                (workdir / fragments[name]).write_text(render(template(model.template),
                                                              model.deck_values(rows, len(rows) + 1)))
            values = scene.deck_values(rows, dump_name, contact_name, fragments)
        deck = render(template(scene.template), values)
        (workdir / contact_name).write_text(contact)
        (workdir / deck_name).write_text(deck)
        dumps.append((int(segment), workdir / dump_name))
        included.update(scene.included_decks)
    for name in sorted(included):
        (workdir / name).write_text(read_template(name, template_dir))
    driver = workdir / "batch.in"
    driver.write_text(render(read_template(BATCH_TEMPLATE, template_dir), {"n_segments": by_segment.ngroups}))
    return driver, dumps
