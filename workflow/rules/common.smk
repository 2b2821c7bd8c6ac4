# Shared by all rule files and included first -- the config check, every path (from
# aepromp.layout), every Paramspace and constant, the job resources and every input, params and
# output function of the rules. No rule file uses a name that a later file defines.

import json
import os
import shlex
from dataclasses import dataclass
from typing import Any, Callable

from snakemake.utils import Paramspace

from aepromp import arguments, layout
from aepromp.arguments import (
    BaselineTraining,
    GenerationRun,
    SpaceFiles,
    Strip,
    TrainingRun,
)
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
    generator_keys,
    job_batches,
    packed,
    picture_runs,
    run_batches,
    runs_of,
    stacks,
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
#: The parameters (as strings, in RUN_PARAMS order) of every run directory.
RUN_PARAMETERS = {
    run: {name: str(value) for name, value in row.items()}
    for run, row in zip(AE_RUN_DIRS, AE_RUNS.dataframe.to_dict("records"))
}
#: The run directory of each run's parameters (sorted (name, string) pairs).
_RUN_DIR_OF = {
    tuple(sorted(parameters.items())): run for run, parameters in RUN_PARAMETERS.items()
}
#: Snakemake priorities (the scheduler starts the ready job of the highest first): the
#: gathers of the result tables and the claims (short; the figures wait for them), the
#: learned baselines' training (it waits for the main runs and is the longest step before
#: the gathers), the per-run steps that the gathers wait for, the training jobs of the runs
#: that prediction and generation use; the rest (the grid's other runs, whose only use is the
#: autoencoder figures, and the figures) fills the cores.
JOB_PRIORITY = {"gather": 4, "train_baseline": 3, "per_run": 2, "used_runs": 1}
#: The files of one trained autoencoder run, and of one trained baseline.
AE_FILES = ("model.pt", "model.json", "metrics.parquet", "history.parquet")
BASELINE_FILES = ("model.pt", "model.json", "history.parquet")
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
#: The replicates (aepromp.streams): the autoencoder seeds of the main setting, in which the
#: joint space and real motion are measured as every AE space is in its run's seed.
REPLICATES = _AE_CFG["seeds"]
#: (model, space) of every generator whose examples become GIFs, in figure order.
GIF_GENERATORS = generator_keys(_AE_CFG["models"], config["baselines"]["models"])


def settings(section):
    """A config section as a JSON string for an `aepromp ... --<section>` option."""
    return json.dumps(config[section], sort_keys=True)


def section_arguments(*names):
    """The config sections ``names`` as `aepromp` arguments: ``["--promp", "{...}", ...]``."""
    return [part for name in names for part in (f"--{name}", settings(name))]


def sections(*names):
    """The config sections ``names`` as `aepromp` options (``--promp '{...}' ...``)."""
    return shlex.join(section_arguments(*names))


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


#: The filter's settings: alignability is judged from the same reference frames that
#: align_trim uses.
FILTER_SETTINGS = json.dumps(
    {**config["filter"], "reference_frames": config["align_trim"]["reference_frames"]},
    sort_keys=True,
)


def filter_align_commands(wildcards, input, output):
    """The data job of one action: `aepromp filter` (its report, kept frames and dropped
    bodies), then `aepromp align-trim` of the kept frames, in one `aepromp each`."""
    filter_command = [
        "filter",
        "--samples",
        input.samples,
        "--action",
        wildcards.action,
    ]
    filter_command += ["--frames", input.frames, "--missing-list", str(input.missing)]
    filter_command += [
        "--exclusions",
        str(input.exclusions),
        "--settings",
        FILTER_SETTINGS,
    ]
    filter_command += ["--report", output.report, "--kept", output.kept]
    align_command = [
        "align-trim",
        "--kept",
        output.kept,
        "--settings",
        settings("align_trim"),
    ]
    align_command += ["--trajectories", output.trajectories, "--trims", output.trims]
    commands = [[*filter_command, "--dropped-bodies", output.dropped], align_command]
    return json.dumps(commands)


def gather_data_commands(wildcards, input, output):
    """The data tables from the actions' parts, in one `aepromp each`: the filter report,
    dropped bodies and summary (`gather-filter`), the trajectories and trims
    (`gather-parts`, in the order of one job over all actions), the split and the realism
    statistics of the kept frames."""
    missing = str(input.missing)
    gather_filter = [
        "gather-filter",
        "--samples",
        input.samples,
        "--reports",
        *input.reports,
    ]
    gather_filter += ["--dropped-bodies", *input.dropped, "--missing-list", missing]
    gather_filter += ["--settings", FILTER_SETTINGS, "--report", output.report]
    gather_filter += [
        "--dropped-bodies-out",
        output.dropped,
        "--summary",
        output.summary,
    ]
    trajectories = ["gather-parts", *input.trajectories, "--table", "trajectories"]
    trajectories += ["--by", "sample_id", "frame", "--out", output.trajectories]
    trims = ["gather-parts", *input.trims, "--table", "trims", "--by", "sample_id"]
    split = ["split", "--report", output.report, "--trims", output.trims]
    split += ["--settings", settings("split"), "--out", output.split]
    realism = ["data-realism", "--kept", *input.kept, "--report", output.report]
    realism += [
        "--reference",
        json.dumps(config["realism"]["reference"], sort_keys=True),
    ]
    realism += ["--fps", str(config["filter"]["fps"]), "--out", output.realism]
    commands = [
        gather_filter,
        trajectories,
        [*trims, "--out", output.trims],
        split,
        realism,
    ]
    return each_commands("gather_data", commands, "the number of data.actions")


def action_parts(name):
    """The per-action parts of the data table `name`, one per configured action."""
    return [layout.action_part(name, action) for action in config["data"]["actions"]]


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


def train_priority(batch):
    """The priority of a training job: that of the runs prediction and generation use if it
    trains one of them (their steps wait for it), else 0."""
    used = {*PREDICTION_RUNS.instance_patterns}
    return (
        JOB_PRIORITY["used_runs"] if any(AE_RUN_DIRS[i] in used for i in batch) else 0
    )


def training_runs(batch):
    """The TrainingRun records of the runs (positions in AE_RUNS) of one training job."""
    records = []
    for i in batch:
        run = AE_RUN_DIRS[i]
        model, _, metrics, history = (layout.ae_file(run, f) for f in AE_FILES)
        records.append(TrainingRun(RUN_PARAMETERS[run], model, metrics, history))
    return arguments.dump(records)


def train_settings():
    return json.dumps(
        {k: _AE_CFG[k] for k in ("epochs", "lr", "test_every", "adversarial")}
    )


def get_run_model(run):
    """model.pt of the autoencoder run `run` (a dict of all the run parameters)."""
    return layout.ae_file(get_run_dir(run), "model.pt")


def get_run_dir(run):
    """The directory part of the autoencoder run `run` (a dict of all the run parameters)."""
    key = tuple(sorted((name, str(value)) for name, value in run.items()))
    if key not in _RUN_DIR_OF:
        raise ValueError(f"the autoencoder run {run} is not trained by the grid")
    return _RUN_DIR_OF[key]


# ---------------------------------------------------------------- the per-run steps (runs.smk)

#: The data that every per-run command reads, and its options.
DATA_FILES = {
    "trajectories": layout.data_table("trajectories"),
    "split": layout.data_table("split"),
}
DATA_ARGUMENTS = [
    part for name, path in DATA_FILES.items() for part in (f"--{name}", path)
]


def replicate_arguments(replicate=None):
    """The data options of a step that draws its replicate's ProMP demonstrations
    (aepromp.split.replicate_split): the data, `--split-seed` and, for a space without an
    autoencoder run (the joint space, real motion), `--replicate`."""
    chosen = [] if replicate is None else ["--replicate", str(replicate)]
    return [*DATA_ARGUMENTS, "--split-seed", str(config["split"]["seed"]), *chosen]


def replicate_space(space, replicate):
    """The directory part of a space without an autoencoder run (joint, real) in a replicate,
    named like a run's: `joint/seed~0`."""
    return f"{space}/seed~{replicate}"


#: The longest command line of a job (Linux takes at most 128 KiB in one argument).
MAX_COMMAND_BYTES = 100_000


def each_commands(step, commands, lower):
    """`commands` (each a list of strings) as the JSON list that `aepromp each` takes, for a
    job of `step`; if they do not fit a command line, an error says to lower `lower` (the
    config key of the items per job, with its value)."""
    text = json.dumps(commands)
    if len(text) > MAX_COMMAND_BYTES:
        raise ValueError(
            f"a {step} job's commands take {len(text)} bytes, more than a command line"
            f" holds: lower {lower}"
        )
    return text


@dataclass(frozen=True)
class RunStep:
    """One per-run step of prediction or generation (rules `name`_000, `name`_001, ...): an
    `aepromp` command (`command`, its arguments) per item (a run directory, or a run and a
    baseline method), reading the item's `inputs` and writing its `outputs`. A job holds
    autoencoders.runs_per_job items, run one after the other by `aepromp each`: one Python
    and torch start-up a job, not a run (each command seeds itself: the tables do not
    depend on the batching). A step `together` runs one `command` of the job's items (a
    list): it reads what they share once. With a stacking `key`, the items of one key train
    together (aepromp.stacked_training): a job holds whole stacks (aepromp.grid.stacks).
    """

    name: str
    items: list
    inputs: Callable[[Any], list]
    outputs: Callable[[Any], list]
    command: Callable[[Any], list]
    threads: int
    resources: dict
    key: Callable[[Any], Any] | None = None
    together: bool = False
    #: the jobs' Snakemake priority (JOB_PRIORITY): the steps that the end of the run waits
    #: for most go first
    priority: int = 0

    def jobs(self):
        """(job number, items) of every job of the step."""
        size = _AE_CFG["runs_per_job"]
        if self.key is None:
            return list(enumerate(job_batches(self.items, size)))
        parts = stacks([self.key(item) for item in self.items], size)
        return [
            (job, [self.items[i] for i in positions])
            for job, positions in enumerate(packed(parts, size))
        ]

    def job_inputs(self, batch):
        """The files the items of a job read (with the data), once each."""
        files = [f for item in batch for f in self.inputs(item)]
        return list(dict.fromkeys([*files, *DATA_FILES.values()]))

    def job_outputs(self, batch):
        return [f for item in batch for f in self.outputs(item)]

    def job_commands(self, batch):
        """The JSON list of the job's commands for `aepromp each`."""
        commands = [self.command(batch)] if self.together else map(self.command, batch)
        return each_commands(
            self.name,
            list(commands),
            f"autoencoders.runs_per_job ({_AE_CFG['runs_per_job']})",
        )


def run_arguments(run):
    """`--run` (the run's parameters) of an autoencoder run directory."""
    return ["--run", json.dumps(RUN_PARAMETERS[run])]


def ae_model(run):
    return layout.ae_file(run, "model.pt")


# ---------------------------------------------------------------- movement prediction (prediction.smk)

_MAIN_RUN_DIRS = set(MAIN_RUNS.instance_patterns)


def scoring_arguments(*names):
    """The config sections ``names`` as `aepromp` arguments (:func:`section_arguments`)
    and the trajectories' frame rate `--fps` (align_trim.fps, of the velocity jump at the
    start of a prediction): the options of a step that scores predictions."""
    return [*section_arguments(*names), "--fps", str(config["align_trim"]["fps"])]


_CALIBRATED_RUN_DIRS = {*_MAIN_RUN_DIRS, *FUTURE_RUNS.instance_patterns}


def run_baselines(run, methods):
    """{method: model.pt} of the trained baselines `methods` in the space of `run` (none
    unless baselines.models has its model)."""
    if RUN_PARAMETERS[run]["model"] not in config["baselines"]["models"]:
        return {}
    return {m: layout.baseline_file(m, run, "model.pt") for m in methods}


def space_arguments(run, methods):
    """`--space` of a run: its autoencoder and its trained baselines `methods`."""
    space = SpaceFiles(ae_model(run), run_baselines(run, methods))
    return ["--space", arguments.dump_record(space)]


def predict_command(run, sweep=False):
    """`aepromp predict` in the space of an AE run: the protocol, with the noise model's
    candidates and, for the main and future runs (whose predictive distributions the
    figures and claims judge; the KL grid's are not), --calibrate; or the basis sweep.
    The primitives of `primitives.run` predict in the main setting's spaces, the ProMP
    alone in the others (config.yaml, primitives).
    """
    out = layout.prediction_part(run, "sweep" if sweep else "promp")
    command = ["predict", "--model", ae_model(run), *run_arguments(run)]
    command += ["--epochs", str(_AE_CFG["epochs"]), *replicate_arguments()]
    command += [*scoring_arguments("promp", "prediction"), "--out", out]
    command += ["--threads", str(config["prediction"]["threads"])]
    if sweep:
        return [*command, "--sweep"]
    if run in _MAIN_RUN_DIRS:
        command += section_arguments("primitives")
    calibrate = ["--calibrate"] if run in _CALIBRATED_RUN_DIRS else []
    return [*command, "--noise-out", layout.prediction_part(run, "noise"), *calibrate]


def baseline_outputs(item):
    run, method = item
    return [layout.baseline_file(method, run, f) for f in BASELINE_FILES]


def train_baseline_command(items):
    """`aepromp train-baseline` of (run, method) items of BASELINE_TRAINING, those of one
    method trained together."""
    records = []
    for run, method in items:
        model, _, history = baseline_outputs((run, method))
        records.append(
            BaselineTraining(method, ae_model(run), RUN_PARAMETERS[run], model, history)
        )
    command = [
        "train-baseline",
        "--baselines",
        arguments.dump(records),
        *DATA_ARGUMENTS,
    ]
    command += ["--settings", settings("baselines")]
    return [*command, "--threads", str(config["baselines"]["threads"])]


def predict_baselines_command(run):
    """`aepromp predict-baselines` in the space of a main run (PREDICTION_BASELINES: not the
    action-conditioned LSTM-3LR, whose predictor would need the action)."""
    command = ["predict-baselines", *space_arguments(run, PREDICTION_BASELINES)]
    command += [
        *run_arguments(run),
        "--epochs",
        str(_AE_CFG["epochs"]),
        *DATA_ARGUMENTS,
    ]
    command += scoring_arguments("prediction")
    command += ["--threads", str(config["prediction"]["threads"])]
    return [*command, "--out", layout.prediction_part(run, "baselines")]


def picture_strips():
    """The Strip records of every prediction picture whose action is configured, with the
    noise table of a space whose noise model the protocol chose (the joint space, the main
    and future runs)."""
    return [
        Strip(spec.id, action, label, *strip_files(run))
        for spec in FIGURES.values()
        if "prediction_pictures" in spec.tables
        and (action := figure_action(spec, config)) in config["data"]["actions"]
        for label, run in picture_runs(spec.params["variants"], config)
    ]


def strip_files(run):
    """model.pt of the run of a strip (None: the joint space) and its noise table, if the
    protocol chose its noise model (--calibrate)."""
    if run is None:
        joint = replicate_space("joint", config["prediction"]["pictures"]["seed"])
        return None, layout.prediction_part(joint, "noise")
    run_dir = get_run_dir(run)
    calibrated = run_dir in _CALIBRATED_RUN_DIRS
    noise = layout.prediction_part(run_dir, "noise") if calibrated else None
    return layout.ae_file(run_dir, "model.pt"), noise


def timed_spaces(runs, methods):
    """The SpaceFiles of the joint space and the `runs` (a Paramspace), each with its trained
    baselines of `methods` where baselines.models has its model."""
    return [SpaceFiles(None, {})] + [
        SpaceFiles(ae_model(run), run_baselines(run, methods))
        for run in runs.instance_patterns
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


def generation_outputs(run):
    return [layout.generation_part(run, name) for name in ("quality", "examples")]


def generate_command(runs):
    """`aepromp evaluate-generation` in the spaces of main or future runs, each with its
    trained generation baselines (GENERATION_BASELINES: LSTM-3LR and its action-conditioned
    variant)."""
    records = [
        GenerationRun(
            ae_model(run),
            run_baselines(run, GENERATION_BASELINES),
            RUN_PARAMETERS[run],
            *generation_outputs(run),
        )
        for run in runs
    ]
    return generation_arguments(
        ["--spaces", arguments.dump(records), *replicate_arguments()]
    )


def generation_arguments(source):
    """`aepromp evaluate-generation` of `source` (its arguments: --spaces and the
    GenerationRun records, or --real and its outputs, with the data options of
    replicate_arguments)."""
    command = ["evaluate-generation", *source]
    command += ["--classifier", layout.classifier_file("model.pt")]
    command += section_arguments("promp", "generation")
    return [*command, "--threads", str(config["generation"]["threads"])]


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
        spaces = [*MAIN_RUNS.instance_patterns, *replicate_spaces("joint", "real")]
    return [layout.generation_part(space, name) for space in spaces]


def replicate_spaces(*spaces):
    """The directory parts of `spaces` without an autoencoder run in every replicate."""
    return [replicate_space(space, r) for space in spaces for r in REPLICATES]


# ---------------------------------------------------------------- the per-run steps, listed (runs.smk)

#: (run, method) of every learned baseline: each method in the space of each main run whose
#: model baselines.models has.
BASELINE_TRAINING = [
    (run, method)
    for run in MAIN_RUNS.instance_patterns
    if RUN_PARAMETERS[run]["model"] in config["baselines"]["models"]
    for method in BASELINES
]
RUN_STEPS = [
    RunStep(
        "predict_ae",
        PREDICTION_RUNS.instance_patterns,
        lambda run: [ae_model(run)],
        lambda run: [layout.prediction_part(run, p) for p in ("promp", "noise")],
        predict_command,
        config["prediction"]["threads"],
        RESOURCES["small"],
        priority=JOB_PRIORITY["per_run"],
    ),
    RunStep(
        "sweep_ae",
        SWEEP_RUNS.instance_patterns,
        lambda run: [ae_model(run)],
        lambda run: [layout.prediction_part(run, "sweep")],
        lambda run: predict_command(run, sweep=True),
        config["prediction"]["threads"],
        RESOURCES["large"],
        priority=JOB_PRIORITY["per_run"],
    ),
    RunStep(
        "train_baseline",
        BASELINE_TRAINING,
        lambda item: [ae_model(item[0])],
        baseline_outputs,
        train_baseline_command,
        config["baselines"]["threads"],
        RESOURCES["train"],
        key=lambda item: item[1],
        together=True,
        priority=JOB_PRIORITY["train_baseline"],
    ),
    RunStep(
        "predict_baselines",
        MAIN_RUNS.instance_patterns,
        lambda run: [ae_model(run), *run_baselines(run, PREDICTION_BASELINES).values()],
        lambda run: [layout.prediction_part(run, "baselines")],
        predict_baselines_command,
        config["prediction"]["threads"],
        RESOURCES["small"],
        priority=JOB_PRIORITY["per_run"],
    ),
    RunStep(
        "generate_ae",
        [*MAIN_RUNS.instance_patterns, *FUTURE_RUNS.instance_patterns],
        lambda run: [
            ae_model(run),
            *run_baselines(run, GENERATION_BASELINES).values(),
            layout.classifier_file("model.pt"),
        ],
        generation_outputs,
        generate_command,
        config["generation"]["threads"],
        RESOURCES["small"],
        together=True,
        priority=JOB_PRIORITY["per_run"],
    ),
]
