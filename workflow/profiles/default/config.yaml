# Used automatically by `snakemake` run from the repository root (workflow profile).
printshellcmds: true
show-failed-logs: true
# Greedy job selection: on a few cores the ILP scheduler's solver runs after every finished
# job and buys nothing (config/test.yaml: 257 s -> 240 s wall, equal tables).
scheduler: greedy
# After a crash (README, "If a run was interrupted"), the next run redoes the jobs that were
# cut off instead of stopping at their incomplete outputs.
rerun-incomplete: true
