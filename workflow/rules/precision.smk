# Speed against error: snakemake --cores 2 precision


rule precision:
    input:
        "results/precision.csv",
        "results/precision.json",
        "results/work_precision.png",


rule precision_study:
    input:
        grid=os.path.join(workflow.basedir, "config/paper.yaml"),
    output:
        records="results/precision.csv",
        summary="results/precision.json",
    log:
        "results/logs/precision_study.log",
    conda:
        "../envs/mastercurve.yaml"
    resources:
        runtime=30,
        mem_mb=4000,
    params:
        repeats=3,
    script:
        "../../scripts/precision.py"


rule plot_work_precision:
    input:
        "results/precision.csv",
    output:
        report(
            "results/work_precision.png",
            caption="../report/work_precision.rst",
            category="Speed and accuracy",
        ),
    log:
        "results/logs/plot_work_precision.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/plot_work_precision.py"


# What error in e do 10 %, 20 % and 40 % of the Rayleigh time give (docs/accuracy.md, the Rayleigh study)
rule rayleigh:
    output:
        records="results/rayleigh.csv",
        summary="results/rayleigh.json",
    log:
        "results/logs/rayleigh.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/rayleigh.py"
