"""The dynamical movement primitive (DMP; Ijspeert et al., "Dynamical movement primitives:
learning attractor models for motor behaviors", Neural Computation 2013), deterministic.

The transformation system ``y'' = alpha (beta (g - y) - y') + f(x)``, ``beta = alpha / 4``,
on the linear phase ``s`` in ``[0, 1]`` with the forcing term ``f(x) = x phi(x)^T w`` of
``movement_primitives``' basis (normalised RBFs in the canonical phase ``x = exp(-alpha_x
s)``, ``x(1) = goal_phase``, overlapping at ``overlap``) is integrated in closed form, the
ProDMP's solution (:mod:`aepromp.primitives.prodmp`; Li et al. 2023 solve exactly this
system), not step by step. ``tests/test_dmp.py`` checks it against ``movement_primitives``'
Runge-Kutta integration.

- **fit**: every demonstration's forcing weights and goal with its start state, by the
  ProDMP's regression; the action's DMP is their mean, their Gaussian (with the start state)
  the generation's;
- **predict** from the first ``k`` frames: the action's DMP integrated from the last observed
  state (its position, and its backward difference as velocity) towards the demonstrations'
  mean goal. We take the mean goal, not one estimated from the observation: 4 observed frames
  (8 %) of a motion that returns to rest say nothing about where it ends, and a goal fitted
  to them would follow the observation's noise;
- **generate**: the forcing weights, the goal and the start state drawn together from their
  Gaussian over the demonstrations.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from ..promp.linalg import as_float64
from .prodmp import ForcingBasisColumns, ProDMP, state_at, state_terms


class DMP:
    """A DMP over ``D``-dimensional trajectories of ``T`` frames (module docstring).

    Args:
        n_basis: forcing basis functions per dimension.
        alpha: the stiffness ``alpha_y`` (``beta_y = alpha / 4``), per unit of ``s``.
        goal_phase: the canonical phase at the end, ``x(1)`` (``movement_primitives``: 0.01).
        overlap: the value of an RBF at the next one's centre (``movement_primitives``: 0.8).
        substeps: integration steps per frame of the basis integrals (50: the closed form
            within 1e-6 of the converged integration, ``tests/test_dmp.py``).
        ridge, shrinkage: of the weight regression and their Gaussian (as for the ProMP).
    """

    def __init__(
        self, n_basis: int = 10, alpha: float = 25.0, goal_phase: float = 0.01,
        overlap: float = 0.8, substeps: int = 50, *, ridge: float = 1e-6,
        shrinkage: float = 1e-3,
    ) -> None:  # fmt: skip
        if not 0 < goal_phase < 1:
            raise ValueError(f"goal_phase must lie in (0, 1), got {goal_phase}")
        if not 0 < overlap < 1:
            raise ValueError(f"overlap must lie in (0, 1), got {overlap}")
        self.prodmp = ProDMP(n_basis, alpha, -math.log(goal_phase), -2.0 * math.log(overlap),
                             substeps, ridge=ridge, shrinkage=shrinkage,
                             last_width="repeated")  # fmt: skip

    def trajectory(self, weights: torch.Tensor, position: torch.Tensor, velocity: torch.Tensor,
                   n_frames: int, frame: int = 0) -> torch.Tensor:  # fmt: skip
        """The DMP of forcing weights and goal ``weights`` ``(..., D, n_basis + 1)`` from the
        state ``position``, ``velocity`` ``(..., D)`` at ``frame``: ``(..., T, D)``."""
        return self.prodmp.trajectory(weights, position, velocity, n_frames, frame)

    def fit(self, demos: torch.Tensor | np.ndarray) -> DMP:
        """The action's DMP and the Gaussian of the demonstrations ``(N, T, D)``; ``self``."""
        self.prodmp.fit(demos)
        return self

    @property
    def residual_variance(self) -> torch.Tensor:
        """Per dimension, the variance of the demonstrations around their fit ``(D,)``."""
        return self.prodmp.residual_variance

    def mean_predictor(self, k: int, noise: float = 0.0, T: int | None = None
                       ) -> Callable[[torch.Tensor | np.ndarray], torch.Tensor]:  # fmt: skip
        """The prediction from the first ``k`` frames ``obs`` ``(B, k, D)`` (or ``(k, D)``):
        the action's DMP from the last observed state, ``(B, T, D)``; affine in ``obs``,
        its rollout computed once. ``noise`` is not used (a DMP has no posterior)."""
        n_frames = self.prodmp.n_frames if T is None else T
        xi1, xi2, design = self.prodmp.boundary(n_frames, k - 1)
        forced = design @ self._mean_weights()  # (T, D)

        def predict(obs: torch.Tensor | np.ndarray) -> torch.Tensor:
            return forced + state_terms(xi1, xi2, *state_at(as_float64(obs, "obs"), n_frames))

        return predict

    def _mean_weights(self) -> torch.Tensor:
        """The demonstrations' mean forcing weights and goal, unscaled: ``(n_basis + 1, D)``."""
        prodmp, n_frames = self.prodmp, self.prodmp.n_frames
        per_dim = prodmp._fitted().weight_mean.reshape(-1, prodmp.n_basis + 3)
        return (per_dim[:, : prodmp.n_basis + 1] * prodmp._scale(n_frames)).T

    def sample(self, n: int, T: int | None = None,
               generator: torch.Generator | None = None) -> torch.Tensor:  # fmt: skip
        """``n`` trajectories ``(n, T, D)``: weights, goal and start state drawn together."""
        return self.prodmp.sample(n, T, generator)


@dataclass(frozen=True)
class DmpSettings(ForcingBasisColumns):
    """The DMP of a prediction (the ``primitives.dmp`` config section; ours, no thesis
    setting): its basis and time constants (defaults: ``movement_primitives``'), ``ridge``
    and ``shrinkage`` as the ProMP's; ``noise`` (unused: a DMP conditions on nothing) keeps
    the settings' interface."""

    n_basis: int = 10
    alpha: float = 25.0
    goal_phase: float = 0.01
    overlap: float = 0.8
    substeps: int = 50
    shrinkage: float = 1e-3
    ridge: float = 1e-6
    noise: float = 0.0

    def fit(self, demos: np.ndarray) -> DMP:
        """A DMP of these settings fitted on demonstrations ``(N, T, D)``."""
        dmp = DMP(self.n_basis, self.alpha, self.goal_phase, self.overlap, self.substeps,
                  ridge=self.ridge, shrinkage=self.shrinkage)  # fmt: skip
        return dmp.fit(demos)
