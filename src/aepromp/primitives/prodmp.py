"""The probabilistic dynamic movement primitive (ProDMP; Li et al., "ProDMP: A Unified
Perspective on Dynamic and Probabilistic Movement Primitives", RA-L 2023): the solution of
a DMP's second-order system in closed form, linear in its weights given the boundary
condition, with a Gaussian over the weights as a ProMP has.

A DMP ``y'' = alpha (beta (g - y) - y') + f(x)``, ``beta = alpha / 4`` (critically damped),
with the forcing term ``f(x) = x phi(x)^T w`` on the exponentially decaying phase
``x = exp(-alpha_x s)`` of the linear phase ``s = t / (T - 1)`` in ``[0, 1]``, has the
solution (Li et al., eq. 5-11)

    y(s) = c1 y1(s) + c2 y2(s) + H(s)^T theta,     theta = (w, g),

with ``y1 = exp(-alpha s / 2)``, ``y2 = s y1``, and the basis ``H`` of the particular
solution (the integrals ``p1``, ``p2`` of the forcing basis, trapezoidal on a grid of
``substeps`` steps per frame, as ``mp_pytorch`` computes them). A boundary condition, the
position ``y_b`` and velocity ``y'_b`` (per unit of ``s``) at frame ``b``, fixes ``c1, c2``:

    y(s) = xi1(s) y_b + xi2(s) y'_b + (H(s) - xi1(s) H(s_b) - xi2(s) H'(s_b))^T theta,

so a trajectory is an affine function of ``theta``: a ProMP with the basis ``A_b`` and an
offset. :class:`ProDMP` keeps the ProMP's weight machinery (:class:`aepromp.promp.ProMP`:
the shrunk Gaussian of the demonstrations' weights, conditioning, pathwise samples, the
cached mean predictor) and only supplies the basis and the offset:

- **fit**: every demonstration's ``(theta, y_0, y'_0)`` is the ridge regression of it onto
  the basis ``(A_0, xi1, xi2)`` of the start at frame 0 (the start state fitted with the
  weights: a frame difference would misread the start velocity of a system as fast as
  ``alpha = 25``); the Gaussian is over ``(theta, y_0, y'_0)`` per dimension, so the start
  state and the weights keep their correlation;
- **predict** from the first ``k`` frames: the weights and the start state are conditioned
  on the observed frames (thesis eq. 2.14, forwards from the start, where the solution is
  well conditioned), and the weights are rolled out from the boundary at the last observed
  frame (its position, and its backward difference as velocity; zero velocity from one
  frame), so the prediction starts where the observed motion ends;
- **generate**: a sample of ``(theta, y_0, y'_0)`` from the Gaussian, rolled out from its
  start state.
"""

from __future__ import annotations

import copy
import functools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch
from scipy.integrate import cumulative_trapezoid
from scipy.special import softmax

from ..promp import ProMP
from ..promp.conditioning import MeanPredictor
from ..promp.linalg import as_float64

#: How the last forcing basis function gets its width: from a centre one step further
#: (``mp_pytorch``) or the width of the one before it (``movement_primitives``).
LAST_WIDTHS = ("extrapolated", "repeated")


@functools.lru_cache(maxsize=32)
def prodmp_basis(
    n_frames: int, n_basis: int, alpha: float, alpha_phase: float, bandwidth: float,
    substeps: int, last_width: str = "extrapolated",
) -> tuple[torch.Tensor, ...]:  # fmt: skip
    """The ProDMP's functions at the ``n_frames`` frames (Li et al. 2023, eq. 5-11):
    ``y1, y2, dy1, dy2`` ``(T,)`` (derivatives per unit of ``s``) and the bases ``H``,
    ``dH`` ``(T, n_basis + 1)`` of the forcing weights and the goal. The forcing basis is
    the normalised RBF in the phase of :func:`_rbf`; ``p1, p2`` are integrated by the
    trapezoid rule on ``substeps`` steps per frame (cached, read only)."""
    if n_frames < 2:
        raise ValueError(f"a ProDMP needs T >= 2 frames, got {n_frames}")
    s = np.linspace(0.0, 1.0, (n_frames - 1) * substeps + 1)
    rbf = _rbf(s, n_basis, alpha_phase, bandwidth, last_width)
    forcing = np.exp(-alpha_phase * s)[:, None] * rbf
    grow = np.exp(0.5 * alpha * s)
    p1 = cumulative_trapezoid((s * grow)[:, None] * forcing, s, axis=0, initial=0.0)
    p2 = cumulative_trapezoid(grow[:, None] * forcing, s, axis=0, initial=0.0)
    q1 = (0.5 * alpha * s - 1.0) * grow + 1.0
    q2 = 0.5 * alpha * (grow - 1.0)
    y1 = 1.0 / grow
    y2 = s * y1
    dy1 = -0.5 * alpha * y1
    dy2 = -0.5 * alpha * y2 + y1
    basis = np.column_stack([p2 * y2[:, None] - p1 * y1[:, None], q2 * y2 - q1 * y1])
    velocity = np.column_stack([p2 * dy2[:, None] - p1 * dy1[:, None], q2 * dy2 - q1 * dy1])
    frames = slice(None, None, substeps)
    return tuple(torch.from_numpy(np.ascontiguousarray(part[frames]))
                 for part in (y1, y2, dy1, dy2, basis, velocity))  # fmt: skip


def _rbf(
    s: np.ndarray, n_basis: int, alpha_phase: float, bandwidth: float, last_width: str
) -> np.ndarray:
    """The normalised RBF basis in the phase ``x = exp(-alpha_phase s)`` of ``mp_pytorch``
    and ``movement_primitives``: ``exp(-bandwidth (x - c_i)^2 / (2 d_i^2))`` with centres
    ``c_i`` at the phases of ``n_basis`` equally spaced times in ``[0, 1]`` and ``d_i`` the
    distance to the next centre; the last one's ``d`` is that to a centre one step further
    (``last_width`` "extrapolated") or the one before it ("repeated").
    ``movement_primitives``' overlap ``o`` is ``bandwidth = -2 ln o``."""
    if last_width not in LAST_WIDTHS:
        raise ValueError(f"last_width must be one of {LAST_WIDTHS}, got {last_width!r}")
    times = np.linspace(0.0, 1.0, n_basis)
    step = times[1] - times[0] if n_basis > 1 else 1.0
    centres = np.exp(-alpha_phase * np.append(times, times[-1] + step))
    distances = np.diff(centres)
    if last_width == "repeated" and n_basis > 1:
        distances[-1] = distances[-2]
    widths = bandwidth / distances**2 if n_basis > 1 else np.ones(1)
    x = np.exp(-alpha_phase * s)[:, None]
    log_values = -0.5 * widths * (x - centres[:-1]) ** 2
    # normalised in log space (a softmax), so that narrow bases far from every centre do not
    # underflow to 0 / 0 (as the ProMP's bases, aepromp.promp.bases)
    return softmax(log_values, axis=1) if n_basis > 1 else np.exp(log_values)


def boundary_terms(
    functions: tuple[torch.Tensor, ...], boundary: int
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """``xi1, xi2`` ``(T,)`` and the basis ``A_b`` ``(T, n_basis + 1)`` of the boundary
    condition at frame ``boundary`` (module docstring): ``y = xi1 y_b + xi2 y'_b + A_b
    theta``, so ``A_b`` is 0 at the boundary frame."""
    y1, y2, dy1, dy2, basis, velocity = functions
    det = y1[boundary] * dy2[boundary] - y2[boundary] * dy1[boundary]
    xi1 = (dy2[boundary] * y1 - dy1[boundary] * y2) / det
    xi2 = (y1[boundary] * y2 - y2[boundary] * y1) / det
    design = basis - xi1[:, None] * basis[boundary] - xi2[:, None] * velocity[boundary]
    return xi1, xi2, design


def state_terms(xi1: torch.Tensor, xi2: torch.Tensor, position: torch.Tensor,
                 velocity: torch.Tensor) -> torch.Tensor:  # fmt: skip
    """``xi1 y_b + xi2 y'_b``: the trajectories ``(..., T, D)`` of the boundary state."""
    return xi1[:, None] * position[..., None, :] + xi2[:, None] * velocity[..., None, :]


def _state_scale(state: torch.Tensor) -> torch.Tensor:
    """The largest magnitude of the start state's columns ``(xi1, xi2)`` ``(T, 2)``."""
    return state.abs().amax(dim=0)


class _BasisProMP(ProMP):
    """The ProMP's weight machinery on given bases ``(T, n)`` per dimension: ``observed``
    for the observations (fit, conditioning), ``rolled_out`` for the trajectories it
    gives (moments, samples, mean predictor; None: the observed one), plus an offset
    trajectory ``(..., T, D)`` (None: none)."""

    def __init__(self, observed: Callable[[int], torch.Tensor], n_basis: int, *,
                 ridge: float, shrinkage: float) -> None:  # fmt: skip
        super().__init__(n_basis, 1.0, "gaussian", ridge=ridge, shrinkage=shrinkage)
        self.observed = observed
        self.rolled_out: Callable[[int], torch.Tensor] | None = None
        self.offset: torch.Tensor | None = None

    def _basis(self, n_frames: int | None) -> torch.Tensor:
        return self.observed(self._horizon(n_frames))

    def _output_basis(self, n_frames: int | None) -> torch.Tensor:
        if self.rolled_out is None:
            return self._basis(n_frames)
        return self.rolled_out(self._horizon(n_frames))

    def mean(self, T: int | None = None) -> torch.Tensor:
        mean = super().mean(T)
        return mean if self.offset is None else mean + self.offset

    def sample(self, n: int, T: int | None = None, generator: torch.Generator | None = None,
               noise: object = None) -> torch.Tensor:  # fmt: skip
        draws = super().sample(n, T, generator, noise)
        return draws if self.offset is None else draws + self.offset[..., None, :, :]

    def __repr__(self) -> str:
        return f"{type(self).__name__}(n_basis={self.n_basis}, n_frames={self.n_frames})"


def _check_observed(obs: torch.Tensor, n_frames: int) -> None:
    """ValueError unless ``obs`` is ``(k, D)`` or ``(B, k, D)`` with ``1 <= k <= n_frames``."""
    if obs.ndim not in (2, 3) or not 1 <= obs.shape[-2] <= n_frames:
        raise ValueError(f"obs must have shape (k, D) or (B, k, D) with 1 <= k <= T ="
                         f" {n_frames}, got {tuple(obs.shape)}")  # fmt: skip


def state_at(frames: torch.Tensor, n_frames: int) -> tuple[torch.Tensor, torch.Tensor]:
    """The position and velocity (per unit of the phase ``s``) at the last of the observed
    ``frames`` ``(..., k, D)`` of a trajectory of ``n_frames`` frames: the last frame and
    the backward difference of the last two (zero velocity from a single frame)."""
    position = frames[..., -1, :]
    if frames.shape[-2] < 2:
        return position, torch.zeros_like(position)
    return position, (frames[..., -1, :] - frames[..., -2, :]) * (n_frames - 1)


class ProDMP:
    """A ProDMP over ``D``-dimensional trajectories of ``T`` frames (module docstring).

    Args:
        n_basis: forcing basis functions per dimension (the goal is one weight more).
        alpha: the DMP's stiffness ``alpha`` (``beta = alpha / 4``), per unit of ``s``.
        alpha_phase: the decay of the canonical phase ``x = exp(-alpha_phase s)``.
        bandwidth: ``mp_pytorch``'s ``basis_bandwidth_factor`` of the forcing basis.
        substeps: integration steps per frame of the basis integrals.
        ridge, shrinkage: as for :class:`aepromp.promp.ProMP`.
        last_width: the width rule of the last forcing basis function (:func:`_rbf`).
    """

    def __init__(
        self, n_basis: int = 10, alpha: float = 25.0, alpha_phase: float = 3.0,
        bandwidth: float = 3.0, substeps: int = 10, *, ridge: float = 1e-6,
        shrinkage: float = 1e-3, last_width: str = "extrapolated",
    ) -> None:  # fmt: skip
        if int(n_basis) != n_basis or n_basis < 1:
            raise ValueError(f"n_basis must be an integer >= 1, got {n_basis}")
        for name, value in (("alpha", alpha), ("alpha_phase", alpha_phase),
                            ("bandwidth", bandwidth)):  # fmt: skip
            if not (np.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {value}")
        if int(substeps) != substeps or substeps < 1:
            raise ValueError(f"substeps must be an integer >= 1, got {substeps}")
        self.n_basis, self.alpha, self.alpha_phase = int(n_basis), float(alpha), float(alpha_phase)
        self.bandwidth, self.substeps = float(bandwidth), int(substeps)
        self.ridge, self.shrinkage = float(ridge), float(shrinkage)
        if last_width not in LAST_WIDTHS:
            raise ValueError(f"last_width must be one of {LAST_WIDTHS}, got {last_width!r}")
        self.last_width = last_width
        #: the Gaussian over ``(theta, y_0, y'_0)`` per dimension, with the basis
        #: ``(A_0, xi1, xi2)`` of the start state at frame 0 (:meth:`fit`)
        self.generative: _BasisProMP | None = None

    # ------------------------------------------------------------------ bases

    def functions(self, n_frames: int) -> tuple[torch.Tensor, ...]:
        """:func:`prodmp_basis` of these settings for ``n_frames`` frames."""
        return prodmp_basis(n_frames, self.n_basis, self.alpha, self.alpha_phase,
                            self.bandwidth, self.substeps, self.last_width)  # fmt: skip

    def boundary(self, n_frames: int, frame: int) -> tuple[torch.Tensor, ...]:
        """:func:`boundary_terms` at ``frame`` of a trajectory of ``n_frames`` frames."""
        return boundary_terms(self.functions(n_frames), frame)

    def _scale(self, n_frames: int) -> torch.Tensor:
        """The scale of the weights' basis columns ``(n_basis + 1,)``: 1 / their largest
        magnitude over the frames (``mp_pytorch``'s ``auto_scale_basis``). The forcing
        columns are ~1e-3 of the goal's; on a common scale the ridge and the shrinkage act
        on every weight alike."""
        return 1.0 / self.functions(n_frames)[4].abs().amax(dim=0)

    def _design(self, n_frames: int, frame: int) -> torch.Tensor:
        """The scaled basis ``A_b`` of the weights with the boundary at ``frame``."""
        return self.boundary(n_frames, frame)[2] * self._scale(n_frames)

    def _start_basis(self, n_frames: int) -> torch.Tensor:
        """The scaled basis of ``(theta, y_0, y'_0)`` from the start state at frame 0."""
        xi1, xi2, _ = self.boundary(n_frames, 0)
        state = torch.column_stack([xi1, xi2])
        return torch.column_stack([self._design(n_frames, 0), state / _state_scale(state)])

    def trajectory(self, weights: torch.Tensor, position: torch.Tensor, velocity: torch.Tensor,
                   n_frames: int, frame: int = 0) -> torch.Tensor:  # fmt: skip
        """The trajectories ``(..., T, D)`` of weights ``(..., D, n_basis + 1)`` (forcing
        weights, then the goal) from the state ``position``, ``velocity`` ``(..., D)`` at
        ``frame``."""
        xi1, xi2, design = self.boundary(n_frames, frame)
        forced = torch.einsum("ti,...di->...td", design, as_float64(weights, "weights"))
        return forced + state_terms(xi1, xi2, position, velocity)

    # ------------------------------------------------------------------ fit

    def fit(self, demos: torch.Tensor | np.ndarray) -> ProDMP:
        """The Gaussian of the demonstrations ``(N, T, D)`` (module docstring): the ProMP's
        fit (:meth:`aepromp.promp.ProMP.fit`, its checks of ``demos`` too) on the basis of
        the start at frame 0; ``self``."""
        self.generative = self._weights_model(self._start_basis, self.n_basis + 3).fit(demos)
        return self

    def _weights_model(self, basis: Callable[[int], torch.Tensor], size: int) -> _BasisProMP:
        return _BasisProMP(basis, size, ridge=self.ridge, shrinkage=self.shrinkage)

    @property
    def residual_variance(self) -> torch.Tensor:
        """Per dimension, the variance of the demonstrations around their fit ``(D,)``."""
        return self._fitted().residual_variance

    @property
    def n_frames(self) -> int:
        return self._fitted().n_frames

    def _fitted(self) -> _BasisProMP:
        if self.generative is None:
            raise ValueError("this ProDMP has no weight distribution yet: call fit(demos) first")
        return self.generative

    # ------------------------------------------------------------------ predict

    def _rolled_out_from(self, frame: int) -> _BasisProMP:
        """The fitted Gaussian whose trajectories roll the weights out from the boundary at
        ``frame`` (the basis ``A_b``, the start state no longer enters); the frames before
        it keep the fit from the start (the solution from the boundary grows as
        ``exp(alpha (s_b - s) / 2)`` backwards in time)."""
        model = copy.copy(self._fitted())

        def rolled_out(n_frames: int) -> torch.Tensor:
            design = self._design(n_frames, frame)
            after = torch.column_stack([design, design.new_zeros(n_frames, 2)])
            return torch.cat([self._start_basis(n_frames)[:frame], after[frame:]])

        model.rolled_out = rolled_out
        return model

    def _state_weights(self, n_frames: int, frame: int) -> tuple[torch.Tensor, torch.Tensor]:
        """``xi1, xi2`` ``(T,)`` of the boundary at ``frame``, 0 before it (the frames that
        keep the fit from the start, :meth:`_rolled_out_from`)."""
        xi1, xi2, _ = self.boundary(n_frames, frame)
        xi1, xi2 = xi1.clone(), xi2.clone()
        xi1[:frame], xi2[:frame] = 0.0, 0.0
        return xi1, xi2

    def _boundary_offset(self, obs: torch.Tensor, n_frames: int) -> torch.Tensor:
        """``xi1 y_b + xi2 y'_b`` ``(..., T, D)`` of the boundary at the last of the
        observed frames ``obs`` ``(..., k, D)``, from that frame on (0 before it)."""
        xi1, xi2 = self._state_weights(n_frames, obs.shape[-2] - 1)
        return state_terms(xi1, xi2, *state_at(obs, n_frames))

    def condition(self, obs: torch.Tensor | np.ndarray, noise: float = 1e-6,
                  T: int | None = None) -> _BasisProMP:  # fmt: skip
        """The posterior given the first ``k`` frames ``obs`` ``(k, D)`` or ``(B, k, D)``:
        the weights and start state conditioned on the observed frames (thesis eq.
        2.14-2.15, forwards from the start), rolled out from the boundary at frame
        ``k - 1`` (its state from the observation). Its ``mean``, ``variance`` and
        ``sample`` are those of the trajectory; the variance is 0 at the boundary."""
        obs = as_float64(obs, "obs")
        n_frames = self.n_frames if T is None else T
        _check_observed(obs, n_frames)
        posterior = self._rolled_out_from(obs.shape[-2] - 1).condition(obs, noise=noise,
                                                                       T=n_frames)  # fmt: skip
        posterior.offset = self._boundary_offset(obs, n_frames)
        return posterior

    def mean_predictor(self, k: int, noise: float = 1e-6, T: int | None = None
                       ) -> Callable[[torch.Tensor | np.ndarray], torch.Tensor]:  # fmt: skip
        """``condition(obs, noise, T).mean(T)`` for the first ``k`` frames as a precomputed
        function of them (affine: the boundary state and the conditioning both are)."""
        n_frames = self.n_frames if T is None else T
        weights: MeanPredictor = self._rolled_out_from(k - 1).mean_predictor(
            k, noise=noise, T=n_frames)  # fmt: skip
        xi1, xi2 = self._state_weights(n_frames, k - 1)

        def predict(obs: torch.Tensor | np.ndarray) -> torch.Tensor:
            obs = as_float64(obs, "obs")
            _check_observed(obs, n_frames)
            return weights(obs) + state_terms(xi1, xi2, *state_at(obs, n_frames))

        return predict

    # ------------------------------------------------------------------ generate

    def sample(self, n: int, T: int | None = None,
               generator: torch.Generator | None = None) -> torch.Tensor:  # fmt: skip
        """``n`` trajectories ``(n, T, D)``: weights and start state drawn together."""
        return self._fitted().sample(n, T, generator)

    def mean(self, T: int | None = None) -> torch.Tensor:
        """The trajectory of the mean weights and start state ``(T, D)``."""
        return self._fitted().mean(T)


class ForcingBasisColumns:
    """The prediction rows' basis columns of a primitive of a DMP's forcing basis: no
    ``promp_basis`` or ``width``, its ``n_basis``."""

    n_basis: int

    @property
    def basis_columns(self) -> tuple[str | None, int | None, float | None]:
        """The ``promp_basis``, ``n_basis`` and ``width`` of its prediction rows."""
        return None, self.n_basis, None


@dataclass(frozen=True)
class ProdmpSettings(ForcingBasisColumns):
    """The ProDMP of a prediction (the ``primitives.prodmp`` config section; ours, no thesis
    setting): the basis and time constants of :class:`ProDMP` (defaults: ``mp_pytorch``'s),
    and, as for the ProMP (:class:`aepromp.spaces.PrompSettings`), the observation
    ``noise`` variance of the conditioning, ``shrinkage`` and ``ridge``."""

    n_basis: int = 10
    alpha: float = 25.0
    alpha_phase: float = 3.0
    bandwidth: float = 3.0
    substeps: int = 10
    noise: float = 1e-6
    shrinkage: float = 1e-3
    ridge: float = 1e-6

    def fit(self, demos: np.ndarray) -> ProDMP:
        """A ProDMP of these settings fitted on demonstrations ``(N, T, D)``."""
        prodmp = ProDMP(self.n_basis, self.alpha, self.alpha_phase, self.bandwidth,
                        self.substeps, ridge=self.ridge, shrinkage=self.shrinkage)  # fmt: skip
        return prodmp.fit(demos)
