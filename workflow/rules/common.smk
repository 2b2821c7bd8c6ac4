# Shared by all rule files and included first -- the config check, every path (from
# aepromp.layout), every Paramspace and constant, the job resources and every input, params and
# output function of the rules. No rule file uses a name that a later file defines.

import json
import os
import shlex

import pandas as pd
from snakemake.utils import Paramspace

from aepromp import arguments, layout
from aepromp.arguments import SpaceFiles, Strip, TrainingRun
from aepromp.actions import action_slug
from aepromp.config import load_schema, validate_config
from aepromp.figures.registry import (
    FIGURES,
    SECTION_GENERATION,
    figure_action,
    figure_file,
    figure_settings,
    wanted_figures,
)
from aepromp.grid import (
    RUN_PARAMS,
    generator_keys,
    picture_runs,
    run_batches,
    runs_of,
    unique_runs,
)
from aepromp.models.registry import (
    BASELINES,
    GENERATION_BASELINES,
    PREDICTION_BASELINES,
)

validate_config(
    config, load_schema(workflow.source_path("../schemas/config.schema.yaml"))
)

#: The resources of every rule's jobs (``mem_mb``: MB, ``runtime``: minutes), which the SLURM
#: profile turns into sbatch's --mem and --time: the peak RSS measured on the default config
#: (results/benchmarks, max_rss) with ample headroom; "data" holds the release-scale ingest.
RESOURCES = {
    "small": {"mem_mb": 1000, "runtime": 15},
    "large": {"mem_mb": 3000, "runtime": 30},
    "train": {"mem_mb": 2000, "runtime": 60},
    "data": {"mem_mb": 4000, "runtime": 30},
}

_AE_CFG = config["autoencoders"]
#: Every autoencoder run the grid trains, and the runs (their directory parts) of each
#: training job.
AE_RUNS = Paramspace(unique_runs(_AE_CFG))
AE_RUN_DIRS = list(AE_RUNS.instance_patterns)
AE_BATCHES = run_batches(_AE_CFG)
#: The files of one trained autoencoder run.
AE_FILES = ("model.pt", "model.json", "metrics.parquet", "history.parquet")
#: The main runs: the baselines are trained and predicted, and generation runs, in their spaces.
MAIN_RUNS = Paramspace(runs_of(_AE_CFG, ["main"]))
#: The runs of the thesis' future work (autoencoders.future): predicted with calibration and
#: generated like the main runs, into tables of their own for generation.
FUTURE_RUNS = Paramspace(runs_of(_AE_CFG, ["future"]))
#: Autoencoder runs whose spaces the prediction protocol runs in: the main models, the KL grid
#: and the future work.
PREDICTION_RUNS = Paramspace(runs_of(_AE_CFG, ["main", "kl", "future"]))
#: The main models of the basis sweep's and the timings' seeds.
SWEEP_RUNS = Paramspace(
    runs_of(_AE_CFG, ["main"], seed=config["prediction"]["sweep"]["seed"])
)
TIMING_RUNS = Paramspace(
    runs_of(_AE_CFG, ["main"], seed=config["prediction"]["timing"]["seed"])
)
GENERATION_TIMING_RUNS = Paramspace(
    runs_of(_AE_CFG, ["main"], seed=config["generation"]["timing"]["seed"])
)
#: (model, space) of every generator whose examples become GIFs, in figure order.
GIF_GENERATORS = generator_keys(_AE_CFG["models"], config["baselines"]["models"])

#: The Paramspace patterns of the per-run files.
MAIN_RUN = MAIN_RUNS.wildcard_pattern
PREDICTION_RUN = PREDICTION_RUNS.wildcard_pattern


def settings(section):
    """A config section as a JSON string for an `aepromp ... --<section>` option."""
    return json.dumps(config[section], sort_keys=True)


def sections(*names):
    """The config sections ``names`` as `aepromp` options (``--promp '{...}' ...``)."""
    return " ".join(f"--{name} {shlex.quote(settings(name))}" for name in names)


# ---------------------------------------------------------------- the data (data.smk)


def get_skeleton_dir(wildcards):
    """The directory of .skeleton files: the synthetic set, or the user's NTU RGB-D files."""
    if config["data"]["source"] == "ntu":
        return config["data"]["ntu_dir"]
    return layout.synthetic_skeletons()


def get_missing_list(wildcards):
    """The release's missing-skeleton list: the user's (ntu) or the one synthesize writes."""
    if config["data"]["source"] == "ntu":
        return config["data"]["missing_list"] or []
    return layout.synthetic_missing_list()


def get_exclusions(wildcards):
    return config["data"]["exclusions"] or []


def get_final_outputs():
    return [
        layout.data_table("trajectories"),
        layout.data_table("split"),
        *map(layout.result_table, ["filter_summary", "data_realism", "ae_grid"]),
        *map(
            layout.result_table,
            [
                "prediction",
                "generation",
                "generation_future",
                "metric_sensitivity",
                "claims",
            ],
        ),
        *generation_gifs(),
        *[layout.figure(name) for name in wanted_figures(config)],
    ]


# ---------------------------------------------------------------- the autoencoder grid (autoencoders.smk)


def latent2d_models():
    """model.pt of the latent-2 runs of figures 4.6, A.2, A.3."""
    return [
        get_run_model(run) for run in runs_of(_AE_CFG, ["latent2d"]).to_dict("records")
    ]


def latent2d_actions():
    """The configured actions that a 2D latent figure (figures 4.6, A.2, A.3) shows."""
    actions = [
        figure_action(spec, config)
        for spec in FIGURES.values()
        if "ae_latent2d" in spec.tables
    ]
    return sorted({a for a in actions if a in config["data"]["actions"]})


def get_run(wildcards):
    """The run's hyper-parameters (as strings) for `aepromp ... --run`."""
    return json.dumps({name: wildcards[name] for name in RUN_PARAMS})


_CALIBRATED_RUN_DIRS = {*MAIN_RUNS.instance_patterns, *FUTURE_RUNS.instance_patterns}


def noise_options(wildcards, output):
    """`aepromp predict`'s noise-model options of an AE run: its candidates' file, and
    --calibrate (the noise model, the model and conformal variants) for the main and future
    runs, whose predictive distributions the figures and claims judge (the KL grid's are not).
    """
    run = PREDICTION_RUNS.wildcard_pattern.format(**wildcards)
    return f"--noise-out {output.noise}" + (
        " --calibrate" if run in _CALIBRATED_RUN_DIRS else ""
    )


def training_runs(batch):
    """The TrainingRun records of the runs (positions in AE_RUNS) of one training job."""
    runs = AE_RUNS.dataframe.reset_index(drop=True)
    records = []
    for i in batch:
        params = {name: str(value) for name, value in runs.iloc[i].items()}
        model, _, metrics, history = (
            layout.ae_file(AE_RUN_DIRS[i], f) for f in AE_FILES
        )
        records.append(TrainingRun(params, model, metrics, history))
    return arguments.dump(records)


def train_settings():
    return json.dumps(
        {k: _AE_CFG[k] for k in ("epochs", "lr", "test_every", "adversarial")}
    )


def get_run_model(run):
    """model.pt of the autoencoder run `run` (a dict of the run parameters)."""
    runs = AE_RUNS.dataframe.reset_index(drop=True)
    hit = (runs[list(run)] == pd.Series(run)).all(axis=1)
    if not hit.any():
        raise ValueError(f"the autoencoder run {run} is not trained by the grid")
    return layout.ae_file(AE_RUN_DIRS[int(hit.idxmax())], "model.pt")


# ---------------------------------------------------------------- movement prediction (prediction.smk)


def run_of(wildcards):
    """The run directory part of the wildcards of a main run."""
    return MAIN_RUN.format(**wildcards)


def baseline_files(wildcards, methods):
    """The trained baselines `methods` of a main run's space (none unless baselines.models
    has it)."""
    if wildcards.model not in config["baselines"]["models"]:
        return {}
    return {m: layout.baseline_file(m, run_of(wildcards), "model.pt") for m in methods}


def get_prediction_baselines(wildcards):
    """The trained prediction baselines of a main run's space (PREDICTION_BASELINES: not the
    action-conditioned LSTM-3LR, whose predictor would need the action)."""
    return baseline_files(wildcards, PREDICTION_BASELINES)


def space_argument(wildcards, input):
    """`--space` of a main run: its autoencoder and the trained baselines among the inputs."""
    baselines = {m: input[m] for m in BASELINES if m in input.keys()}
    return shlex.quote(arguments.dump_record(SpaceFiles(input.model, baselines)))


def picture_strips():
    """The Strip records of every prediction picture whose action is configured."""
    return [
        Strip(spec.id, action, label, None if run is None else get_run_model(run))
        for spec in FIGURES.values()
        if "prediction_pictures" in spec.tables
        and (action := figure_action(spec, config)) in config["data"]["actions"]
        for label, run in picture_runs(spec.params["variants"], config)
    ]


def timed_spaces(runs, methods):
    """The SpaceFiles of the joint space and the `runs` (a Paramspace), each with its trained
    baselines of `methods` where baselines.models has its model."""
    return [SpaceFiles(None, {})] + [
        SpaceFiles(
            layout.ae_file(run, "model.pt"),
            {
                m: layout.baseline_file(m, run, "model.pt")
                for m in methods
                if model in config["baselines"]["models"]
            },
        )
        for run, model in zip(runs.instance_patterns, runs.dataframe["model"])
    ]


def model_files(records):
    """Every model.pt that the records (SpaceFiles or Strip) name, once each."""
    paths = [
        path
        for record in records
        for path in [record.model, *getattr(record, "baselines", {}).values()]
        if path is not None
    ]
    return list(dict.fromkeys(paths))


# ---------------------------------------------------------------- motion generation (generation.smk)


def get_generation_baselines(wildcards):
    """The trained generation baselines of a main run's space (GENERATION_BASELINES:
    LSTM-3LR and its action-conditioned variant), if baselines.models has it."""
    return baseline_files(wildcards, GENERATION_BASELINES)


def generation_gifs():
    """Every GIF that `rule all` builds, one per configured action and generator."""
    return [
        layout.gif(action_slug(action), *key)
        for action in config["data"]["actions"]
        for key in GIF_GENERATORS
    ]


def generation_parts(name, future=False):
    """The `name` (quality or examples) tables of every generation job of the thesis'
    generators (the main runs, the joint space, real motion), or of its future work."""
    if future:
        spaces = FUTURE_RUNS.instance_patterns
    else:
        spaces = [*MAIN_RUNS.instance_patterns, "joint", "real"]
    return [layout.generation_part(space, name) for space in spaces]


# ---------------------------------------------------------------- the figures (figures.smk)


def get_table_arguments(wildcards, input):
    """The figure's tables as `aepromp plot` takes them: NAME=PATH ..."""
    return " ".join(f"{name}={path}" for name, path in input.items())
