"""Snakemake entry point: the plan rows of one batch -> LIGGGHTS -> results/batches/<batch>/states.csv."""
import sys
import traceback
from pathlib import Path

import pandas as pd

from mastercurve.io.batch import simulate_batch_logged, write_states
from mastercurve.pipeline.plan import batch_name

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    try:
        plan = pd.read_csv(sm.input.plan)
        batch = sm.wildcards.batch
        rows = plan[plan["batch"].map(batch_name) == batch]
        workdir = Path(sm.output.states).parent
        template_dir = Path(sm.input.templates[0]).parent
        states = simulate_batch_logged(rows, workdir, log, binary=sm.config.get("liggghts"),
                                       template_dir=template_dir, label=f"batch {batch}")
        write_states(states, sm.output.states)
    except Exception as err:
        # into the job log while it is open (a traceback printed at exit would be lost), and onto the console
        traceback.print_exc(file=log)
        print(f"ERROR: {err}", file=sys.__stderr__)
        sys.exit(1)
