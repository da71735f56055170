# The Hertzian master curve (docs/hertz.md): snakemake --cores 2 hertz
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


rule hertz_pipeline:
    input:
        config=HERTZ_CONFIG,
        templates=[
            os.path.join(workflow.basedir, "liggghts_templates", name)
            for name in ("drop_hertz.in", "drop_hertz_stiffness.in", "drop_linear.in")
        ],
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
    script:
        "../../scripts/hertz_pipeline.py"


rule hertz_table:
    input:
        cases=f"{HERTZ_DIR}/results/cases.csv",
    output:
        table="results/hertz.csv",
        summary="results/hertz.json",
    log:
        "results/logs/hertz_table.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/hertz_table.py"


rule plot_master_curve_hertz:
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
        "results/logs/plot_master_curve_hertz.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/plot_master_curve_hertz.py"


rule hertz_precision:
    output:
        records="results/hertz_precision.csv",
        summary="results/hertz_precision.json",
    log:
        "results/logs/hertz_precision.log",
    conda:
        "../envs/mastercurve.yaml"
    resources:
        runtime=30,
        mem_mb=2000,
    script:
        "../../scripts/hertz_precision.py"
