"""Benchmark: where the Python-float lanes beat the NumPy loop (``LANES_MAX_CASES`` of ``physics.accurate`` and
``physics.verlet3d_lanes``, and its ``PAIR_LANES_MAX_CASES``).

    .venv/bin/python scripts/lanes_threshold.py [DECK ...]

Captures every call of :func:`mastercurve.physics.verlet3d.wall_impact` (the 3-D wall replica of the tangential
and rolling tables), of :func:`mastercurve.physics.verlet3d.head_on_impact` (the cohesion table's pairs) and of :func:`mastercurve.physics.accurate.accurate_rebound` with a Hertz law (the RK4
reference) that ``mastercurve check`` makes on the decks (default: the test decks), then runs each
again both ways, lanes forced on and off, in this one process, and prints the number of cases, the steps (the
longest case and their sum), both times and their ratio.  Both ways give the same doubles
(``tests/unit/test_verlet3d_lanes.py``, ``tests/unit/test_accurate_lanes.py``): only the time differs.  A
``head_on_impact`` call is run again with the synthetic head-on pairs of ``tests/unit/test_verlet3d_flight.py``
repeated to 7-420 cases (hertz + sjkr2, hooke + easo), where the test decks have only 1-39.  The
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
    calls = {"wall_impact": [], "accurate_rebound": [], "head_on_impact": []}
    real = verlet3d.wall_impact, accurate.accurate_rebound, verlet3d.head_on_impact

    def wall(*a, **k):
        calls["wall_impact"].append((a, k))
        return real[0](*a, **k)

    def rk4(*a, **k):
        if type(a[1]) is accurate.HertzDamped:
            calls["accurate_rebound"].append((a, k))
        return real[1](*a, **k)

    def pairs(*a, **k):
        calls["head_on_impact"].append((a, k))
        return real[2](*a, **k)
    verlet3d.wall_impact, accurate.accurate_rebound, verlet3d.head_on_impact = wall, rk4, pairs
    try:
        for deck in decks:
            check_deck(deck)
    finally:
        verlet3d.wall_impact, accurate.accurate_rebound, verlet3d.head_on_impact = real
    return calls


def _timed(module, run, lanes, limit="LANES_MAX_CASES"):
    saved = getattr(module, limit)
    setattr(module, limit, FORCED[lanes])
    try:
        start = time.perf_counter()
        out = run()
        return time.perf_counter() - start, out
    finally:
        setattr(module, limit, saved)


def _synthetic_pairs():
    """``(label, args)`` of head_on_impact: the head-on pairs of tests/unit/test_verlet3d_flight.py (1000 steps and
    more), repeated to 7-420 cases."""
    sys.path[:0] = [str(DECKS.parents[1] / "unit"), str(DECKS.parents[1])]  # the test module and its conftest
    import test_verlet3d_flight as T
    from mastercurve.models import replica_kernel
    from mastercurve.physics import cohesion as C
    for model, name in (("hertz", "sjkr2"), ("hooke", "easo")):
        for reps in (1, 6, 20, 60):
            n0, line, _ = T._head_on_cases(1000)
            n = n0 * reps
            law = verlet3d.material_coefficients(replica_kernel(model), T.Y, T.NU, T.Y, T.NU, np.full(n, 0.5), 0.3,
                                                 char_vel_m_per_s=1.0)
            law = law._replace(cohesion=C.Cohesion3D(T.KERNELS[name], T._params(name, n)))
            yield f"{model}+{name}", (law, *(np.tile(a, reps) if np.ndim(a) else a for a in line))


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
    pair_calls = [("head_on_impact", a) for a, _ in calls["head_on_impact"]] + list(_synthetic_pairs())
    for label, a in pair_calls:
        run = (lambda a=a: verlet3d.head_on_impact(*a))
        t_lanes, _ = _timed(verlet3d.lanes, run, True, "PAIR_LANES_MAX_CASES")
        t_numpy, _ = _timed(verlet3d.lanes, run, False, "PAIR_LANES_MAX_CASES")
        steps = np.broadcast_to(np.asarray(a[10]), np.broadcast_shapes(*(np.shape(x) for x in a[1:])) or (1,))
        print(f"{label:18s} {steps.size:5d} {int(steps.max()):9d} {int(steps.sum()):10d} {t_lanes:8.3f} "
              f"{t_numpy:8.3f} {t_numpy / t_lanes:11.2f}")


if __name__ == "__main__":
    main()
