# Default reproduction: the embedded synthetic NTU-format data set, sized for a 2-core machine.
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
  # Per-action checks of the motion (aepromp.preprocess.ActionRule); other actions: none.
  # The thesis keeps only right-handed overhead throws (section 4.2, by hand; ours by rule).
  action_rules:
    A007: {hand: right, overhead: true}
  fps: 30

align_trim:
  seq_len: 50 # thesis section 4.2
  speed_threshold: 0.1 # m/s, mean joint speed that marks the end of the idle lead-in
  smooth_frames: 7 # positions averaged before the idle-trim speed (Kinect noise)
  fps: 30

split:
  # NTU RGB-D cross-subject training performers (Shahroudy et al. 2016; the thesis states no split)
  train_performers: [1, 2, 4, 5, 8, 9, 13, 14, 15, 16, 17, 18, 19, 25, 27, 28, 31, 34, 35, 38]
  # held out of the learned baselines' training for their early stopping (not in the thesis;
  # they stay training performers: the autoencoders train on them, ProMP demos may be theirs)
  validation_performers: [34, 35, 38]
  n_promp_demos: 25 # per action (thesis 3, 4.4.1); one view each of distinct recordings (ours)
  seed: 2020 # draws the demonstrations: split.parquet's (figure A.1) and each replicate's (AE seed)

baselines:
  # Learned baselines of prediction (thesis section 4.4.4: lstm3lr, gru) and generation (4.5:
  # lstm3lr, lstm3lr_action) in the latent spaces of these main-setting autoencoders, every
  # seed; AE frozen, all actions pooled. They train on the training split
  # without split.validation_performers and stop early on their next-frame MSE (the thesis
  # gives no budget; ours: trained to convergence, the best epoch's weights kept).
  models: [lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
  # Sizes chosen on validation; rerun on a default run's results/ (6 min): python
  # benchmarks/baseline_size.py --sizes 64 128 256 (AE lstm seed 0, these settings). Best
  # validation MSE x 1e-4 (epochs run, training s): LSTM-3LR 64: 2.50 (86, 19), 128: 4.23
  # (33, 19; stopped on a noisy stretch), 256: 3.14 (86, 172); GRU 64: 1.57 (126, 33), 128:
  # 1.53 (75, 31), 256: 1.48 (69, 55). The smallest within the noise (about 5 % between
  # epochs), so the 24 jobs take ~1.3x the old 20-epoch ones (at most 2x, at the cap); the
  # published sizes are config/paper.yaml's.
  lstm3lr: {hidden: 64, layers: 3} # Fragkiadaki et al. 2015: 3 x 1000
  gru: {hidden: 64, layers: 1} # Martinez et al. 2017: 1 x 1024
  # LSTM-3LR with the action's one-hot beside the latent frame at every step: a generation
  # baseline only (not in the thesis, whose LSTM-3LR knows no action, so its motion is
  # recognised at chance by construction; ours, to compare the ProMPs with a learned model
  # that is told the action). LSTM-3LR's size, for a like-for-like comparison.
  lstm3lr_action: {hidden: 64, layers: 3}
  max_epochs: 150 # a cap: the runs stop at 65-126 epochs, 13-33 s of training a job
  patience: 10 # epochs without a lower validation MSE before stopping
  lr: 0.005 # reaches in ~80 epochs the validation MSE that 0.002 reaches in ~140 (size 64)
  batch_size: 16
  threads: 1 # torch threads per training job

realism:
  # Kinect v2 reference ranges for results/tables/data_realism.parquet: the per-sample statistics
  # (defined in aepromp.realism) of five real NTU RGB-D .skeleton files (70-124 frames, the main
  # body) as measured for issue 7; each range spans the five samples.
  reference:
    bone_length_std_mm: [8, 19] # per-bone length std over the sample, mean over the 24 bones
    bone_length_cv: [0.08, 0.15] # the same relative to the bone's mean length
    jitter_mm: [0.5, 4.6] # median distance to the centred 5-frame moving average, all joints
    hand_jitter_mm: [7, 18] # the same, the four hand joints (hands and hand tips)
    acceleration_m_s2: [0.9, 7.5] # median norm of the second difference x fps^2
    height_m: [1.2, 1.4] # head minus mean of the two feet, standing performers

promp:
  # The ProMP of the movement prediction (thesis section 4.4: Gaussian bases, 25 per dimension,
  # width 0.001); aepromp.spaces.PrompSettings, aepromp.promp.ProMP.
  basis: gaussian
  n_basis: 25
  width: 0.001
  # noise, shrinkage, ridge: not in the thesis; small enough not to bias the fit, large enough
  # to keep 25 demonstrations of up to 50 x 75 weights well conditioned (its 4.4.1 instabilities)
  noise: 1.0e-6 # observation noise variance of the conditioning
  shrinkage: 1.0e-3 # of the weight covariance towards a scaled identity
  ridge: 1.0e-6 # of the per-demonstration weight regression

primitives:
  # The movement primitives of the prediction beside the ProMP (ours, not the thesis'; issue 32,
  # aepromp.primitives): each predicts, with both estimates and calibration, in the joint space
  # and in every space of the main setting, and is timed. The KL grid, the future work's
  # spaces, the basis sweep and the pictures keep the ProMP alone (the time budget).
  run: [promp, prodmp, dmp] # the ProMP (its settings: the promp section) first, always
  prodmp:
    # aepromp.primitives.prodmp.ProdmpSettings (Li et al. 2023): mp_pytorch's defaults of the
    # basis and time constants (10 forcing bases of bandwidth factor 3, alpha 25, phase decay
    # 3), basis integrals on 10 substeps per frame; noise, shrinkage and ridge as the ProMP's
    n_basis: 10
    alpha: 25.0
    alpha_phase: 3.0
    bandwidth: 3.0
    substeps: 10
    noise: 1.0e-6
    shrinkage: 1.0e-3
    ridge: 1.0e-6
  dmp:
    # aepromp.primitives.dmp.DmpSettings (Ijspeert et al. 2013), deterministic: it predicts
    # towards the demonstrations' mean goal and has split-conformal bands like the baselines.
    # movement_primitives' defaults (10 forcing bases overlapping at 0.8, alpha 25, phase 0.01
    # at the end); basis integrals on 50 substeps per frame (within 1e-6 of the integration)
    n_basis: 10
    alpha: 25.0
    goal_phase: 0.01
    overlap: 0.8
    substeps: 50
    shrinkage: 1.0e-3
    ridge: 1.0e-6

prediction:
  # Thesis section 4.4; models and seeds are those of the autoencoders' main setting and KL grid.
  observed: [0.08, 0.6] # fractions of align_trim.seq_len observed (4 and 30 of 50 frames)
  n_samples: 10 # posterior samples per test trajectory (estimate "sample"; the count is not in the thesis)
  seed: 0 # of the posterior samples
  divergence_m: 5.0 # a decoded joint farther from the origin (m) makes a prediction "diverged"
  threads: 1 # torch threads per prediction job
  calibration: # the ProMP's noise model (not in the thesis; aepromp.prediction.uncertainty)
    # chosen per space by the negative log-likelihood of the predicted frames of the calibration
    # performers (split.validation_performers), never by the test split; promp_noise.parquet
    shrinkage: [1.0e-3, 1.0e-2, 0.1, 0.5]
    noise_scale: [1, 10, 100, 1000, 1.0e+4, 1.0e+5, 1.0e+6]
  sweep: # figure 4.7: the ProMPs of every main model of this seed, and the joint-space ProMP
    seed: 0
    # posterior samples per test trajectory (estimate "sample", the thesis' prediction; 0: the
    # posterior mean only). Fewer than n_samples: drawing needs the posterior covariance's
    # Cholesky factor per setting (most of the joint-space sweep's time), and a cell already
    # averages over the ~1,800 predictions of its actions and fractions. Not in the thesis.
    n_samples: 1
    # the thesis' figure 4.7 sweeps Gaussian bases (4.4.1; von Mises it rejected by trial and
    # error, 4.5); config/paper.yaml sweeps both (the default run's budget: 136 s of jobs)
    basis: [gaussian]
    n_basis: [3, 5, 7, 10, 15, 25, 35, 50]
    width: [1.0e-4, 3.0e-4, 1.0e-3, 3.0e-3, 1.0e-2, 5.0e-2, 0.1]
  timing: # figure 4.8: medians of single (and batched) predictions, one thread
    seed: 0 # AE seed of the timed models
    warmup: 50
    # medians of 60 calls (100 before the generation evaluation of issue 18 needed the time;
    # the medians of 60 and 100 calls differ by less than the calls' spread)
    repeats: 60
    reference_repeats: 3 # movement_primitives' frame-by-frame conditioning takes seconds
  pictures: # figures 4.14-4.17: one test sample of the action in figures.actions
    seed: 0 # AE seed of the main-setting models shown (the KL models: autoencoders.grid_seed)
    observed: 0.08
    sample_seed: 0
    kl_factors: [0, 1.0e-4, 1] # figures 4.14, 4.15: of autoencoders.kl.kl_factor
    repeats: 20 # timed predictions of each picture

generation:
  # Thesis section 4.5: unconditioned ProMP samples, decoded, for every main-setting AE (each seed)
  # and the joint space; LSTM-3LR (baselines.models) from a random first latent frame, and (ours)
  # the same with the action's one-hot input. Measured as in ACTOR (Petrovich et al. 2021) with
  # the features of an action classifier.
  promp: {basis: gaussian, n_basis: 7, width: 0.05} # latent-space ProMPs (thesis)
  joint_promp: {basis: gaussian, n_basis: 25, width: 0.001} # the joint-space ProMP (thesis)
  # the quality is measured on as many motions per action as the measured half of the test
  # performers has (like-for-like with the real row, aepromp.generation.quality); n_samples:
  # the motions of one batched call of the generation timing (figure 4.18)
  n_samples: 100
  seeds: [0, 1, 2] # generation seeds: the spread of every metric
  n_examples: 1 # motions per action and generator kept for figures 4.19-4.21 and the GIFs
  diversity_pairs: 200 # random pairs of the whole set (ACTOR's S_d)
  # same-action pairs per action (ACTOR's S_l is 20; with 20 the spread of the estimate hid the
  # drop of within-action variety under mode dropping, metric_sensitivity.parquet)
  multimodality_pairs: 200
  nearest_k: 5 # neighbours of precision, recall, density and coverage (Naeem et al. 2020: 5)
  fps: 30 # of the jerk (third difference x fps^3)
  seated_ratio: 0.7 # seated: the pelvis less than this share of a leg length above the lower foot
  threads: 1 # torch threads per job
  classifier: # the evaluation classifier (GRU, Guo et al. 2020; aepromp.classifier_training)
    hidden: 128
    layers: 2
    features: 30
    # not Guo et al.'s training (theirs has no held-out set; trained to 1.000 accuracy the tanh
    # features saturate): stopped early on the cross-entropy of split.validation_performers,
    # label smoothing and dropout between the GRU layers; the test split is never used
    max_epochs: 40 # at 40 the validation loss has flattened (default data: best epoch ~48 of 60, within 1 %)
    patience: 5
    label_smoothing: 0.1
    dropout: 0.2
    # the GRU reads each frame's joint velocities (m/s: frame differences x 30) beside the
    # positions; on positions alone the features did not see joint noise of 8 cm (FID flat,
    # metric_sensitivity.parquet), on velocities they do
    velocity_scale: 30
    lr: 0.001
    batch_size: 16
    seed: 0
  timing: {seed: 0, warmup: 20, repeats: 100} # figure 4.18: AE seed of the timed generators
  examples_seed: 0 # AE seed of the generators shown in figures 4.19-4.21 and the GIFs
  gif_dpi: 60

figures:
  dpi: 150
  poses_per_strip: 8
  # figures per job, of one report section (schema default 10; workflow/rules/figures.smk): every
  # job starts Python and matplotlib (about 2 s); the figures do not depend on it
  per_job: 10
  actions: # the action of each single-action figure (thesis choices)
    fig4_6: A038 # salute
    figA_2: A007 # throw
    figA_3: A023 # hand waving
    fig4_14: A007 # throw: the prediction pictures
    fig4_15: A007
    fig4_16: A007
    fig4_17: A007
    fig4_19: A007 # throw, taking a selfie, salute: the generated motions
    fig4_20: A032
    fig4_21: A038
    fig_future_throw: A007 # throw: the future work's generated motion (the stretched arm, 6.2)

threads:
  synthesize: 2
  ingest: 2

autoencoders:
  # Sized for a 2-core machine (see README); config/paper.yaml has the thesis-scale grid.
  # Adam; epochs and learning rate are not in the thesis (paper.yaml: 100). 24 (30 before issue
  # 18): the grid is 60 % of the run, and the budget had to pay for the generation evaluation
  epochs: 24
  lr: 0.001
  threads: 1 # torch threads per job: `--cores 2` trains two models side by side
  # runs per job of training, prediction and generation (schema default 5; workflow/rules/
  # runs.smk): every job starts Python and torch (about 2-3 s); the results do not depend on it
  runs_per_job: 10
  # the history's test MSE every 5 epochs and at the last (not in the thesis: a learning curve
  # only, nothing is chosen by it; every epoch would cost a quarter of the grid's training time)
  test_every: 5
  grid_seed: 0
  models: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
  # main models, KL grid, future work and init-state comparison: the spread over initialisations
  # (five: the claims' units, aepromp.claims.rule; three before issue 31)
  seeds: [0, 1, 2, 3, 4]
  # main: thesis 4.3.5; init_state random: the recurrent decoders draw a new N(0, I) initial state
  # on every decode (thesis 4.3.2, 4.4.8; N(0, I) is not in the thesis); linear decoders: zeros
  main: {latent: 16, hidden: 60, batch_size: 10, seq_len: 50, kl_factor: 1.0e-6, init_state: random}
  # the thesis' future work (chapters 5, 6; aepromp.models.registry.FUTURE_WORK), not its
  # models: at the main setting, predicted with calibration and generated; the report's
  # "Future work" section (the thesis' figures show its six). Every seed of the main setting
  # (autoencoders.future.seeds may name fewer)
  future:
    models: [nlpca, graph, graph_fk, lstm_vae_action, linear_adv]
  # linear_adv: the linear AE's training, then its decoder fine-tuned against a discriminator
  # of real and generated motion (aepromp.adversarial; thesis 6.1 names the idea only, every
  # value is ours, chosen before any result: a few epochs at a tenth of the AE's learning
  # rate, the generator loss weighted to the order of the reconstruction MSE's gradient)
  adversarial: {epochs: 5, batch_size: 16, lr: 1.0e-4, weight: 1.0e-3, hidden: 32,
                velocity_scale: 30, n_basis: 7, width: 0.05}
  latent_hidden: # figure 4.2
    models: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
    latent: [2, 8, 16] # (20 before issue 18, for the budget; paper.yaml: 2 ... 20)
    hidden: [30, 60, 90]
  batch_seq: # figure 4.3
    models: [rnn, lstm, linear]
    batch_size: [5, 10, 40]
    seq_len: [10, 30, 50]
  kl: # figures 4.4 and 4.5, every seed. Loss = MSE (mean over coordinates) + factor x KL (sum
    # over latent dimensions, mean over frames and batch): the normalisation is not in the thesis
    models: [lstm_vae, lstm_vae_linear]
    kl_factor: [0, 1.0e-6, 1.0e-4, 1.0e-2, 1]
  latent2d: # figures 4.6, A.2, A.3
    models: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
    n_trajectories: 30
  init_state: # the recurrent decoders from a random state (main, thesis 4.3.2), zeros and learned
    models: [rnn, lstm, lstm_vae]
