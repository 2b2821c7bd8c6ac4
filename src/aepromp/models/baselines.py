"""Learned prediction baselines in an autoencoder's latent space (thesis section 4.4.4).

Both predict the next latent frame from the frames so far, are trained with teacher forcing
(the true frame is the next input) and predict by feeding their own outputs back
(:func:`rollout`):

- ``lstm3lr``: LSTM-3LR of Fragkiadaki et al., "Recurrent Network Models for Human
  Dynamics" (ICCV 2015): three stacked LSTM layers between an encoder and a decoder; here
  the frozen autoencoder is the encoder/decoder and a linear layer maps the top LSTM's
  state to the next latent frame.
- ``gru``: the residual GRU of Martinez et al., "On human motion prediction using
  recurrent neural networks" (CVPR 2017): one GRU layer whose linear output is added to
  the input frame, so it predicts the velocity; with zero output weights it is the zero
  velocity baseline.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import torch
from torch import Tensor, nn

from .autoencoders import positive_int
from .registry import BASELINES
from .store import load_module, save_module

#: ``step(frames (B, t, L), state) -> (next frames (B, t, L), state)``.
Step = Callable[[Tensor, object], tuple[Tensor, object]]


@dataclass(frozen=True)
class BaselineConfig:
    """A learned baseline: ``method`` (one of :data:`BASELINES`), the ``latent`` size of
    its space, the ``hidden`` size and the number of recurrent ``layers``."""

    method: str
    latent: int
    hidden: int = 128
    layers: int = 3

    def __post_init__(self) -> None:
        if self.method not in BASELINES:
            raise ValueError(f"method must be one of {BASELINES}, got {self.method!r}")
        for name in ("latent", "hidden", "layers"):
            object.__setattr__(self, name, positive_int(name, getattr(self, name)))


class NextFramePredictor(nn.Module):
    """A recurrent network over latent frames whose output at step t predicts frame t + 1."""

    def __init__(self, config: BaselineConfig, cell: type[nn.RNNBase], residual: bool) -> None:
        super().__init__()
        self.config = config
        self.residual = residual
        self.rnn = cell(config.latent, config.hidden, num_layers=config.layers, batch_first=True)
        self.head = nn.Linear(config.hidden, config.latent)

    def forward(self, frames: Tensor, state: object = None) -> tuple[Tensor, object]:
        """The predicted next frames ``(B, t, L)`` of ``frames`` ``(B, t, L)``, and the state."""
        hidden, state = self.rnn(frames, state)
        out = self.head(hidden)
        return (frames + out if self.residual else out), state

    def next_frame_loss(self, frames: Tensor) -> Tensor:
        """The teacher-forced loss of ``frames`` ``(B, T, L)``: the MSE of the predictions
        of frames ``1..T-1``, each from the true frames before it."""
        predicted, _ = self(frames[:, :-1])
        return torch.mean((predicted - frames[:, 1:]) ** 2)

    @torch.no_grad()
    def next_frame_mse(self, frames: Tensor) -> float:
        """:meth:`next_frame_loss` of ``frames`` in eval mode, without gradients."""
        self.eval()
        return float(self.next_frame_loss(frames))

    @torch.no_grad()
    def predict(self, observed: Tensor, n_steps: int) -> Tensor:
        """The ``n_steps`` frames after ``observed`` ``(B, k, L)``: :func:`rollout`."""
        return rollout(self, observed, n_steps)


def rollout(step: Step, observed: Tensor, n_steps: int) -> Tensor:
    """Frames ``(B, n_steps, L)`` that continue ``observed`` ``(B, k, L)``.

    ``step`` first reads all observed frames (its last output predicts frame ``k``); then
    each predicted frame is fed back as the next input.
    """
    if n_steps < 1:
        raise ValueError(f"n_steps must be >= 1, got {n_steps}")
    out, state = step(observed, None)
    frame = out[:, -1:]
    frames = [frame]
    for _ in range(n_steps - 1):
        frame, state = step(frame, state)
        frames.append(frame)
    return torch.cat(frames, dim=1)


def build_baseline(config: BaselineConfig) -> NextFramePredictor:
    """A freshly initialised baseline (weights from torch's global RNG)."""
    if config.method == "lstm3lr":
        return NextFramePredictor(config, nn.LSTM, residual=False)
    return NextFramePredictor(config, nn.GRU, residual=True)


def save_baseline(model: NextFramePredictor, path: str | Path) -> None:
    """Write the state dict to ``path`` (``model.pt``) and the config beside it (``model.json``)."""
    save_module(model, path)


def load_baseline(path: str | Path) -> NextFramePredictor:
    """The baseline saved by :func:`save_baseline` at ``path`` (its ``model.pt``), in eval mode."""
    return load_module(path, BaselineConfig, build_baseline)
