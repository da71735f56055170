"""Snakemake entry point of the cohesion study's rules (workflow/rules/cohesion.smk): config/cohesion.yaml ->
results/cohesion_{impacts,sticking,convergence,master}.csv and their figures (docs/cohesion.md)."""
import sys
import time
from pathlib import Path

import pandas as pd

from mastercurve.io.files import write_csv
from mastercurve.studies import cohesion_study as study

sm = snakemake  # noqa: F821 (injected by Snakemake)
RUNS = Path("results/cohesion")  # LIGGGHTS' run directories, one subdirectory per rule
with open(sm.log[0], "w") as log:
    sys.stderr = log
    start = time.perf_counter()
    binary = sm.config.get("liggghts")
    if sm.rule == "cohesion_figures":
        from mastercurve.plots import cohesion as plots

        plots.plot_impacts(pd.read_csv(sm.input.impacts), sm.output.impacts)
        plots.plot_master(pd.read_csv(sm.input.master), pd.read_csv(sm.input.collapse), sm.output.master)
        plots.plot_convergence(pd.read_csv(sm.input.convergence), pd.read_csv(sm.input.orders),
                               sm.output.convergence)
    else:
        config = study.load_config(sm.input.config)
        if sm.rule == "cohesion_impacts":
            table = study.impacts_table(config, RUNS / "impacts", binary=binary)
            print(table["status"].value_counts().to_string(), file=log)
            write_csv(table, sm.output.table)
        elif sm.rule == "cohesion_sticking":
            table = study.sticking_table(config, RUNS / "sticking", binary=binary)
            write_csv(table, sm.output.table)
            write_csv(study.energy_density_exponents(table), sm.output.exponents)
        elif sm.rule == "cohesion_convergence":
            table = study.convergence_table(config, RUNS / "convergence", binary=binary)
            write_csv(table, sm.output.table)
            write_csv(study.convergence_orders(table), sm.output.orders)
        elif sm.rule == "cohesion_master":
            table = study.master_table(config)
            write_csv(table, sm.output.table)
            write_csv(study.collapse_table(table), sm.output.collapse)
        else:
            raise ValueError(f"rule {sm.rule}: not a rule of the cohesion study")
    print(f"{sm.rule}: {time.perf_counter() - start:.1f} s", file=log)
