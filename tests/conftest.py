"""Shared test helpers: test skeletons built from bone offsets, and the command-line chain on
tiny files (without Snakemake).

The fixtures below call every ``aepromp`` command in-process, each on the outputs of the one
before, as the pipeline's rules do: a tiny synthetic data set (two actions, three performers),
one recurrent and one latent-2 autoencoder trained for an epoch, the prediction protocol and
its baselines, the classifier and generation. The test modules of :mod:`aepromp.cli`
(``test_cli_*.py``) check what each command wrote.
"""

from __future__ import annotations

import functools
import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import yaml

from aepromp import arguments, cli
from aepromp.arguments import BaselineTraining, GenerationRun, SpaceFiles, Strip, TrainingRun
from aepromp.skeleton import BONES, JOINT_NAMES, N_JOINTS

ROOT = Path(__file__).resolve().parents[1]
#: The xdist group of tests/test_pipeline.py: the longest tests (one Snakemake run of
#: config/test.yaml), run first so that the other worker runs the unit tests beside them.
PIPELINE_GROUP = "pipeline"


#: The niceness a pytest-xdist worker takes on once it runs a unit test: the pipeline's
#: Snakemake jobs, started by the other worker, get the CPU first (the pipeline is the
#: suite's longest path; the unit tests fill the CPU it leaves and finish with both workers).
UNIT_TEST_NICENESS = 10


#: The xdist group of the test modules of the command line (``test_cli_*.py``): one worker
#: builds the command-line chain of the session fixtures below, not both.
CLI_GROUP = "cli"


def _group(item: pytest.Item) -> str | None:
    marker = item.get_closest_marker("xdist_group")
    return marker.args[0] if marker else None


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """The tests of :data:`PIPELINE_GROUP` first, the others in their order."""
    items.sort(key=lambda item: _group(item) != PIPELINE_GROUP)


@functools.cache
def _yield_the_cpu() -> None:
    os.nice(UNIT_TEST_NICENESS)


@pytest.fixture(autouse=True)
def _unit_tests_yield_to_the_pipeline(request: pytest.FixtureRequest) -> None:
    """Under pytest-xdist, lower this worker's priority before its first unit test."""
    if "PYTEST_XDIST_WORKER" in os.environ and _group(request.node) != PIPELINE_GROUP:
        _yield_the_cpu()


# ---------------------------------------------------------------- test skeletons

#: Child -> offset from its parent (m) of a standing performer, arms hanging (x to the
#: performer's left, y up, z forward).
STANDING = {
    "spine_mid": (0.0, 0.25, 0.0),
    "spine_shoulder": (0.0, 0.2, 0.0),
    "neck": (0.0, 0.07, 0.0),
    "head": (0.0, 0.1, 0.0),
    "shoulder_left": (0.15, 0.0, 0.0),
    "elbow_left": (0.0, -0.25, 0.0),
    "wrist_left": (0.0, -0.22, 0.0),
    "hand_left": (0.0, -0.07, 0.0),
    "hand_tip_left": (0.0, -0.06, 0.0),
    "thumb_left": (0.0, -0.04, 0.03),
    "hip_left": (0.08, -0.05, 0.0),
    "knee_left": (0.0, -0.4, 0.0),
    "ankle_left": (0.0, -0.38, 0.0),
    "foot_left": (0.0, -0.04, 0.1),
}
STANDING |= {
    k.replace("_left", "_right"): (-x, y, z) for k, (x, y, z) in STANDING.items() if "left" in k
}
#: Seated: thighs horizontal, pointing forward.
SEATED = STANDING | {"knee_left": (0.0, 0.0, 0.4), "knee_right": (0.0, 0.0, 0.4)}


def pose(
    offsets: dict[str, tuple[float, float, float]] = STANDING,
    root: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> np.ndarray:
    """(25, 3) joints from child ``offsets``, spine_base at ``root`` (BONES is root-first)."""
    joints = np.zeros((N_JOINTS, 3))
    joints[0] = root
    for parent, child in BONES:
        joints[child] = joints[parent] + np.array(offsets[JOINT_NAMES[child]])
    return joints


# ---------------------------------------------------------------- the command-line chain

ACTIONS = ["A007", "A038"]
SYNTHETIC = {"seed": 11, "n_performers": 4, "n_replications": 2, "cameras": [1, 2],
             "keep_fraction": 1.0, "fault_rate": 0.0}  # fmt: skip
SPLIT = {"train_performers": [1, 2], "validation_performers": [2], "n_promp_demos": 2, "seed": 0}
RUN = {"model": "lstm", "latent": 4, "hidden": 8, "batch_size": 10, "seq_len": 50,
       "kl_factor": 1e-6, "init_state": "random", "seed": 0}  # fmt: skip
LATENT2D_RUN = {**RUN, "model": "linear", "latent": 2, "init_state": "zeros"}
PREDICTION = {
    "observed": [0.08, 0.6], "n_samples": 2, "seed": 0, "divergence_m": 5.0, "threads": 1,
    "calibration": {"shrinkage": [1e-3, 0.1], "noise_scale": [1, 100]},
    "sweep": {"seed": 0, "n_samples": 1, "basis": ["gaussian"], "n_basis": [5, 25],
              "width": [1e-3]},
    "timing": {"seed": 0, "warmup": 1, "repeats": 2, "reference_repeats": 0},
    "pictures": {"seed": 0, "observed": 0.08, "sample_seed": 0, "kl_factors": [0],
                 "repeats": 1},
}  # fmt: skip
BASELINES = {"models": ["lstm"], "lstm3lr": {"hidden": 4, "layers": 1},
             "gru": {"hidden": 4, "layers": 1}, "lstm3lr_action": {"hidden": 4, "layers": 1},
             "max_epochs": 2, "patience": 1, "lr": 0.01, "batch_size": 8,
             "threads": 1}  # fmt: skip


def shipped(name: str = "config.yaml") -> dict:
    """A shipped config file as written (no defaults filled)."""
    return yaml.safe_load((ROOT / "config" / name).read_text(encoding="utf-8"))


def run(*argv: object) -> None:
    """``aepromp ARGV`` in-process; fails the test with the exit code if it fails."""
    code = cli.main([str(arg) for arg in argv])
    assert code == 0, f"aepromp {' '.join(map(str, argv))} exited with {code}"


def as_json(value: object) -> str:
    return json.dumps(value, sort_keys=True)


@dataclass
class Files:
    """The files the command-line chain wrote, by name."""

    root: Path
    paths: dict[str, Path] = field(default_factory=dict)

    def __getitem__(self, name: str) -> Path:
        return self.paths[name]

    def add(self, name: str, relative: str) -> Path:
        self.paths[name] = self.root / relative
        return self.paths[name]


def _action_part(files: Files, action: str, name: str) -> Path:
    """``<name>/<action>.parquet``, named ``<name>_<action>`` among the files."""
    return files.add(f"{name}_{action}", f"{name}/{action}.parquet")


def data_chain(files: Files, skeletons: Path, missing: Path) -> None:
    """The data commands from ingest to split on the .skeleton files of ``skeletons``, as the
    pipeline runs them: filter and align-trim once per action, their parts gathered."""
    config = shipped()
    run("ingest", skeletons, "--actions", *ACTIONS, "--source", "synthetic",
        "--samples", files.add("samples", "samples.parquet"),
        "--frames", files.root / "frames/{action}.parquet")  # fmt: skip
    settings = as_json({**config["filter"], "reference_frames": 5})
    for action in ACTIONS:  # one filter and one align-trim job per action, as in the pipeline
        part = functools.partial(_action_part, files, action)
        run("filter", "--samples", files["samples"], "--action", action,
            "--frames", part("frames"), "--missing-list", missing,
            "--exclusions", ROOT / "config/exclusions.tsv", "--settings", settings,
            "--report", part("report"), "--kept", part("kept"),
            "--dropped-bodies", part("dropped"))  # fmt: skip
        run("align-trim", "--kept", files[f"kept_{action}"],
            "--settings", as_json(config["align_trim"]),
            "--trajectories", part("trajectories"), "--trims", part("trims"))  # fmt: skip
    run("gather-filter", "--samples", files["samples"], "--missing-list", missing,
        "--settings", settings, "--reports", *(files[f"report_{a}"] for a in ACTIONS),
        "--dropped-bodies", *(files[f"dropped_{a}"] for a in ACTIONS),
        "--report", files.add("report", "filter_report.parquet"),
        "--dropped-bodies-out", files.add("dropped", "dropped_bodies.parquet"),
        "--summary", files.add("summary", "filter_summary.parquet"))  # fmt: skip
    run("gather-parts", *(files[f"trajectories_{a}"] for a in ACTIONS), "--table", "trajectories",
        "--by", "sample_id", "frame",
        "--out", files.add("trajectories", "data/trajectories.parquet"))  # fmt: skip
    run("gather-parts", *(files[f"trims_{a}"] for a in ACTIONS), "--table", "trims",
        "--out", files.add("trims", "trims.parquet"))  # fmt: skip
    run("split", "--report", files["report"], "--trims", files["trims"], "--settings",
        as_json(SPLIT), "--out", files.add("split", "data/split.parquet"))  # fmt: skip


@pytest.fixture(scope="session")
def cli_data(tmp_path_factory: pytest.TempPathFactory) -> Files:
    """The data commands: synthesize, ingest, filter and align-trim per action, gather-filter,
    gather-parts, split, data-realism."""
    files = Files(tmp_path_factory.mktemp("cli"))
    config = shipped()
    skeletons = files.add("skeletons", "skeletons")
    run("synthesize", skeletons, "--settings", as_json(SYNTHETIC), "--actions", *ACTIONS,
        "--missing-list", files.add("missing", "missing.txt"),
        "--manifest", files.add("manifest", "manifest.parquet"))  # fmt: skip
    data_chain(files, skeletons, files["missing"])
    run("data-realism", "--kept", *(files[f"kept_{a}"] for a in ACTIONS),
        "--report", files["report"],
        "--reference", as_json(config["realism"]["reference"]), "--fps", 30,
        "--out", files.add("realism", "data_realism.parquet"))  # fmt: skip
    return files


def data_arguments(files: Files) -> list[object]:
    return ["--trajectories", files["trajectories"], "--split", files["split"]]


def replicate_arguments(files: Files, replicate: int | None = None) -> list[object]:
    """The data options of a step that draws its replicate's ProMP demonstrations: the
    shipped test config's split seed and, for a space without a run, ``--replicate``."""
    chosen = [] if replicate is None else ["--replicate", replicate]
    return [*data_arguments(files), "--split-seed", shipped("test.yaml")["split"]["seed"], *chosen]


@pytest.fixture(scope="session")
def cli_ae(cli_data: Files) -> Files:
    """The autoencoder commands: train-ae (one job of a recurrent and a latent-2 run),
    gather-ae, encode-latent2d."""
    files = cli_data
    runs = [
        TrainingRun({k: str(v) for k, v in params.items()},
                    str(files.add(f"{name}_model", f"{name}/model.pt")),
                    str(files.add(f"{name}_metrics", f"{name}/metrics.parquet")),
                    str(files.add(f"{name}_history", f"{name}/history.parquet")))
        for name, params in (("ae", RUN), ("ae2d", LATENT2D_RUN))
    ]  # fmt: skip
    run("train-ae", *data_arguments(files), "--runs", arguments.dump(runs),
        "--settings", as_json({"epochs": 1, "lr": 0.01, "test_every": 1}))  # fmt: skip
    run("gather-ae", files["ae_metrics"], files["ae2d_metrics"],
        "--settings", as_json(shipped("test.yaml")["autoencoders"]),
        "--grid", files.add("ae_grid", "ae_grid.parquet"),
        "--runs", files.add("ae_runs", "ae_runs.parquet"))  # fmt: skip
    run(
        "encode-latent2d",
        files["ae2d_model"],
        *data_arguments(files),
        "--actions",
        "A038",
        "--n-trajectories",
        2,
        "--out",
        files.add("latent2d", "ae_latent2d.parquet"),
    )
    return files


@pytest.fixture(scope="session")
def cli_prediction(cli_ae: Files) -> Files:
    """The prediction commands: predict (AE, sweep, joint), train-baseline, predict-baselines,
    gather-prediction, predict-pictures, time-prediction."""
    files = cli_ae
    promp = as_json(shipped()["promp"])
    run_json = as_json({k: str(v) for k, v in RUN.items()})
    sections = ["--promp", promp, "--prediction", as_json(PREDICTION)]
    common = [*replicate_arguments(files), *sections]
    fps = ["--fps", 30]
    primitives = ["--primitives", as_json(shipped()["primitives"])]
    run("predict", "--model", files["ae_model"], "--run", run_json, "--epochs", 1, *common, *fps,
        *primitives, "--out", files.add("promp", "prediction/ae/promp.parquet"), "--calibrate",
        "--noise-out", files.add("noise", "prediction/ae/noise.parquet"))  # fmt: skip
    run("predict", "--model", files["ae_model"], "--run", run_json, "--epochs", 1, *common, *fps,
        "--sweep", "--out", files.add("sweep", "prediction/ae/sweep.parquet"))  # fmt: skip
    run("predict", *replicate_arguments(files, RUN["seed"]), *sections, *fps, "--experiment",
        "main", "--out", files.add("joint", "prediction/joint/promp.parquet"))  # fmt: skip
    baselines = {}
    for method in ("lstm3lr", "gru", "lstm3lr_action"):
        baselines[method] = str(files.add(method, f"baselines/{method}/model.pt"))
        history = files.add(f"{method}_history", f"baselines/{method}/history.parquet")
        record = BaselineTraining(method, str(files["ae_model"]), json.loads(run_json),
                                  baselines[method], str(history))  # fmt: skip
        run("train-baseline", "--baselines", arguments.dump([record]), *data_arguments(files),
            "--settings", as_json(BASELINES))  # fmt: skip
    # the prediction baselines (the action-conditioned LSTM-3LR generates only)
    space = SpaceFiles(str(files["ae_model"]), {m: baselines[m] for m in ("lstm3lr", "gru")})
    run("predict-baselines", "--space", arguments.dump_record(space), "--run", run_json,
        "--epochs", 1, *data_arguments(files), "--prediction", as_json(PREDICTION), *fps,
        "--out", files.add("baselines", "prediction/ae/baselines.parquet"))  # fmt: skip
    run(
        "gather-prediction",
        files["promp"],
        files["sweep"],
        files["joint"],
        files["baselines"],
        "--runs",
        files["ae_runs"],
        "--out",
        files.add("prediction", "prediction.parquet"),
    )
    strips = [Strip("fig4_16", "A007", "joint-space ProMP", None),
              Strip("fig4_16", "A007", "LSTM AE", str(files["ae_model"]))]  # fmt: skip
    run("predict-pictures", "--strips", arguments.dump(strips), *replicate_arguments(files),
        "--promp", promp, "--prediction", as_json(PREDICTION),
        "--out", files.add("pictures", "prediction_pictures.parquet"))  # fmt: skip
    run("time-prediction", "--spaces", arguments.dump([SpaceFiles(None, {}), space]), *common,
        "--out", files.add("prediction_timing", "prediction_timing.parquet"))  # fmt: skip
    return files


@pytest.fixture(scope="session")
def cli_generation(cli_prediction: Files) -> Files:
    """The generation commands: train-classifier, evaluate-generation (an AE space with its
    LSTM-3LR with and without the action, the joint space, real motion), gather-generation,
    metric-sensitivity, time-generation."""
    files = cli_prediction
    config = shipped()
    generation = {**config["generation"], "n_samples": 4, "seeds": [0, 1], "nearest_k": 2,
                  "timing": {"seed": 0, "warmup": 1, "repeats": 2}}  # fmt: skip
    classifier = {**config["generation"]["classifier"], "hidden": 8, "layers": 1, "dropout": 0.0,
                  "max_epochs": 2}  # fmt: skip
    run("train-classifier", *data_arguments(files), "--settings", as_json(classifier),
        "--out", files.add("classifier", "classifier/model.pt"),
        "--history", files.add("classifier_history", "classifier/history.parquet"),
        "--accuracy", files.add("classifier_accuracy", "classifier/accuracy.parquet"))  # fmt: skip
    sections = ["--promp", as_json(config["promp"]), "--generation", as_json(generation)]
    common = ["--classifier", files["classifier"], *replicate_arguments(files, RUN["seed"]),
              *sections]  # fmt: skip
    generating = {m: str(files[m]) for m in ("lstm3lr", "lstm3lr_action")}
    jobs = ("ae", "joint", "real")
    outputs = {name: [str(files.add(f"{name}_{part}", f"generation/{name}/{part}.parquet"))
                      for part in ("quality", "examples")] for name in jobs}  # fmt: skip
    # the AE space and the joint space in one command (their reference motion measured once)
    spaces = [GenerationRun(str(files["ae_model"]), generating, {k: str(v) for k, v in RUN.items()},
                            *outputs["ae"]),
              GenerationRun(None, {}, None, *outputs["joint"])]  # fmt: skip
    run("evaluate-generation", "--spaces", arguments.dump(spaces), *common)
    run("evaluate-generation", "--real", *common, "--quality", outputs["real"][0],
        "--examples", outputs["real"][1])  # fmt: skip
    run("gather-generation", "--quality", *(files[f"{n}_quality"] for n in jobs),
        "--examples", *(files[f"{n}_examples"] for n in jobs),
        "--out", files.add("generation", "generation.parquet"), "--out-examples",
        files.add("generation_examples", "generation_examples.parquet"))  # fmt: skip
    run("metric-sensitivity", "--classifier", files["classifier"], *data_arguments(files),
        "--generation", as_json(generation),
        "--out", files.add("metric_sensitivity", "metric_sensitivity.parquet"))  # fmt: skip
    space = SpaceFiles(str(files["ae_model"]), generating)
    run("time-generation", "--spaces", arguments.dump([SpaceFiles(None, {}), space]),
        *replicate_arguments(files), *sections,
        "--out", files.add("generation_timing", "generation_timing.parquet"))  # fmt: skip
    return files


# ---------------------------------------------------------------- figures


@pytest.fixture
def close_figures():
    """Close every matplotlib figure after the test (the plot and figure tests use it with
    ``pytestmark = pytest.mark.usefixtures("close_figures")``)."""
    import matplotlib.pyplot as plt

    yield
    plt.close("all")
