# Every study's plan, then one LIGGGHTS process per batch (a `run:` job: inside Snakemake's process
# locally, one cluster job each on Slurm).  {study} is the study's directory (common.smk): results
# for the run's config, results/hertz, results/regression, results/oblique.
# The plan is made in the Snakefile (Study.plan, mastercurve.jobs.plans); this job only writes it,
# inside the Snakemake process (`run:`), so that a dry run writes nothing.
from mastercurve.jobs.steps import simulate_batch_job, write_plan


rule plan:
    input:
        plan_inputs,
    output:
        plan="{study}/plan.csv",
    log:
        "{study}/logs/plan.log",
    wildcard_constraints:
        study=ANY_STUDY,
    localrule: True
    run:
        write_plan(study_of(wildcards).plan, output.plan, log[0])


# The one batch rule of every study (workflow/profiles/slurm sets its resources).
rule simulate_batch:
    input:
        plan="{study}/plan.csv",
        templates=TEMPLATES,
    output:
        states="{study}/batches/{batch}/states.csv",
    log:
        "{study}/logs/simulate_batch/{batch}.log",
    wildcard_constraints:
        study=ANY_STUDY,
    message:
        "LIGGGHTS batch {wildcards.batch} (progress in {log})"
    run:
        simulate_batch_job(
            input.plan,
            wildcards.batch,
            input.templates,
            output.states,
            log[0],
            binary=study_of(wildcards).binary,
        )
