# CI regression of the master-curve coefficients (docs/regression.md).
#   snakemake --cores 2 regression          run config/regression.yaml, refit, compare with the golden
#   snakemake --cores 2 regression_update   the same run, then rewrite the golden (shows old and new)
# config/regression.yaml is the study in results/regression/ (common.smk): its plan, batches,
# references, cases and fit come from the same rules as the run's own, so the default run's
# results/cases.csv is never touched.  Its plan depends on results/regression/liggghts.json:
# a new LIGGGHTS binary or version, or an edit to any source that can move the coefficients,
# writes that file again, and so re-plans and re-runs every job of the regression.
# LIGGGHTS: the config's `liggghts` key, or $MASTERCURVE_LIGGGHTS (wins).
from mastercurve.io.runner import liggghts_version
from mastercurve.studies.regression import SOURCE_PATTERNS, sources_digest

REGRESSION_GOLDEN = "tests/golden/coefficients.json"


# the binary the regression uses, its version, and a digest of every source that can move the
# coefficients: as params, a change to any of them re-runs this job, and after it the regression
rule regression_provenance:
    output:
        liggghts=REGRESSION.path("liggghts.json"),
    log:
        "results/logs/regression_provenance.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    params:
        liggghts=lambda wildcards: liggghts_version(REGRESSION.binary),
        sources=lambda wildcards: sources_digest(workflow.basedir, SOURCE_PATTERNS),
    script:
        "../../scripts/regression_provenance.py"


rule regression:
    input:
        cases=REGRESSION.path("cases.csv"),
        fit=REGRESSION.path("fit.json"),
        liggghts=REGRESSION.path("liggghts.json"),
        config=REGRESSION.config_file,
        golden=REGRESSION_GOLDEN,
    log:
        "results/logs/regression.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    params:
        mode="compare",
        report=REGRESSION.path("comparison.txt"),
    script:
        "../../scripts/regression.py"


rule regression_update:
    input:
        cases=REGRESSION.path("cases.csv"),
        fit=REGRESSION.path("fit.json"),
        liggghts=REGRESSION.path("liggghts.json"),
        config=REGRESSION.config_file,
    log:
        "results/logs/regression_update.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    params:
        mode="update",
        golden=REGRESSION_GOLDEN,
        report=REGRESSION.path("comparison.txt"),
    script:
        "../../scripts/regression.py"
