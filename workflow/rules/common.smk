# Validate the config, then plan: the batches are known before any job runs.
import gc
import glob
import os
import threading

from mastercurve.pipeline.config import ConfigError, load_schema, validated_config
from mastercurve.pipeline.plan import batch_names, plan_cases
from mastercurve.plots import warm as warm_plotting

SCHEMA = os.path.join(workflow.basedir, "workflow/schemas/config.schema.yaml")
try:
    config.update(validated_config(config, load_schema(SCHEMA)))
    PLAN = plan_cases(config)
except ConfigError as err:
    raise WorkflowError(f"invalid config: {err}") from None
BATCHES = batch_names(PLAN)
# every template (scene skeletons, contact decks, batch driver, included decks and meshes): editing any re-runs
# the batches
TEMPLATES = sorted(
    glob.glob(os.path.join(workflow.basedir, "liggghts_templates", "*.in"))
    + glob.glob(os.path.join(workflow.basedir, "liggghts_templates", "*.stl"))
)


def batch_states(wildcards):
    return expand("results/batches/{batch}/states.csv", batch=BATCHES)


def start_running():
    """onstart (a real run, not a dry run).

    * Stop the garbage collector walking the parse's objects.  The parse leaves
      ~180,000 tracked objects (Snakemake, pandas, the plan, the DAG); every full
      collection during the run would walk them all again. ``gc.freeze`` moves
      them to the permanent generation: they are still freed by reference
      counting, only no longer scanned for cycles.
    * If the figures will be drawn, have matplotlib loaded while LIGGGHTS runs
      (mastercurve.plots.warm), off the run's last, single-core stretch.
    """
    gc.freeze()
    # a Snakemake without this DAG call: no early loading, the figures job loads matplotlib itself
    try:
        jobs = list(workflow.dag.needrun_jobs())
    except AttributeError:
        jobs = []
    if any(job.rule.name == "plots" for job in jobs):
        warm_plotting.request()


def end_without_waiting():
    """onsuccess/onerror: end the process as soon as the workflow is done.

    * Cancel the timers Snakemake's job rate limiter leaves behind.  After each
      scheduling round the scheduler starts a threading.Timer of the
      --max-jobs-per-timespan timespan (1 s by default) to wake itself; Python
      waits for such a thread at exit, so every run ended about 1 s after its
      last job.  Once the workflow is done, nothing needs waking.
    * Freeze the garbage collector's objects: Python's exit collects them
      (0.4 s for the paper grid's process) only to hand the memory back to the
      OS, which takes it anyway.  Every output was written and closed before.
    """
    for thread in threading.enumerate():
        if isinstance(thread, threading.Timer):
            thread.cancel()
    gc.freeze()


onstart:
    start_running()


onsuccess:
    end_without_waiting()


onerror:
    end_without_waiting()
