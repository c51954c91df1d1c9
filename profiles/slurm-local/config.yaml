# The one-node Slurm cluster of scripts/slurm-single-node (`make check-slurm`): the same
# resources and groups as profiles/slurm, with that cluster's account and partition filled in.
executor: slurm
jobs: 8             # the cluster runs as many as its 2 CPUs allow; the rest wait in its queue
cores: 2            # the node's CPUs: a group job runs at most two of its jobs at a time
latency-wait: 10
# one node on this machine: the first status check after 2 s, not the default 40 s (the
# plugin still waits 40 s after each round in which a job finished, which the groups below
# make rare)
slurm-init-seconds-before-status-checks: 2
seconds-between-status-checks: 2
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
  slurm_account: "hrc"
  slurm_partition: "main"
  runtime: 5           # minutes; a group job asks for its jobs' runtimes in series
  mem_mb: 2000
set-resources:
  fit_policy:
    cpus_per_task: 2
    runtime: 30
  fit_negotiation:
    cpus_per_task: 2
    runtime: 30
  recover:
    runtime: 30
  ann_search:
    runtime: 30
  fit_ann:
    runtime: 30
  calibrate_pace:
    runtime: 30
  closed_loop_sessions:
    runtime: 30
