# Plan, then one LIGGGHTS process per batch (a `run:` job: inside Snakemake's process locally,
# one cluster job each on Slurm).
# The plan was made at parse time (PLAN, common.smk); this job only writes it, inside the
# Snakemake process (`run:`), so that a dry run writes nothing.
from mastercurve.pipeline.steps import simulate_batch_job, write_plan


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
    message:
        "LIGGGHTS batch {wildcards.batch} (progress in {log})"
    run:
        simulate_batch_job(
            input.plan,
            wildcards.batch,
            input.templates,
            output.states,
            log[0],
            binary=config.get("liggghts"),
        )
