"""Writing results so that a killed job leaves the whole file or none."""

from __future__ import annotations

import contextlib
import os
from pathlib import Path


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


def write_csv(table, path):
    """``table.to_csv(path, index=False)``, atomically."""
    with atomic_path(path) as tmp:
        table.to_csv(tmp, index=False)


def write_text(text, path):
    """Write ``text`` to ``path``, atomically."""
    with atomic_path(path) as tmp:
        Path(tmp).write_text(text)
