"""Reference pipeline for calibrating DEM contact damping (Lim 2008 master curve).

Four places, one concern each:

* ``mastercurve.physics``: closed forms, the NumPy integrator, the fits (pure).
* ``mastercurve.io``: deck rendering, running LIGGGHTS, dump parsing.
* ``workflow/``: orchestration (Snakemake).
* ``mastercurve.plots.master_curve``: presentation.
"""

__version__ = "0.1.0"
