# Snakemake profile for a Slurm cluster (snakemake-executor-plugin-slurm, the `slurm` extra:
# `pip install --constraint requirements.lock -e '.[slurm]'`), with your account and
# partition below. Use:  snakemake --profile profiles/slurm --configfile <config>
# `make check-slurm` runs the test config through profiles/slurm-local on a one-node cluster.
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
    runtime: 240       # a thesis-profile fit of one model (see docs/chapter4.md)
    mem_mb: 8000
    cpus_per_task: 2
  fit_negotiation:
    runtime: 720
    mem_mb: 16000
    cpus_per_task: 2
