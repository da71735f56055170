"""Benchmark: the converged Hertz reference against the RK4 in time it replaced, on the rows ``check`` asks for.

    .venv/bin/python scripts/hertz_reference_cost.py [DECK ...] [--repeats N]

For every deck (default: the test decks with a ``hertz`` or ``hertz/stiffness`` contact) it runs
:func:`mastercurve.check.deck.check_deck` once, records the rows of each call of the Hertz laws' reference
(:func:`mastercurve.models.normal._hertz_family.reference`) that takes the converged reference (not the
planner's, which asks for RK4 at its own steps, as before), then times
:func:`mastercurve.physics.accurate.accurate_rebound_rows` on those rows both ways, in this process: converged
(:func:`mastercurve.physics.hertz_reference.hertz_rebound_converged`, what ``check`` uses) and RK4 in time at
``REFERENCE_STEPS_PER_CONTACT`` per contact time (before).  It prints the fastest of ``--repeats`` calls of
each, their ratio and the largest difference in e.  The machine is shared: compare the ratios, from one run.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import mastercurve.models.normal._hertz_family as family
from mastercurve.check.deck import check_deck
from mastercurve.physics.accurate import accurate_rebound_rows
from mastercurve.physics.hertz_reference import REFERENCE_STEPS_PER_CONTACT, hertz_rebound_converged

DECKS = Path(__file__).resolve().parents[1] / "tests" / "fixtures" / "decks"
DEFAULT = ("centrifuge.in", "box_cohesion.in", "legacy_1x.in", "cohesion_sjkr2_hertz.in", "hertz_walls.in",
           "hertz_limitforce.in")


def reference_calls(deck):
    """The ``accurate_rebound_rows`` arguments of each converged Hertz reference call of ``check_deck(deck)``."""
    calls, real = [], family.accurate_rebound_rows

    def record(*args, **kwargs):
        if kwargs.get("converged") is not None:
            calls.append(args[:7])
        return real(*args, **kwargs)

    family.accurate_rebound_rows = record
    try:
        check_deck(deck)
    finally:
        family.accurate_rebound_rows = real
    return calls


def fastest(fn, repeats):
    best = None
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        took = time.perf_counter() - start
        best = took if best is None or took < best else best
    return best, out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("decks", nargs="*", help="decks (default: the test decks with Hertz contacts)")
    parser.add_argument("--repeats", type=int, default=5, help="timed calls of each way (default 5)")
    args = parser.parse_args(argv)
    decks = [Path(d) for d in args.decks] or [DECKS / name for name in DEFAULT]
    print(f"{'deck':28s} {'rows':>5s} {'converged [ms]':>15s} {'RK4 [ms]':>10s} {'ratio':>7s} {'max |de|':>10s}")
    for deck in decks:
        for m, law, v0, tc, _, g, lf in reference_calls(deck):
            t_new, new = fastest(lambda: accurate_rebound_rows(m, law, v0, tc, None, g, lf,
                                                               converged=hertz_rebound_converged), args.repeats)
            t_old, old = fastest(lambda: accurate_rebound_rows(m, law, v0, tc, REFERENCE_STEPS_PER_CONTACT, g, lf),
                                 args.repeats)
            diff = float(np.max(np.abs(new.e - old.e))) if np.size(m) else 0.0
            print(f"{deck.name:28s} {np.size(m):5d} {1e3 * t_new:15.1f} {1e3 * t_old:10.1f} {t_old / t_new:7.1f} "
                  f"{diff:10.2e}")


if __name__ == "__main__":
    main()
