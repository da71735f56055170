# Plan, then one LIGGGHTS process per batch.


rule plan:
    output:
        "results/plan.csv",
    log:
        "results/logs/plan.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    params:
        config=config,
    script:
        "../../scripts/plan.py"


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
