# Snakemake profile for a Slurm cluster (snakemake-executor-plugin-slurm); not tested here,
# where there is no cluster. Use:  snakemake --profile profiles/slurm --configfile <config>
# after `pip install snakemake-executor-plugin-slurm`, with your account below.
executor: slurm
jobs: 20
latency-wait: 60
default-resources:
  slurm_account: "<account>"
  slurm_partition: "<partition>"
  runtime: 30          # minutes
  mem_mb: 4000
set-resources:
  fit_policy:
    runtime: 240       # a thesis-profile fit of one model (see README, Chapter 4)
    mem_mb: 8000
    cpus_per_task: 2
  fit_negotiation:
    runtime: 720
    mem_mb: 16000
    cpus_per_task: 2
