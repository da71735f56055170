"""Snakemake entry point: the plan rows of one batch -> LIGGGHTS -> results/batches/<batch>/states.csv."""
import sys
from pathlib import Path

import pandas as pd

from mastercurve.io.batch import simulate_batch_logged
from mastercurve.plan import batch_name

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    plan = pd.read_csv(sm.input.plan)
    batch = sm.wildcards.batch
    rows = plan[plan["batch"].map(batch_name) == batch]
    workdir = Path(sm.output.states).parent
    template_dir = Path(sm.input.templates[0]).parent
    states = simulate_batch_logged(rows, workdir, log, binary=sm.config.get("liggghts"), template_dir=template_dir,
                                   label=f"batch {batch}")
    states.to_csv(sm.output.states, index=False)
