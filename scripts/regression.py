"""Snakemake entry point: the regression run's fit -> compare with the golden, or rewrite the golden.

``mode`` ``compare``: print the comparison table and the paper check, exit 1 on drift.
``mode`` ``update``: print old and new values, write the new golden.
"""
import contextlib
import datetime
import json
import os
import sys

from mastercurve.io.files import write_text
from mastercurve.pipeline.cases import read_cases
from mastercurve.studies.regression import (compare, format_comparison, format_paper_comparison, format_update,
                                    make_record, paper_comparison, read_yaml, write_json)
from mastercurve.studies.master_curve import fit_points

sm = snakemake  # noqa: F821 (injected by Snakemake)
with open(sm.log[0], "w") as log, contextlib.redirect_stderr(log):
    cases = read_cases(sm.input.cases)
    with open(sm.input.fit) as f:
        fit = json.load(f)
    with open(sm.input.liggghts) as f:
        liggghts = json.load(f)
    settings = read_yaml(sm.input.config)
    now = make_record(fit, cases, settings, sm.input.config, liggghts, datetime.date.today().isoformat())
    paper = format_paper_comparison(paper_comparison(fit_points(cases)))
    if sm.params.mode == "update":
        old = None
        if os.path.exists(sm.params.golden):
            with open(sm.params.golden) as f:
                old = json.load(f)
        report = format_update(old, now) + f"\n\nwrote {sm.params.golden}\n\n" + paper
        os.makedirs(os.path.dirname(sm.params.golden) or ".", exist_ok=True)
        write_json(now, sm.params.golden)
        passed = True
    else:
        with open(sm.input.golden) as f:  # compare mode: the golden is an input
            golden = json.load(f)
        comparison = compare(golden, now)
        report = format_comparison(comparison, golden, now) + "\n\n" + paper
        passed = comparison.passed
    print(report)
    print(report, file=log)
    write_text(report + "\n", sm.params.report)
    if not passed:
        sys.exit(1)
