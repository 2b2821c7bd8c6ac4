"""The generators and their labels, generation quality and example tables, waving motions."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import torch

from aepromp.generation.experiments import with_intervals
from aepromp.generation.metrics import METRICS
from aepromp.generation.sensitivity import EXPECTED
from aepromp.models.classifier import ClassifierConfig, build_classifier
from aepromp.skeleton import N_JOINTS
from aepromp.tables import COORD_COLUMNS, GENERATION_EXAMPLES, GENERATION_PART
from conftest import pose

# (model, space) of every kind of generator, in display order, and their names
GENERATORS = [
    ("joint", "joint"),
    ("linear", "linear"),
    ("lstm_vae", "lstm_vae"),
    ("lstm3lr", "linear"),
    ("lstm3lr", "lstm_vae"),
    ("real", "real"),
]
LABELS = [
    "joint-space ProMP",
    "ProMP, Linear AE",
    "ProMP, LSTM VAE",
    "LSTM-3LR, Linear AE",
    "LSTM-3LR, LSTM VAE",
    "real motion",
]


# ---------------------------------------------------------------- the generation figures' tables

N_FRAMES = 50


def motion(n_frames: int = N_FRAMES, seed: int = 0) -> np.ndarray:
    """A standing skeleton ``(T, 25, 3)`` (joints spread over 1.7 m) swaying a little."""
    rng = np.random.default_rng(seed)
    pose = rng.normal(0, 0.2, (N_JOINTS, 3)) + [0, 0.9, 3.0]
    sway = 0.05 * np.sin(np.linspace(0, 2 * np.pi, n_frames))[:, None, None]
    return pose + sway * [1.0, 0.0, 0.0]


def seeds(model: str) -> list[int]:
    """The AE seeds of a generator: the replicates, the joint space's and real motion's too."""
    return [0, 1]


def quality_table(
    metrics=METRICS, generation_seeds=(0, 1), seed=0, generators=GENERATORS
) -> pd.DataFrame:
    """``generation`` rows of every generator, AE seed, generation seed and metric, of the
    whole set (``all``) and of one action."""
    rng = np.random.default_rng(seed)
    records = [
        {"model": model, "space": space, "seed": s, "generation_seed": g, "action": action,
         "metric": metric, "value": float(rng.lognormal(0, 0.5)), "n": 100}
        for (model, space), metric, g, action in itertools.product(
            generators, metrics, generation_seeds, ("all", "A007")
        )
        for s in seeds(model)
    ]  # fmt: skip
    return with_intervals(pd.DataFrame(records)[list(GENERATION_PART.columns)])


def accuracy_table(validation: float = 0.97, test: float = 0.95) -> pd.DataFrame:
    """``classifier_accuracy`` rows of the three split parts."""
    rows = [(part, metric, value, 40) for part, accuracy in
            (("fit", 1.0), ("validation", validation), ("test", test))
            for metric, value in (("accuracy", accuracy), ("saturated", 0.1))]  # fmt: skip
    return pd.DataFrame(rows, columns=["part", "metric", "value", "n"])


def sensitivity_rows(strengths=(0.0, 0.5, 1.0), seeds=(0, 1, 2)) -> pd.DataFrame:
    """``metric_sensitivity`` rows of every corruption of :data:`EXPECTED` and metric: the
    expected direction times the strength (plus seed noise), except FID under joint noise,
    which stays flat."""
    rng = np.random.default_rng(0)
    rows = []
    for corruption, expected in EXPECTED.items():
        for metric in METRICS:
            for strength, seed in itertools.product(strengths, seeds):
                direction = expected.get(metric, 0)
                if (corruption, metric) == ("joint_noise", "fid"):
                    direction = 0
                row = {"corruption": corruption, "strength": strength, "n": 5,
                       "generation_seed": seed, "metric": metric}  # fmt: skip
                rows.append({**row, "value": 1 + direction * strength + 0.01 * rng.normal()})
    return pd.DataFrame(rows)


def examples_table(actions=("A007", "A008"), samples=2, generators=GENERATORS) -> pd.DataFrame:
    """``generation_examples`` rows: per generator, AE seed, action and sample a motion."""
    frames = []
    for (model, space), action, sample in itertools.product(generators, actions, range(samples)):
        for s in seeds(model):
            coords = motion(seed=sample + 10 * s).reshape(N_FRAMES, -1)
            part = pd.DataFrame(coords, columns=COORD_COLUMNS)
            ids = {"model": model, "space": space, "seed": s, "action": action, "sample": sample,
                   "frame": np.arange(N_FRAMES)}  # fmt: skip
            frames.append(part.assign(**ids))
    return pd.concat(frames, ignore_index=True)[list(GENERATION_EXAMPLES.columns)]


# ---------------------------------------------------------------- the generators' motions

T = 20


def waving(n: int, amplitude: float, rng: np.random.Generator, noise: float = 0.0) -> np.ndarray:
    """``n`` motions ``(n, T, 75)``: the standing pose translated along x by a sine."""
    t = np.linspace(0.0, 1.0, T)
    shift = amplitude * np.sin(2 * np.pi * t)[None, :] + noise * rng.standard_normal((n, T))
    joints = pose()[None, None] + shift[..., None, None] * np.array([1.0, 0.0, 0.0])
    return joints.reshape(n, T, -1)


# ---------------------------------------------------------------- a data set of performers

QUALITY = {"n_samples": 6, "seeds": [0, 1], "n_examples": 1, "diversity_pairs": 200,
           "multimodality_pairs": 20, "nearest_k": 2, "fps": 30.0, "seated_ratio": 0.7}  # fmt: skip
ACTIONS = ("A001", "A007")
AMPLITUDE = {"A001": 0.1, "A007": 0.3}
TEST_PERFORMERS = (3, 4, 5, 6, 7, 8)


def classifier():
    torch.manual_seed(0)
    return build_classifier(ClassifierConfig(actions=ACTIONS, hidden=8, features=4))


def data() -> tuple[pd.DataFrame, pd.DataFrame]:
    """Trajectories and split: per action, performers 1-2 train (ProMP demonstrations),
    3-8 test, two recordings each; every motion shifted along z by its performer's number
    (cm), so that a motion tells its performer."""
    rng = np.random.default_rng(4)
    frames, rows = [], []
    for action in ACTIONS:
        for performer in range(1, 9):
            for replication in (1, 2):
                sample_id = f"S001C001P{performer:03d}R{replication:03d}{action}"
                motion = waving(1, AMPLITUDE[action], rng, 0.01)[0]
                motion = motion + np.tile([0.0, 0.0, 0.01 * performer], 25)
                part = pd.DataFrame(motion.astype(np.float32), columns=COORD_COLUMNS)
                frames.append(part.assign(sample_id=sample_id, frame=np.arange(T)))
                rows.append({"sample_id": sample_id, "action": action, "performer": performer,
                             "split": "train" if performer < 3 else "test", "validation": False,
                             "promp_demo": performer < 3})  # fmt: skip
    return pd.concat(frames, ignore_index=True), pd.DataFrame(rows)


def performers_of(motion: np.ndarray) -> set[int]:
    """The performers of motions ``(n, T, 75)`` or ``(n, T, 25, 3)`` of :func:`data` (the z
    shift of their first joint)."""
    z = np.asarray(motion).reshape(len(motion), T, -1)[:, 0, 2] - pose()[0, 2]
    return set(np.round(100 * z).astype(int).tolist())
