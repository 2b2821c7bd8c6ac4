"""Training of the evaluation action classifier (:mod:`aepromp.models.classifier`).

The architecture is that of Guo et al. 2020 (Action2Motion): two GRU layers and a 30-d tanh
feature layer. Its training is not theirs to the letter: trained to 1.000 accuracy without a
held-out set, the classifier's tanh features saturate and every generator's FID looks alike.
So it is trained like this pipeline's learned baselines (:mod:`aepromp.early_stopping`):
cross-entropy with label smoothing (Szegedy et al., CVPR 2016) and dropout between the GRU
layers, Adam on shuffled mini-batches of whole sequences, stopped early on the
cross-entropy of held-out training performers (``split.validation_performers``; never the
test split) and the best epoch's weights kept.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import torch
from torch.nn import functional as nn_functional

from .early_stopping import EarlyStopping, fit_early_stopping
from .models.classifier import (
    ActionClassifier,
    ClassifierConfig,
    build_classifier,
    classifier_features,
    predicted_labels,
)
from .train import (
    TrainConfig,
    TrainResult,
    check_data,
    optimised_epoch,
    seeded_start,
    torch_threads,
)

#: A tanh feature with ``|f|`` above this counts as saturated (:func:`accuracy_rows`).
SATURATED = 0.99


@dataclass(frozen=True)
class Labelled:
    """Trajectories ``x`` ``(N, T, n_input)`` with class indices ``y`` ``(N,)``."""

    x: np.ndarray
    y: np.ndarray

    @classmethod
    def of(cls, motions: Mapping[str, np.ndarray], actions: list[str]) -> Labelled:
        """The motions of every action (action -> ``(n, T, 75)``) labelled by the position of
        the action in ``actions``; ValueError names an action the classes do not have."""
        unknown = sorted(set(motions) - set(actions))
        if unknown:
            raise ValueError(f"actions {unknown} are not classes of the classifier {actions}")
        x = np.concatenate([motions[a] for a in actions if a in motions])
        y = np.concatenate([np.full(len(motions[a]), i) for i, a in enumerate(actions)
                            if a in motions])  # fmt: skip
        return cls(x, y)


def _class_indices(labels: np.ndarray, n: int, n_classes: int) -> np.ndarray:
    """``labels`` as int64 if they are ``n`` integer class indices in ``[0, n_classes)``."""
    labels = np.asarray(labels)
    if labels.shape != (n,):
        raise ValueError(f"labels must be an ({n},) array, one per trajectory, got {labels.shape}")
    if not np.issubdtype(labels.dtype, np.integer):
        raise ValueError(f"labels must be integer class indices, got dtype {labels.dtype}")
    if labels.min() < 0 or labels.max() >= n_classes:
        raise ValueError(
            f"labels must lie in [0, {n_classes}), got values in [{labels.min()}, {labels.max()}]"
        )
    return labels.astype(np.int64)


def _tensors(name: str, data: Labelled, config: ClassifierConfig) -> tuple[torch.Tensor, ...]:
    """``data`` checked (shape, finite, labels) as float32 inputs and int64 targets."""
    check_data(name, data.x, config.n_input)
    if not np.isfinite(data.x).all():
        raise ValueError(f"{name} trajectories must be finite (no NaN or inf)")
    labels = _class_indices(data.y, len(data.x), config.n_classes)
    return torch.as_tensor(data.x, dtype=torch.float32), torch.as_tensor(labels)


def train_classifier(
    config: ClassifierConfig,
    train_cfg: TrainConfig,
    fit: Labelled,
    validation: Labelled,
    *,
    patience: int,
    label_smoothing: float,
    progress: bool | None = None,
) -> TrainResult:
    """Train a fresh action classifier on ``fit``: cross-entropy of the logits with
    ``label_smoothing``, Adam, shuffled mini-batches of whole sequences (``seq_len`` and
    ``kl_factor`` of ``train_cfg`` are not used), at most ``train_cfg.epochs`` epochs,
    stopped after ``patience`` epochs without a lower (unsmoothed) cross-entropy on
    ``validation`` and the best epoch's weights kept. Deterministic for ``train_cfg.seed``.

    The history holds per epoch ``train_loss`` (the smoothed loss of the batches),
    ``val_loss``, ``val_accuracy``, ``seconds`` and ``best_epoch``."""
    if not 0.0 <= label_smoothing < 1.0:
        raise ValueError(f"label_smoothing must be in [0, 1), got {label_smoothing!r}")
    x, y = _tensors("fit", fit, config)
    x_val, y_val = _tensors("validation", validation, config)
    with torch_threads(train_cfg.threads):
        model, optimizer, generator = seeded_start(lambda: build_classifier(config), train_cfg)

        def epoch() -> float:
            return _classifier_epoch(model, optimizer, x, y, train_cfg.batch_size, generator,
                                     label_smoothing)  # fmt: skip

        def held_out() -> dict[str, float]:
            with torch.no_grad():
                logits = model.eval()(x_val)
            loss = float(torch.nn.functional.cross_entropy(logits, y_val))
            return {"val_loss": loss, "val_accuracy": float((logits.argmax(1) == y_val).mean(
                dtype=torch.float64))}  # fmt: skip

        history = fit_early_stopping(model, epoch, held_out,
                                     EarlyStopping(train_cfg.epochs, patience),
                                     desc="classifier", progress=progress,
                                     names=("train_loss", "val_loss"))  # fmt: skip
    seconds = float(history["seconds"].sum())
    return TrainResult(model=model.eval(), history=history, metrics=pd.DataFrame(),
                       seconds=seconds)  # fmt: skip


def _classifier_epoch(
    model: ActionClassifier,
    optimizer: torch.optim.Optimizer,
    data: torch.Tensor,
    targets: torch.Tensor,
    batch_size: int,
    generator: torch.Generator,
    label_smoothing: float,
) -> float:
    """One pass over ``data``; returns the sample-weighted mean of the batches' smoothed
    cross-entropy."""
    model.train()
    smoothing = {"label_smoothing": label_smoothing}
    return optimised_epoch(
        len(data),
        batch_size,
        generator,
        optimizer,
        lambda i: nn_functional.cross_entropy(model(data[i]), targets[i], **smoothing),
    )


def classifier_config(
    settings: Mapping[str, Any], actions: list[str], n_input: int
) -> ClassifierConfig:
    """The :class:`ClassifierConfig` of the ``generation.classifier`` config section."""
    return ClassifierConfig(
        actions=tuple(actions), n_input=n_input, hidden=settings["hidden"],
        layers=settings["layers"], features=settings["features"], dropout=settings["dropout"],
        velocity_scale=settings["velocity_scale"],
    )  # fmt: skip


def train_action_classifier(
    parts: Mapping[str, Mapping[str, np.ndarray]], settings: Mapping[str, Any], threads: int = 1
) -> TrainResult:
    """The evaluation classifier of generated motion (``settings``: the
    ``generation.classifier`` config section) trained on ``parts["fit"]`` and stopped early
    on ``parts["validation"]`` (each action -> ``(n, T, 75)`` trajectories; the class order
    is the order of ``parts["fit"]``)."""
    actions = list(parts["fit"])
    fit, validation = (Labelled.of(parts[p], actions) for p in ("fit", "validation"))
    config = classifier_config(settings, actions, fit.x.shape[-1])
    train_cfg = TrainConfig(
        epochs=settings["max_epochs"], lr=settings["lr"], batch_size=settings["batch_size"],
        seq_len=fit.x.shape[1], seed=settings["seed"], threads=threads,
    )  # fmt: skip
    return train_classifier(config, train_cfg, fit, validation, patience=settings["patience"],
                            label_smoothing=settings["label_smoothing"])  # fmt: skip


def accuracy_rows(
    model: ActionClassifier, parts: Mapping[str, Mapping[str, np.ndarray]]
) -> pd.DataFrame:
    """Per split part (``fit``, ``validation``, ``test``): the classifier's ``accuracy``
    and the share of ``saturated`` features (``|f| > SATURATED``), with the motions ``n``:
    the rows of ``classifier_accuracy``."""
    actions = list(model.config.actions)
    rows = []
    for part, motions in parts.items():
        data = Labelled.of(motions, actions)
        hits = predicted_labels(model, data.x) == data.y
        saturated = np.abs(classifier_features(model, data.x)) > SATURATED
        rows += [(part, "accuracy", float(hits.mean()), len(hits)),
                 (part, "saturated", float(saturated.mean()), len(hits))]  # fmt: skip
    return pd.DataFrame(rows, columns=["part", "metric", "value", "n"])
