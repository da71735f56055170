"""Writing results so that a killed job leaves the whole file or none."""

from __future__ import annotations

import contextlib
import os
import re
from pathlib import Path

import numpy as np
import pandas as pd


@contextlib.contextmanager
def atomic_path(path):
    """Yield a temporary path beside ``path``; move it onto ``path`` only if the block succeeds.

    A job killed mid-write leaves no partial output, so Snakemake re-runs it
    on the next invocation instead of stopping on an incomplete file.
    """
    path = Path(path)
    partial = path.with_name(f".{path.name}.partial{path.suffix}")
    try:
        yield partial
        os.replace(partial, path)
    finally:
        partial.unlink(missing_ok=True)


def _csv_fields(column):
    """The text of each value of ``column`` as ``DataFrame.to_csv`` writes it, or None if not handled here.

    float64: the shortest repr that reads back to the same double (what
    ``to_csv``'s ``astype(str)`` gives), '' for NaN; integers and booleans: ``str``;
    strings: as they are, '' for a missing value.  Any other dtype or value: None.
    """
    if not isinstance(column.dtype, (np.dtype, pd.StringDtype)):  # e.g. nullable integers: to_csv's own text
        return None
    values = column.to_numpy()
    kind = values.dtype.kind
    if values.dtype == np.float64:
        # each distinct double formatted once (a plan's columns hold few): distinct by bits, so -0.0 is not 0.0
        bits, where = np.unique(values.view(np.uint64), return_inverse=True)
        text = np.array(list(map(float.__repr__, bits.view(np.float64).tolist())), dtype=object)
        text[np.isnan(bits.view(np.float64))] = ""
        return text[where.ravel()].tolist()
    if kind in "iub":
        return list(map(str, values.tolist()))
    if kind == "O":
        fields = values.tolist()
        for i, value in enumerate(fields):
            if not isinstance(value, str):
                if value is None or (isinstance(value, float) and value != value):
                    fields[i] = ""
                else:
                    return None
            elif _CSV_SPECIAL.search(value):
                fields[i] = _csv_quoted(value)
        return fields
    return None


# to_csv's csv dialect: delimiter ",", quotechar '"' (doubled inside a field), line terminator "\n", minimal
# quoting, which quotes a field holding any of the three (tests/unit/test_files.py compares the bytes)
_CSV_SPECIAL = re.compile('[,"\n]')


def _csv_quoted(text):
    return '"' + text.replace('"', '""') + '"'


def write_csv(table, path):
    """``table.to_csv(path, index=False)``, atomically; the same bytes, written faster.

    ``to_csv`` formats each float through NumPy's ``astype(str)``: 0.5 s for the
    paper grid's plan (19,800 rows, 41 columns), on the run's critical path.  The
    columns of our tables (float64, integers, booleans, strings) are formatted here
    with ``float.__repr__``, the same shortest round-trip text, each distinct value
    once, and quoted as ``to_csv``'s ``csv`` dialect quotes (``tests/unit/test_files.py``
    compares the bytes); any other table, and a one-column one, goes through ``to_csv``.
    """
    fields = [_csv_fields(table[name]) for name in table.columns] if all(
        isinstance(name, str) for name in table.columns) and table.columns.is_unique and len(table.columns) else [None]
    with atomic_path(path) as tmp:
        if any(f is None for f in fields) or len(fields) < 2:  # one column: csv writes an empty field as ""
            table.to_csv(tmp, index=False)
            return
        header = ",".join(_csv_quoted(n) if _CSV_SPECIAL.search(n) else n for n in table.columns)
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            f.write(header + "\n")
            f.writelines(",".join(row) + "\n" for row in zip(*fields))


def write_text(text, path):
    """Write ``text`` to ``path``, atomically."""
    with atomic_path(path) as tmp:
        Path(tmp).write_text(text)
