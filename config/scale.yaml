# Release-scale rehearsal of the data stages: a synthetic set the size of the real NTU RGB-D 120
# release for the five actions (about 4,700 files; the release has about 114,000 for all 120).
# Our synthetic performer is recorded in one setup, so the release's count comes from more
# performers: 160 x 3 cameras x 2 replications x 5 actions x 0.98 kept = 4,704 files, with the
# faults of the default set. Measure with (README, "Release scale"):
#   snakemake --cores 2 --configfile=config/scale.yaml results/data/split.parquet
synthetic:
  seed: 2020
  n_performers: 160
  n_replications: 2
  cameras: [1, 2, 3]
  keep_fraction: 0.98
  fault_rate: 0.03

