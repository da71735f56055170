"""LIGGGHTS' loop-time lines (mastercurve.io.liggghts_log) on a committed log excerpt."""

import pytest

from mastercurve.io.liggghts_log import LoopTime, loop_times, stepping_seconds

from conftest import FIXTURES

FIXTURE = FIXTURES / "two_runs.liggghts.log"


def test_reads_every_run():
    # values copied by hand from the fixture (two runs of a real batch log)
    assert loop_times(FIXTURE) == [LoopTime(0.00524086, 1, 8762, 11), LoopTime(0.00861029, 1, 8723, 22)]
    assert stepping_seconds(FIXTURE) == pytest.approx(0.00524086 + 0.00861029, rel=1e-12)


def test_log_without_runs(tmp_path):
    log = tmp_path / "log.liggghts"
    log.write_text("LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)\n")
    assert loop_times(log) == [] and stepping_seconds(log) == 0.0


@pytest.mark.parametrize("line", ["Loop time of", "Loop time of x on 1 procs for 10 steps with 1 atoms",
                                  "Loop time of 0.1 on 1 procs for", "Loop time of -1 on 1 procs for 10 steps with 1 atoms"])
def test_unreadable_line_names_file_and_line(tmp_path, line):
    log = tmp_path / "log.liggghts"
    log.write_text(f"header\n{line}\n")
    with pytest.raises(ValueError, match=r"log\.liggghts:2: unreadable loop-time line"):
        loop_times(log)
