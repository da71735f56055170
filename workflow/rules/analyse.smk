# References, the case table, the fit and the figures.
# These jobs run inside the Snakemake process (`run:`, with force-use-threads in
# profiles/default), so none pays a Python start-up (README "Speed").
from mastercurve.pipeline.steps import (
    draw_figures,
    write_case_table,
    write_fit,
    write_references,
)


rule references:
    input:
        plan="results/plan.csv",
    output:
        references="results/references.csv",
    log:
        "results/logs/references.log",
    # start it first, beside the first LIGGGHTS batch: it is the longest single job
    priority: 10
    localrule: True
    run:
        write_references(input.plan, output.references, log[0])


rule cases:
    input:
        plan="results/plan.csv",
        states=batch_states,
        references="results/references.csv",
    output:
        cases="results/cases.csv",
    log:
        "results/logs/cases.log",
    localrule: True
    run:
        write_case_table(
            input.plan, input.states, input.references, output.cases, log[0]
        )


rule fit:
    input:
        cases="results/cases.csv",
    output:
        fit="results/fit.json",
    log:
        "results/logs/fit.log",
    localrule: True
    run:
        write_fit(input.cases, output.fit, log[0])


# the three figures in one job: pyplot is not thread-safe, and these jobs share a process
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
