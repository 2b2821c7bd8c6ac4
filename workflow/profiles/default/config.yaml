# Used automatically by `snakemake` run from the repository root (workflow profile).
printshellcmds: true
show-failed-logs: true
