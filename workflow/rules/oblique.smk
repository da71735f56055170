# Chung & Ooi's (2011) impact-level tests 1-8 on LIGGGHTS: snakemake --cores 2 oblique
# The cases are rows of the registry's scenes oblique_wall and oblique_spheres (mastercurve.models.oblique) with
# model hertz and tangential history; the batches run through the same LIGGGHTS entry point as
# the master curve's (mastercurve.pipeline.steps.simulate_batch_job).  docs/oblique.md.
from mastercurve.studies.chung_ooi import (
    load_config as _load_impact_config,
    plan_impacts as _plan_impacts,
)

IMPACT_CONFIG = os.path.join(workflow.basedir, "config/chung_ooi_2011.yaml")
IMPACT_BATCHES = batch_names(_plan_impacts(_load_impact_config(IMPACT_CONFIG)))


rule oblique:
    input:
        "results/oblique.csv",
        "results/oblique_test4.png",
        "results/oblique_tests56.png",
        "results/oblique_tests123.png",
        "results/oblique_tests78.png",
        "results/oblique_convergence.csv",
        "results/oblique_convergence.json",
        "results/oblique_convergence.png",


rule oblique_plan:
    input:
        config=IMPACT_CONFIG,
    output:
        plan="results/oblique/plan.csv",
    log:
        "results/logs/oblique_plan.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/impact_plan.py"


rule oblique_batch:
    input:
        plan="results/oblique/plan.csv",
        templates=TEMPLATES,
    output:
        states="results/oblique/batches/{batch}/states.csv",
    log:
        "results/logs/oblique_batch/{batch}.log",
    message:
        "LIGGGHTS oblique batch {wildcards.batch} (progress in {log})"
    run:
        simulate_batch_job(
            input.plan,
            wildcards.batch,
            input.templates,
            output.states,
            log[0],
            binary=config.get("liggghts"),
        )


rule oblique_replica:
    input:
        plan="results/oblique/plan.csv",
    output:
        replica="results/oblique/replica.csv",
    log:
        "results/logs/oblique_replica.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/impact_replica.py"


rule oblique_table:
    input:
        plan="results/oblique/plan.csv",
        states=expand(
            "results/oblique/batches/{batch}/states.csv", batch=IMPACT_BATCHES
        ),
        replica="results/oblique/replica.csv",
    output:
        table="results/oblique.csv",
    log:
        "results/logs/oblique_table.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/impact_table.py"


rule oblique_figures:
    input:
        table="results/oblique.csv",
    output:
        test4=report(
            "results/oblique_test4.png",
            caption="../report/oblique_test4.rst",
            category="Oblique impacts",
        ),
        tests56=report(
            "results/oblique_tests56.png",
            caption="../report/oblique_tests56.rst",
            category="Oblique impacts",
        ),
        tests123=report(
            "results/oblique_tests123.png",
            caption="../report/oblique_tests123.rst",
            category="Oblique impacts",
        ),
        tests78=report(
            "results/oblique_tests78.png",
            caption="../report/oblique_tests78.rst",
            category="Oblique impacts",
        ),
    log:
        "results/logs/oblique_figures.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/impact_figures.py"


rule oblique_convergence:
    output:
        records="results/oblique_convergence.csv",
        summary="results/oblique_convergence.json",
        figure=report(
            "results/oblique_convergence.png",
            caption="../report/oblique_convergence.rst",
            category="Oblique impacts",
        ),
    log:
        "results/logs/oblique_convergence.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/impact_convergence.py"
