# The laws with a Pi group of their own against the master curve (docs/hertz.md): snakemake --cores 2 hertz
# config/hertz.yaml runs as its own pipeline, nested in results/hertz/ (its own results/,
# .snakemake/ and logs, as the regression does), so results/cases.csv is never touched.
HERTZ_CONFIG = "config/hertz.yaml"
HERTZ_DIR = "results/hertz"


rule hertz:
    input:
        "results/hertz.csv",
        "results/hertz.json",
        "results/master_curve_hertz.png",
        "results/hertz_precision.csv",
        "results/hertz_precision.json",


# Why a nested snakemake and not one DAG: common.smk plans the one `config` at parse time, and the
# batch wildcards come from that plan.  A second config in the same DAG needs a second plan and a
# second set of the core rules under results/hertz/ (a Snakemake `module` of simulate.smk and
# analyse.smk with a `prefix`), which means moving every core rule out of the Snakefile; until then
# the nested run is the same rules on another config, and its figures reach `snakemake --report`
# through the outer rules below (plot_collapse).
rule hertz_pipeline:
    input:
        config=HERTZ_CONFIG,
        templates=TEMPLATES,
    output:
        cases=f"{HERTZ_DIR}/results/cases.csv",
    log:
        "results/logs/hertz_pipeline.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    # a nested run on all the cores Snakemake gives it (a claim above --cores is scaled down;
    # workflow.cores would fail where no --cores is set, as with the Slurm executor)
    threads: 1024
    params:
        snakefile=workflow.main_snakefile,
        # results/hertz: the nested run's directory, above its results/cases.csv
        directory=lambda wildcards, output: os.path.dirname(
            os.path.dirname(output.cases)
        ),
        targets=["results/cases.csv"],
        what="Hertz pipeline",
    script:
        "../../scripts/nested_pipeline.py"


# the laws with a Pi group of their own (mastercurve.studies.collapse): per-case table and collapse constants
rule collapse_table:
    input:
        cases=f"{HERTZ_DIR}/results/cases.csv",
    output:
        table="results/hertz.csv",
        summary="results/hertz.json",
    log:
        "results/logs/collapse_table.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/collapse_table.py"


rule plot_collapse:
    input:
        table="results/hertz.csv",
        summary="results/hertz.json",
        cases=f"{HERTZ_DIR}/results/cases.csv",
    output:
        report(
            "results/master_curve_hertz.png",
            caption="../report/master_curve_hertz.rst",
            category="Master curve",
        ),
    log:
        "results/logs/plot_collapse.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/plot_collapse.py"


# LIGGGHTS' scheme per contact law, on each law's representative cases (mastercurve.studies.precision)
rule law_precision:
    output:
        records="results/hertz_precision.csv",
        summary="results/hertz_precision.json",
    log:
        "results/logs/law_precision.log",
    conda:
        "../envs/mastercurve.yaml"
    resources:
        runtime=30,
        mem_mb=2000,
    script:
        "../../scripts/law_precision.py"
