# The laws with a Pi group of their own against the master curve (docs/hertz.md): snakemake --cores 2 hertz
# config/hertz.yaml is the study in results/hertz/ (common.smk): its plan, batches, references
# and cases come from the same rules as the run's own, so results/cases.csv is never touched.


rule hertz:
    input:
        "results/hertz.csv",
        "results/hertz.json",
        "results/master_curve_hertz.png",
        "results/hertz_precision.csv",
        "results/hertz_precision.json",


# the laws with a Pi group of their own (mastercurve.studies.collapse): per-case table and collapse constants
rule collapse_table:
    input:
        cases=HERTZ.path("cases.csv"),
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
        cases=HERTZ.path("cases.csv"),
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
