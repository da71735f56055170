"""``check`` on many decks without LIGGGHTS: the check config, deck names, the summary rows, and
``mastercurve check DECK...`` with ``--no-liggghts``."""

import json
from pathlib import Path

import pytest

from mastercurve.check.deck import check_deck
from mastercurve.check.many import (SUMMARY_COLUMNS, CheckConfigError, check_config, deck_names, expand_decks,
                                    failure_record, read_check_config, report_record, summary_row)
from mastercurve.cli.main import EXIT_INPUT, EXIT_OK, main

from conftest import DECKS


def test_folder_gives_its_decks_and_a_file_itself(tmp_path):
    (tmp_path / "a.in").write_text("units si\n")
    (tmp_path / "in.liggghts_run").write_text("units si\n")
    (tmp_path / "notes.txt").write_text("not a deck\n")
    decks = expand_decks([str(tmp_path), str(tmp_path / "a.in")])
    assert decks == [tmp_path / "a.in", tmp_path / "in.liggghts_run"]  # sorted, each once


@pytest.mark.parametrize("raw, match", [
    ({"decks": ["no/such.in"]}, r"'no/such.in' does not exist"),
    ({"decks": []}, r"decks = \[\]: must be a non-empty list"),
    ({}, r"decks = None: must be a non-empty list"),
    ({"decks": [3]}, r"entry 3 is not a path"),
    ({"decks": ["x.in"], "deck": 1}, r"unknown key 'deck'; valid keys: decks"),
    ({"decks": ["x.in"], "impact_velocity": -1.0}, r"impact_velocity = -1.0: must be m/s, a number > 0"),
    ({"decks": ["x.in"], "error_target": "small"}, r"error_target = 'small': must be a number > 0"),
    (["x.in"], r"must be a mapping"),
])
def test_bad_check_config_is_named(tmp_path, raw, match):
    (tmp_path / "x.in").write_text("units si\n")
    with pytest.raises(CheckConfigError, match=match):
        check_config(raw, base=tmp_path)


def test_empty_folder_is_named(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(CheckConfigError, match=r"folder 'empty' .* holds no deck"):
        check_config({"decks": ["empty"]}, base=tmp_path)


def test_config_file(tmp_path):
    path = tmp_path / "check.yaml"
    path.write_text(f"decks:\n  - {DECKS / 'hooke.in'}\n  - {DECKS / 'ranges.in'}\nerror_target: 1.0e-3\n")
    config = read_check_config(path)
    assert config.decks == {"hooke": DECKS / "hooke.in", "ranges": DECKS / "ranges.in"}
    assert (config.error_target, config.impact_velocity) == (1e-3, None)
    path.write_text("decks: [unclosed\n")
    with pytest.raises(CheckConfigError, match=r"check config .*check.yaml: not YAML"):
        read_check_config(path)


def test_the_shipped_check_config_is_valid():
    config = read_check_config(Path(__file__).parents[2] / "config" / "check.yaml", base=Path(__file__).parents[2])
    assert "hooke" in config.decks and all(p.is_file() for p in config.decks.values())


def test_deck_names_are_unique():
    names = deck_names([Path("a/run1/in.liggghts"), Path("a/run2/in.liggghts"), Path("b/chute.in"),
                        Path("c/my deck.in")])
    assert list(names) == ["run1__in.liggghts", "run2__in.liggghts", "chute", "my_deck"]


def test_summary_rows_of_a_report_and_a_failure():
    report = check_deck(DECKS / "ranges.in", run_liggghts=False)
    record = json.loads(json.dumps(report_record(report), default=str))  # as read back from its JSON file
    row = summary_row("ranges", record)
    assert list(row) == list(SUMMARY_COLUMNS)
    assert row == {"deck": "ranges", "path": str(DECKS / "ranges.in"), "contacts": len(report.contacts),
                   "measured": 0, "warnings": report.n_warnings(),
                   "unsupported": sum(i.kind == "unsupported" for i in report.issues), "status": "ok"}
    assert row["contacts"] == 14  # ranges.in: both ends of its radius ranges on walls and in pairs
    failed = summary_row("gone", failure_record("gone.in", "gone.in: no such deck file"))
    assert failed["status"] == "error: gone.in: no such deck file" and failed["contacts"] == 0


def test_cli_many_decks_keeps_going_past_a_bad_one(capsys):
    code = main(["check", "--no-liggghts", "--json", str(DECKS / "hooke.in"), "missing.in", str(DECKS / "ranges.in")])
    captured = capsys.readouterr()
    record = json.loads(captured.out)
    assert code == EXIT_INPUT  # the worst of the decks': one could not be read
    assert [r["deck"] for r in record["summary"]] == ["hooke", "missing", "ranges"]
    assert [r["status"] for r in record["summary"]] == ["ok", "error: missing.in: no such deck file", "ok"]
    assert len(record["reports"]) == 3 and record["reports"][1] == {"deck": "missing.in",
                                                                     "error": "missing.in: no such deck file"}
    assert "missing.in: error" in captured.err


def test_cli_one_deck_output_unchanged(capsys):
    assert main(["check", "--no-liggghts", "--json", str(DECKS / "hooke.in")]) == EXIT_OK
    record = json.loads(capsys.readouterr().out)
    assert record["deck"] == str(DECKS / "hooke.in") and "summary" not in record


def test_cli_without_liggghts_says_a_tangential_table_has_no_rows(capsys):
    """Without LIGGGHTS a tangential table has no rows (each is LIGGGHTS' run of one angle): the text says so
    instead of printing the table's header over nothing."""
    assert main(["check", "--no-liggghts", str(DECKS / "hertz_walls.in")]) == EXIT_OK
    out = capsys.readouterr().out
    block = out[out.index("tangential: "):]
    assert "no rows: each row is LIGGGHTS' run of one impact angle" in block
    assert "e_t limit" not in block
