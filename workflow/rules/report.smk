# Every figure of the pipeline and of the studies, for the report (make report):
#   snakemake --cores 2 figures && snakemake --report results/report.html figures
# The report holds the report()-marked outputs of the jobs the target needs: the pipeline
# (rule all), the work-precision study and the Hertz study.  The regression study draws no figure.


rule figures:
    input:
        rules.all.input,
        rules.precision.input,
        rules.hertz.input,
