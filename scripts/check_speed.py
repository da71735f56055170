"""Benchmark: what ``mastercurve check`` costs beside its LIGGGHTS run, per test deck (issue 23's speed goal).

    .venv/bin/python scripts/check_speed.py [DECK ...] [--repeats N] [--before CHECKOUT] [--out FILE]

For every deck (default: ``tests/fixtures/decks/*.in``) it runs
:func:`mastercurve.check.deck.check_deck` in this process (the interpreter and
its imports are not counted: one warm-up run first, then the minimum of
``--repeats`` runs, each with LIGGGHTS), as ``check`` runs (``total``: the work
that needs no LIGGGHTS result done while LIGGGHTS runs) and with that work done
after LIGGGHTS (``seq``, ``mastercurve.io.runner.CONCURRENT`` off), the two
alternating.  It prints both totals, LIGGGHTS' process time alone (``liggghts_s``
of the sequential run: beside a busy Python LIGGGHTS may run slower on a shared
machine, and that would be counted as LIGGGHTS' time), the time outside LIGGGHTS
(``total`` minus that), the sequential run's split (references, replicas,
planning, rest), the concurrent run's ``concurrent_s`` (the seconds of that work
done while LIGGGHTS ran) and whether the time outside is within the goal of
``GOAL_OUTSIDE_S``.  ``--before CHECKOUT`` also times the same call of another
checkout (its ``.venv/bin/python``: e.g. ``/work/main`` before a change) in the
same way; its LIGGGHTS work is the same (same plans), so its time outside
LIGGGHTS is given as its total minus this run's ``liggghts_s``; a warning says so if
its interpreter is not this one (the ratios would compare interpreters).  The machine is
shared: compare ratios, and figures from one run.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

from mastercurve.check.deck import check_deck
from mastercurve.check.report import TIMING_PARTS
from mastercurve.io import runner

REPO = Path(__file__).resolve().parents[1]
DECKS = REPO / "tests" / "fixtures" / "decks"
GOAL_OUTSIDE_S = 0.5  # issue 23: at most 0.5 s beside LIGGGHTS' process time

# the same measurement in another checkout's interpreter: warm-up, then the minimum of the repeats
_BEFORE = """
import sys, time
from mastercurve.check.deck import check_deck
path, repeats = sys.argv[1], int(sys.argv[2])
check_deck(path)
best = min((lambda t: (check_deck(path), time.perf_counter() - t)[1])(time.perf_counter()) for _ in range(repeats))
print(best)
"""


def measure(deck, repeats):
    """``(total_s, timing, sequential_total_s, sequential_timing)``: the fastest of ``repeats`` checks of
    ``deck`` after one warm-up, with the work that needs no LIGGGHTS result done while LIGGGHTS runs (as
    ``check`` does) and done after it (``runner.CONCURRENT`` off: LIGGGHTS' process time alone, the Python
    parts without a LIGGGHTS beside them), the two runs alternating."""
    check_deck(deck)
    best = {True: None, False: None}
    for _ in range(repeats):
        for concurrent in (False, True):
            runner.CONCURRENT = concurrent
            try:
                start = time.perf_counter()
                report = check_deck(deck)
                total = time.perf_counter() - start
            finally:
                runner.CONCURRENT = True
            if best[concurrent] is None or total < best[concurrent][0]:
                best[concurrent] = (total, report.timing)
    return (*best[True], *best[False])


def measure_before(checkout, deck, repeats):
    python = Path(checkout) / ".venv" / "bin" / "python"
    proc = subprocess.run([str(python), "-c", _BEFORE, str(deck), str(repeats)], capture_output=True, text=True,
                          cwd=checkout)
    if proc.returncode != 0:
        return float("nan")
    return float(proc.stdout.split()[-1])


def interpreter_of(checkout):
    """``sys.version`` of ``checkout``'s ``.venv/bin/python`` ("" if it does not run)."""
    python = Path(checkout) / ".venv" / "bin" / "python"
    proc = subprocess.run([str(python), "-c", "import sys; print(sys.version)"], capture_output=True, text=True)
    return proc.stdout.strip() if proc.returncode == 0 else ""


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("decks", nargs="*", help="decks (default: tests/fixtures/decks/*.in)")
    parser.add_argument("--repeats", type=int, default=2, help="timed runs per deck after the warm-up (default 2)")
    parser.add_argument("--before", default=None, help="another checkout to time the same way (its .venv)")
    parser.add_argument("--out", default=None, help="also write the figures as JSON here")
    args = parser.parse_args(argv)
    decks = [Path(d) for d in args.decks] or sorted(DECKS.glob("*.in"))
    rows = []
    head = (f"{'deck':<22} {'total':>7} {'seq':>6} {'LIGGGHTS':>8} {'outside':>7} " + " ".join(
        f"{p[:-2]:>10}" for p in TIMING_PARTS[1:]) + f" {'rest':>6} {'overlap':>7}  goal"
        + ("  before  outside  speed-up" if args.before else ""))
    if args.before:
        other = interpreter_of(args.before)
        if other != sys.version:  # here Debian's python3 ran these checks 10-25 % faster than a pyenv build
            print(f"warning: {args.before}'s interpreter is {other!r}, this one {sys.version!r}: the speed-ups "
                  "compare the interpreters too", flush=True)
    print(head)
    for deck in decks:
        total, timing, total_seq, timing_seq = measure(deck, args.repeats)
        liggghts = timing_seq["liggghts_s"]  # LIGGGHTS' process alone (beside Python it may run slower)
        outside = total - liggghts
        row = {"deck": deck.name, "total_s": total, "sequential_total_s": total_seq, **timing_seq,
               "concurrent_s": timing["concurrent_s"], "outside_liggghts_s": outside,
               "within_goal": outside <= GOAL_OUTSIDE_S}
        line = (f"{deck.name:<22} {total:7.3f} {total_seq:6.3f} {liggghts:8.3f} {outside:7.3f} " + " ".join(
            f"{timing_seq[p]:10.3f}" for p in TIMING_PARTS[1:]) + f" {timing_seq['rest_s']:6.3f} "
            f"{timing['concurrent_s']:7.3f}  " + ("ok  " if row["within_goal"] else "OVER"))
        if args.before:
            before = measure_before(args.before, deck.resolve(), args.repeats)
            row |= {"before_total_s": before, "before_outside_liggghts_s": before - liggghts}
            line += f"  {before:6.3f}  {before - liggghts:7.3f}  {before / total:7.1f}x"
        print(line, flush=True)
        rows.append(row)
    over = [r["deck"] for r in rows if not r["within_goal"]]
    print(f"goal: at most {GOAL_OUTSIDE_S} s outside LIGGGHTS per deck; over it: {', '.join(over) or 'none'}")
    slowest = sorted(rows, key=lambda r: r["outside_liggghts_s"], reverse=True)[:3]
    for r in slowest:
        print(f"slowest: {r['deck']}: " + ", ".join(f"{p} {r[p]:.3f}" for p in (*TIMING_PARTS, "rest_s")))
    if args.out:
        Path(args.out).write_text(json.dumps({"goal_outside_liggghts_s": GOAL_OUTSIDE_S, "decks": rows}, indent=2)
                                  + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
