# References, the case table, the fit and the figures.


rule references:
    input:
        plan="results/plan.csv",
    output:
        "results/references.csv",
    log:
        "results/logs/references.log",
    # start it first, beside the first LIGGGHTS batch: it is the longest single job
    priority: 10
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/references.py"


rule cases:
    input:
        plan="results/plan.csv",
        states=batch_states,
        references="results/references.csv",
    output:
        "results/cases.csv",
    log:
        "results/logs/cases.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/cases.py"


rule fit:
    input:
        cases="results/cases.csv",
    output:
        "results/fit.json",
    log:
        "results/logs/fit.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/fit.py"


rule plot_master_curve:
    input:
        cases="results/cases.csv",
        fit="results/fit.json",
    output:
        report(
            "results/master_curve.png",
            caption="../report/master_curve.rst",
            category="Master curve",
        ),
    log:
        "results/logs/plot_master_curve.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/plot_master_curve.py"


rule plot_sweeps:
    input:
        cases="results/cases.csv",
    output:
        report(
            "results/sweeps.png",
            caption="../report/sweeps.rst",
            category="Master curve",
        ),
    log:
        "results/logs/plot_sweeps.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    params:
        groups=config.get("sweep_groups", []),
    script:
        "../../scripts/plot_sweeps.py"


rule plot_parity:
    input:
        cases="results/cases.csv",
        fit="results/fit.json",
    output:
        figure=report(
            "results/parity.png",
            caption="../report/parity.rst",
            category="Master curve",
        ),
        summary="results/parity.json",
    log:
        "results/logs/plot_parity.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/plot_parity.py"
