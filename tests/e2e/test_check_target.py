"""End to end: the Snakemake target ``check`` on three test decks (and one that cannot be read) with the real
LIGGGHTS: one job per deck, ``results/check/<deck>.json`` equal to ``mastercurve check --json`` of the deck,
one summary row per deck, and a failing deck that costs only its own result."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from mastercurve.check.many import SUMMARY_COLUMNS
from mastercurve.io.deckread import MAX_DECK_BYTES

from conftest import DECKS, REPO

pytestmark = pytest.mark.liggghts

NAMES = ("hooke_stiffness_abs", "hertz_walls", "ranges_materials")  # small: 2, 2 and 0 contacts


def snakemake(workdir, *args):
    exe = Path(sys.executable).with_name("snakemake")
    cmd = [str(exe), "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir), "--cores", "2", *args]
    return subprocess.run(cmd, capture_output=True, text=True)


def without_timing(record):
    return {k: v for k, v in record.items() if k != "timing"}


@pytest.fixture(scope="module")
def run(tmp_path_factory, liggghts):
    work = tmp_path_factory.mktemp("check_target")
    big = work / "huge.in"  # refused unread by the deck reader: this deck's check fails
    big.write_text("# " + "x" * MAX_DECK_BYTES + "\n")
    config = work / "check.yaml"
    config.write_text(yaml.safe_dump({"decks": [str(DECKS / f"{n}.in") for n in NAMES] + [str(big)]}))
    proc = snakemake(work, "check", "--config", f"check_config={config}")
    assert proc.returncode == 0, proc.stderr[-3000:]
    return work, proc


def test_one_job_per_deck(run):
    work, proc = run
    out = work / "results" / "check"
    assert sorted(p.stem for p in out.glob("*.json")) == sorted([*NAMES, "huge"])
    assert sorted(p.stem for p in (out / "logs").glob("*.log")) == sorted([*NAMES, "huge", "summary"])
    # Snakemake's job count table: one check_deck job per deck, one check job
    counts = dict(line.split() for line in proc.stderr.splitlines() if line.split()[:1] in (["check_deck"], ["check"])
                  and len(line.split()) == 2 and line.split()[1].isdigit())
    assert counts == {"check_deck": "4", "check": "1"}


def test_each_deck_json_is_check_json(run):
    work, _ = run
    for name in NAMES:
        cli = subprocess.run([str(Path(sys.executable).with_name("mastercurve")), "check", "--json",
                              str(DECKS / f"{name}.in")], capture_output=True, text=True, check=True)
        target = json.loads((work / "results" / "check" / f"{name}.json").read_text())
        # the same deck, the same LIGGGHTS, the same code: every value equal (tolerance 0), but the timing
        assert without_timing(target) == without_timing(json.loads(cli.stdout)), name
        assert set(target["timing"]) == {"liggghts_s", "references_s", "replicas_s", "planning_s", "concurrent_s",
                                         "rest_s", "total_s"}


def test_summary_has_a_row_per_deck(run):
    work, _ = run
    summary = pd.read_csv(work / "results" / "check" / "summary.csv", keep_default_na=False)
    assert list(summary.columns) == list(SUMMARY_COLUMNS)
    assert list(summary["deck"]) == [*NAMES, "huge"]
    rows = summary.set_index("deck")
    for name in NAMES:
        record = json.loads((work / "results" / "check" / f"{name}.json").read_text())
        assert rows.loc[name, "status"] == "ok"
        assert rows.loc[name, "contacts"] == len(record["contacts"])
        assert rows.loc[name, "measured"] == sum(c["liggghts_status"] in ("ok", "stuck") for c in record["contacts"])
        assert rows.loc[name, "warnings"] == record["n_warnings"]
    assert rows.loc["hooke_stiffness_abs", "measured"] == 2 and rows.loc["hertz_walls", "measured"] == 2
    # the deck that cannot be read: named with its error, the others' results kept
    assert rows.loc["huge", "status"].startswith("error: ") and "not read" in rows.loc["huge", "status"]
    assert "error" in json.loads((work / "results" / "check" / "huge.json").read_text())


def test_missing_deck_stops_before_any_job(tmp_path):
    config = tmp_path / "check.yaml"
    config.write_text(yaml.safe_dump({"decks": [str(DECKS / "hooke.in"), "no/such/deck.in"]}))
    proc = snakemake(tmp_path, "check", "--config", f"check_config={config}")
    assert proc.returncode != 0
    assert "'no/such/deck.in' does not exist" in proc.stderr
    assert not (tmp_path / "results" / "check").exists()  # no job ran
