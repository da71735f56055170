"""Reference pipeline for calibrating DEM contact damping (Lim 2008 master curve).

One contract, many implementations:

* ``mastercurve.models``: the registries ``LAWS`` (LIGGGHTS' normal contact
  models) and ``SCENES``, and the contract each entry fulfils (``models.base``).
* ``mastercurve.physics``: closed forms, the NumPy replicas of LIGGGHTS, the
  accurate integrator, the fits (pure functions).
* ``mastercurve.io``: deck rendering, reading a user's deck, running LIGGGHTS, dumps.
* ``mastercurve.pipeline``: what the Snakemake rules call (config, plan, references,
  case table), generic over the registries.
* ``mastercurve.studies`` and ``mastercurve.plots``: the studies and their figures.
* ``mastercurve.check``: the library of ``calibrate`` and ``check`` (a deck's contacts,
  their laws, LIGGGHTS on the scene serving each, the report as values).
* ``mastercurve.cli``: the ``mastercurve`` command (``calibrate``, ``check``): arguments
  in, tables out.
* ``workflow/``: orchestration (Snakemake).
"""

__version__ = "0.1.0"
