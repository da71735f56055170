"""Tuning of the Snakemake process, called from ``onstart``/``onsuccess``/``onerror`` (common.smk).

Every job of the pipeline runs inside the Snakemake process (``run:`` with
force-use-threads, docs/performance.md), so the process itself is part of the run's
time.  Two hooks:

* :func:`start_running` (``onstart``, a real run, not a dry run): stop the garbage
  collector walking the parse's objects, and have matplotlib loaded beside the
  LIGGGHTS batches if the figures will be drawn (:mod:`mastercurve.plots.warm`).
* :func:`end_without_waiting` (``onsuccess``/``onerror``): cancel the timers
  Snakemake's job rate limiter leaves behind, and skip the exit's collection.

Both leave every output as it is: they only change when the process does its
housekeeping.  Where a Snakemake lacks the DAG call used here, the figures job
loads matplotlib itself (slower, same figures).
"""

from __future__ import annotations

import gc
import threading

from ..plots import warm as warm_plotting

# The rule whose job draws the figures (workflow/rules/analyse.smk): matplotlib is loaded early only for it.
FIGURES_RULE = "plots"


def rules_to_run(workflow):
    """Names of the rules with a job to run in this invocation (empty where Snakemake has no ``needrun_jobs``)."""
    try:
        jobs = list(workflow.dag.needrun_jobs())
    except AttributeError:
        return set()
    return {job.rule.name for job in jobs}


def start_running(workflow):
    """onstart: freeze the parse's objects out of the collector; ask for matplotlib early if figures are drawn.

    The parse leaves ~180,000 tracked objects (Snakemake, pandas, the plan, the
    DAG); every full collection during the run would walk them all again.
    ``gc.freeze`` moves them to the permanent generation: they are still freed by
    reference counting, only no longer scanned for cycles.  If the figures job is
    to run, matplotlib is loaded while LIGGGHTS runs
    (:func:`mastercurve.plots.warm.request`), off the run's last, single-core stretch.
    """
    gc.freeze()
    if FIGURES_RULE in rules_to_run(workflow):
        warm_plotting.request()


def cancel_timers():
    """Cancel every pending ``threading.Timer`` of the process; the number cancelled.

    After each scheduling round Snakemake's scheduler starts a Timer of the
    ``--max-jobs-per-timespan`` timespan (1 s by default) to wake itself; Python
    waits for such a thread at exit, so every run ended about 1 s after its last
    job.  Once the workflow is done, nothing needs waking.
    """
    timers = [t for t in threading.enumerate() if isinstance(t, threading.Timer)]
    for timer in timers:
        timer.cancel()
    return len(timers)


def end_without_waiting():
    """onsuccess/onerror: end the process as soon as the workflow is done.

    Cancels the scheduler's timers (:func:`cancel_timers`) and freezes the
    collector's objects: Python's exit collects them (0.4 s for the paper grid's
    process) only to hand the memory back to the OS, which takes it anyway.
    Every output was written and closed before.
    """
    cancel_timers()
    gc.freeze()
