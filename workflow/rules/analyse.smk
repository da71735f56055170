# References, the case table and the fit of every master-curve study ({study}: results,
# results/hertz, results/regression; common.smk), and the run's figures.
# These jobs run inside the Snakemake process (`run:`, with force-use-threads in
# profiles/default), so none pays a Python start-up (docs/performance.md).
from mastercurve.jobs.steps import (
    draw_figures,
    write_case_table,
    write_fit,
    write_references,
)


rule references:
    input:
        plan="{study}/plan.csv",
    output:
        references="{study}/references.csv",
    log:
        "{study}/logs/references.log",
    wildcard_constraints:
        study=MASTER_CURVE_STUDIES,
    # start it first, beside the first LIGGGHTS batch: it is the longest single job
    priority: 10
    localrule: True
    run:
        write_references(input.plan, output.references, log[0])


rule cases:
    input:
        plan="{study}/plan.csv",
        states=study_states,
        references="{study}/references.csv",
    output:
        cases="{study}/cases.csv",
    log:
        "{study}/logs/cases.log",
    wildcard_constraints:
        study=MASTER_CURVE_STUDIES,
    localrule: True
    run:
        write_case_table(
            input.plan, input.states, input.references, output.cases, log[0]
        )


rule fit:
    input:
        cases="{study}/cases.csv",
    output:
        fit="{study}/fit.json",
    log:
        "{study}/logs/fit.log",
    wildcard_constraints:
        study=MASTER_CURVE_STUDIES,
    localrule: True
    run:
        write_fit(input.cases, output.fit, log[0])


# the three figures of the run's config in one job: pyplot is not thread-safe, and these jobs
# share a process
rule plots:
    input:
        cases="results/cases.csv",
        fit="results/fit.json",
    output:
        master_curve=report(
            "results/master_curve.png",
            caption="../report/master_curve.rst",
            category="Master curve",
        ),
        sweeps=report(
            "results/sweeps.png",
            caption="../report/sweeps.rst",
            category="Master curve",
        ),
        parity=report(
            "results/parity.png",
            caption="../report/parity.rst",
            category="Master curve",
        ),
        parity_summary="results/parity.json",
    log:
        "results/logs/plots.log",
    localrule: True
    params:
        groups=config.get("sweep_groups", []),
    run:
        draw_figures(input.cases, input.fit, params.groups, output, log[0])
