# The cohesion study (docs/cohesion.md), config/cohesion.yaml: LIGGGHTS' four cohesion models through the scenes
# cohesion_wall and cohesion_pair (mastercurve.models.cohesion_scenes), LIGGGHTS against its replica (bit for bit,
# the liquid left on each body too) and the DP5 reference; the sticking speed against the cohesion energy density
# and e, its convergence with dt, and the cohesive master curve.
COHESION_CONFIG = "config/cohesion.yaml"


rule cohesion:
    input:
        "results/cohesion.csv",
        "results/cohesion_impacts.csv",
        "results/cohesion_sticking.csv",
        "results/cohesion_convergence.csv",
        "results/cohesion_master.csv",
        "results/cohesion_impacts.png",
        "results/cohesion_master.png",
        "results/cohesion_convergence.png",


rule cohesion_cases:
    output:
        cases="results/cohesion.csv",
    log:
        "results/logs/cohesion.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/cohesion.py"


rule cohesion_impacts:
    input:
        config=COHESION_CONFIG,
    output:
        table="results/cohesion_impacts.csv",
    log:
        "results/logs/cohesion_impacts.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/cohesion_study.py"


rule cohesion_sticking:
    input:
        config=COHESION_CONFIG,
    output:
        table="results/cohesion_sticking.csv",
        exponents="results/cohesion_sticking_exponents.csv",
    log:
        "results/logs/cohesion_sticking.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/cohesion_study.py"


rule cohesion_convergence:
    input:
        config=COHESION_CONFIG,
    output:
        table="results/cohesion_convergence.csv",
        orders="results/cohesion_orders.csv",
    log:
        "results/logs/cohesion_convergence.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/cohesion_study.py"


rule cohesion_master:
    input:
        config=COHESION_CONFIG,
    output:
        table="results/cohesion_master.csv",
        collapse="results/cohesion_collapse.csv",
    log:
        "results/logs/cohesion_master.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/cohesion_study.py"


rule cohesion_figures:
    input:
        impacts="results/cohesion_impacts.csv",
        master="results/cohesion_master.csv",
        collapse="results/cohesion_collapse.csv",
        convergence="results/cohesion_convergence.csv",
        orders="results/cohesion_orders.csv",
    output:
        impacts="results/cohesion_impacts.png",
        master="results/cohesion_master.png",
        convergence="results/cohesion_convergence.png",
    log:
        "results/logs/cohesion_figures.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/cohesion_study.py"
