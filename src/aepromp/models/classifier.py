"""The action classifier that judges generated motion.

A GRU over the joint coordinates of each frame (25 joints x 3 = 75), as the evaluation
classifier of Guo et al., "Action2Motion: Conditioned Generation of 3D Human Motions"
(ACM Multimedia 2020) and Petrovich et al., "Action-Conditioned 3D Human Motion Synthesis
with Transformer VAE" (ACTOR, ICCV 2021): two GRU layers of 128 units, a 30-dimensional
tanh feature layer on the top layer's final hidden state, then a linear layer to the class
logits; optional dropout between the GRU layers and the joints' velocities beside their
positions as the GRU's input (its training: :mod:`aepromp.classifier_training`). Trained on
real motion, its recognition accuracy on generated motion and the statistics of its features
(FID, KID, precision and recall, diversity, multimodality) measure how realistic and
action-specific the generated motion is.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch import Tensor, nn

from .autoencoders import action_names, positive_int
from .store import load_module, save_module

#: Trajectories per forward pass of :func:`classifier_features` / :func:`predicted_labels`.
CHUNK = 256


@dataclass(frozen=True)
class ClassifierConfig:
    """An action classifier: the class names ``actions`` in class-index order (at least
    two, unique; a list, as read from JSON, is stored as a tuple), the ``n_input``
    coordinates per frame, the GRU's ``hidden`` size and ``layers``, the size of the tanh
    ``features`` layer, the ``dropout`` probability between GRU layers (in [0, 1); only
    with ``layers > 1``) and the ``velocity_scale``: > 0 feeds the GRU, beside each frame's
    coordinates, their difference to the previous frame times this factor (the frame rate:
    velocities in m/s; 0 for the first frame), 0 the coordinates alone."""

    actions: tuple[str, ...]
    n_input: int = 75
    hidden: int = 128
    layers: int = 2
    features: int = 30
    dropout: float = 0.0
    velocity_scale: float = 0.0

    def __post_init__(self) -> None:
        actions = action_names(self.actions, "class names")
        if len(actions) < 2:
            raise ValueError(f"actions must name at least 2 classes, got {actions!r}")
        object.__setattr__(self, "actions", actions)
        for name in ("n_input", "hidden", "layers", "features"):
            object.__setattr__(self, name, positive_int(name, getattr(self, name)))
        dropout = self.dropout
        if isinstance(dropout, bool) or not isinstance(dropout, int | float):
            raise ValueError(f"dropout must be a number in [0, 1), got {dropout!r}")
        if not 0.0 <= dropout < 1.0 or (dropout > 0 and self.layers == 1):
            raise ValueError(f"dropout must be in [0, 1) and 0 with one layer, got {dropout!r}"
                             f" with {self.layers} layer(s)")  # fmt: skip
        object.__setattr__(self, "dropout", float(dropout))
        scale = self.velocity_scale
        if isinstance(scale, bool) or not isinstance(scale, int | float) or not scale >= 0:
            raise ValueError(f"velocity_scale must be a number >= 0, got {scale!r}")
        object.__setattr__(self, "velocity_scale", float(scale))

    @property
    def n_classes(self) -> int:
        """The number of classes, ``len(actions)``."""
        return len(self.actions)


class ActionClassifier(nn.Module):
    """GRU -> tanh feature layer -> class logits, over trajectories ``(B, T, n_input)``."""

    def __init__(self, config: ClassifierConfig) -> None:
        super().__init__()
        self.config = config
        n_rnn = config.n_input * (2 if config.velocity_scale > 0 else 1)
        self.rnn = nn.GRU(n_rnn, config.hidden, num_layers=config.layers, batch_first=True,
                          dropout=config.dropout)  # fmt: skip
        self.embed = nn.Linear(config.hidden, config.features)
        self.head = nn.Linear(config.features, config.n_classes)

    def features(self, x: Tensor) -> Tensor:
        """The features ``(B, features)`` in (-1, 1) of trajectories ``x`` ``(B, T, n_input)``:
        tanh of a linear map of the top GRU layer's final hidden state (the GRU reads the
        coordinates and, with a ``velocity_scale``, their scaled frame differences)."""
        if self.config.velocity_scale > 0:
            velocity = torch.diff(x, dim=1, prepend=x[:, :1]) * self.config.velocity_scale
            x = torch.cat([x, velocity], dim=-1)
        _, state = self.rnn(x)
        return torch.tanh(self.embed(state[-1]))

    def forward(self, x: Tensor) -> Tensor:
        """The class logits ``(B, n_classes)`` of trajectories ``x`` ``(B, T, n_input)``."""
        return self.head(self.features(x))


def build_classifier(config: ClassifierConfig) -> ActionClassifier:
    """A freshly initialised classifier (weights from torch's global RNG)."""
    return ActionClassifier(config)


def save_classifier(model: ActionClassifier, path: str | Path) -> None:
    """Write the state dict to ``path`` (``model.pt``) and the config beside it (``model.json``)."""
    save_module(model, path)


def load_classifier(path: str | Path) -> ActionClassifier:
    """The classifier saved by :func:`save_classifier` at ``path`` (its ``model.pt``), in
    eval mode."""
    return load_module(path, ClassifierConfig, build_classifier)


def classifier_features(
    model: ActionClassifier, joints: np.ndarray, chunk: int = CHUNK
) -> np.ndarray:
    """The features ``(N, features)`` (float64) of trajectories ``joints`` ``(N, T, n_input)``."""
    return _apply(model.features, model, joints, chunk).numpy().astype(np.float64)


def predicted_labels(model: ActionClassifier, joints: np.ndarray, chunk: int = CHUNK) -> np.ndarray:
    """The predicted class indices ``(N,)`` (int64) of trajectories ``joints``
    ``(N, T, n_input)``: the arg max of the logits."""
    return _apply(model, model, joints, chunk).argmax(dim=1).numpy().astype(np.int64)


@torch.no_grad()
def feature_labels(model: ActionClassifier, features: np.ndarray) -> np.ndarray:
    """The predicted class indices ``(N,)`` (int64) of trajectories whose
    :func:`classifier_features` are ``features`` ``(N, features)``: the same as
    :func:`predicted_labels` of the trajectories, without running the GRU again."""
    logits = model.head(torch.as_tensor(features, dtype=torch.float32))
    return logits.argmax(dim=1).numpy().astype(np.int64)


@torch.no_grad()
def _apply(
    fn: Callable[[Tensor], Tensor], model: ActionClassifier, joints: np.ndarray, chunk: int
) -> Tensor:
    """``fn`` of ``joints`` in chunks of ``chunk`` trajectories, ``model`` in eval mode."""
    n_input = model.config.n_input
    joints = np.asarray(joints)
    if joints.ndim != 3 or joints.shape[-1] != n_input or 0 in joints.shape:
        raise ValueError(f"joints must be a non-empty (N, T, {n_input}) array, got {joints.shape}")
    chunk = positive_int("chunk", chunk)
    data = torch.as_tensor(joints, dtype=torch.float32)
    training = model.training
    model.eval()
    try:
        return torch.cat([fn(data[i : i + chunk]) for i in range(0, len(data), chunk)])
    finally:
        model.train(training)
