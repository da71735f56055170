"""Plain-text tables for the console (the CLI's and the regression's reports)."""

from __future__ import annotations

import argparse
import math


def format_number(x, digits=6):
    """``x`` to ``digits`` significant digits; ``-`` for None or NaN."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return f"{x:.{digits}g}"


def table(headers, rows):
    """Columns left-aligned to their widest cell, a dashed rule under the header."""
    widths = [max(len(h), *(len(r[k]) for r in rows)) for k, h in enumerate(headers)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(headers, widths)), "  ".join("-" * w for w in widths)]
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in rows]
    return "\n".join(lines)


def finite_number(text):
    """An ``argparse`` type: ``text`` as a finite float, or an error naming it."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value
