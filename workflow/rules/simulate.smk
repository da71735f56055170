# Plan, then one LIGGGHTS process per batch.
# The plan was made at parse time (PLAN, common.smk); this job only writes it, inside the
# Snakemake process (`run:`), so that a dry run writes nothing.
from mastercurve.pipeline.steps import write_plan


rule plan:
    output:
        plan="results/plan.csv",
    log:
        "results/logs/plan.log",
    localrule: True
    run:
        write_plan(PLAN, output.plan, log[0])


rule simulate_batch:
    input:
        plan="results/plan.csv",
        templates=TEMPLATES,
    output:
        states="results/batches/{batch}/states.csv",
    log:
        "results/logs/simulate_batch/{batch}.log",
    conda:
        "../envs/mastercurve.yaml"
    message:
        "LIGGGHTS batch {wildcards.batch} (progress in {log})"
    script:
        "../../scripts/simulate_batch.py"
