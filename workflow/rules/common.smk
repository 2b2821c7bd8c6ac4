# Shared by all rule files -- the config check, the result folders, the job resources and every
# input, params and output function of the rules (grouped by the rule file that uses them).

import json
import os
import shlex
from pathlib import Path

import pandas as pd

from aepromp.actions import action_slug
from aepromp.config import load_schema, validate_config
from aepromp.figures import FIGURES, figure_action, picture_variants, wanted_figures
from aepromp.generation import generator_file
from aepromp.grid import RUN_PARAMS, experiment_runs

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

DATA = "results/data"
TABLES = "results/tables"
FIGURES_DIR = "results/figures"
LOGS = "results/logs"
BENCHMARKS = "results/benchmarks"


def settings(section):
    """A config section as a JSON string for the `aepromp --settings` option."""
    return json.dumps(config[section], sort_keys=True)


def get_skeleton_dir(wildcards):
    """The directory of .skeleton files: the synthetic set, or the user's NTU RGB-D files."""
    if config["data"]["source"] == "ntu":
        return config["data"]["ntu_dir"]
    return rules.synthesize.output.skeletons


def get_missing_list(wildcards):
    """The release's missing-skeleton list: the user's (ntu) or the one synthesize writes."""
    if config["data"]["source"] == "ntu":
        return config["data"]["missing_list"] or []
    return rules.synthesize.output.missing


def get_exclusions(wildcards):
    return config["data"]["exclusions"] or []


def get_final_outputs():
    return [
        f"{DATA}/trajectories.parquet",
        f"{DATA}/split.parquet",
        f"{TABLES}/filter_summary.parquet",
        f"{TABLES}/data_realism.parquet",
        f"{TABLES}/ae_grid.parquet",
        f"{TABLES}/prediction.parquet",
        f"{TABLES}/generation.parquet",
        *generation_gifs(),
        *[f"{FIGURES_DIR}/{name}.png" for name in wanted_figures(config)],
    ]


# ---------------------------------------------------------------- the autoencoder grid (autoencoders.smk)


def latent2d_runs():
    """Run directories of the latent-2 models of figures 4.6, A.2, A.3."""
    runs = experiment_runs(config["autoencoders"])
    wanted = runs.loc[runs["experiment"] == "latent2d", list(RUN_PARAMS)]
    chosen = AE_RUNS.dataframe.reset_index(drop=True).merge(
        wanted.assign(chosen=True), how="left"
    )
    patterns = AE_RUNS.instance_patterns
    return [
        f"{AE}/{p}" for p, hit in zip(patterns, chosen["chosen"].fillna(False)) if hit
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
    """The run's hyper-parameters (as strings) for `aepromp train-ae --run`."""
    return json.dumps({name: wildcards[name] for name in RUN_PARAMS})


def train_settings():
    cfg = config["autoencoders"]
    return json.dumps({k: cfg[k] for k in ("epochs", "lr")})


# ---------------------------------------------------------------- movement prediction (prediction.smk)


def get_learned_baselines(wildcards):
    """The trained baselines of a main run's space (none unless baselines.models has it)."""
    if wildcards.model not in config["baselines"]["models"]:
        return {}
    run = Path(f"{AE}/{MAIN_RUNS.wildcard_pattern}".format(**wildcards)).relative_to(AE)
    return {
        method: f"{BASELINES}/{method}/{run}/model.pt" for method in LEARNED_BASELINES
    }


def baseline_arguments(wildcards, input):
    """`--baseline METHOD MODEL` of every trained baseline among the inputs."""
    return " ".join(
        f"--baseline {m} {input[m]}" for m in LEARNED_BASELINES if m in input.keys()
    )


def predict_settings():
    """The promp and prediction config sections as `aepromp predict` options."""
    return f"--promp {shlex.quote(settings('promp'))} --prediction {shlex.quote(settings('prediction'))}"


def get_run_model(run):
    """model.pt of the autoencoder run `run` (a dict of the run parameters)."""
    runs = AE_RUNS.dataframe.reset_index(drop=True)
    hit = (runs[list(run)] == pd.Series(run)).all(axis=1)
    if not hit.any():
        raise ValueError(f"the autoencoder run {run} is not trained by the grid")
    return f"{AE}/{list(AE_RUNS.instance_patterns)[int(hit.idxmax())]}/model.pt"


def picture_figures():
    """(figure spec, action) of every prediction picture whose action is configured."""
    return [
        (spec, figure_action(spec, config))
        for spec in FIGURES.values()
        if "prediction_pictures" in spec.tables
        and figure_action(spec, config) in config["data"]["actions"]
    ]


def picture_strips():
    """(figure id, action, label, model.pt or 'joint') of every strip of the pictures."""
    return [
        (spec.id, action, label, "joint" if run is None else get_run_model(run))
        for spec, action in picture_figures()
        for label, run in picture_variants(spec, config)
    ]


def timed_baselines():
    """(AE model.pt, method, baseline model.pt) of the learned baselines of the timed runs."""
    return [
        (f"{AE}/{run}/model.pt", method, f"{BASELINES}/{method}/{run}/model.pt")
        for run, model in zip(
            TIMING_RUNS.instance_patterns, TIMING_RUNS.dataframe["model"]
        )
        if model in config["baselines"]["models"]
        for method in LEARNED_BASELINES
    ]


# ---------------------------------------------------------------- motion generation (generation.smk)


def generation_settings():
    """The promp and generation config sections as `aepromp` options."""
    return f"--promp {shlex.quote(settings('promp'))} --generation {shlex.quote(settings('generation'))}"


def get_lstm3lr(wildcards):
    """The trained LSTM-3LR of a main run's space, if baselines.models has it."""
    return {
        method: path
        for method, path in get_learned_baselines(wildcards).items()
        if method == "lstm3lr"
    }


def lstm3lr_argument(wildcards, input):
    return f"--lstm3lr {input.lstm3lr}" if "lstm3lr" in input.keys() else ""


def generation_gifs():
    """Every GIF that `rule all` builds, one per configured action and generator."""
    return [
        f"{GIFS}/{action_slug(action)}/{generator_file(*key)}.gif"
        for action in config["data"]["actions"]
        for key in GIF_GENERATORS
    ]


def generation_parts(name):
    """The `name` (quality or examples) tables of every generation job."""
    return [
        *expand(
            f"{GENERATION}/{{run}}/{name}.parquet", run=MAIN_RUNS.instance_patterns
        ),
        f"{GENERATION}/joint/{name}.parquet",
        f"{GENERATION}/real/{name}.parquet",
    ]


def timed_generators():
    """(AE model.pt, its LSTM-3LR model.pt or '-') of the timed runs."""
    return [
        (
            f"{AE}/{run}/model.pt",
            (
                f"{BASELINES}/lstm3lr/{run}/model.pt"
                if model in config["baselines"]["models"]
                else "-"
            ),
        )
        for run, model in zip(
            GENERATION_TIMING_RUNS.instance_patterns,
            GENERATION_TIMING_RUNS.dataframe["model"],
        )
    ]


# ---------------------------------------------------------------- the figures (figures.smk)


def get_table_arguments(wildcards, input):
    """The figure's tables as `aepromp plot` takes them: NAME=PATH ..."""
    return " ".join(f"{name}={path}" for name, path in input.items())
