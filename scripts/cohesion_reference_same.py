"""Are the DP5 cohesion reference's outcomes the same doubles in two checkouts?

    CHECKOUT/.venv/bin/python scripts/cohesion_reference_same.py snapshot FILE [DECK ...]
    .venv/bin/python scripts/cohesion_reference_same.py compare FILE_BEFORE FILE_AFTER

``snapshot`` (run with a checkout's interpreter: its ``mastercurve`` is the one
measured) takes the reference problem of every cohesion contact that ``check``
measures on each deck (default: the test decks with cohesion contacts), runs
``physics.cohesion_reference.impacts`` on each at 40 impact speeds from 1e-4 to
3 m/s and DP5 rtol 1e-4, 1e-7 and 1e-9, with its resting overlap and rupture
gap, and pickles them to FILE.  ``compare`` lists every value that differs,
bit for bit (signs of zeros included; NaN equals NaN), and exits 1 if any does.
A change to the reference that should give the same doubles must list nothing.
"""

from __future__ import annotations

import math
import pickle
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
DECKS = [REPO / "tests" / "fixtures" / "decks" / name for name in
         ("cohesion_easo_hooke.in", "box_cohesion.in", "cohesion_sjkr2_hertz.in", "legacy_1x.in")]
SPEEDS = np.geomspace(1e-4, 3.0, 40)  # m/s
RTOLS = (1e-4, 1e-7, 1e-9)


def snapshot(out_file, decks):
    import mastercurve.check.cohesion as CC
    import mastercurve.physics.cohesion_reference as R
    from mastercurve.check.deck import check_deck
    from mastercurve.io import runner
    runner.CONCURRENT = False
    result = {}
    references = CC._references
    for deck in decks:
        asked = []
        CC._references = lambda items, d: (asked.append((items, d)), references(items, d))[1]
        try:
            check_deck(str(deck))
        finally:
            CC._references = references
        if not asked:
            continue
        items, d = asked[0]
        imps = [CC.reference_problem(CC._rows(rep, keys, t.impact_speed_m_per_s, d.timestep_s), rep.kind)
                for t, (rep, keys) in items]
        outs = {rtol: [tuple(o) for o in R.impacts([i for i in imps for _ in SPEEDS], np.tile(SPEEDS, len(imps)),
                                                    rtol=rtol)] for rtol in RTOLS}
        result[Path(deck).name] = dict(impacts=outs, resting=[R.resting_overlap_m(i) for i in imps],
                                       rupture=[R.rupture_gap_m(i) for i in imps])
        print(f"{Path(deck).name}: {len(imps)} problems, {len(imps) * SPEEDS.size * len(RTOLS)} impacts")
    Path(out_file).write_bytes(pickle.dumps(result))


def _same(x, y):
    if x is None or y is None:
        return x is y
    x, y = float(x), float(y)
    return (x == y and math.copysign(1.0, x) == math.copysign(1.0, y)) or (x != x and y != y)


def compare(before_file, after_file):
    before, after = (pickle.loads(Path(f).read_bytes()) for f in (before_file, after_file))
    differ = 0
    for deck in sorted(set(before) | set(after)):
        if deck not in before or deck not in after:
            print(f"{deck}: only in {'after' if deck not in before else 'before'}")
            differ += 1
            continue
        b, a = before[deck], after[deck]
        n = 0
        for rtol in RTOLS:
            for k, (ob, oa) in enumerate(zip(b["impacts"][rtol], a["impacts"][rtol])):
                n += 1
                if len(ob) != len(oa) or not all(_same(x, y) for x, y in zip(ob, oa)):
                    print(f"{deck}: impact {k} at rtol {rtol:g}: {ob} -> {oa}")
                    differ += 1
        for name in ("resting", "rupture"):
            for k, (vb, va) in enumerate(zip(b[name], a[name])):
                if not _same(vb, va):
                    print(f"{deck}: {name} {k}: {vb!r} -> {va!r}")
                    differ += 1
        print(f"{deck}: {n} impacts compared")
    print(f"{differ} difference(s)")
    return 1 if differ else 0


def main(argv):
    if len(argv) >= 2 and argv[0] == "snapshot":
        snapshot(argv[1], argv[2:] or DECKS)
        return 0
    if len(argv) == 3 and argv[0] == "compare":
        return compare(argv[1], argv[2])
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
