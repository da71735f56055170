"""Seeded fuzz: mutated test decks never give a traceback, never hang, and exit 0, 1 or 2.

Every deck of tests/fixtures/decks (with its STL meshes and data file) is mutated by a seeded
generator -- drop, duplicate, swap or truncate lines; junk, NaN, inf or huge numbers in place of
values; an unbalanced '&'; now and then the mesh or data file it reads -- and fed to
``mastercurve check --no-liggghts`` (the console script's ``main``, in-process, so that a few
hundred mutations take seconds; a handful also run as real subprocesses).  No LIGGGHTS is run.

Asserted per mutation: ``main`` returns (an exception escaping it is a traceback), within
``TIMEOUT_S`` (SIGALRM), with an exit status in {0, 1, 2}.  A failure names the seed and the
mutation, so it replays with ``_case(workspace, seed)``.

Cost: the Hertz reference (RK4 over every contact) takes 1-2 s per Hertz deck, so on seven of
eight mutations it is replaced by a stand-in that only asserts what the real one needs -- finite
masses, stiffnesses, damping and speeds, all > 0 (the exponent and gravity finite) -- and returns
a plausible rebound; every eighth mutation runs the real reference.  The same for the cohesion table's two
searches (the reference's sticking speed, a root-find over DP5 impacts, and LIGGGHTS' at the deck's dt on the
replica): their stand-ins assert finite, positive speeds and a finite impact problem and return a plausible speed.
"""

import contextlib
import io
import random
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

import numpy as np

import dataclasses

from mastercurve import models
from mastercurve.check import cohesion as check_cohesion
from mastercurve.cli import main as cli
from mastercurve.physics.cohesion_reference import Outcome
from mastercurve.physics.linear import Rebound

from conftest import DECKS

N_MUTATIONS = 400
N_SUBPROCESS = 4
TIMEOUT_S = 20  # per mutation; a clean deck takes well under a second
SEED = 20261215
VALUES = ["nan", "NaN", "-nan", "inf", "-inf", "1e308", "1e400", "-1e308", "1e-320", "0", "-0", "-1", "1e30",
          "abc", "${undefined}", "$", "&", '"', "'", "#", "9" * 400, "0x10", "1e-300", "${v0}", "v_x", "()",
          "2^2000", "type", "mesh", "primitive", "zcylinder"]
_NUMBER = re.compile(r"(?<![\w.$])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")


def mutate(rng, lines):
    """One mutation of ``lines`` (a list of str); returns the new lines and a description."""
    lines = list(lines)
    kind = rng.choice(["drop", "duplicate", "truncate", "value", "value", "value", "ampersand", "swap", "word"])
    k = rng.randrange(len(lines)) if lines else 0
    if not lines:
        return ["&"], "empty deck -> '&'"
    if kind == "drop":
        del lines[k]
    elif kind == "duplicate":
        lines.insert(k, lines[k])
    elif kind == "truncate":
        lines[k] = lines[k][:rng.randrange(len(lines[k]) + 1)]
    elif kind == "swap":
        j = rng.randrange(len(lines))
        lines[k], lines[j] = lines[j], lines[k]
    elif kind == "ampersand":
        lines[k] = lines[k] + " &"
        if rng.random() < 0.5:
            lines = lines[:k + 1]  # the file ends on the continuation
    elif kind == "word":
        words = lines[k].split()
        if words:
            words[rng.randrange(len(words))] = rng.choice(VALUES)
            lines[k] = " ".join(words)
    else:
        numbers = [m for n, line in enumerate(lines) for m in [(n, mm) for mm in _NUMBER.finditer(line)]]
        if numbers:
            n, m = rng.choice(numbers)
            lines[n] = lines[n][:m.start()] + rng.choice(VALUES) + lines[n][m.end():]
            k = n
    return lines, f"{kind} at line {k + 1}"


@pytest.fixture(scope="module")
def workspace(tmp_path_factory):
    root = tmp_path_factory.mktemp("fuzz")
    shutil.copytree(DECKS, root / "pristine")
    return root


def _case(workspace, seed):
    rng = random.Random(seed)
    decks = sorted((workspace / "pristine").glob("*.in"))
    deck = rng.choice(decks)
    work = workspace / f"m{seed}"
    if work.exists():
        shutil.rmtree(work)
    shutil.copytree(workspace / "pristine", work)
    target = work / deck.name
    what = []
    n = 1 + (rng.random() < 0.3) + (rng.random() < 0.1)
    for _ in range(n):
        lines, desc = mutate(rng, target.read_text().splitlines())
        target.write_text("\n".join(lines) + "\n")
        what.append(desc)
    if rng.random() < 0.15:  # the files the decks read
        side = rng.choice(sorted(work.glob("meshes/*.stl")) + [work / "particles.data"])
        data = side.read_bytes()
        if b"\0" in data or not data:
            side.write_bytes(data[:rng.randrange(len(data) + 1)])
            what.append(f"{side.name} truncated")
        else:
            lines, desc = mutate(rng, data.decode().splitlines())
            side.write_text("\n".join(lines) + "\n")
            what.append(f"{side.name}: {desc}")
    flags = rng.choice([[], ["--json"], ["--strict"], ["--impact-velocity", "nan"], ["--impact-velocity", "1e300"]])
    return target, flags, f"seed {seed}: {deck.name}: {'; '.join(what)}; flags {flags}"


class _Timeout(Exception):
    pass


class _BadReferenceInput(Exception):
    pass


def _reference_stand_in(cases, gravity_m_per_s2, steps_per_contact=None):
    """What an RK4 reference (the Hertz laws') needs, asserted; a cheap rebound returned."""
    for name in ("mass", "radius", "impact_speed", "k_hertz", "t_contact"):
        x = cases[name].to_numpy(dtype=float)
        if not (np.all(np.isfinite(x)) and np.all(x > 0)):
            raise _BadReferenceInput(f"reference given {name} = {x!r}")
    for name, x in (("damping_hertz", cases["damping_hertz"].to_numpy(dtype=float)),
                    ("damping_exponent", cases["damping_exponent"].to_numpy(dtype=float)),
                    ("gravity", np.asarray(gravity_m_per_s2, dtype=float))):
        if not (np.all(np.isfinite(x)) and np.all(x >= 0)):
            raise _BadReferenceInput(f"reference given {name} = {x!r}")
    n = len(cases)
    return Rebound(e=np.full(n, 0.5), t_end_s=np.ones(n), overlap_max_m=np.full(n, 1e-6), leaves=np.ones(n, bool),
                   t_separation_s=np.ones(n))


def _sticking_references_stand_in(imps, v0s):
    """What the reference's impacts and sticking-speed search need, asserted; plausible outcomes returned."""
    for imp, v0 in zip(imps, v0s):
        for name in ("mass", "radius_i", "radius", "p1"):
            x = float(getattr(imp, name))
            if not (np.isfinite(x) and x > 0):
                raise _BadReferenceInput(f"sticking speed given {name} = {x!r}")
        if not (np.isfinite(imp.gravity) and np.isfinite(imp.p2) and np.isfinite(v0) and v0 > 0):
            raise _BadReferenceInput(f"sticking speed given gravity {imp.gravity!r}, p2 {imp.p2!r}, v0 {v0!r}")
    out = Outcome(0.5, False, 1e-6, 1e-4, 1, 0.0)
    return [out] * len(imps), [0.1 * v0 for v0 in v0s], [out] * len(imps)


def _sticking_dt_stand_in(rep, keys, dt, v_ref, outcome, gap0, rupture, run_rows=None):
    """What the replica's sticking-speed search needs, asserted; the reference's value returned."""
    if not (np.isfinite(dt) and dt > 0 and np.isfinite(gap0) and gap0 >= 0 and np.isfinite(rupture) and rupture >= 0):
        raise _BadReferenceInput(f"replica search given dt {dt!r}, gap0 {gap0!r}, rupture {rupture!r}")
    return v_ref, None  # None: the run at the deck's speed is left to the caller


def _with_stand_ins(monkeypatch, real):
    """The RK4 laws of the registry (``real``: the shipped entries) with the stand-in reference, and the cohesion
    table's two sticking-speed searches with theirs."""
    for name, law in real.items():
        if not law.closed_form:
            monkeypatch.setitem(models.LAWS, name, dataclasses.replace(
                law, reference=_reference_stand_in, e_no_gravity=lambda c: np.full(len(c), 0.5)))
    monkeypatch.setattr(check_cohesion, "_sticking_references", _sticking_references_stand_in)
    monkeypatch.setattr(check_cohesion, "sticking_speed_at_dt", _sticking_dt_stand_in)


def _alarm(signum, frame):
    raise _Timeout()


def test_fuzz_check_in_process(workspace, monkeypatch):
    monkeypatch.chdir(workspace)  # a 'shell' line must never run; if it did, it would be here
    real_laws = dict(models.LAWS)
    real_searches = check_cohesion._sticking_references, check_cohesion.sticking_speed_at_dt
    old = signal.signal(signal.SIGALRM, _alarm)
    failures, statuses = [], {}
    try:
        for seed in range(SEED, SEED + N_MUTATIONS):
            target, flags, label = _case(workspace, seed)
            if seed % 8 == 0:
                models.LAWS.update(real_laws)  # the real RK4 references on one mutation in eight
                monkeypatch.setattr(check_cohesion, "_sticking_references", real_searches[0])
                monkeypatch.setattr(check_cohesion, "sticking_speed_at_dt", real_searches[1])
            else:
                _with_stand_ins(monkeypatch, real_laws)
            out, err = io.StringIO(), io.StringIO()
            signal.alarm(TIMEOUT_S)
            try:
                with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                    status = cli.main(["check", str(target), "--no-liggghts", *flags])
            except _Timeout:
                failures.append(f"{label}: no answer within {TIMEOUT_S} s")
                continue
            except SystemExit as exc:  # argparse refusing an option value exits 2 itself
                status = exc.code
            except Exception as exc:  # a traceback
                failures.append(f"{label}: {type(exc).__name__}: {exc}")
                continue
            finally:
                signal.alarm(0)
            statuses[status] = statuses.get(status, 0) + 1
            if status not in (0, 1, 2):
                failures.append(f"{label}: exit status {status!r}")
            shutil.rmtree(target.parent)
    finally:
        signal.signal(signal.SIGALRM, old)
    assert not failures, "\n".join(failures[:20])
    assert sum(statuses.values()) == N_MUTATIONS
    assert len(statuses) >= 2  # the mutations reach both clean reports and refusals


def test_fuzz_check_as_a_command(workspace):
    exe = Path(sys.executable).with_name("mastercurve")
    for seed in range(SEED + N_MUTATIONS, SEED + N_MUTATIONS + N_SUBPROCESS):
        target, flags, label = _case(workspace, seed)
        proc = subprocess.run([str(exe), "check", str(target), "--no-liggghts", *flags], cwd=workspace,
                              capture_output=True, text=True, timeout=60)
        assert proc.returncode in (0, 1, 2), label
        assert "Traceback" not in proc.stderr + proc.stdout, f"{label}\n{proc.stderr[-2000:]}"


# ---- every line of the decks as written (2.x styles, /omp, set atom, pour, restart, fork models, multisphere) ----
WRITTEN = ("legacy_1x.in", "legacy_2x.in", "omp.in", "set_atom_pair.in", "pour.in", "fork_model.in",
           "multisphere.in", "cfdem/in.liggghts_init", "cfdem/in.liggghts_run")


def line_mutations(rng, lines, k):
    """Mutations of line ``k`` of each kind: drop, duplicate, truncate, a word and a number replaced, '&'."""
    line = lines[k]
    words = line.split()
    out = [("drop", lines[:k] + lines[k + 1:]), ("duplicate", lines[:k + 1] + lines[k:]),
           ("truncate", lines[:k] + [line[:rng.randrange(len(line) + 1)]] + lines[k + 1:]),
           ("ampersand", lines[:k] + [line + " &"] + lines[k + 1:])]
    if words:
        w = list(words)
        w[rng.randrange(len(w))] = rng.choice(VALUES)
        out.append(("word", lines[:k] + [" ".join(w)] + lines[k + 1:]))
    numbers = list(_NUMBER.finditer(line))
    if numbers:
        m = rng.choice(numbers)
        out.append(("number", lines[:k] + [line[:m.start()] + rng.choice(VALUES) + line[m.end():]] + lines[k + 1:]))
    return out


def _restart_stand_in(path):
    """Stands for LIGGGHTS reading a restart (tests/e2e/test_check_decks_as_written.py reads real ones)."""
    from mastercurve.io.restart import RestartParticles
    return RestartParticles(types=np.array([1, 1]), radii_m=np.array([0.0015, 0.001]),
                            densities_kg_per_m3=np.array([2500.0, 2500.0]), velocities_m_per_s=np.zeros((2, 3)))


def test_fuzz_every_line_of_the_decks_as_written(tmp_path, monkeypatch):
    """Each line of each deck as written, mutated in each way: ``check --no-liggghts`` and the reader with a
    restart stand-in (so that the restart path runs too) answer without a traceback, within ``TIMEOUT_S``."""
    from mastercurve.io.deckread import read_deck

    shutil.copytree(DECKS, tmp_path / "decks")
    (tmp_path / "decks" / "cfdem" / "post" / "restart").mkdir(parents=True)
    (tmp_path / "decks" / "cfdem" / "post" / "restart" / "liggghts.restart").write_bytes(b"\0")
    monkeypatch.chdir(tmp_path)
    _with_stand_ins(monkeypatch, dict(models.LAWS))
    rng = random.Random(SEED)
    old = signal.signal(signal.SIGALRM, _alarm)
    failures, n = [], 0
    try:
        for name in WRITTEN:
            target = tmp_path / "decks" / name
            pristine = target.read_text().splitlines()
            commands = [k for k, line in enumerate(pristine) if line.strip() and not line.startswith("#")]
            for k in [0, *commands]:  # every command line, and one comment line
                for kind, lines in line_mutations(rng, pristine, k):
                    target.write_text("\n".join(lines) + "\n")
                    label = f"{name}: {kind} at line {k + 1}"
                    signal.alarm(TIMEOUT_S)
                    try:
                        read_deck(target, restart_reader=_restart_stand_in)
                        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
                            status = cli.main(["check", str(target), "--no-liggghts"])
                    except _Timeout:
                        failures.append(f"{label}: no answer within {TIMEOUT_S} s")
                        continue
                    except Exception as exc:  # a traceback
                        failures.append(f"{label}: {type(exc).__name__}: {exc}")
                        continue
                    finally:
                        signal.alarm(0)
                    n += 1
                    if status not in (0, 1, 2):
                        failures.append(f"{label}: exit status {status!r}")
            target.write_text("\n".join(pristine) + "\n")
    finally:
        signal.signal(signal.SIGALRM, old)
    assert not failures, "\n".join(failures[:20])
    assert n > 900  # every command line of the eight decks, four to six mutations each
