"""Are the ``check --json`` reports of all test decks the same in two checkouts (timing apart)?

    .venv/bin/python scripts/check_json_same.py snapshot CHECKOUT DIR [DECK ...]
    .venv/bin/python scripts/check_json_same.py compare DIR_BEFORE DIR_AFTER

``snapshot`` runs ``CHECKOUT/.venv/bin/mastercurve check --json`` on every deck
(default: ``tests/fixtures/decks/*.in`` and ``tests/fixtures/decks/cfdem/in.*``
of this checkout, by their absolute paths, so both checkouts read the same
files) and writes each report, without its ``timing``, to ``DIR/<deck>.json``.
``compare`` lists every value that differs between two such snapshots (exact
comparison: a float that differs in its last digit is listed with its relative
change) and exits 1 if any does.  A speed change must list nothing.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DECKS = REPO / "tests" / "fixtures" / "decks"


def default_decks():
    return sorted(DECKS.glob("*.in")) + sorted((DECKS / "cfdem").glob("in.*"))


def without_timing(value):
    """``value`` with every ``timing`` entry removed (the only part that may change)."""
    if isinstance(value, dict):
        return {k: without_timing(v) for k, v in value.items() if k != "timing"}
    if isinstance(value, list):
        return [without_timing(v) for v in value]
    return value


def snapshot(checkout, out_dir, decks):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    exe = Path(checkout).resolve() / ".venv" / "bin" / "mastercurve"
    for deck in decks:
        deck = Path(deck).resolve()
        proc = subprocess.run([str(exe), "check", "--json", str(deck)], capture_output=True, text=True,
                              cwd=checkout)
        record = {"returncode": proc.returncode, "stderr_lines": len(proc.stderr.splitlines())}
        try:
            record["report"] = without_timing(json.loads(proc.stdout))
        except json.JSONDecodeError:
            record["stdout"] = proc.stdout
        name = deck.name if deck.parent == DECKS else f"{deck.parent.name}_{deck.name}"
        (out_dir / f"{name}.json").write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
        print(f"{name}: rc {proc.returncode}", flush=True)


def differences(a, b, where=""):
    """Every ``(where, a, b)`` at which two JSON values differ."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = [(f"{where}.{k}", a.get(k, "<missing>"), b.get(k, "<missing>")) for k in sorted(set(a) ^ set(b))]
        for k in sorted(set(a) & set(b)):
            out += differences(a[k], b[k], f"{where}.{k}")
        return out
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [(f"{where}[len]", len(a), len(b))]
        return [d for k, (x, y) in enumerate(zip(a, b)) for d in differences(x, y, f"{where}[{k}]")]
    same = a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))
    return [] if same and type(a) is type(b) else [(where, a, b)]


def compare(before_dir, after_dir):
    before_dir, after_dir = Path(before_dir), Path(after_dir)
    names = sorted({p.name for p in before_dir.glob("*.json")} | {p.name for p in after_dir.glob("*.json")})
    n_diff = 0
    for name in names:
        pa, pb = before_dir / name, after_dir / name
        if not (pa.exists() and pb.exists()):
            print(f"{name}: only in {'before' if pa.exists() else 'after'}")
            n_diff += 1
            continue
        diffs = differences(json.loads(pa.read_text()), json.loads(pb.read_text()))
        n_diff += len(diffs)
        for where, x, y in diffs:
            rel = ""
            if isinstance(x, float) and isinstance(y, float) and x != 0.0:
                rel = f"  (relative change {(y - x) / abs(x):.3g})"
            print(f"{name}{where}: {x!r} -> {y!r}{rel}")
        print(f"{name}: {'same' if not diffs else f'{len(diffs)} value(s) differ'}")
    print(f"{len(names)} deck(s), {n_diff} difference(s)")
    return 1 if n_diff else 0


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) >= 3 and argv[0] == "snapshot":
        snapshot(argv[1], argv[2], argv[3:] or default_decks())
        return 0
    if len(argv) == 3 and argv[0] == "compare":
        return compare(argv[1], argv[2])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
