"""Run the LIGGGHTS binary on a deck and turn every failure into a clear message."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import tempfile
import threading
import time
from pathlib import Path

DEFAULT_BINARY = "liggghts"
BINARY_ENV = "MASTERCURVE_LIGGGHTS"  # overrides the config's binary, e.g. in a user's CI
# Variables by which an MPI library (Debian's LIGGGHTS links Open MPI) takes a process
# started by `srun` for one rank of a direct launch and then needs Slurm's PMI; a
# batch is one serial process, so LIGGGHTS runs without them, as an MPI singleton.
STEP_VARIABLES = ("SLURM_STEP_ID", "SLURM_STEPID")
STEP_PREFIXES = ("PMI_", "PMIX_")
# Open MPI settings for a one-rank LIGGGHTS (every run here is one): no orted daemon for the
# singleton, and no UCX probing.  Debian's Open MPI 4.1 spends about 0.3 s of wall time in
# MPI_Init without them, 0.04 s with them (docs/performance.md).  A variable the user has set wins.
SINGLETON_MCA = {"OMPI_MCA_ess_singleton_isolated": "1", "OMPI_MCA_pml": "ob1", "OMPI_MCA_osc": "^ucx",
                 "OMPI_MCA_btl": "self"}
# Open MPI's session directory: each run gets one of its own.  Singletons started at once share
# /tmp/ompi.<host>.<uid> and race on creating and removing it: "orte_init failed ... orte_session_dir
# failed", then "Local abort before MPI_INIT".  Measured with 6 x 80 concurrent `liggghts -h`: 7 of 480
# runs aborted with the shared directory, 0 of 480 with one each.  A value the user has set wins.
SESSION_DIR_MCA = "OMPI_MCA_orte_tmpdir_base"
# run_liggghts' while_running during LIGGGHTS' process (False: after it, e.g. to time LIGGGHTS alone, as
# scripts/check_speed.py does; the results are the same)
CONCURRENT = True


class LiggghtsError(RuntimeError):
    """LIGGGHTS is missing or a run failed; the message names the run, the error line and the log."""


def resolve_binary(binary=None):
    """Absolute path of the LIGGGHTS executable.

    ``$MASTERCURVE_LIGGGHTS`` wins over ``binary``; a bare name is looked up on PATH.
    """
    wanted = os.environ.get(BINARY_ENV) or binary or DEFAULT_BINARY
    found = shutil.which(wanted)
    if found is None:
        raise LiggghtsError(
            f"LIGGGHTS executable {wanted!r} not found (set 'liggghts' in the config or ${BINARY_ENV}); "
            "on Debian: apt-get install liggghts")
    return found


def first_error_line(log_path):
    """The first ``ERROR`` line of a LIGGGHTS log, or None."""
    try:
        with open(log_path, errors="replace") as log:
            for line in log:
                if "ERROR" in line:
                    return line.strip()
    except FileNotFoundError:
        return None
    return None


def singleton_env(environ=None):
    """``environ`` (default ``os.environ``) without the Slurm job-step and PMI variables.

    Inside a Slurm job step (the Slurm executor runs each job through ``srun``)
    Open MPI sees ``SLURM_STEP_ID`` and expects a PMI wire-up, which a cluster with
    ``MpiDefault=none`` does not provide: ``MPI_Init`` aborts.  Without these
    variables LIGGGHTS starts as an MPI singleton, as it does outside Slurm; the
    job's resource limits and process tracking are unaffected.
    """
    environ = os.environ if environ is None else environ
    return {key: value for key, value in environ.items()
            if key not in STEP_VARIABLES and not key.startswith(STEP_PREFIXES)}


def liggghts_env(environ=None, session_dir=None):
    """The environment LIGGGHTS runs in: :func:`singleton_env`, with ``SINGLETON_MCA`` where unset and Open
    MPI's session directory under ``session_dir`` (:data:`SESSION_DIR_MCA`) unless the user set one."""
    env = {**SINGLETON_MCA, **singleton_env(environ)}
    if session_dir is not None:
        env.setdefault(SESSION_DIR_MCA, str(session_dir))
    return env


def _run(cmd, cwd, while_running=None, timings=None):
    """One LIGGGHTS process in an Open MPI session directory of its own (removed after): its
    ``CompletedProcess`` (stdout with stderr).

    ``while_running``: a function called once the process has started, in this thread, while a waiter thread
    collects the process's output (LIGGGHTS runs on another core meanwhile); the process is waited for after
    it returns, and killed if it raises (with :data:`CONCURRENT` off it is called once the process has
    exited).  ``timings`` (a dict) gets ``process`` (the wall seconds from the start to the exit of the
    process) and ``overlap`` (the seconds of ``while_running`` before that exit).
    """
    with tempfile.TemporaryDirectory(prefix="ompi") as session_dir:
        start = time.perf_counter()
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                env=liggghts_env(session_dir=session_dir))
        done = {}

        def wait():
            done["stdout"] = proc.communicate()[0]
            done["exit"] = time.perf_counter()

        waiter = threading.Thread(target=wait, daemon=True)
        waiter.start()
        overlap = 0.0
        try:
            if while_running is not None and not CONCURRENT:
                waiter.join()
            if while_running is not None:
                begun = time.perf_counter()
                while_running()
                ended = time.perf_counter()
                overlap = max(0.0, min(ended, done.get("exit", ended)) - begun)
            waiter.join()
        except BaseException:  # an error of while_running, or an interrupt: no LIGGGHTS left running
            proc.kill()
            waiter.join()
            raise
        if timings is not None:
            timings.update(process=done["exit"] - start, overlap=overlap)
        return subprocess.CompletedProcess(cmd, proc.returncode, done["stdout"])


def screen_path(log_path):
    """Where :func:`run_liggghts` sends LIGGGHTS' screen output: beside the log, suffix ``.screen``."""
    return Path(log_path).with_suffix(".screen")


def run_liggghts(deck, workdir, log_path, binary=None, label="run", while_running=None, timings=None):
    """Run ``liggghts -in deck`` in ``workdir``, writing its log to ``log_path``.

    ``while_running``: work of the caller done while LIGGGHTS runs (on another core), before the run's errors
    are looked at; ``timings``: a dict that gets the process's wall seconds and the overlap (:func:`_run`).

    The screen output goes to :func:`screen_path` (``-screen FILE``), never
    ``-screen none``: Debian's LIGGGHTS 3.8.0 then has a NULL ``screen`` and
    segfaults in ``InputMeshTri::meshtrifile`` (``input_mesh_tri.cpp`` line
    121: ``fprintf(screen, "\nReading STL file ...")``) as soon as a deck reads an
    STL mesh (``tests/e2e/test_runner_screen.py`` shows both).

    Raises
    ------
    LiggghtsError
        If the binary is missing, exits non-zero or writes an ``ERROR`` line;
        the message names ``label``, the error line and the log path.
    """
    workdir = Path(workdir)
    log_path = Path(log_path).resolve()
    try:
        exe = resolve_binary(binary)
    except LiggghtsError as err:
        raise LiggghtsError(f"{label}: {err}; log: {log_path} (not written)") from None
    cmd = [exe, "-in", str(Path(deck).resolve()), "-log", str(log_path), "-screen", str(screen_path(log_path)),
           "-nocite"]
    try:
        proc = _run(cmd, workdir, while_running, timings)
    except OSError as err:  # found but not executable, not a program, ...
        raise LiggghtsError(f"{label}: cannot run LIGGGHTS {exe!r}: {err}; log: {log_path} (not written)") from None
    error = first_error_line(log_path)
    if proc.returncode != 0 or error is not None:
        detail = error or (proc.stdout.strip().splitlines() or ["(no output)"])[-1]
        if proc.returncode < 0:
            try:
                name = signal.Signals(-proc.returncode).name
            except ValueError:
                name = f"signal {-proc.returncode}"
            detail = f"killed by {name}; {detail}"
        raise LiggghtsError(f"{label}: LIGGGHTS failed (exit code {proc.returncode}): {detail}; log: {log_path}")
    return log_path


def liggghts_version(binary=None):
    """Resolved path and banner line of the LIGGGHTS executable (``$MASTERCURVE_LIGGGHTS`` wins).

    Runs ``liggghts -h`` in a scratch directory (it writes ``log.liggghts``) and
    returns ``{"binary": path, "version": "LIGGGHTS (Version ...)"}``.

    Raises
    ------
    LiggghtsError
        If the binary is missing or prints no ``LIGGGHTS (Version`` line.
    """
    exe = resolve_binary(binary)
    with tempfile.TemporaryDirectory() as scratch:
        proc = _run([exe, "-h"], scratch)
    for line in proc.stdout.splitlines():
        if line.startswith("LIGGGHTS (Version"):
            return {"binary": exe, "version": line.strip()}
    raise LiggghtsError(f"{exe} -h printed no 'LIGGGHTS (Version' line (exit code {proc.returncode})")
