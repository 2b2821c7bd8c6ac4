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
rerun-incomplete: true # as in the default profile: a crashed run's cut-off jobs are redone
default-resources:
  slurm_partition: cpu
# Small jobs go to the cluster together: the rules of a `group:` (the figures with the GIFs and
# the claims, "report"; the joint space's prediction, "joint"; the classifier with the
# generation references, "references") run as one cluster job per group, up to this many
# unconnected jobs of a group in one (each cluster job starts its own Snakemake). The per-run
# steps are batched in the workflow itself (autoencoders.runs_per_job); the data stages stay one
# job per action, so that the actions spread over the cluster.
# The CPUs of one cluster node: a group job's jobs run at most this many side by side (layers
# of parallel jobs beyond it are stacked in series, so that the group job fits on a node); with
# an executor, Snakemake does not limit the cluster's jobs by it. Set it to your nodes' CPUs.
cores: 2
group-components:
  - report=1000
  - joint=10
  - references=10
