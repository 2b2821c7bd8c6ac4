$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the aepromp pipeline (config/config.yaml, config/test.yaml, config/paper.yaml)
type: object
additionalProperties: false
required: [data, synthetic, filter, align_trim, split, autoencoders]
$defs:
  action_id:
    type: string
    enum: [A001, A007, A023, A032, A038]
  seed:
    type: integer
    minimum: 0
  model_name:
    type: string
    enum: [linear, rnn, lstm, lstm_vae, lstm_ae_linear, lstm_vae_linear]
  model_list:
    type: array
    items: {$ref: "#/$defs/model_name"}
    minItems: 1
    uniqueItems: true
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
      throw_action:
        description: The action whose samples must be right-handed overhead throws
        $ref: "#/$defs/action_id"
        default: A007
      throw_min_right_peak:
        description: Lowest allowed peak of the right wrist relative to the head, in head heights
        type: number
        default: -0.5
      throw_min_peak_margin:
        description: Right wrist peak must exceed the left's by this many head heights
        type: number
        minimum: 0
        default: 0.5
      throw_min_path_ratio:
        description: Right wrist path length must be this many times the left's
        type: number
        exclusiveMinimum: 0
        default: 1.2
      throw_smooth_frames: {type: integer, minimum: 1, default: 5}
      fps: {type: number, exclusiveMinimum: 0, default: 30}
  align_trim:
    description: Alignment, idle trimming and fixed length (aepromp.preprocess.AlignTrimConfig)
    type: object
    additionalProperties: false
    properties:
      seq_len: {type: integer, minimum: 2, maximum: 1000, default: 50}
      speed_threshold: {type: number, exclusiveMinimum: 0, default: 0.1}
      smooth_frames: {type: integer, minimum: 1, default: 3}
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
      n_promp_demos: {type: integer, minimum: 2, default: 25}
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
      grid_seed: {$ref: "#/$defs/seed", default: 0}
      models: {$ref: "#/$defs/model_list"}
      seeds:
        description: Seeds of the main models and of the init-state comparison
        type: array
        items: {$ref: "#/$defs/seed"}
        minItems: 1
        uniqueItems: true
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
          init_state: {type: string, enum: [zeros, learned], default: zeros}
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
  figures:
    type: object
    additionalProperties: false
    default: {}
    properties:
      dpi: {type: integer, minimum: 30, maximum: 600, default: 150}
      poses_per_strip: {type: integer, minimum: 2, maximum: 30, default: 8}
  threads:
    description: Threads per job of the parallel rules
    type: object
    additionalProperties: false
    default: {}
    properties:
      synthesize: {type: integer, minimum: 1, default: 2}
      ingest: {type: integer, minimum: 1, default: 2}
