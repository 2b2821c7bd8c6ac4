"""The generators and their labels, generation quality and example tables, waving motions."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from aepromp.generation.metrics import METRICS
from aepromp.skeleton import N_JOINTS
from aepromp.tables import COORD_COLUMNS, GENERATION, GENERATION_EXAMPLES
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
    """The AE seeds of a generator: none (0) for the joint space and real motion."""
    return [0] if model in ("joint", "real") else [0, 1]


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
    return pd.DataFrame(records)[list(GENERATION.columns)]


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
