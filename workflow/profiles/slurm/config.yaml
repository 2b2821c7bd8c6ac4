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
# No groups, and no `group-components`: the workflow batches its small jobs itself
# (autoencoders.runs_per_job runs, figures.per_job figures a job, run in one process by
# `aepromp each`). The plugin runs a group job's jobs one after the other, each through its own
# srun and Snakemake (snakemake-executor-plugin-slurm issue #469), while asking for the CPUs of
# the group's widest layer; on the one-node cluster of workflow/scripts/slurm-local the groups of
# the figures, the joint space and the references made the run slower, not faster (README,
# "Running on a cluster"). The data stages are one job per action, so that the actions spread.
# The embedded data's generator, the gathers of the result tables, the claims check and the
# figures are `localrule`s: they run beside this Snakemake on the submitting host.
