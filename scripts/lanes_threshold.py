"""Benchmark: where the Python-float lanes beat the NumPy loop (``LANES_MAX_CASES`` of ``physics.accurate`` and
``physics.verlet3d_lanes``).

    .venv/bin/python scripts/lanes_threshold.py [DECK ...]

Captures every call of :func:`mastercurve.physics.verlet3d.wall_impact` (the 3-D wall replica of the tangential
and rolling tables) and of :func:`mastercurve.physics.accurate.accurate_rebound` with a Hertz law (the RK4
reference) that ``mastercurve check`` makes on the decks (default: the test decks), then runs each
again both ways, lanes forced on and off, in this one process, and prints the number of cases, the steps (the
longest case and their sum), both times and their ratio.  Both ways give the same doubles
(``tests/unit/test_verlet3d_lanes.py``, ``tests/unit/test_accurate_lanes.py``): only the time differs.  The
machine is shared: compare the ratios of one run.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

import mastercurve.physics.accurate as accurate
import mastercurve.physics.verlet3d as verlet3d
from mastercurve.check.deck import check_deck

DECKS = Path(__file__).resolve().parents[1] / "tests" / "fixtures" / "decks"
FORCED = {True: 10 ** 9, False: 0}  # lanes on: any number of cases; off: none


def _capture(decks):
    calls = {"wall_impact": [], "accurate_rebound": []}
    real = verlet3d.wall_impact, accurate.accurate_rebound

    def wall(*a, **k):
        calls["wall_impact"].append((a, k))
        return real[0](*a, **k)

    def rk4(*a, **k):
        if type(a[1]) is accurate.HertzDamped:
            calls["accurate_rebound"].append((a, k))
        return real[1](*a, **k)
    verlet3d.wall_impact, accurate.accurate_rebound = wall, rk4
    try:
        for deck in decks:
            check_deck(deck)
    finally:
        verlet3d.wall_impact, accurate.accurate_rebound = real
    return calls


def _timed(module, run, lanes):
    saved = module.LANES_MAX_CASES
    module.LANES_MAX_CASES = FORCED[lanes]
    try:
        start = time.perf_counter()
        out = run()
        return time.perf_counter() - start, out
    finally:
        module.LANES_MAX_CASES = saved


def main(argv=None):
    decks = [Path(d) for d in (sys.argv[1:] if argv is None else argv)] or sorted(DECKS.glob("*.in"))
    calls = _capture(decks)
    print(f"{'call':18s} {'cases':>5s} {'max steps':>9s} {'sum steps':>10s} {'lanes s':>8s} {'NumPy s':>8s} "
          f"{'NumPy/lanes':>11s}")
    for name, module in (("wall_impact", verlet3d.lanes), ("accurate_rebound", accurate)):
        seen = set()
        for a, k in calls[name]:
            run = (lambda a=a, k=k: verlet3d.wall_impact(*a, **k)) if name == "wall_impact" else (
                lambda a=a, k=k: accurate.accurate_rebound(*a, **k))
            t_lanes, out = _timed(module, run, True)
            t_numpy, _ = _timed(module, run, False)
            if name == "wall_impact":  # the steps asked for (a case's run ends there)
                n = np.asarray(out.x_m).shape[0]
                steps = np.broadcast_to(np.asarray(k.get("n_steps", a[7] if len(a) > 7 else 0)), (n,))
            else:
                steps = np.asarray(out.steps)
            key = (name, steps.size, int(steps.max(initial=0)), int(steps.sum()))
            if key in seen or steps.size == 0:
                continue
            seen.add(key)
            print(f"{name:18s} {steps.size:5d} {key[2]:9d} {key[3]:10d} {t_lanes:8.3f} {t_numpy:8.3f} "
                  f"{t_numpy / t_lanes:11.2f}")


if __name__ == "__main__":
    main()
