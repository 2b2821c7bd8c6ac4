"""Display names and the text forms of numbers: how figures, captions and the prediction
pictures' labels name the models, spaces, methods and generators (the thesis' names).

A leaf of the package (nothing heavy is imported), so that the experiment design
(:mod:`aepromp.grid`), the caption facts (:mod:`aepromp.figures.facts`) and the plots
(:mod:`aepromp.plots`) share one set of names.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np
import pandas as pd

from .methods import METHODS

#: Autoencoder model ids in display order, with the names the thesis uses for them.
MODEL_NAMES: dict[str, str] = {
    "linear": "Linear AE",
    "rnn": "RNN AE",
    "lstm": "LSTM AE",
    "lstm_vae": "LSTM VAE",
    "lstm_ae_linear": "LSTM AE Linear",
    "lstm_vae_linear": "LSTM VAE Linear",
    "nlpca": "NLPCA",
    "graph": "Graph AE",
    "graph_fk": "Graph AE (FK)",
    "lstm_vae_action": "LSTM VAE per action",
    "linear_adv": "Linear AE (adversarial)",
}
#: Spaces in display order (the joint space first, then the autoencoders) and their names.
SPACE_NAMES: dict[str, str] = {"joint": "Joint space", **MODEL_NAMES}
#: Prediction methods in display order and their names (:data:`aepromp.methods.METHODS`).
METHOD_NAMES: dict[str, str] = {method: spec.name for method, spec in METHODS.items()}
#: ProMP basis functions in display order and their names.
BASIS_NAMES: dict[str, str] = {"gaussian": "Gaussian", "vonmises": "Von Mises"}
#: Kinds of generator in display order: the joint-space ProMP, the AE-ProMPs, the LSTM-3LR
#: baselines (without, then with the action input) and real motion.
GENERATOR_KINDS: tuple[str, ...] = ("joint", "promp", "lstm3lr", "lstm3lr_action", "real")
#: Generated-motion quality metrics (:data:`aepromp.generation.metrics.METRICS`) with their
#: panel titles and which direction is better.
METRIC_NAMES: dict[str, str] = {
    "fid": "FID",
    "kid": "KID",
    "kid_se": "KID standard error",
    "precision": "precision",
    "recall": "recall",
    "density": "density",
    "coverage": "coverage",
    "accuracy": "action recognition accuracy",
    "diversity": "diversity",
    "multimodality": "multimodality",
    "bone_length_deviation": "bone length deviation",
    "jerk": "jerk",
    "mean_speed": "mean joint speed",
    "range_of_motion": "range of motion",
    "hand_travel": "hand travel",
    "start_speed_ratio": "start speed ratio",
    "seated_share": "share of seated poses",
    "nearest_demo": "distance to the nearest demonstration",
    "nearest_test": "distance to the nearest test motion",
    "demo_ratio": "nearest demonstration / nearest test distance",
}
METRIC_BETTER: dict[str, str] = {
    "fid": "lower is better",
    "kid": "lower is better",
    "kid_se": "lower is more precise",
    "precision": "higher is better",
    "recall": "higher is better",
    "density": "closer to real is better",
    "coverage": "higher is better",
    "accuracy": "higher is better",
    "diversity": "closer to real is better",
    "multimodality": "closer to real is better",
    "bone_length_deviation": "lower is better",
    "jerk": "closer to real is better",
    "mean_speed": "closer to real is better",
    "range_of_motion": "closer to real is better",
    "hand_travel": "closer to real is better",
    "start_speed_ratio": "closer to real is better",
    "seated_share": "lower is better",
    "nearest_demo": "closer to real is better",
    "nearest_test": "lower is better",
    "demo_ratio": "closer to real is better",
}


def model_label(model: str) -> str:
    """Display name of a model id (the id itself if unknown)."""
    return MODEL_NAMES.get(model, model)


def space_label(space: str) -> str:
    """Display name of a space (``"joint"`` or an autoencoder model id)."""
    return SPACE_NAMES.get(space, space)


def method_label(method: str) -> str:
    """Display name of a prediction method."""
    return METHOD_NAMES.get(method, method)


def generator_kind(model: str) -> str:
    """The kind of generator (:data:`GENERATOR_KINDS`) of a ``model``."""
    return model if model in GENERATOR_KINDS else "promp"


def generator_label(model: str, space: str) -> str:
    """Display name of the generator (``model``, ``space``), e.g. ``"ProMP, LSTM VAE"``."""
    kind = generator_kind(model)
    if kind == "joint":
        return "joint-space ProMP"
    if kind == "real":
        return "real motion"
    return f"{method_label(kind)}, {model_label(space)}"


def distinct(values: Iterable) -> set:
    """The distinct ``values`` (of a column: its unique values, found without a Python loop
    over its rows)."""
    unique = getattr(values, "unique", None)
    return set(values if unique is None else unique())


def relabelled(values: pd.Series, label: Callable[[Any], Any]) -> pd.Series:
    """``values.map(label)``, with ``label`` called once per distinct value (a column of
    millions of rows has a handful)."""
    return values.map({value: label(value) for value in values.dropna().unique()})


def ordered(values: Iterable, known: Sequence) -> list:
    """The distinct ``values``: those in ``known`` in its order, then the rest sorted."""
    present = distinct(values)
    return [v for v in known if v in present] + sorted(present - set(known))


def generator_order(generators: Iterable[tuple[str, str]]) -> list[tuple[str, str]]:
    """The distinct (``model``, ``space``) pairs in display order: the joint-space ProMP,
    the AE-ProMPs, then the LSTM-3LR baselines, without and then with the action (each in
    :data:`MODEL_NAMES` order, unknown spaces sorted after them) and real motion last."""
    known = list(MODEL_NAMES)

    def key(generator: tuple[str, str]) -> tuple:
        model, space = generator
        place = known.index(space) if space in known else len(known)
        return GENERATOR_KINDS.index(generator_kind(model)), place, space, model

    return sorted({(str(m), str(s)) for m, s in generators}, key=key)


def number_text(value: object) -> str:
    """A config value as a caption or label shows it (``1e-6``, ``0.001``, ``16``, ``zeros``)."""
    if isinstance(value, float):
        return f"{value:g}".replace("e-0", "e-")
    return str(value)


def join(values: Iterable[object]) -> str:
    """``"a, b, c"``."""
    return ", ".join(str(v) for v in values)


def count_range(counts: pd.Series) -> str:
    """``"n"`` if all counts equal, else ``"min-max"``."""
    low, high = int(counts.min()), int(counts.max())
    return f"{low}" if low == high else f"{low}-{high}"


def count_text(counts: pd.Series, noun: str, plural: str = "") -> str:
    """``"3 seeds"``, ``"1 seed"`` or ``"2-3 seeds"`` from per-group counts."""
    number = count_range(counts)
    return f"{number} {noun}" if number == "1" else f"{number} {plural or noun + 's'}"


def seconds_text(seconds: float) -> str:
    """``"104 ms"`` below a second, ``"5.2 s"`` above; empty for NaN."""
    if not np.isfinite(seconds):
        return ""
    return f"{seconds * 1000:.3g} ms" if seconds < 1 else f"{seconds:.3g} s"
