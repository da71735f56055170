# CI regression of the master-curve coefficients (docs/regression.md).
#   snakemake --cores 2 regression          re-run config/regression.yaml, refit, compare with the golden
#   snakemake --cores 2 regression_update   the same run, then rewrite the golden (shows old and new)
# The regression config runs as its own pipeline, nested in results/regression/ (its own
# results/, .snakemake/ and logs), so the default run's results/cases.csv is never touched.
# Nested, not one DAG: the plan (and the batch wildcards) of the one `config` is made at parse time
# (common.smk), so a second config needs its own snakemake (see hertz.smk); here `--forceall` also
# re-runs every job of the regression, which a rule of this DAG could not ask for its inputs.
# Paths are relative to the working directory (the repository root), as results/ is.
# LIGGGHTS: the config's `liggghts` key, or $MASTERCURVE_LIGGGHTS (wins).
from mastercurve.io.runner import liggghts_version
from mastercurve.studies.regression import SOURCE_PATTERNS, read_yaml, sources_digest

REGRESSION_CONFIG = "config/regression.yaml"
REGRESSION_GOLDEN = "tests/golden/coefficients.json"
REGRESSION_DIR = "results/regression"


rule regression_pipeline:
    input:
        config=REGRESSION_CONFIG,
    output:
        cases=f"{REGRESSION_DIR}/results/cases.csv",
        fit=f"{REGRESSION_DIR}/results/fit.json",
        liggghts=f"{REGRESSION_DIR}/liggghts.json",
    log:
        "results/logs/regression_pipeline.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    # a nested run on all the cores Snakemake gives it (a claim above --cores is scaled down;
    # workflow.cores would fail where no --cores is set, as with the Slurm executor)
    threads: 1024
    params:
        snakefile=workflow.main_snakefile,
        directory=lambda wildcards, output: os.path.dirname(output.liggghts),
        # the binary the nested run will use, its version, and a digest of every source that
        # can move the coefficients: as params, a change to any of them re-runs the regression
        liggghts=lambda wildcards: liggghts_version(
            read_yaml(REGRESSION_CONFIG).get("liggghts")
        ),
        sources=lambda wildcards: sources_digest(workflow.basedir, SOURCE_PATTERNS),
    script:
        "../../scripts/regression_pipeline.py"


rule regression:
    input:
        cases=f"{REGRESSION_DIR}/results/cases.csv",
        fit=f"{REGRESSION_DIR}/results/fit.json",
        liggghts=f"{REGRESSION_DIR}/liggghts.json",
        config=REGRESSION_CONFIG,
        golden=REGRESSION_GOLDEN,
    log:
        "results/logs/regression.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    params:
        mode="compare",
        report=f"{REGRESSION_DIR}/comparison.txt",
    script:
        "../../scripts/regression.py"


rule regression_update:
    input:
        cases=f"{REGRESSION_DIR}/results/cases.csv",
        fit=f"{REGRESSION_DIR}/results/fit.json",
        liggghts=f"{REGRESSION_DIR}/liggghts.json",
        config=REGRESSION_CONFIG,
    log:
        "results/logs/regression_update.log",
    localrule: True
    conda:
        "../envs/mastercurve.yaml"
    params:
        mode="update",
        golden=REGRESSION_GOLDEN,
        report=f"{REGRESSION_DIR}/comparison.txt",
    script:
        "../../scripts/regression.py"
