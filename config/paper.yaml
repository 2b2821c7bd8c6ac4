# Thesis-scale reproduction (hours on a 2-core machine; meant for a cluster profile).
# Same data stages as config/config.yaml; the autoencoder grid of thesis section 4.3.
# Every key is documented in workflow/schemas/config.schema.yaml.
data:
  source: synthetic # synthetic | ntu (set ntu_dir to the directory of .skeleton files)
  ntu_dir: null
  missing_list: null # ntu: the release's samples_with_missing_skeletons.txt
  exclusions: config/exclusions.tsv
  actions: [A001, A007, A023, A032, A038]

synthetic:
  seed: 2020
  n_performers: 40
  n_replications: 2
  cameras: [1, 2, 3]
  keep_fraction: 0.85 # of the 40 x 3 x 2 x 5 = 1200 recordings, about 1000 files
  fault_rate: 0.03

filter:
  min_frames: 30
  max_untracked_fraction: 0.2
  min_body_frames: 15
  max_flatness: 2.0
  min_body_motion: 0.01
  fps: 30

align_trim:
  seq_len: 50 # thesis section 4.2
  speed_threshold: 0.1 # m/s, mean joint speed that marks the end of the idle lead-in
  smooth_frames: 7
  fps: 30

split:
  # NTU RGB-D cross-subject training performers (Shahroudy et al. 2016)
  train_performers: [1, 2, 4, 5, 8, 9, 13, 14, 15, 16, 17, 18, 19, 25, 27, 28, 31, 34, 35, 38]
  validation_performers: [34, 35, 38] # the baselines' early stopping (config.yaml)
  n_promp_demos: 25 # per action (thesis 3, 4.4.1); one view each of distinct recordings (ours)
  seed: 2020

baselines:
  # the published sizes: LSTM-3LR 3 x 1000 (Fragkiadaki et al. 2015), GRU 1 x 1024 (Martinez
  # et al. 2017); the rest as config.yaml
  lstm3lr: {hidden: 1000, layers: 3}
  gru: {hidden: 1024, layers: 1}
  # not in the thesis (config.yaml): LSTM-3LR's published size with the action's one-hot input
  lstm3lr_action: {hidden: 1000, layers: 3}

figures:
  dpi: 150
  poses_per_strip: 8

threads:
  synthesize: 2
  ingest: 2

autoencoders:
  epochs: 100
  lr: 0.001
  threads: 1
  grid_seed: 0
  models: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
  seeds: [0, 1, 2, 3, 4]
  future: # the thesis' future work (chapters 5, 6), as in the default config
    models: [nlpca, graph, graph_fk, lstm_vae_action, linear_adv]
  adversarial: {epochs: 10, batch_size: 16, lr: 1.0e-4, weight: 1.0e-3, hidden: 64,
                velocity_scale: 30, n_basis: 7, width: 0.05}
  main: {latent: 16, hidden: 60, batch_size: 10, seq_len: 50, kl_factor: 1.0e-6, init_state: random}
  latent_hidden: # figure 4.2: latent 2..20, hidden 30..90
    models: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
    latent: [2, 4, 6, 8, 10, 12, 14, 16, 18, 20]
    hidden: [30, 40, 50, 60, 70, 80, 90]
  batch_seq: # figure 4.3: batch 5..60, sequence length 10..50
    models: [rnn, lstm, linear]
    batch_size: [5, 10, 20, 30, 40, 50, 60]
    seq_len: [10, 20, 30, 40, 50]
  kl: # figures 4.4 and 4.5: 0 and 1e-7 .. 1
    models: [lstm_vae, lstm_vae_linear]
    kl_factor: [0, 1.0e-7, 1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 1.0e-1, 1]
  latent2d:
    models: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
    n_trajectories: 30
  init_state:
    models: [rnn, lstm, lstm_vae]

prediction:
  sweep: # figure 4.7 with both basis functions of thesis section 2 (the default: Gaussian only)
    basis: [gaussian, vonmises]
