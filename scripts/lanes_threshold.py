"""Benchmark: where the Python-float lanes beat the NumPy loop (``LANES_MAX_CASES`` of ``physics.accurate`` and
``physics.verlet3d_lanes``, its ``PAIR_LANES_MAX_CASES``, and ``LANES_MAX_CASES`` of ``physics.integrator``).

    .venv/bin/python scripts/lanes_threshold.py [DECK ...]

Captures every call of :func:`mastercurve.physics.verlet3d.wall_impact` (the 3-D wall replica of the tangential
and rolling tables), of :func:`mastercurve.physics.verlet3d.head_on_impact` (the cohesion table's pairs), of
:func:`mastercurve.physics.integrator.liggghts_verlet` with a cohesion model (its walls) and of
:func:`mastercurve.physics.accurate.accurate_rebound` with a Hertz law (the RK4 reference) that ``mastercurve
check`` makes on the decks (default: the test decks), then runs each again both ways, lanes forced on and off,
in this one process, and prints the number of cases, the steps (the longest case and their sum), both times and
their ratio.  Both ways give the same doubles (``tests/unit/test_verlet3d_lanes.py``,
``tests/unit/test_accurate_lanes.py``, ``tests/unit/test_integrator.py``): only the time differs.  A
``head_on_impact`` call is run again with the synthetic head-on pairs of ``tests/unit/test_verlet3d_flight.py``
repeated to 7-420 cases (hertz + sjkr2, hooke + easo), where the test decks have only 1-39, and
``liggghts_verlet`` with 9-400 random hertz walls (sjkr2, easo; 1500 steps under gravity).  The
machine is shared: compare the ratios of one run.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

import mastercurve.models.cohesion_cases as cases
import mastercurve.physics.accurate as accurate
import mastercurve.physics.integrator as integrator
import mastercurve.physics.verlet3d as verlet3d
from mastercurve.check.deck import check_deck

DECKS = Path(__file__).resolve().parents[1] / "tests" / "fixtures" / "decks"
FORCED = {True: 10 ** 9, False: 0}  # lanes on: any number of cases; off: none


def _capture(decks):
    calls = {"wall_impact": [], "accurate_rebound": [], "head_on_impact": [], "liggghts_verlet": []}
    real = verlet3d.wall_impact, accurate.accurate_rebound, verlet3d.head_on_impact, cases.liggghts_verlet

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

    def walls_1d(*a, **k):  # its cohesion's bridge history changes in place: a copy from before the call
        calls["liggghts_verlet"].append((a, dict(k, cohesion=k["cohesion"].take(np.arange(k["cohesion"].bridge.size)))))
        return real[3](*a, **k)
    verlet3d.wall_impact, accurate.accurate_rebound, verlet3d.head_on_impact, cases.liggghts_verlet = (
        wall, rk4, pairs, walls_1d)
    try:
        for deck in decks:
            check_deck(deck)
    finally:
        verlet3d.wall_impact, accurate.accurate_rebound, verlet3d.head_on_impact, cases.liggghts_verlet = real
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


def _synthetic_walls():
    """``(label, args, kwargs)`` of liggghts_verlet: 9-400 random hertz walls (radii 0.35-0.65 mm, speeds
    10^-2.5-10^0.5 m/s, 1500 steps of 5e-7 s under gravity) with sjkr2 and easo (the e2e decks' values)."""
    from mastercurve.physics import cohesion as C
    from mastercurve.physics.hertz import hertz_wall_force
    from mastercurve.physics.linear import sphere_mass_kg
    sys.path[:0] = [str(DECKS.parents[1] / "unit"), str(DECKS.parents[1])]
    from test_verlet3d_lanes import _pair_params
    for name, kernel in (("sjkr2", C.SJKR2), ("easo", C.EASO)):
        for n in (9, 40, 128, 400):
            rng = np.random.default_rng(1)
            r = 0.5e-3 * (0.7 + 0.6 * rng.random(n))
            coh = C.WallCohesion1D(kernel, _pair_params(name, n, False))
            yield (f"hertz+{name}", (sphere_mass_kg(2500.0, 2 * r), r, 5e7 / 1.82, -0.2, r + 1e-6,
                                     -(10 ** rng.uniform(-2.5, 0.5, n)), 5e-7, 1500),
                   dict(gravity_m_per_s2=9.81, replay=True, normal_force=hertz_wall_force, cohesion=coh,
                        track_separation=True))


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
    for label, a, k in [("liggghts_verlet", a, k) for a, k in calls["liggghts_verlet"]] + list(_synthetic_walls()):
        fresh = lambda a=a, k=k: integrator.liggghts_verlet(*a, **dict(k, cohesion=k["cohesion"].take(
            np.arange(k["cohesion"].bridge.size))))
        t_lanes, _ = _timed(integrator, fresh, True)
        t_numpy, _ = _timed(integrator, fresh, False)
        steps = np.broadcast_to(np.asarray(a[7]), np.shape(k["cohesion"].bridge))
        print(f"{label:18s} {steps.size:5d} {int(steps.max()):9d} {int(steps.sum()):10d} {t_lanes:8.3f} "
              f"{t_numpy:8.3f} {t_numpy / t_lanes:11.2f}")


if __name__ == "__main__":
    main()
