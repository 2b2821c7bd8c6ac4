"""Learned baselines in an autoencoder's latent space: of prediction (thesis section 4.4.4)
and generation (section 4.5).

All predict the next latent frame from the frames so far, are trained with teacher forcing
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
- ``lstm3lr_action``: LSTM-3LR whose input at every step is the latent frame concatenated
  with the one-hot of the action (not in the thesis, whose LSTM-3LR has no action input, so
  that an action classifier recognises its generated motion at chance by construction; ours,
  a generation baseline that knows which action to make). Its ``predict`` and
  ``next_frame_loss`` take the actions as class indices into ``config.actions``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import torch
from torch import Tensor, nn

from .autoencoders import action_names, positive_int
from .registry import ACTION_CONDITIONED, BASELINES
from .store import load_module, save_module

#: ``step(frames (B, t, L), state) -> (next frames (B, t, L), state)``.
Step = Callable[[Tensor, object], tuple[Tensor, object]]


@dataclass(frozen=True)
class BaselineConfig:
    """A learned baseline: ``method`` (one of :data:`BASELINES`), the ``latent`` size of
    its space, the ``hidden`` size and the number of recurrent ``layers``; for an
    action-conditioned method (:data:`ACTION_CONDITIONED`) the action ids ``actions`` in
    class-index order (at least one, unique; a list, as read from JSON, is stored as a
    tuple), for the others none. ``n_actions`` is their number (0: unconditioned)."""

    method: str
    latent: int
    hidden: int = 128
    layers: int = 3
    actions: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.method not in BASELINES:
            raise ValueError(f"method must be one of {BASELINES}, got {self.method!r}")
        for name in ("latent", "hidden", "layers"):
            object.__setattr__(self, name, positive_int(name, getattr(self, name)))
        actions = action_names(self.actions)
        conditioned = self.method in ACTION_CONDITIONED
        if conditioned and not actions:
            raise ValueError(f"method {self.method!r} is action-conditioned: actions must name"
                             " its actions in class-index order, got none")  # fmt: skip
        if not conditioned and actions:
            raise ValueError(f"method {self.method!r} has no action input: actions must be"
                             f" empty, got {actions!r}")  # fmt: skip
        object.__setattr__(self, "actions", actions)

    @property
    def n_actions(self) -> int:
        """The number of actions of the one-hot input (0: the method has none)."""
        return len(self.actions)

    def checked_indices(self, actions: object, n: int, name: str = "actions") -> Tensor | None:
        """``actions`` (``n`` integer class indices into :attr:`actions`: a tensor or an
        array) as a long tensor if the method is action-conditioned; None if it is not and
        they are None; else ValueError naming ``name``."""
        if not self.n_actions:
            if actions is not None:
                raise ValueError(f"{name}: {self.method} has no action input; give no actions")
            return None
        if actions is None:
            raise ValueError(f"{name}: {self.method} is action-conditioned; give the class index"
                             f" into {list(self.actions)} of every trajectory")  # fmt: skip
        indices = torch.as_tensor(actions)
        if tuple(indices.shape) != (n,) or indices.dtype.is_floating_point or indices.dtype in (
            torch.bool, torch.complex64, torch.complex128):  # fmt: skip
            raise ValueError(f"{name} must be ({n},) integer class indices, one per trajectory,"
                             f" got {indices.dtype} of shape {tuple(indices.shape)}")  # fmt: skip
        if n and not 0 <= int(indices.min()) <= int(indices.max()) < self.n_actions:
            raise ValueError(f"{name} must lie in [0, {self.n_actions}), got values in"
                             f" [{int(indices.min())}, {int(indices.max())}]")  # fmt: skip
        return indices.long()

    def action_indices(self, actions: Sequence[str]) -> Tensor:
        """The class indices ``(B,)`` (long) of the action ids ``actions``."""
        index = {action: i for i, action in enumerate(self.actions)}
        missing = sorted(set(actions) - set(index))
        if missing:
            raise ValueError(f"{self.method} was trained on the actions {list(self.actions)},"
                             f" not on {missing}")  # fmt: skip
        return torch.tensor([index[action] for action in actions], dtype=torch.long)


class NextFramePredictor(nn.Module):
    """A recurrent network over latent frames whose output at step t predicts frame t + 1;
    with ``config.n_actions`` its input at every step is the frame and the action's one-hot.

    ``actions`` (of :meth:`forward`, :meth:`next_frame_loss`, :meth:`predict`): the class
    indices ``(B,)`` (long, into ``config.actions``) of the trajectories; required by an
    action-conditioned baseline, rejected by the others (``ValueError``)."""

    def __init__(self, config: BaselineConfig, cell: type[nn.RNNBase], residual: bool) -> None:
        super().__init__()
        self.config = config
        self.residual = residual
        n_input = config.latent + config.n_actions
        self.rnn = cell(n_input, config.hidden, num_layers=config.layers, batch_first=True)
        self.head = nn.Linear(config.hidden, config.latent)

    def forward(
        self, frames: Tensor, state: object = None, actions: Tensor | None = None
    ) -> tuple[Tensor, object]:
        """The predicted next frames ``(B, t, L)`` of ``frames`` ``(B, t, L)``, and the state."""
        hidden, state = self.rnn(self._inputs(frames, actions), state)
        out = self.head(hidden)
        return (frames + out if self.residual else out), state

    def _inputs(self, frames: Tensor, actions: Tensor | None) -> Tensor:
        """``frames``, with the one-hot of ``actions`` appended to every frame if conditioned
        (:meth:`BaselineConfig.checked_indices`)."""
        indices = self.config.checked_indices(actions, len(frames))
        if indices is None:
            return frames
        one_hot = nn.functional.one_hot(indices, self.config.n_actions).to(frames.dtype)
        return torch.cat([frames, one_hot[:, None].expand(-1, frames.shape[1], -1)], dim=-1)

    def next_frame_loss(self, frames: Tensor, actions: Tensor | None = None) -> Tensor:
        """The teacher-forced loss of ``frames`` ``(B, T, L)``: the MSE of the predictions
        of frames ``1..T-1``, each from the true frames before it (and the actions)."""
        predicted, _ = self(frames[:, :-1], None, actions)
        return torch.mean((predicted - frames[:, 1:]) ** 2)

    @torch.no_grad()
    def next_frame_mse(self, frames: Tensor, actions: Tensor | None = None) -> float:
        """:meth:`next_frame_loss` of ``frames`` in eval mode, without gradients."""
        self.eval()
        return float(self.next_frame_loss(frames, actions))

    @torch.no_grad()
    def predict(self, observed: Tensor, n_steps: int, actions: Tensor | None = None) -> Tensor:
        """The ``n_steps`` frames after ``observed`` ``(B, k, L)``: :func:`rollout`, the
        one-hot of ``actions`` fed at every step."""

        def step(frames: Tensor, state: object) -> tuple[Tensor, object]:
            return self(frames, state, actions)

        return rollout(step, observed, n_steps)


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
    if config.method in ("lstm3lr", "lstm3lr_action"):
        return NextFramePredictor(config, nn.LSTM, residual=False)
    return NextFramePredictor(config, nn.GRU, residual=True)


def save_baseline(model: NextFramePredictor, path: str | Path) -> None:
    """Write the state dict to ``path`` (``model.pt``) and the config beside it (``model.json``)."""
    save_module(model, path)


def load_baseline(path: str | Path) -> NextFramePredictor:
    """The baseline saved by :func:`save_baseline` at ``path`` (its ``model.pt``), in eval mode."""
    return load_module(path, BaselineConfig, build_baseline)
