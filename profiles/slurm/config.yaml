# Snakemake profile for a Slurm cluster (snakemake-executor-plugin-slurm, the `slurm` extra:
# `pip install --constraint requirements.lock -e '.[slurm]'`), with your account and
# partition below. Use:  snakemake --profile profiles/slurm --configfile <config>
# `make check-slurm` runs the test config through profiles/slurm-local on a one-node cluster.
executor: slurm
jobs: 20
cores: 4            # a group job's width: at most four of its jobs at a time
latency-wait: 60
# The rules' groups (inputs, hrc_inputs, exhibits; see the Snakefile), each one
# Slurm job: the synthetic cohorts with the motion logs' validation and fitting input; the
# HRC logs' validation and measures (under input.hrc: closed_loop they wait for the
# sessions); every exhibit with the ledger, the report and the manifest. Not ~100 jobs of
# a few seconds each.
group-components:
  inputs: 100
  hrc_inputs: 100
  exhibits: 1000
default-resources:
  slurm_account: "<account>"
  slurm_partition: "<partition>"
  runtime: 5           # minutes; a group job asks for its jobs' runtimes in series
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
  recover:
    runtime: 240
  ann_search:
    runtime: 120
  fit_ann:
    runtime: 120
  calibrate_pace:
    runtime: 60
  closed_loop_sessions:
    runtime: 60
