"""Load the plotting machinery in the background while LIGGGHTS runs (README "Speed").

The figures job runs last, on one core, after the final LIGGGHTS batch.  Its
first figure used to pay, on that critical path, for importing matplotlib and
the figure modules, loading the fonts and building the mathtext parser (about
0.4-0.7 s).  :func:`start` does that work in a daemon thread of the Snakemake
process while the batches run; :func:`wait`, called by the figures job before it
draws, joins that thread, so the two never touch matplotlib at the same time
(its fonts are shared objects and not thread-safe).
"""

from __future__ import annotations

import io
import threading

_thread = None


def _load():
    from matplotlib.figure import Figure  # no pyplot: no global figure state is touched here

    from . import master_curve, parity  # noqa: F401 (the figure modules, and matplotlib's Agg backend)

    fig = Figure(figsize=(2.0, 1.0))
    ax = fig.add_subplot()
    ax.set_xlabel(r"$\Pi = \eta / \sqrt{\rho \kappa D^3}$")  # the mathtext parser and its fonts
    ax.text(0.5, 0.5, "mean", family="monospace")  # the monospace font of Fig. 3's table
    fig.savefig(io.BytesIO(), format="png")


def start():
    """Start loading the plotting machinery in a daemon thread (once per process)."""
    global _thread
    if _thread is None:
        _thread = threading.Thread(target=_load, name="load-plotting", daemon=True)
        _thread.start()


def wait():
    """Return once the loading started by :func:`start` is over (at once if it never started)."""
    if _thread is not None:
        _thread.join()
