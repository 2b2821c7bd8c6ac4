# Tiny configuration for CI: a small synthetic data set, the same stages.
data:
  source: synthetic
  ntu_dir: null
  missing_list: null
  exclusions: config/exclusions.tsv
  actions: [A001, A007, A023, A032, A038]

synthetic:
  seed: 7
  n_performers: 12 # test performers 3, 6-12: four per half of the generation reference
  n_replications: 1
  cameras: [1, 2]
  keep_fraction: 1.0
  fault_rate: 0.05

filter:
  min_frames: 30
  max_untracked_fraction: 0.2
  min_body_frames: 15
  max_flatness: 2.0
  min_body_motion: 0.01
  fps: 30

align_trim:
  seq_len: 50
  speed_threshold: 0.1
  smooth_frames: 7
  fps: 30

split:
  train_performers: [1, 2, 4, 5]
  validation_performers: [5]
  n_promp_demos: 3
  seed: 7

baselines:
  models: [lstm, lstm_ae_linear]
  lstm3lr: {hidden: 8, layers: 3}
  gru: {hidden: 8, layers: 1}
  lstm3lr_action: {hidden: 8, layers: 3} # generation only, not in the thesis (config.yaml)
  max_epochs: 3
  patience: 2

prediction:
  n_samples: 3
  sweep:
    seed: 0
    basis: [gaussian, vonmises] # both, as config/paper.yaml (the default: Gaussian only)
    n_basis: [5, 25]
    width: [1.0e-3, 5.0e-2]
  timing:
    seed: 0
    warmup: 2
    repeats: 5
    reference_repeats: 0 # movement_primitives' conditioning: 15 of CI's seconds (tests/test_reference.py)
  pictures:
    seed: 0
    observed: 0.08
    sample_seed: 0
    kl_factors: [0, 1.0e-3]
    repeats: 2

generation:
  n_samples: 8
  seeds: [0, 1]
  nearest_k: 1 # every set needs nearest_k + 2 motions per action; a half has 3 at least
  classifier: {hidden: 32, layers: 2, features: 30, max_epochs: 10, patience: 3,
               label_smoothing: 0.1, dropout: 0.2, velocity_scale: 30, lr: 0.003,
               batch_size: 8, seed: 0}
  timing: {seed: 0, warmup: 2, repeats: 5}

figures:
  dpi: 60
  poses_per_strip: 5

threads:
  synthesize: 2
  ingest: 2

autoencoders:
  epochs: 2
  lr: 0.003
  threads: 1
  # runs per job: a run of this config takes a fraction of a second, so 20 runs (the default
  # config: 10 of its longer runs) keep a job's Python and torch start-up small beside its work
  runs_per_job: 20
  grid_seed: 0
  models: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
  seeds: [0, 1]
  future: # one seed: the CI budget (the default config: every seed of the main models)
    models: [nlpca, graph, graph_fk, lstm_vae_action, linear_adv]
    seeds: [0]
  adversarial: {epochs: 1, batch_size: 8, hidden: 8}
  main: {latent: 4, hidden: 8, batch_size: 10, seq_len: 50, kl_factor: 1.0e-6, init_state: random}
  latent_hidden:
    models: [linear, lstm]
    latent: [2, 4]
    hidden: [8]
  batch_seq:
    models: [rnn, linear]
    batch_size: [10]
    seq_len: [20, 50]
  kl:
    models: [lstm_vae, lstm_vae_linear]
    kl_factor: [0, 1.0e-3]
  latent2d:
    models: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
    n_trajectories: 3
  init_state:
    models: [rnn, lstm]
