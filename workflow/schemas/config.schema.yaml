$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the aepromp pipeline (config/config.yaml, config/test.yaml, config/paper.yaml)
type: object
additionalProperties: false
required: [data, synthetic, filter, align_trim, split, realism, autoencoders, promp, primitives, prediction, baselines, generation]
$defs:
  action_id:
    description: an NTU RGB-D 120 action id, A001..A120 (names in aepromp.actions)
    type: string
    pattern: "^A(0[0-9][1-9]|0[1-9]0|1[01][0-9]|120)$"
  seed:
    type: integer
    minimum: 0
  model_name:
    type: string
    enum: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear, nlpca, graph, graph_fk, lstm_vae_action, linear_adv]
  model_list:
    type: array
    items: {$ref: "#/$defs/model_name"}
    minItems: 1
    uniqueItems: true
  recurrent:
    type: object
    additionalProperties: false
    required: [hidden, layers]
    properties:
      hidden: {type: integer, minimum: 1}
      layers: {type: integer, minimum: 1}
  basis:
    type: string
    enum: [gaussian, vonmises]
  promp_basis:
    type: object
    additionalProperties: false
    required: [basis, n_basis, width]
    properties:
      basis: {$ref: "#/$defs/basis"}
      n_basis: {type: integer, minimum: 1, maximum: 200}
      width: {type: number, exclusiveMinimum: 0}
  range:
    type: array
    items: {type: number, minimum: 0}
    minItems: 2
    maxItems: 2
  int_list:
    type: array
    items: {type: integer, minimum: 1}
    minItems: 1
    uniqueItems: true
properties:
  data:
    type: object
    additionalProperties: false
    properties:
      source:
        description: "synthetic: the embedded procedural data set; ntu: real NTU RGB-D files in ntu_dir"
        type: string
        enum: [synthetic, ntu]
        default: synthetic
      ntu_dir:
        description: Directory of NTU RGB-D .skeleton files (used when source is ntu)
        type: [string, "null"]
        default: null
      missing_list:
        description: The release's samples_with_missing_skeletons.txt (source ntu; synthetic writes its own)
        type: [string, "null"]
        default: null
      exclusions:
        description: TSV of manually excluded samples (columns sample_id, reason)
        type: [string, "null"]
        default: config/exclusions.tsv
      actions:
        description: NTU action ids to use
        type: array
        items: {$ref: "#/$defs/action_id"}
        minItems: 1
        uniqueItems: true
        default: [A001, A007, A023, A032, A038]
  synthetic:
    description: The embedded procedural data set (aepromp.synthetic.generate_dataset)
    type: object
    additionalProperties: false
    properties:
      seed: {$ref: "#/$defs/seed", default: 2020}
      n_performers: {type: integer, minimum: 1, maximum: 999, default: 40}
      n_replications: {type: integer, minimum: 1, maximum: 9, default: 2}
      cameras:
        type: array
        items: {type: integer, enum: [1, 2, 3]}
        minItems: 1
        uniqueItems: true
        default: [1, 2, 3]
      keep_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.85}
      fault_rate: {type: number, minimum: 0, maximum: 0.5, default: 0.03}
  filter:
    description: Sample and body filtering (aepromp.preprocess.FilterConfig)
    type: object
    additionalProperties: false
    properties:
      min_frames: {type: integer, minimum: 2, default: 30}
      max_untracked_fraction: {type: number, minimum: 0, maximum: 1, default: 0.2}
      min_body_frames: {type: integer, minimum: 1, default: 15}
      max_flatness: {type: number, exclusiveMinimum: 0, default: 2.0}
      min_body_motion: {type: number, minimum: 0, default: 0.01}
      action_rules:
        description: >-
          Per-action checks of the performed motion (aepromp.preprocess.ActionRule); actions
          without an entry are not checked
        type: object
        default: {}
        propertyNames: {$ref: "#/$defs/action_id"}
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            hand:
              description: The wrist that must lead the motion (any - no handedness check)
              type: string
              enum: [right, left, any]
              default: any
            overhead:
              description: The leading wrist must rise to the head (wrist_min_peak)
              type: boolean
              default: false
      wrist_min_peak:
        description: Overhead rules - lowest allowed peak of the leading wrist relative to the head, in head heights
        type: number
        default: -0.5
      wrist_min_peak_margin:
        description: Handedness rules - the leading wrist's peak must exceed the other's by this many head heights
        type: number
        minimum: 0
        default: 0.5
      wrist_min_path_ratio:
        description: Handedness rules - the leading wrist's path must be this many times the other's
        type: number
        exclusiveMinimum: 0
        default: 1.2
      wrist_smooth_frames: {type: integer, minimum: 1, default: 5}
      fps: {type: number, exclusiveMinimum: 0, default: 30}
  align_trim:
    description: Alignment, idle trimming and fixed length (aepromp.preprocess.AlignTrimConfig)
    type: object
    additionalProperties: false
    properties:
      seq_len: {type: integer, minimum: 2, maximum: 1000, default: 50}
      speed_threshold: {type: number, exclusiveMinimum: 0, default: 0.1}
      smooth_frames: {type: integer, minimum: 1, default: 7}
      reference_frames:
        description: First frames averaged for the alignment reference pose
        type: integer
        minimum: 1
        default: 5
      fps: {type: number, exclusiveMinimum: 0, default: 30}
  split:
    description: Cross-subject split and ProMP demonstrations
    type: object
    additionalProperties: false
    properties:
      train_performers:
        type: array
        items: {type: integer, minimum: 1}
        minItems: 1
        uniqueItems: true
        default: [1, 2, 4, 5, 8, 9, 13, 14, 15, 16, 17, 18, 19, 25, 27, 28, 31, 34, 35, 38]
      validation_performers:
        description: >-
          Training performers held out from the learned baselines' training for their early
          stopping (split column validation; their samples stay in the training split of the
          autoencoders and may be ProMP demonstrations); a subset of train_performers
        type: array
        items: {type: integer, minimum: 1}
        minItems: 1
        uniqueItems: true
        default: [34, 35, 38]
      n_promp_demos:
        description: >-
          ProMP demonstrations per action: one camera view each of distinct training
          recordings (setup, performer, replication)
        type: integer
        minimum: 2
        default: 25
      seed: {$ref: "#/$defs/seed", default: 2020}
  autoencoders:
    description: Autoencoder training and the experiments of thesis section 4.3 (aepromp.grid)
    type: object
    additionalProperties: false
    required: [models, seeds, main, latent_hidden, batch_seq, kl, latent2d, init_state]
    properties:
      epochs: {type: integer, minimum: 1, default: 30}
      lr: {type: number, exclusiveMinimum: 0, default: 0.001}
      threads: {description: torch threads per training job, type: integer, minimum: 1, default: 1}
      test_every:
        description: >-
          The training history's test MSE after every test_every-th epoch and the last one (a
          learning curve to look at; nothing is chosen by it)
        type: integer
        minimum: 1
        default: 5
      runs_per_job:
        description: >-
          Autoencoder runs of one job of each per-run step (train_ae, and in workflow/rules/runs.smk
          predict_ae, sweep_ae, train_baseline (runs x methods), predict_baselines, generate_ae):
          one process works through them one after the other, each seeded on its own, so the
          results do not depend on it; fewer jobs start Python and torch fewer times
        type: integer
        minimum: 1
        default: 5
      grid_seed: {$ref: "#/$defs/seed", default: 0}
      models: {$ref: "#/$defs/model_list"}
      seeds:
        description: Seeds of the main models and of the init-state comparison
        type: array
        items: {$ref: "#/$defs/seed"}
        minItems: 1
        uniqueItems: true
      future:
        description: >-
          The models of the thesis' future work (chapters 5 and 6; aepromp.models.registry.FUTURE_WORK)
          at the main setting, every seed: trained, predicted (with calibration) and generated
          like the main models, shown in the report's "Future work" section (experiment future)
        type: object
        additionalProperties: false
        default: {models: []}
        required: [models]
        properties:
          models:
            type: array
            items: {type: string, enum: [nlpca, graph, graph_fk, lstm_vae_action, linear_adv]}
            uniqueItems: true
          seeds:
            description: Their seeds (default, and for a fair comparison with the main models, autoencoders.seeds)
            type: array
            items: {$ref: "#/$defs/seed"}
            minItems: 1
            uniqueItems: true
      adversarial:
        description: >-
          The adversarial fine-tuning of linear_adv's decoder after its training (aepromp.adversarial;
          thesis 6.1 names the idea, not a setting: all values ours)
        type: object
        additionalProperties: false
        default: {}
        properties:
          epochs: {type: integer, minimum: 1, default: 5}
          batch_size: {type: integer, minimum: 1, default: 16}
          lr: {type: number, exclusiveMinimum: 0, default: 1.0e-4}
          weight: {type: number, minimum: 0, default: 1.0e-3, description: "of the generator loss beside the reconstruction MSE"}
          hidden: {type: integer, minimum: 1, default: 32, description: "discriminator GRU units"}
          velocity_scale: {type: number, minimum: 0, default: 30}
          n_basis: {type: integer, minimum: 1, default: 7, description: "Gaussian bases of the ProMPs that G samples (thesis 4.5's generation ProMP)"}
          width: {type: number, exclusiveMinimum: 0, default: 0.05}
      main:
        description: The main setting (thesis section 4.3.5)
        type: object
        additionalProperties: false
        properties:
          latent: {type: integer, minimum: 1, default: 16}
          hidden: {type: integer, minimum: 1, default: 60}
          batch_size: {type: integer, minimum: 1, default: 10}
          seq_len: {type: integer, minimum: 2, default: 50}
          kl_factor: {type: number, minimum: 0, default: 1.0e-6}
          init_state: {type: string, enum: [random, zeros, learned], default: random, description: "initial state of the recurrent decoders (random: a new N(0, I) draw on every decode, thesis 4.3 and 4.4.8); linear decoders have none"}
      latent_hidden:
        type: object
        additionalProperties: false
        required: [models, latent, hidden]
        properties:
          models: {$ref: "#/$defs/model_list"}
          latent: {$ref: "#/$defs/int_list"}
          hidden: {$ref: "#/$defs/int_list"}
      batch_seq:
        type: object
        additionalProperties: false
        required: [models, batch_size, seq_len]
        properties:
          models: {$ref: "#/$defs/model_list"}
          batch_size: {$ref: "#/$defs/int_list"}
          seq_len:
            type: array
            items: {type: integer, minimum: 2}
            minItems: 1
            uniqueItems: true
      kl:
        type: object
        additionalProperties: false
        required: [models, kl_factor]
        properties:
          models:
            type: array
            items: {type: string, enum: [lstm_vae, lstm_vae_linear]}
            minItems: 1
            uniqueItems: true
          kl_factor:
            type: array
            items: {type: number, minimum: 0}
            minItems: 1
            uniqueItems: true
      latent2d:
        type: object
        additionalProperties: false
        required: [models]
        properties:
          models: {$ref: "#/$defs/model_list"}
          n_trajectories: {type: integer, minimum: 1, default: 30}
      init_state:
        type: object
        additionalProperties: false
        required: [models]
        properties:
          models:
            type: array
            items: {type: string, enum: [rnn, lstm, lstm_vae]}
            minItems: 1
            uniqueItems: true
  promp:
    description: The ProMP of the movement prediction (aepromp.spaces.PrompSettings; thesis section 4.4)
    type: object
    additionalProperties: false
    required: [basis, n_basis, width, noise, shrinkage, ridge]
    properties:
      basis: {$ref: "#/$defs/basis"}
      n_basis: {type: integer, minimum: 1, maximum: 200}
      width: {type: number, exclusiveMinimum: 0}
      noise:
        description: Observation noise variance of the conditioning
        type: number
        exclusiveMinimum: 0
      shrinkage: {type: number, minimum: 0, maximum: 1}
      ridge: {type: number, minimum: 0}
  primitives:
    description: >-
      The movement primitives of the prediction (aepromp.primitives): which run in the joint
      space and the main setting's spaces (the ProMP always), and the settings of the others
    type: object
    additionalProperties: false
    required: [run, prodmp, dmp]
    properties:
      run:
        type: array
        items: {enum: [promp, prodmp, dmp]}
        contains: {const: promp}
        uniqueItems: true
      prodmp:
        description: The ProDMP (aepromp.primitives.prodmp.ProdmpSettings; Li et al. 2023)
        type: object
        additionalProperties: false
        required: [n_basis, alpha, alpha_phase, bandwidth, substeps, noise, shrinkage, ridge]
        properties:
          n_basis: {type: integer, minimum: 1, maximum: 200}
          alpha: {type: number, exclusiveMinimum: 0, maximum: 100}
          alpha_phase: {type: number, exclusiveMinimum: 0, maximum: 20}
          bandwidth: {type: number, exclusiveMinimum: 0}
          substeps: {type: integer, minimum: 1, maximum: 100}
          noise: {type: number, exclusiveMinimum: 0}
          shrinkage: {type: number, minimum: 0, maximum: 1}
          ridge: {type: number, minimum: 0}
      dmp:
        description: The DMP (aepromp.primitives.dmp.DmpSettings; Ijspeert et al. 2013)
        type: object
        additionalProperties: false
        required: [n_basis, alpha, goal_phase, overlap, substeps, shrinkage, ridge]
        properties:
          n_basis: {type: integer, minimum: 2, maximum: 200}
          alpha: {type: number, exclusiveMinimum: 0, maximum: 100}
          goal_phase: {type: number, minimum: 1.0e-6, exclusiveMaximum: 1}
          overlap: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          substeps: {type: integer, minimum: 1, maximum: 200}
          shrinkage: {type: number, minimum: 0, maximum: 1}
          ridge: {type: number, minimum: 0}
  baselines:
    description: >-
      Learned baselines (aepromp.models.baselines): of prediction (thesis section 4.4.4) and
      generation (4.5; lstm3lr_action, LSTM-3LR with the action's one-hot input, is ours)
    type: object
    additionalProperties: false
    required: [models, lstm3lr, gru, lstm3lr_action, max_epochs, patience, lr, batch_size, threads]
    properties:
      models:
        description: Autoencoders (of autoencoders.models) in whose latent spaces the baselines run
        type: array
        items: {$ref: "#/$defs/model_name"}
        uniqueItems: true
      lstm3lr: {$ref: "#/$defs/recurrent"}
      gru: {$ref: "#/$defs/recurrent"}
      lstm3lr_action: {$ref: "#/$defs/recurrent"}
      max_epochs:
        description: Most training epochs (early stopping on split.validation_performers)
        type: integer
        minimum: 1
      patience:
        description: >-
          Stop when the validation next-frame MSE has not improved for this many epochs; the
          weights of the best epoch are kept
        type: integer
        minimum: 1
      lr: {type: number, exclusiveMinimum: 0}
      batch_size: {type: integer, minimum: 1}
      threads: {type: integer, minimum: 1}
  prediction:
    description: Movement prediction experiments (thesis section 4.4, aepromp.prediction)
    type: object
    additionalProperties: false
    required: [observed, n_samples, seed, divergence_m, threads, calibration, sweep, timing, pictures]
    properties:
      observed:
        description: Observed fractions of align_trim.seq_len
        type: array
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        minItems: 1
        uniqueItems: true
      n_samples: {description: Posterior samples per test trajectory (0 - none), type: integer, minimum: 0}
      seed: {$ref: "#/$defs/seed"}
      divergence_m: {type: number, exclusiveMinimum: 0}
      threads: {type: integer, minimum: 1}
      calibration:
        description: >-
          Candidates of the ProMP's noise model (aepromp.prediction.uncertainty): the one with
          the lowest negative log-likelihood of the calibration performers' predicted frames is
          used; the test split is only scored
        type: object
        additionalProperties: false
        required: [shrinkage, noise_scale]
        properties:
          shrinkage:
            description: Shrinkages of the weight covariance
            type: array
            items: {type: number, minimum: 0, maximum: 1}
            minItems: 1
            uniqueItems: true
          noise_scale:
            description: Scales c of the observation noise Sigma_y = c x the demos' residual variance
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 1
            uniqueItems: true
      sweep:
        type: object
        additionalProperties: false
        required: [seed, n_samples, basis, n_basis, width]
        properties:
          seed: {description: AE seed (one of autoencoders.seeds), $ref: "#/$defs/seed"}
          n_samples: {description: Posterior samples per test trajectory and setting (0 - the posterior mean only), type: integer, minimum: 0}
          basis:
            type: array
            items: {$ref: "#/$defs/basis"}
            minItems: 1
            uniqueItems: true
          n_basis:
            type: array
            items: {type: integer, minimum: 1, maximum: 200}
            minItems: 1
            uniqueItems: true
          width:
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 1
            uniqueItems: true
      timing:
        type: object
        additionalProperties: false
        required: [seed, warmup, repeats, reference_repeats]
        properties:
          seed: {description: AE seed (one of autoencoders.seeds), $ref: "#/$defs/seed"}
          warmup: {type: integer, minimum: 0}
          repeats: {type: integer, minimum: 1}
          reference_repeats: {description: timed calls of movement_primitives (0 - none), type: integer, minimum: 0}
      pictures:
        type: object
        additionalProperties: false
        required: [seed, observed, sample_seed, kl_factors, repeats]
        properties:
          seed: {description: AE seed of the main-setting models (one of autoencoders.seeds), $ref: "#/$defs/seed"}
          observed: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          sample_seed: {$ref: "#/$defs/seed"}
          kl_factors:
            description: KL factors of figures 4.14 and 4.15 (of autoencoders.kl.kl_factor)
            type: array
            items: {type: number, minimum: 0}
            minItems: 1
            uniqueItems: true
          repeats: {type: integer, minimum: 1}
  generation:
    description: Motion generation and its quality (thesis section 4.5, aepromp.generation)
    type: object
    additionalProperties: false
    required: [promp, joint_promp, n_samples, seeds, n_examples, diversity_pairs,
               multimodality_pairs, nearest_k, fps, seated_ratio, threads, classifier, timing,
               examples_seed, gif_dpi]
    properties:
      promp: {description: the basis of the latent-space ProMPs, $ref: "#/$defs/promp_basis"}
      joint_promp: {description: the basis of the joint-space ProMP, $ref: "#/$defs/promp_basis"}
      n_samples: {description: motions of one batched call of the generation timing, type: integer, minimum: 2}
      seeds:
        type: array
        items: {$ref: "#/$defs/seed"}
        minItems: 1
        uniqueItems: true
      n_examples: {type: integer, minimum: 1}
      diversity_pairs: {type: integer, minimum: 1}
      multimodality_pairs: {type: integer, minimum: 1}
      nearest_k:
        description: >-
          neighbours of precision, recall, density and coverage; every action needs at least
          nearest_k + 2 test motions in each half of the test performers
        type: integer
        minimum: 1
      fps: {type: number, exclusiveMinimum: 0}
      seated_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
      threads: {type: integer, minimum: 1}
      classifier:
        type: object
        additionalProperties: false
        required: [hidden, layers, features, max_epochs, patience, label_smoothing, dropout,
                   velocity_scale, lr, batch_size, seed]
        properties:
          hidden: {type: integer, minimum: 1}
          layers: {type: integer, minimum: 1}
          features: {type: integer, minimum: 1}
          max_epochs: {type: integer, minimum: 1}
          patience: {description: epochs without a lower validation cross-entropy, type: integer, minimum: 1}
          label_smoothing: {type: number, minimum: 0, exclusiveMaximum: 1}
          dropout: {description: between the GRU layers (0 with one layer), type: number, minimum: 0, exclusiveMaximum: 1}
          velocity_scale:
            description: >-
              > 0: the GRU reads the frame differences times this factor beside the positions
              (the frame rate: m/s); 0: positions alone
            type: number
            minimum: 0
          lr: {type: number, exclusiveMinimum: 0}
          batch_size: {type: integer, minimum: 1}
          seed: {$ref: "#/$defs/seed"}
      timing:
        type: object
        additionalProperties: false
        required: [seed, warmup, repeats]
        properties:
          seed: {description: AE seed (one of autoencoders.seeds), $ref: "#/$defs/seed"}
          warmup: {type: integer, minimum: 0}
          repeats: {type: integer, minimum: 1}
      examples_seed: {description: AE seed (one of autoencoders.seeds), $ref: "#/$defs/seed"}
      gif_dpi: {type: integer, minimum: 10}
  realism:
    description: Kinect realism statistics of the data (aepromp.realism, results/tables/data_realism.parquet)
    type: object
    additionalProperties: false
    required: [reference]
    properties:
      reference:
        description: Reference range [low, high] of every statistic, measured on real NTU RGB-D files
        type: object
        additionalProperties: false
        required: [bone_length_std_mm, bone_length_cv, jitter_mm, hand_jitter_mm, acceleration_m_s2, height_m]
        properties:
          bone_length_std_mm: {$ref: "#/$defs/range"}
          bone_length_cv: {$ref: "#/$defs/range"}
          jitter_mm: {$ref: "#/$defs/range"}
          hand_jitter_mm: {$ref: "#/$defs/range"}
          acceleration_m_s2: {$ref: "#/$defs/range"}
          height_m: {$ref: "#/$defs/range"}
  figures:
    type: object
    additionalProperties: false
    default: {}
    properties:
      dpi: {type: integer, minimum: 30, maximum: 600, default: 150}
      poses_per_strip: {type: integer, minimum: 2, maximum: 30, default: 8}
      per_job:
        description: >-
          Figures (or actions' GIFs) of one report section per job (workflow/rules/figures.smk):
          one process draws them one after the other, each from the same random state, so the
          figures do not depend on it; fewer jobs start Python and matplotlib fewer times, and
          on a cluster far fewer jobs wait in the queue
        type: integer
        minimum: 1
        default: 10
      actions:
        description: >-
          The action that each single-action figure shows (figure id -> action id); a figure
          whose action is not among data.actions is left out of rule all
        type: object
        default: {}
        additionalProperties: {$ref: "#/$defs/action_id"}
  threads:
    description: Threads per job of the parallel rules
    type: object
    additionalProperties: false
    default: {}
    properties:
      synthesize: {type: integer, minimum: 1, default: 2}
      ingest: {type: integer, minimum: 1, default: 2}
