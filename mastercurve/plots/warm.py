"""Load the plotting machinery in the background while LIGGGHTS runs (docs/performance.md).

The figures job runs last, on one core, after the final LIGGGHTS batch.  Its
first figure used to pay, on that critical path, for importing matplotlib and
the figure modules, loading the fonts and building the mathtext parser (about
0.3-0.5 s).  The run asks for that work at its start (:func:`request`, from
Snakemake's ``onstart`` when the figures will be drawn); the first LIGGGHTS
batch to finish starts it (:func:`start_if_requested`), in a daemon thread of
the Snakemake process, while the other batches run: started any earlier, it
would hold the interpreter lock while the plan is written, the one stretch where
nothing else can run.  :func:`wait`, called by the figures job before it draws,
joins that thread, so the two never touch matplotlib at the same time (its fonts
are shared objects and not thread-safe).
"""

import io
import threading

_requested = False
_thread = None


def _load():
    from matplotlib.figure import Figure  # no pyplot: no global figure state is touched here

    from . import master_curve, parity  # noqa: F401 (the figure modules, and matplotlib's Agg backend)

    fig = Figure(figsize=(2.0, 1.0))
    ax = fig.add_subplot()
    ax.set_xlabel(r"$\Pi = \eta / \sqrt{\rho \kappa D^3}$")  # the mathtext parser and its fonts
    ax.text(0.5, 0.5, "mean", family="monospace")  # the monospace font of Fig. 3's table
    fig.savefig(io.BytesIO(), format="png")


def request():
    """Ask for the plotting machinery to be loaded once a LIGGGHTS batch is done."""
    global _requested
    _requested = True


def start_if_requested():
    """Start loading the plotting machinery in a daemon thread, if asked for and not started yet."""
    global _thread
    if _requested and _thread is None:
        _thread = threading.Thread(target=_load, name="load-plotting", daemon=True)
        _thread.start()


def wait():
    """Return once the loading started by :func:`start_if_requested` is over (at once if it never started)."""
    if _thread is not None:
        _thread.join()
