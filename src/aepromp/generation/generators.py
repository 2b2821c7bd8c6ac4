"""The generators of thesis section 4.5: each makes ``(n, T, 75)`` joint-space motion of one
action from a seed.

- an **AE-ProMP**: the ProMP fitted on the action's encoded demonstrations is sampled
  without conditioning (thesis: 7 Gaussian bases of width 0.05 in a latent space) and the
  samples are decoded;
- the **joint-space ProMP**: the same in the 75 coordinates (thesis: 25 bases, 0.001);
- **LSTM-3LR** (Fragkiadaki et al. 2015, the baseline of section 4.4.4): a first latent
  frame drawn from the Gaussian of the action's training encodings' first frames (the
  thesis "randomly initialised" it), then the model's own rollout, decoded;
- **LSTM-3LR (action)** (``lstm3lr_action``, not in the thesis): the same from the same
  Gaussian, with the action's one-hot fed beside the latent frame at every step.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import torch

from ..models.registry import ACTION_CONDITIONED, GENERATION_BASELINES
from ..spaces import PrompSettings, Space, for_action, reseeded, with_bones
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
    (thesis section 4.5: no conditioning, so every sample is a new motion); the decoder's
    random states drawn from the sample seed too (:func:`aepromp.spaces.reseeded`); an FK
    decoder gives the bones the demonstrations' mean lengths (:func:`aepromp.spaces.
    with_bones`)."""
    promp = settings.fit(space.encode(demos))
    space = with_bones(space, demos, per_trajectory=False)
    n_frames = demos.shape[1]

    def sample(n: int, seed: int) -> np.ndarray:
        generator = torch.Generator().manual_seed(seed)
        latent = promp.sample(n, n_frames, generator=generator).numpy()
        return reseeded(space, seed).decode(latent)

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


def rollout_generator(
    space: Space, model: Any, start: FirstFrames, n_frames: int, action: int | None = None
) -> Generator:
    """LSTM-3LR generation: a first latent frame from ``start``, then ``model``'s rollout of
    ``n_frames - 1`` frames (:func:`aepromp.models.baselines.rollout`), decoded; an
    action-conditioned ``model`` is given the class index ``action`` of every motion."""

    def sample(n: int, seed: int) -> np.ndarray:
        first = start.sample(n, np.random.default_rng(seed))[:, None]
        conditions = {} if action is None else {"actions": torch.full((n,), action)}
        with torch.no_grad():
            observed = torch.as_tensor(first, dtype=torch.float32)
            rest = model.predict(observed, n_frames - 1, **conditions).numpy()
        return reseeded(space, seed).decode(np.concatenate([first, rest], axis=1))

    return sample


def generators(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
    learned: Mapping[str, Any] | None = None,
) -> dict[str, dict[str, Generator]]:
    """Generator name -> action -> :data:`Generator`: ``space.name`` for the ProMP, and
    each generation baseline (:data:`aepromp.models.registry.GENERATION_BASELINES`:
    ``lstm3lr``, ``lstm3lr_action``) of ``learned`` (method -> trained baseline; the other
    methods, the prediction-only GRU, are not generators). The baselines start from the
    same :class:`FirstFrames` of each action; ``lstm3lr_action`` is told the action's
    class index in its ``config.actions``. Each action's motion is made in its space
    (:func:`aepromp.spaces.for_action`)."""
    demos = motions_by_action(trajectories, split, "demos")
    settings = generation_settings(promp, generation, space.name)
    out = {space.name: {a: promp_generator(for_action(space, a), d, settings)
                        for a, d in demos.items()}}  # fmt: skip
    baselines = {m: model for m, model in (learned or {}).items() if m in GENERATION_BASELINES}
    if not baselines:
        return out
    train = motions_by_action(trajectories, split, "train")
    n_frames = next(iter(demos.values())).shape[1]
    starts = {action: FirstFrames.of(for_action(space, action).encode(x))
              for action, x in train.items() if action in demos}  # fmt: skip
    for method in GENERATION_BASELINES:
        if method not in baselines:
            continue
        model = baselines[method]
        conditioned = method in ACTION_CONDITIONED
        indices = model.config.action_indices(list(starts)) if conditioned else None
        out[method] = {
            action: rollout_generator(for_action(space, action), model, start, n_frames,
                                      None if indices is None else int(indices[i]))
            for i, (action, start) in enumerate(starts.items())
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
    return promp_generator(for_action(space, action), demos[action], settings)(n, seed)
