"""``check`` on many decks: the decks of a list of files and folders, one name per deck, and the summary table.

``mastercurve check DECK...`` and the Snakemake target ``check`` (``config/check.yaml``:
``results/check/<deck>.json`` per deck, ``results/check/summary.csv``) share these:

* :func:`read_check_config` / :func:`check_config`: the decks of a config (files and folders),
  every one checked to exist before any run, each with a unique name (:func:`deck_names`);
* :func:`report_json`: the JSON of one deck's report, the same text as ``check --json``, and
  :func:`failure_record`: the record of a deck whose check failed (the others go on);
* :func:`summary_row`: one row of the summary table per deck record (:data:`SUMMARY_COLUMNS`).
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import yaml

from ..io.deckmodel import IssueKind
from .report import MEASURED

# the files of a folder that are decks: LIGGGHTS' own naming (in.*) and the usual suffixes
DECK_PATTERNS = ("*.in", "in.*", "*.liggghts", "*.lmp")
SUMMARY_COLUMNS = ("deck", "path", "contacts", "measured", "warnings", "unsupported", "status")
CHECK_KEYS = {"decks": "a list of deck files and folders", "impact_velocity": "m/s, a number > 0 (default: each "
              "deck's particle velocities, else its characteristicVelocity)", "error_target": "a number > 0"}


class CheckConfigError(ValueError):
    """A check config that cannot be used; the message names the file, the key or entry, and what is valid."""


def decks_of_folder(folder):
    """The deck files of ``folder`` (not recursive): names matching :data:`DECK_PATTERNS`, sorted."""
    found = {p for pattern in DECK_PATTERNS for p in Path(folder).glob(pattern) if p.is_file()}
    return sorted(found)


def expand_decks(entries, base=Path(".")):
    """The deck files of ``entries`` (deck files and folders; relative ones from ``base``), in order, once each.

    Raises
    ------
    CheckConfigError
        For an entry that does not exist, or a folder without a deck.
    """
    out = []
    for entry in entries:
        if not isinstance(entry, str) or not entry.strip():
            raise CheckConfigError(f"decks: entry {entry!r} is not a path (give a deck file or a folder)")
        path = Path(entry).expanduser()
        path = path if path.is_absolute() else Path(base) / path
        if path.is_dir():
            found = decks_of_folder(path)
            if not found:
                raise CheckConfigError(f"decks: folder {entry!r} ({path}) holds no deck (files named "
                                       f"{', '.join(DECK_PATTERNS)})")
            out += found
        elif path.is_file():
            out.append(path)
        else:
            raise CheckConfigError(f"decks: {entry!r} does not exist ({path}): give a deck file or a folder")
    return list(dict.fromkeys(out))


def _stem(path):
    name = path.name
    return name[:-3] if name.endswith(".in") and len(name) > 3 else name


def deck_names(paths):
    """``{name: path}``: a unique name per deck for ``results/check/<name>.json``.

    The file name without ``.in``; where two decks share it, their folders are
    put in front (``run1__in.liggghts`` and ``run2__in.liggghts``).  Characters
    other than letters, digits, ``.``, ``-`` and ``_`` become ``_``.
    """
    paths = [Path(p) for p in paths]
    depth = [0] * len(paths)

    def name(k):
        parts = [*paths[k].parent.parts[len(paths[k].parent.parts) - depth[k]:], _stem(paths[k])] if depth[k] else [
            _stem(paths[k])]
        return re.sub(r"[^A-Za-z0-9._-]", "_", "__".join(parts))

    while True:
        names = [name(k) for k in range(len(paths))]
        clash = {n for n in names if names.count(n) > 1}
        grow = [k for k, n in enumerate(names) if n in clash and depth[k] < len(paths[k].parent.parts)]
        if not grow:
            if clash:  # the same name from the same path spelt differently: keep the first
                raise CheckConfigError(f"decks: two decks get the name {sorted(clash)[0]!r}")
            return dict(zip(names, paths))
        for k in grow:
            depth[k] += 1


class CheckConfig:
    """A validated check config: ``decks`` (``{name: path}``), ``impact_velocity``, ``error_target``."""

    def __init__(self, decks, impact_velocity=None, error_target=None):
        self.decks, self.impact_velocity, self.error_target = decks, impact_velocity, error_target


def check_config(raw, base=Path("."), where="check config"):
    """The :class:`CheckConfig` of a mapping (a config file's contents); deck paths relative to ``base``.

    Raises
    ------
    CheckConfigError
        Naming the key or entry and what is valid, before any deck is checked.
    """
    if not isinstance(raw, dict):
        raise CheckConfigError(f"{where}: must be a mapping with 'decks: [deck files and folders]'")
    unknown = [k for k in raw if k not in CHECK_KEYS]
    if unknown:
        raise CheckConfigError(f"{where}: unknown key {unknown[0]!r}; valid keys: " + "; ".join(
            f"{k} ({text})" for k, text in CHECK_KEYS.items()))
    entries = raw.get("decks")
    if isinstance(entries, str):
        entries = [entries]
    if not isinstance(entries, list) or not entries:
        raise CheckConfigError(f"{where}: decks = {entries!r}: must be a non-empty list of deck files and folders")
    options = {}
    for key in ("impact_velocity", "error_target"):
        value = raw.get(key)
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))
                                  or not math.isfinite(value) or not value > 0):
            raise CheckConfigError(f"{where}: {key} = {value!r}: must be {CHECK_KEYS[key]}")
        options[key] = None if value is None else float(value)
    try:
        decks = deck_names(expand_decks(entries, base))
    except CheckConfigError as err:
        raise CheckConfigError(f"{where}: {err}") from None
    return CheckConfig(decks, **options)


def read_check_config(path, base=Path(".")):
    """:func:`check_config` of the YAML file at ``path``."""
    try:
        text = Path(path).read_text()
    except OSError as err:
        raise CheckConfigError(f"check config {path}: cannot read ({err.strerror})") from None
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise CheckConfigError(f"check config {path}: not YAML ({err})") from None
    return check_config(raw, base, where=f"check config {path}")


def _json_default(obj):
    if hasattr(obj, "item"):
        return obj.item()
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def nan_to_null(obj):
    """``obj`` with every non-finite float as None (JSON has no NaN)."""
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: nan_to_null(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [nan_to_null(v) for v in obj]
    return obj


def to_json(record):
    """The JSON text of a record (indented, NaN as null), as ``check --json`` writes it."""
    return json.dumps(nan_to_null(record), indent=2, allow_nan=False, default=_json_default) + "\n"


def report_record(report):
    """The record of a :class:`~mastercurve.check.report.CheckReport`: its fields and ``n_warnings``."""
    return report.as_dict() | {"n_warnings": report.n_warnings()}


def report_json(report):
    """The JSON text of one deck's report (``check --json``)."""
    return to_json(report_record(report))


def failure_record(deck, error):
    """The record of a deck whose check failed (``error``: the message); the summary says so."""
    return {"deck": str(deck), "error": str(error)}


def summary_row(name, record):
    """One row of the summary table (:data:`SUMMARY_COLUMNS`): deck ``name`` and its record (report or failure)."""
    path = str(record.get("deck", ""))
    if "error" in record:
        return {"deck": name, "path": path, "contacts": 0, "measured": 0, "warnings": 0, "unsupported": 0,
                "status": f"error: {record['error']}"}
    contacts = record.get("contacts") or []
    return {"deck": name, "path": path, "contacts": len(contacts),
            "measured": sum(1 for c in contacts if c.get("liggghts_status") in MEASURED),
            "warnings": int(record.get("n_warnings") or 0),
            "unsupported": sum(1 for i in record.get("issues") or [] if i.get("kind") == IssueKind.UNSUPPORTED),
            "status": "ok"}
