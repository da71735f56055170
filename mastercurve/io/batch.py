"""One batch end to end: render its decks, run LIGGGHTS once, read the final frames."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pandas as pd

from ..models import SCENES
from .deck import TEMPLATE_DIR, render_batch, segment_scene
from ..models.deckvalues import series_file_name
from .dump import DumpError, read_frames, read_last_frame
from .files import write_csv
from .liggghts_log import stepping_seconds
from .runner import run_liggghts

STATE_COLUMNS = ["case_id", "z", "vz", "timestep"]  # of the wall scenes


def simulate_batch(batch_cases, workdir, binary=None, template_dir=TEMPLATE_DIR, label="batch", timings=None,
                   while_running=None):
    """Simulate the plan rows of one batch with LIGGGHTS; return the final state of each case.

    Returns a DataFrame with columns ``case_id``, the scenes' state columns
    (the dump columns but ``id`` and ``type``; for the wall scenes ``z, vz``,
    m and m/s) and ``timestep``, sorted by ``case_id``.  If ``timings`` is a dict it receives the wall
    seconds of ``render``, ``liggghts`` (the process) and ``parse``, and
    ``stepping`` (LIGGGHTS' own loop time, summed over the segments), and ``overlap``: the seconds of
    ``while_running`` (the caller's work done while LIGGGHTS runs, :func:`~mastercurve.io.runner.run_liggghts`)
    before LIGGGHTS exited.

    Raises
    ------
    LiggghtsError
        LIGGGHTS missing or failed (see :func:`run_liggghts`).
    DumpError
        A dump of the batch is missing or cannot be trusted; the message names
        ``label``, the file and the frame.
    """
    workdir = Path(workdir)
    clock = time.perf_counter()
    driver, dumps = render_batch(batch_cases, workdir, template_dir)
    t_render = time.perf_counter()
    for _, dump in dumps:  # a dump left by an earlier (interrupted) run must not pass for this run's
        dump.unlink(missing_ok=True)
        dump.with_name(series_file_name(dump.name)).unlink(missing_ok=True)
    process = {}
    log_path = run_liggghts(driver, workdir, workdir / "liggghts.log", binary=binary, label=label,
                            while_running=while_running, timings=process)
    t_run = time.perf_counter()
    by_segment = dict(tuple(batch_cases.groupby("segment")))
    states = []
    state_columns = {}
    for segment, dump in dumps:
        rows = by_segment[segment].sort_values("sphere")
        scene = segment_scene(rows)
        state_columns.update(dict.fromkeys(scene.state_columns))
        try:
            frame = read_last_frame(dump, required=scene.dump_columns, n_atoms=len(rows) * scene.atoms_per_case)
        except DumpError as err:
            raise DumpError(f"{label}: {err}; log: {log_path}") from None
        try:
            state = None if scene.state_of_frame is None else scene.state_of_frame(rows, frame.columns)
        except ValueError as err:
            raise DumpError(f"{label}: {dump}: {err}; log: {log_path}") from None
        if state is None:
            # atom k was created k-th with type k: map by type (= sphere), checked
            types = frame.columns["type"].astype(np.int64)
            if not np.array_equal(types, rows["sphere"].to_numpy()):
                raise DumpError(f"{label}: {dump}: atom types {types.tolist()} do not match the spheres of segment "
                                f"{segment}")
            state = {c: frame.columns[c] for c in scene.state_columns}
        if scene.series is not None and int(rows["series_every"].iloc[0] if "series_every" in rows else 0) > 0:
            peaks = _series_peaks(scene, rows, dump.with_name(series_file_name(dump.name)), label, log_path)
            state_columns.update(dict.fromkeys(peaks))
            state.update(peaks)
        states.append(pd.DataFrame({"case_id": rows["case_id"].to_numpy(), **state, "timestep": frame.timestep}))
    columns = ["case_id", *state_columns, "timestep"]  # the wall scenes: STATE_COLUMNS
    result = pd.concat(states, ignore_index=True).sort_values("case_id", ignore_index=True)[columns]
    if timings is not None:
        timings.update(render=t_render - clock, liggghts=process["process"], parse=time.perf_counter() - t_run,
                       stepping=loop_seconds(log_path), overlap=process["overlap"])
    return result


def simulate_plans(plans, workdir, binary=None, template_dir=TEMPLATE_DIR, label="batch", timings=None,
                   while_running=None):
    """Several plans (of any scenes) in one LIGGGHTS process: one :func:`simulate_batch` of them all.

    Each plan keeps its own ``case_id`` and ``segment`` numbering: they are
    offset for the run and given back, so the states of plan k come back with
    plan k's case ids.  Returns the list of state tables, in the order of ``plans``.
    ``timings``: a dict that gets :func:`simulate_batch`'s timings; ``while_running``: the caller's work
    while LIGGGHTS runs (:func:`simulate_batch`).
    """
    parts, case_offset, segment_offset = [], 0, 0
    for plan in plans:
        parts.append(plan.assign(case_id=plan["case_id"] + case_offset, segment=plan["segment"] + segment_offset,
                                 batch=0))
        case_offset += int(plan["case_id"].max()) + 1
        segment_offset += int(plan["segment"].max()) + 1
    rows = pd.concat(parts, ignore_index=True)
    if "series_every" in rows:  # a plan without time series: none (0) in its rows
        rows["series_every"] = rows["series_every"].fillna(0).astype(np.int64)
    states = simulate_batch(rows, workdir, binary=binary, template_dir=template_dir, label=label, timings=timings,
                            while_running=while_running)
    out, start = [], 0
    for plan in plans:
        ids = plan["case_id"].to_numpy()
        mine = states[states["case_id"].isin(ids + start)].copy()
        mine["case_id"] -= start
        columns = dict.fromkeys(c for name in plan["scene"].unique() for c in SCENES[name].state_columns)
        # and what a scene's time series gave its rows (the columns its `series` hook adds)
        extra = [c for c in mine.columns if c not in columns and c not in ("case_id", "timestep")
                 and mine[c].notna().any()]
        out.append(mine[["case_id", *columns, *extra, "timestep"]].reset_index(drop=True))
        start += int(ids.max()) + 1
    return out


SERIES_COLUMNS = ("id", "type", "x", "y", "z", "fx", "fy", "fz")  # of a scene's time-series dump


def _series_peaks(scene, rows, path, label, log_path):
    """The scene's per-case contact peaks from the segment's time-series dump at ``path``."""
    try:
        frames = read_frames(path, required=SERIES_COLUMNS)
    except DumpError as err:
        raise DumpError(f"{label}: {err}; log: {log_path}") from None
    every = int(rows["series_every"].iloc[0])
    steps = np.array([fr.timestep for fr in frames])
    if not np.array_equal(steps, every * np.arange(steps.size)) or steps[-1] + every <= int(rows["n_steps"].iloc[0]):
        raise DumpError(f"{label}: {path}: frames at steps {steps[:3].tolist()}...{steps[-1]}, expected every {every} "
                        f"steps from 0 to the run's end; log: {log_path}")
    return scene.series(rows, frames)


def loop_seconds(log_path):
    """Sum of LIGGGHTS' ``Loop time of X`` lines in a log: the seconds spent time stepping."""
    return stepping_seconds(log_path)


def simulate_batch_logged(batch_cases, workdir, log, binary=None, template_dir=TEMPLATE_DIR, label="batch"):
    """:func:`simulate_batch` with progress lines (cases, segments, steps, where the time went) in ``log``."""
    start = time.perf_counter()
    n_segments = batch_cases["segment"].nunique()
    sphere_steps = int(batch_cases["n_steps"].sum())
    print(f"{label}: {len(batch_cases)} cases in {n_segments} segments, {sphere_steps} sphere-steps: running LIGGGHTS",
          file=log, flush=True)
    timings = {}
    states = simulate_batch(batch_cases, workdir, binary, template_dir, label, timings)
    print(f"{label}: done in {time.perf_counter() - start:.2f} s (render {timings['render']:.2f} s, LIGGGHTS "
          f"{timings['liggghts']:.2f} s of which stepping {timings['stepping']:.2f} s, parse {timings['parse']:.2f} s)",
          file=log, flush=True)
    return states


def write_states(states, path):
    """Write ``states`` to the CSV ``path`` atomically: a killed job leaves the whole file or none."""
    write_csv(states, path)
