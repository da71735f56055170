"""write_csv writes the bytes DataFrame.to_csv writes (its fast path formats the values itself)."""

import numpy as np
import pandas as pd
import pytest

from mastercurve.io.files import write_csv


def _same_bytes(table, tmp_path):
    ours, theirs = tmp_path / "ours.csv", tmp_path / "theirs.csv"
    write_csv(table, ours)
    table.to_csv(theirs, index=False)
    return ours.read_bytes() == theirs.read_bytes()


def test_doubles_of_every_magnitude_and_bit_pattern(tmp_path):
    rng = np.random.default_rng(20080101)
    # 200,000 random bit patterns (every exponent, subnormals, NaN payloads, infinities), and the edges
    patterns = rng.integers(0, 2**64, size=200_000, dtype=np.uint64).view(np.float64)
    edges = np.array([0.0, -0.0, 0.1, 1e16, 9.999999999999998e15, 1e-4, 9.999999999999999e-05, 1e-5, 5e-324,
                      2.2250738585072014e-308, 1.7976931348623157e308, np.inf, -np.inf, np.nan, 1e22, 123456789.125,
                      2.0**53, 2.0**53 + 2, 0.30000000000000004])
    values = np.concatenate([patterns, edges])
    table = pd.DataFrame({"x": values, "y": values[::-1].copy()})
    assert _same_bytes(table, tmp_path)  # tolerance: none, byte for byte


def test_columns_of_every_kind_our_tables_hold(tmp_path):
    table = pd.DataFrame({
        "case_id": np.arange(5, dtype=np.int64),
        "n_steps": np.array([1, 2**40, -3, 0, 7], dtype=np.int64),
        "limit_force": [True, False, True, True, False],
        "model": ["hooke/stiffness", "hertz", "hooke", "hertz/stiffness", "hooke"],  # pandas' string dtype
        "reason": np.array(["", "a, b", 'say "x"', "line\nbreak", np.nan], dtype=object),
        "note, quoted": ["carriage\rreturn", " leading space", "tab\there", '"', ","],
        "e": [0.5, np.nan, 1e-300, -0.0, 0.1 + 0.2],
        "tangential": pd.Series(["history", None, "history", np.nan, ""], dtype=object),
    })
    assert _same_bytes(table, tmp_path)
    assert _same_bytes(table.iloc[:0], tmp_path)  # header only
    assert _same_bytes(table[["reason"]], tmp_path)  # one column: an empty field is written ""


@pytest.mark.parametrize("table", [
    pd.DataFrame({"t": pd.to_datetime(["2026-01-01", "2026-12-15"])}),
    pd.DataFrame({"x": np.array([1.5, 2.5], dtype=np.float32)}),
    pd.DataFrame({"mixed": np.array([1, "a"], dtype=object)}),
    pd.DataFrame({0: [1.0, 2.0]}),
    pd.DataFrame({"n": pd.array([1, None], dtype="Int64")}),
    pd.DataFrame(),
], ids=["datetime", "float32", "mixed-objects", "integer-label", "nullable-int", "no-columns"])
def test_other_tables_go_through_to_csv(table, tmp_path):
    assert _same_bytes(table, tmp_path)
