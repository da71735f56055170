"""Snakemake entry point: the Rayleigh-fraction study -> results/rayleigh.csv and rayleigh.json."""
import json
import sys
from pathlib import Path

from mastercurve.io.files import write_csv, write_text
from mastercurve.studies.rayleigh import rayleigh_study, rayleigh_summary

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log:
    sys.stderr = log
    records = rayleigh_study(Path(sm.output.records).with_name("rayleigh"), binary=sm.config.get("liggghts"))
    write_csv(records, sm.output.records)
    write_text(json.dumps(rayleigh_summary(records), indent=2) + "\n", sm.output.summary)
