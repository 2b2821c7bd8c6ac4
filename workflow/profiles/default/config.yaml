# Used automatically by `snakemake` run from the repository root (workflow profile).
printshellcmds: true
show-failed-logs: true
# Greedy job selection: on a few cores the ILP scheduler's solver runs after every finished
# job and buys nothing (config/test.yaml: 257 s -> 240 s wall, equal tables).
scheduler: greedy
