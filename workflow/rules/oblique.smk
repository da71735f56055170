# Chung & Ooi's (2011) impact-level tests 1-8 on LIGGGHTS: snakemake --cores 2 oblique
# The cases are rows of the registry's scenes oblique_wall and oblique_spheres (mastercurve.models.oblique) with
# model hertz and tangential history.  config/chung_ooi_2011.yaml is the study in results/oblique/
# (common.smk): its plan and its batches come from the rules plan and simulate_batch, as the
# master curve's do.  docs/oblique.md.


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


rule oblique_replica:
    input:
        plan=OBLIQUE.path("plan.csv"),
    output:
        replica=OBLIQUE.path("replica.csv"),
    log:
        "results/logs/oblique_replica.log",
    conda:
        "../envs/mastercurve.yaml"
    script:
        "../../scripts/impact_replica.py"


rule oblique_table:
    input:
        plan=OBLIQUE.path("plan.csv"),
        states=lambda wildcards: OBLIQUE.states(),
        replica=OBLIQUE.path("replica.csv"),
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
