# Example cluster profile: `pip install snakemake-executor-plugin-slurm`, then
#   snakemake --workflow-profile workflow/profiles/slurm
# Adjust the partition and account to your cluster.
executor: slurm
jobs: 100
latency-wait: 60
printshellcmds: true
show-failed-logs: true
default-resources:
  slurm_partition: cpu
  slurm_account: null
  runtime: 60 # minutes
  mem_mb: 4000
  cpus_per_task: 1
set-resources:
  ingest:
    mem_mb: 8000
    cpus_per_task: 4
set-threads:
  ingest: 4
  synthesize: 4
