# Used automatically by `snakemake` run from the repository root: Snakemake looks for the
# workflow profile `profiles/default` beside the Snakefile (in workflow/profiles/ until issue
# 31 it was never found, and none of these settings applied).
printshellcmds: true
show-failed-logs: true
# Greedy job selection: on a few cores the ILP scheduler's solver runs after every finished
# job and buys nothing (config/test.yaml: 257 s -> 240 s wall, equal tables).
scheduler: greedy
# After a crash (README, "If a run was interrupted"), the next run redoes the jobs that were
# cut off instead of stopping at their incomplete outputs.
rerun-incomplete: true
# The timing jobs hold every core of a local run (the number is capped at --cores): a job on
# another core slowed the timed calls unequally and moved a timing verdict (README,
# "Claims"). The timed calls themselves use one torch thread (`--threads 1`).
set-threads:
  time_prediction: 1024
  time_generation: 1024
