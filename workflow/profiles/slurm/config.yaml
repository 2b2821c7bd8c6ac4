# The SLURM profile: `snakemake --workflow-profile workflow/profiles/slurm` (the executor plugin,
# snakemake-executor-plugin-slurm, is pinned in environment.lock). Every rule declares its
# threads and resources (mem_mb, runtime: RESOURCES in workflow/rules/common.smk), which the
# plugin turns into sbatch's --cpus-per-task, --mem and --time. workflow/scripts/slurm-local runs
# it on a one-node cluster of this machine. On your cluster, set the partition here and the
# account with `--default-resources slurm_account=...` (or `--slurm-no-account`).
executor: slurm
jobs: 100
latency-wait: 60
printshellcmds: true
show-failed-logs: true
default-resources:
  slurm_partition: cpu
