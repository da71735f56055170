"""Benchmark: ``check``'s sticking-speed search against the search with every round at the tight rtol.

    .venv/bin/python scripts/sticking_search_agreement.py [--problems N] [--seed S]
    .venv/bin/python scripts/sticking_search_agreement.py --decks DECK ... [--repeats N]
    .venv/bin/python scripts/sticking_search_agreement.py --rtols [--decks DECK ... | --problems N] [--model M]

``check`` places the threshold at ``STICK_LOOSE_RTOL`` in rounds 1 and 2 and
brackets it at ``STICK_REFERENCE_RTOL`` in round 3 (``check.cohesion.
_sticking_references``); ``_tight_search`` takes all three rounds at
``STICK_REFERENCE_RTOL``.  On N random impacts (hooke and hertz, Young's moduli
10^6.5-10^8.5 Pa, each cohesion model: sjkr/sjkr2 at 10^4-10^6.5 J/m^3,
easo/washino at surface tensions 10^-2-10^-0.5 N/m, walls and pairs, impact
speeds 10^-2-2 m/s) it prints how many contacts the search had to search again
at the tight rtol, how many sticking speeds agree to ``STICK_SPEED_RTOL`` (both
are the middles of brackets that narrow around the threshold), the others with
their relative difference and whether their outcome is monotone in the speed
at the tight rtol (120 speeds from 3e-4 below the lower to 3e-4 above the
higher), and both searches' seconds in this one process.

``--decks``: for each deck, the search that its ``check`` runs (the problems
and impact speeds of its cohesion contacts), timed alone (one warm-up, the
fastest of ``--repeats``), and each of its rounds: its DP5 step-loop
iterations, its seconds, and the median and largest steps of its trial impacts
(the lanes at the round's own rtol).  It uses only what every checkout since issue 23's speed work has
(``_sticking_references``, ``impacts``, ``dopri_step``), so another
checkout's interpreter gives its figures in the same way.

``--rtols``: for each contact with a finite sticking speed (of the decks' checks,
or of the random impacts, ``--model`` keeping one cohesion model), the sticking
speed at DP5 rtol 1e-9 (bisection to 1e-7) and how far it moves at rtol 1e-4,
1e-5 and 1e-7, and the DP5 steps of the impacts 1 % below and above it at rtol
1e-5 and 1e-7.
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np
import pandas as pd

import mastercurve.check.cohesion as CC
from mastercurve.models.cohesion_cases import prepared
from mastercurve.physics.cohesion_reference import impacts
from mastercurve.studies.cohesion import COHESIONS, HERTZ, HOOKE, SPHERE, pair_impact_of, wall_impact_of

MODELS = ("sjkr", "sjkr2", "easo/capillary/viscous", "washino/capillary/viscous")
SCAN_SPEEDS, SCAN_MARGIN = 120, 3e-4  # where the two differ: this many speeds from 3e-4 below one to above the other


def problem(law, coh, pair):
    """The reference problem of one head-on impact with cohesion (``studies.cohesion``'s sphere)."""
    run = dict(SPHERE, impact_speed=0.05, gap0=0.0, gravity=0.0, dt=1e-8, n_steps=1)
    if pair:
        run |= dict(rho_j=2500.0, diameter_j=SPHERE["diameter"])
    rows = prepared(pd.DataFrame([dict(run, **law, **coh)]), pair=pair)
    return pair_impact_of(rows) if pair else wall_impact_of(rows)


def random_problems(n, seed):
    rng = np.random.default_rng(seed)
    imps, v0s = [], []
    for i in range(n):
        law = dict(HERTZ if i % 3 else HOOKE, youngs_modulus=float(10 ** rng.uniform(6.5, 8.5)))
        name = MODELS[i % 4]
        coh = dict(COHESIONS[name])
        if name.startswith("sjkr"):
            coh["cohesion_energy_density"] = float(10 ** rng.uniform(4.0, 6.5))
        else:
            coh["surface_tension"] = float(10 ** rng.uniform(-2.0, -0.5))
        imps.append(problem(law, coh, pair=bool(i % 2) or name.startswith("washino")))
        v0s.append(float(10 ** rng.uniform(-2.0, 0.3)))
    return imps, v0s


def searches_of(deck):
    """The ``(imps, v0s)`` of every sticking-speed search that ``deck``'s check runs (its cohesion contacts)."""
    from mastercurve.check.deck import check_deck
    from mastercurve.io import runner
    runner.CONCURRENT = False
    search, asked = CC._sticking_references, []
    CC._sticking_references = lambda imps, v0s: (asked.append((imps, v0s)), search(imps, v0s))[1]
    try:
        check_deck(deck)
    finally:
        CC._sticking_references = search
    return asked


def deck_searches(decks, repeats):
    """Print, per deck, the seconds of its check's sticking-speed search and the iterations of each round."""
    import mastercurve.physics.cohesion_reference as R
    search, step, integrate = CC._sticking_references, R.dopri_step, R.impacts
    for deck in decks:
        asked = searches_of(deck)
        if not asked:
            print(f"{deck}: no cohesion contact measured")
            continue
        imps, v0s = asked[0]
        search(imps, v0s)
        best = min((lambda t: (search(imps, v0s), time.perf_counter() - t)[1])(time.perf_counter())
                   for _ in range(repeats))
        steps, rounds = [0], []

        def counted(imps_, speeds, **kw):  # one round: its iterations, seconds and its trials' own steps
            before, start = steps[0], time.perf_counter()
            outs = integrate(imps_, speeds, **kw)
            rtols = np.broadcast_to(np.asarray(kw.get("rtol", 1e-10), dtype=float), (len(outs),))
            values, counts = np.unique(rtols, return_counts=True)
            trial_rtol = values[np.argmax(counts)]  # the rtol of most lanes: the round's trials
            own = [o.steps for o, r in zip(outs, rtols) if r == trial_rtol and isinstance(o, R.Outcome)]
            rounds.append((steps[0] - before, time.perf_counter() - start, trial_rtol, own))
            return outs

        R.dopri_step = lambda *a: (steps.__setitem__(0, steps[0] + 1), step(*a))[1]
        R.impacts = CC.impacts = counted
        try:
            search(imps, v0s)
        finally:
            R.dopri_step, R.impacts, CC.impacts = step, integrate, integrate
        print(f"{deck}: {len(imps)} contacts, {best:.3f} s, iterations per round {[r[0] for r in rounds]} "
              f"(sum {sum(r[0] for r in rounds)})")
        for k, (its, seconds, rtol, own) in enumerate(rounds, 1):
            print(f"  round {k}: {its} iterations, {seconds:.3f} s ({1e3 * seconds / max(its, 1):.2f} ms each); "
                  f"{len(own)} lanes at rtol {rtol:g}, steps median {np.median(own):.0f}, largest {max(own)}")


def deck_problems(decks):
    """The reference problems and impact speeds of the cohesion contacts that each deck's check measures."""
    imps, v0s = [], []
    for deck in decks:
        for i, v in searches_of(deck):
            imps.extend(i)
            v0s.extend(v)
    return imps, v0s


def rtol_study(imps, v0s):
    """Print how the sticking speed of each problem moves with the DP5 rtol, and the steps near it."""
    from mastercurve.physics.cohesion_reference import sticking_speeds
    _, v_stick, _ = CC._sticking_references(imps, v0s)
    worst = {}
    for k in (k for k, v in enumerate(v_stick) if 0.0 < v < math.inf):
        fine = float(sticking_speeds([imps[k]], [v_stick[k] / 3], [v_stick[k] * 3], rtol=1e-9, speed_rtol=1e-7)[0][0])
        moves = []
        for rtol in (1e-4, 1e-5, 1e-7):
            try:
                v = float(sticking_speeds([imps[k]], [fine / 3], [fine * 3], rtol=rtol, speed_rtol=1e-7)[0][0])
                moves.append(v / fine - 1.0)
            except ValueError:  # not bracketed at this rtol
                moves.append(math.nan)
            worst[rtol] = max(worst.get(rtol, 0.0), abs(moves[-1]))
        steps = [[o.steps for o in impacts([imps[k]] * 2, [0.99 * fine, 1.01 * fine], rtol=rtol)]
                 for rtol in (1e-5, 1e-7)]
        print(f"#{k} {imps[k].kernel.name} {'wall' if imps[k].radius_j is None else 'pair'}: v_stick {fine:.7g} m/s; "
              f"moves {', '.join(f'{m:+.2g}' for m in moves)} at rtol 1e-4, 1e-5, 1e-7; steps at 0.99 and 1.01 "
              f"v_stick: {steps[0]} at 1e-5, {steps[1]} at 1e-7")
    print("largest move: " + ", ".join(f"{w:.2g} at rtol {r:g}" for r, w in worst.items()))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=int, default=40)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--decks", nargs="+")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--rtols", action="store_true")
    parser.add_argument("--model", choices=MODELS)
    args = parser.parse_args(argv)
    if args.rtols:
        imps, v0s = deck_problems(args.decks) if args.decks else random_problems(args.problems, args.seed)
        keep = [k for k, imp in enumerate(imps) if args.model is None or imp.kernel.name == args.model]
        rtol_study([imps[k] for k in keep], [v0s[k] for k in keep])
        return
    if args.decks:
        deck_searches(args.decks, args.repeats)
        return
    imps, v0s = random_problems(args.problems, args.seed)
    again = []
    tight_search = CC._tight_search
    CC._tight_search = lambda i, v: (again.extend(i), tight_search(i, v))[1]
    try:
        start = time.perf_counter()
        _, v_check, _ = CC._sticking_references(imps, v0s)
        check_s = time.perf_counter() - start
    finally:
        CC._tight_search = tight_search
    start = time.perf_counter()
    v_tight, _ = tight_search(imps, v0s)
    tight_s = time.perf_counter() - start
    finite = [k for k, w in enumerate(v_tight) if 0.0 < w < math.inf]
    agree = [k for k in finite if abs(v_check[k] - v_tight[k]) <= CC.STICK_SPEED_RTOL * max(v_check[k], v_tight[k])]
    ends = [k for k in range(len(imps)) if k not in finite]
    print(f"{len(imps)} impacts, {len(finite)} with a finite sticking speed, {len(ends)} with 0 or inf "
          f"({sum(v_check[k] == v_tight[k] for k in ends)} the same)")
    print(f"searched again at the tight rtol: {len(again)}")
    print(f"agree to {CC.STICK_SPEED_RTOL:g}: {len(agree)} of {len(finite)}")
    for k in (k for k in finite if k not in agree):
        lo, hi = sorted((v_check[k], v_tight[k]))
        speeds = np.geomspace(lo * (1.0 - SCAN_MARGIN), hi * (1.0 + SCAN_MARGIN), SCAN_SPEEDS)
        trapped = [o.trapped for o in impacts([imps[k]] * speeds.size, speeds, rtol=CC.STICK_REFERENCE_RTOL)]
        monotone = trapped == sorted(trapped, reverse=True)
        print(f"  #{k} {imps[k].kernel.name} {'wall' if imps[k].radius_j is None else 'pair'}: {v_check[k]:.7g} "
              f"against {v_tight[k]:.7g} m/s (relative {abs(v_check[k] / v_tight[k] - 1.0):.2g}); outcome "
              f"{'monotone' if monotone else 'not monotone'} in the speed at rtol {CC.STICK_REFERENCE_RTOL:g}")
    print(f"seconds: check's search {check_s:.3f}, every round tight {tight_s:.3f} (ratio {tight_s / check_s:.2f})")


if __name__ == "__main__":
    main()
