"""The generators of thesis section 4.5: each makes ``(n, T, 75)`` joint-space motion of one
action from a seed.

- an **AE-ProMP**: the ProMP fitted on the action's encoded demonstrations is sampled
  without conditioning (thesis: 7 Gaussian bases of width 0.05 in a latent space) and the
  samples are decoded;
- the **joint-space ProMP**: the same in the 75 coordinates (thesis: 25 bases, 0.001);
- **LSTM-3LR** (Fragkiadaki et al. 2015, the baseline of section 4.4.4): a first latent
  frame drawn from the Gaussian of the action's training encodings' first frames (the
  thesis "randomly initialised" it), then the model's own rollout, decoded.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import torch

from ..spaces import PrompSettings, Space
from ..split import motions_by_action

#: ``generate(n, seed) -> (n, T, 75)`` joint-space motion of one action.
Generator = Callable[[int, int], np.ndarray]


def generation_settings(
    promp: Mapping[str, Any], generation: Mapping[str, Any], space: str
) -> PrompSettings:
    """The ProMP of generation in ``space``: the ``promp`` config section with the basis of
    ``generation.promp`` (latent spaces) or ``generation.joint_promp`` (joint space)."""
    basis = generation["joint_promp" if space == "joint" else "promp"]
    return PrompSettings(**{**promp, **basis})


def promp_generator(space: Space, demos: np.ndarray, settings: PrompSettings) -> Generator:
    """Samples of the ProMP fitted on ``demos`` ``(N, T, 75)`` encoded in ``space``, decoded
    (thesis section 4.5: no conditioning, so every sample is a new motion)."""
    promp = settings.fit(space.encode(demos))
    n_frames = demos.shape[1]

    def sample(n: int, seed: int) -> np.ndarray:
        generator = torch.Generator().manual_seed(seed)
        latent = promp.sample(n, n_frames, generator=generator).numpy()
        return space.decode(latent)

    return sample


@dataclass(frozen=True)
class FirstFrames:
    """The Gaussian of the first latent frames of an action's training encodings, from
    which LSTM-3LR starts (thesis section 4.5: "the first frame was randomly initialized")."""

    mean: np.ndarray
    cov: np.ndarray

    @classmethod
    def of(cls, latent: np.ndarray) -> FirstFrames:
        """Fitted on latent trajectories ``(N, T, L)``, ``N >= 2`` (a small ridge keeps the
        covariance positive definite when ``N <= L``)."""
        if latent.ndim != 3 or len(latent) < 2:
            raise ValueError(f"expected >= 2 latent trajectories (N, T, L), got {latent.shape}")
        first = np.asarray(latent[:, 0], dtype=np.float64)
        cov = np.atleast_2d(np.cov(first, rowvar=False))
        ridge = 1e-6 * max(float(np.trace(cov)) / len(cov), 1e-12)
        return cls(first.mean(axis=0), cov + ridge * np.eye(len(cov)))

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """``n`` first frames ``(n, L)``."""
        factor = np.linalg.cholesky(self.cov)
        return self.mean + rng.standard_normal((n, len(self.mean))) @ factor.T


def rollout_generator(space: Space, model: Any, start: FirstFrames, n_frames: int) -> Generator:
    """LSTM-3LR generation: a first latent frame from ``start``, then ``model``'s rollout of
    ``n_frames - 1`` frames (:func:`aepromp.models.baselines.rollout`), decoded."""

    def sample(n: int, seed: int) -> np.ndarray:
        first = start.sample(n, np.random.default_rng(seed))[:, None]
        with torch.no_grad():
            observed = torch.as_tensor(first, dtype=torch.float32)
            rest = model.predict(observed, n_frames - 1).numpy()
        return space.decode(np.concatenate([first, rest], axis=1))

    return sample


def generators(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
    lstm3lr: Any = None,
) -> dict[str, dict[str, Generator]]:
    """Generator name (``space.name`` for the ProMP; ``lstm3lr`` when its trained model is
    given) -> action -> :data:`Generator`."""
    demos = motions_by_action(trajectories, split, "demos")
    settings = generation_settings(promp, generation, space.name)
    out = {space.name: {a: promp_generator(space, d, settings) for a, d in demos.items()}}
    if lstm3lr is not None:
        train = motions_by_action(trajectories, split, "train")
        n_frames = next(iter(demos.values())).shape[1]
        out["lstm3lr"] = {
            action: rollout_generator(space, lstm3lr, FirstFrames.of(space.encode(x)), n_frames)
            for action, x in train.items() if action in demos
        }  # fmt: skip
    return out


def sample_action(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
    action: str,
    n: int,
    seed: int,
) -> np.ndarray:
    """``n`` motions ``(n, T, 75)`` of ``action`` sampled with ``seed`` from the ProMP
    fitted on its demonstrations in ``space`` (``aepromp generate``)."""
    demos = motions_by_action(trajectories, split, "demos")
    if action not in demos:
        raise ValueError(f"action {action} has no ProMP demonstrations; the split has "
                         f"{', '.join(demos)}")  # fmt: skip
    settings = generation_settings(promp, generation, space.name)
    return promp_generator(space, demos[action], settings)(n, seed)
