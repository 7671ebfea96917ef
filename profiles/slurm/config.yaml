# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm):
#   snakemake --profile profiles/slurm robustness_all
# On a cluster with accounting, drop slurm-no-account and set your account:
#   --default-resources slurm_account=<account>   (and slurm_partition=<partition>)
# On a single node without accounting (tests/test_slurm.py) the two settings below are needed.
executor: slurm
jobs: 50
latency-wait: 30
slurm-status-command: squeue
slurm-no-account: true
slurm-init-seconds-before-status-checks: 1
default-resources:
  runtime: 60
  mem_mb: 1000
  cpus_per_task: 1
