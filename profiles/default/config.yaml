# Default workflow profile: Snakemake reads it for every run of this Snakefile
# (it looks for profiles/default beside the Snakefile). After a killed run,
# outputs of jobs that were running are flagged incomplete; re-run them instead
# of stopping (every output is written atomically, so none is ever half written).
# The Slurm profile is workflow/profiles/slurm (README, "On a cluster").
rerun-incomplete: true
# Jobs with a `run:` block (every job of the pipeline: the plan, the LIGGGHTS batches, the
# references, the tail) run inside this Snakemake process instead of a new one each.
force-use-threads: true
