# Every figure of the pipeline and of the studies, for the report (make report):
#   snakemake --cores 2 figures && snakemake --report results/report.html figures
# The report holds the report()-marked outputs of the jobs the target needs: the pipeline
# (rule all), the work-precision study and the Hertz study, all in this one DAG (no nested
# run).  The regression study draws no figure.  The oblique study's figures are report()-marked
# too, but its convergence study takes about 5 minutes on 2 cores: they have a report of their
# own, `snakemake --cores 2 oblique && snakemake --report results/oblique_report.html oblique`.


rule figures:
    input:
        rules.all.input,
        rules.precision.input,
        rules.hertz.input,
