"""LIGGGHTS' log: the ``Loop time of ...`` line each ``run`` prints when its time stepping ends.

LIGGGHTS (as LAMMPS) writes, after every ``run N``::

    Loop time of 0.00524086 on 1 procs for 8762 steps with 11 atoms, finish time ...

The seconds are wall time of the time-stepping loop only: reading the deck,
creating atoms, ``run`` set-up (``Setting up run ...``, neighbour lists, memory)
and everything after the loop are outside it.  That is the stepping cost of a
run net of start-up, and the cost axis of the work-precision study.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import NamedTuple

LOOP_LINE = re.compile(r"^Loop time of (?P<seconds>\S+) on (?P<procs>\d+) procs for (?P<steps>\d+) steps "
                       r"with (?P<atoms>\d+) atoms")


class LoopTime(NamedTuple):
    """One ``run``'s time stepping: wall seconds (s), processes, steps, atoms."""

    seconds: float
    procs: int
    steps: int
    atoms: int


def loop_times(log_path):
    """Every ``Loop time of`` line of a LIGGGHTS log, in order.

    Raises
    ------
    ValueError
        A ``Loop time of`` line that does not read as LIGGGHTS writes it
        (truncated log, other format); the message names the file and line.
    """
    log_path = Path(log_path)
    runs = []
    with open(log_path, errors="replace") as log:
        for number, line in enumerate(log, start=1):
            if not line.startswith("Loop time of"):
                continue
            match = LOOP_LINE.match(line)
            try:
                seconds = float(match["seconds"]) if match else float("nan")
            except ValueError:
                match = None
            if match is None or not seconds >= 0.0:
                raise ValueError(f"{log_path}:{number}: unreadable loop-time line {line.strip()!r}")
            runs.append(LoopTime(seconds, int(match["procs"]), int(match["steps"]), int(match["atoms"])))
    return runs


def stepping_seconds(log_path):
    """Seconds LIGGGHTS spent time stepping: the sum of the log's loop times."""
    return sum(run.seconds for run in loop_times(log_path))
