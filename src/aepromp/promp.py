"""Probabilistic Movement Primitives (ProMPs): fit, condition, sample; batched and stable.

Implements thesis section 2.6 (Baierl 2020, eq. 2.9-2.15) after Paraschos et al.,
"Probabilistic Movement Primitives" (NeurIPS 2013) and "Using probabilistic movement
primitives in robotics" (Autonomous Robots 2018).

A trajectory ``y_t`` of ``D`` dimensions at phase ``z_t = t / (T - 1)`` is
``y_t = Psi_t^T w`` (eq. 2.9), with ``Psi_t`` block diagonal over the dimensions and the
normalised basis ``phi(z_t)`` of ``n_basis`` functions in each block (eq. 2.10-2.11). The
weights are ordered dimension-major, ``w[d * n_basis + i]``, and distributed as
``N(mu_w, Sigma_w)`` with a full covariance that couples the dimensions (eq. 2.12).

Numerics (float64 throughout):

- the basis is normalised in log space (a softmax of the log basis values), so no width
  underflows or overflows: the thesis' instability with small widths and with the Von
  Mises basis came from normalising raw exponentials;
- every linear system is solved with a Cholesky factorisation (with growing jitter if a
  factorisation fails), or, for the small ``r x r`` blocks that all dimensions share, with a
  symmetric eigendecomposition; no matrix is ever inverted explicitly;
- the structure of ``Psi`` is exploited: products with it cost ``O(D * n_basis)`` per row,
  never a dense ``(k D) x (D n_basis)`` matrix product;
- when more frames are observed than there are basis functions, the observations are
  first compressed without loss onto the basis (a thin QR of the observed basis rows):
  ``k`` frames of isotropic noise carry exactly the information of ``n_basis`` projected
  ones, so the system to factorise never exceeds the weight dimension;
- a fitted ProMP keeps its covariance as ``F F^T + s I`` (``F`` the scaled, centred
  demonstration weights, rank <= N - 1): conditioning then works with Woodbury's identity
  on an ``N x N`` capacitance matrix and never forms a ``K x K`` or ``kD x kD`` system
  (the weight-space form's saving without an inverse of the prior covariance), and its
  posterior covariance is assembled as a sum of positive semi-definite terms;
- any other covariance (``from_distribution``, a posterior) takes the general path: a
  Cholesky factorisation of ``H Sigma H^T + noise I`` with the block structure of ``H``;
- for fixed observed frames the posterior mean is affine in the observations:
  :meth:`ProMP.mean_predictor` computes that map once (:class:`MeanPredictor`), so that a
  prediction is three small matrix products.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import math
from collections.abc import Sequence

import numpy as np
import torch

BASES = ("gaussian", "vonmises")
DTYPE = torch.float64
_JITTER_START = 1e-12  # relative to the mean diagonal
_JITTER_STEPS = 12  # up to 1e-1 of the mean diagonal


def phase(n_frames: int) -> torch.Tensor:
    """The phase ``z_t = t / (T - 1)``, ``t = 0..T-1`` (temporal modulation); ``[0]`` if T=1."""
    if n_frames < 1:
        raise ValueError(f"the number of frames T must be >= 1, got {n_frames}")
    return torch.arange(n_frames, dtype=DTYPE) / max(n_frames - 1, 1)


def basis_functions(z: torch.Tensor, n_basis: int, width: float, basis: str) -> torch.Tensor:
    """Normalised basis values ``phi_i(z)``, shape ``(len(z), n_basis)`` (thesis eq. 2.10-2.11).

    Gaussian: ``b_i = exp(-(z - c_i)^2 / (2 h))``, ``c = linspace(0, 1, n_basis)``.
    Von Mises: ``b_i = exp(cos(2 pi (z - c_i)) / h)``, ``c = linspace(0, 1, n_basis,
    endpoint=False)`` (the thesis prints a minus sign; the standard peaked form is meant).
    ``phi_i = b_i / sum_j b_j``, computed as a softmax of ``log b`` (log-sum-exp).
    """
    _check_basis(n_basis, width, basis)
    z = torch.as_tensor(z, dtype=DTYPE)[:, None]
    if basis == "gaussian":
        centres = torch.linspace(0.0, 1.0, n_basis, dtype=DTYPE)
        log_b = -((z - centres) ** 2) / (2.0 * width)
    else:
        centres = torch.arange(n_basis, dtype=DTYPE) / n_basis
        log_b = torch.cos(2.0 * math.pi * (z - centres)) / width
    phi = torch.softmax(log_b, dim=1)
    # Values below the smallest normal float carry no weight but make BLAS very slow.
    return phi.masked_fill(phi < torch.finfo(DTYPE).tiny, 0.0)


@functools.lru_cache(maxsize=64)
def _cached_basis(n_frames: int, n_basis: int, width: float, basis: str) -> torch.Tensor:
    return basis_functions(phase(n_frames), n_basis, width, basis)


def robust_cholesky(matrix: torch.Tensor, what: str = "matrix") -> torch.Tensor:
    """Lower Cholesky factor of a symmetric matrix, adding growing jitter if it fails.

    The jitter starts at 1e-12 of the mean diagonal and grows tenfold up to 1e-1; a
    matrix that still fails raises ValueError naming ``what``.
    """
    factor, info = torch.linalg.cholesky_ex(matrix)
    if not bool(info.any()):
        return factor
    scale = float(matrix.diagonal(dim1=-2, dim2=-1).abs().mean().clamp_min(1e-300))
    eye = torch.eye(matrix.shape[-1], dtype=matrix.dtype)
    jitter = _JITTER_START * scale
    for _ in range(_JITTER_STEPS):
        factor, info = torch.linalg.cholesky_ex(matrix + jitter * eye)
        if not bool(info.any()):
            return factor
        jitter *= 10.0
    raise ValueError(
        f"{what} is not positive definite, even with jitter {jitter / 10:.3g}; "
        "check the inputs for NaN/Inf or a degenerate covariance"
    )


class ProMP:
    """A ProMP over ``D``-dimensional trajectories, or a batch of ProMPs sharing a covariance.

    ``ProMP(n_basis, width, basis).fit(demos)`` learns the weight distribution from
    demonstrations; ``ProMP.from_distribution(mean, cov, ...)`` builds one from given
    weights. ``condition`` returns the posterior ProMP given observed frames (a batch of
    posteriors for a batch of observations); ``mean``, ``variance``, ``cov``, ``sample``
    and ``log_likelihood`` evaluate it for any trajectory length ``T``.

    Args:
        n_basis: basis functions per dimension.
        width: the basis width ``h`` (> 0): the variance of the Gaussian bases in phase
            units, the inverse concentration of the Von Mises bases.
        basis: ``"gaussian"`` or ``"vonmises"`` (periodic).
        ridge: ridge factor of the per-demonstration weight regression, relative to the
            mean diagonal of ``Phi^T Phi`` (keeps it solvable for overlapping bases).
        shrinkage: ``alpha`` in ``Sigma_w = (1 - alpha) S + alpha nu I``, the sample
            covariance ``S`` of the demonstrations' weights shrunk towards a scaled
            identity, ``nu = max(trace(S) / K, min_variance)``. The sample covariance of
            ``N`` demonstrations has rank at most ``N - 1`` (24 for the thesis' 25 demos,
            in a weight space of 400 or 1,875 dimensions); shrinkage makes it positive
            definite and lets conditioning move the weights outside the demonstrations'
            span. Ledoit & Wolf (2004) motivate the form.
        min_variance: floor of ``nu`` (e.g. for identical demonstrations).
    """

    def __init__(
        self,
        n_basis: int = 25,
        width: float = 1e-3,
        basis: str = "gaussian",
        *,
        ridge: float = 1e-6,
        shrinkage: float = 1e-3,
        min_variance: float = 1e-10,
    ) -> None:
        _check_basis(n_basis, width, basis)
        if not ridge >= 0:
            raise ValueError(f"ridge must be >= 0, got {ridge}")
        if not 0 <= shrinkage <= 1:
            raise ValueError(f"shrinkage must be in [0, 1], got {shrinkage}")
        if not min_variance > 0:
            raise ValueError(f"min_variance must be > 0, got {min_variance}")
        self.n_basis = int(n_basis)
        self.width = float(width)
        self.basis = basis
        self.ridge = float(ridge)
        self.shrinkage = float(shrinkage)
        self.min_variance = float(min_variance)
        self.n_frames: int | None = None
        self._mean: torch.Tensor | None = None
        self._cov: torch.Tensor | None = None
        #: ``(F, s)`` with ``Sigma_w = F F^T + s I`` for a fitted ProMP (low rank + isotropic).
        self._lowrank: tuple[torch.Tensor, float] | None = None
        #: The conditioning step of a posterior whose ``Sigma_w`` is not formed yet.
        self._pending: _DenseInnovation | _LowRankInnovation | None = None

    # ------------------------------------------------------------------ construction

    @classmethod
    def from_distribution(
        cls,
        mean: torch.Tensor | np.ndarray,
        cov: torch.Tensor | np.ndarray,
        n_basis: int,
        width: float,
        basis: str = "gaussian",
        n_frames: int | None = None,
    ) -> ProMP:
        """A ProMP with the weight distribution ``N(mean, cov)`` (dimension-major order).

        ``mean`` is ``(D * n_basis,)`` (or ``(B, D * n_basis)`` for a batch), ``cov`` is
        ``(D * n_basis, D * n_basis)``; ``n_frames`` is the default trajectory length.
        """
        promp = cls(n_basis, width, basis)
        mean = _as_float64(mean, "mean")
        cov = _as_float64(cov, "cov")
        if mean.ndim not in (1, 2) or mean.shape[-1] % promp.n_basis or mean.shape[-1] == 0:
            raise ValueError(
                f"mean must have shape (D * n_basis,) or (B, D * n_basis) with n_basis ="
                f" {promp.n_basis}, got {tuple(mean.shape)}"
            )
        size = mean.shape[-1]
        if cov.shape != (size, size):
            raise ValueError(f"cov must have shape ({size}, {size}), got {tuple(cov.shape)}")
        promp._set(mean, 0.5 * (cov + cov.T), n_frames)
        return promp

    def fit(self, demos: torch.Tensor | np.ndarray) -> ProMP:
        """Learn the weight distribution from demonstrations ``(N, T, D)``; returns ``self``.

        Per demonstration, the weights are the ridge regression of each dimension onto
        the basis, ``w_d = (Phi^T Phi + lambda I)^-1 Phi^T y_d`` (thesis section 2.6.4);
        ``mu_w`` is their mean and ``Sigma_w`` their shrunk sample covariance.
        """
        demos = _as_float64(demos, "demos")
        if demos.ndim != 3:
            raise ValueError(f"demos must have shape (N, T, D), got {tuple(demos.shape)}")
        n_demos, n_frames, n_dims = demos.shape
        if n_demos < 2:
            raise ValueError(f"fit needs at least 2 demos to estimate a covariance, got {n_demos}")
        if n_frames < 2 or n_dims < 1:
            raise ValueError(f"demos need T >= 2 frames and D >= 1, got {tuple(demos.shape)}")
        if not bool(torch.isfinite(demos).all()):
            raise ValueError("demos contain NaN or Inf")
        phi = self._basis(n_frames)
        gram = phi.T @ phi
        gram = gram + self.ridge * float(gram.diagonal().mean()) * torch.eye(
            self.n_basis, dtype=DTYPE
        )
        rhs = phi.T @ demos.permute(1, 0, 2).reshape(n_frames, n_demos * n_dims)
        coef = torch.cholesky_solve(rhs, robust_cholesky(gram, "the basis Gram matrix"))
        weights = coef.reshape(self.n_basis, n_demos, n_dims).permute(1, 2, 0)
        weights = weights.reshape(n_demos, n_dims * self.n_basis)
        mean = weights.mean(dim=0)
        # S = C^T C / (N - 1) is kept as its factor: Sigma_w = F F^T + s I
        centred = (weights - mean).T * math.sqrt((1.0 - self.shrinkage) / (n_demos - 1))
        nu = float((weights - mean).square().sum()) / ((n_demos - 1) * weights.shape[1])
        iso = self.shrinkage * max(nu, self.min_variance)
        self._set(mean, None, n_frames, lowrank=(centred, iso))
        return self

    def _set(
        self,
        mean: torch.Tensor,
        cov: torch.Tensor | None,
        n_frames: int | None,
        lowrank: tuple[torch.Tensor, float] | None = None,
    ) -> None:
        parts = [mean] + ([cov] if cov is not None else [lowrank[0]])
        if not all(bool(torch.isfinite(part).all()) for part in parts):
            raise ValueError("the weight mean and covariance must be finite")
        self._mean, self._cov, self._lowrank, self._pending = mean, cov, lowrank, None
        self.n_frames = n_frames

    # ------------------------------------------------------------------ properties

    @property
    def weight_mean(self) -> torch.Tensor:
        """``mu_w``: ``(K,)``, or ``(B, K)`` for a batch, ``K = D * n_basis``."""
        return self._fitted()

    @property
    def weight_cov(self) -> torch.Tensor:
        """``Sigma_w``: ``(K, K)``, shared by every member of a batch (computed on demand)."""
        self._fitted()
        if self._cov is None and self._lowrank is not None:
            factor, iso = self._lowrank
            cov = factor @ factor.T
            cov.diagonal().add_(iso)
            self._cov = cov
        elif self._cov is None:
            cov = self._pending.posterior_cov()  # eq. 2.15
            self._cov, self._pending = 0.5 * (cov + cov.T), None
        return self._cov

    @property
    def n_dims(self) -> int:
        """``D``, the trajectory dimensions."""
        return self.weight_mean.shape[-1] // self.n_basis

    @property
    def batch_shape(self) -> tuple[int, ...]:
        """``()`` for one ProMP, ``(B,)`` for a batch of posteriors."""
        return tuple(self.weight_mean.shape[:-1])

    def basis_matrix(self, n_frames: int | None = None) -> torch.Tensor:
        """``Phi``: the normalised basis at the ``T`` frames' phases, ``(T, n_basis)``."""
        return self._basis(n_frames).clone()

    def _basis(self, n_frames: int | None) -> torch.Tensor:
        """:meth:`basis_matrix`, shared from a cache (read only)."""
        return _cached_basis(self._horizon(n_frames), self.n_basis, self.width, self.basis)

    # ------------------------------------------------------------------ conditioning

    def condition(
        self,
        obs: torch.Tensor | np.ndarray,
        frames: Sequence[int] | torch.Tensor | np.ndarray | None = None,
        noise: float = 1e-6,
        T: int | None = None,
    ) -> ProMP:
        """The posterior ProMP given observed frames (thesis eq. 2.14-2.15).

        ``obs`` is ``(k, D)`` or ``(B, k, D)`` (B posteriors in one call), observed at the
        frame indices ``frames`` (default ``0..k-1``) of a trajectory of ``T`` frames
        (default: the demonstrations' length), with observation noise ``noise * I``::

            mu' = mu + Sigma H^T (H Sigma H^T + noise I)^-1 (y - H mu)
            Sigma' = Sigma - Sigma H^T (H Sigma H^T + noise I)^-1 H Sigma

        All frames enter one batched update; ``Sigma'`` is only formed if asked for.
        """
        mean = self.weight_mean
        obs = _as_float64(obs, "obs")
        n_dims = self.n_dims
        if obs.ndim not in (2, 3) or obs.shape[-1] != n_dims or obs.shape[-2] == 0:
            raise ValueError(
                f"obs must have shape (k, {n_dims}) or (B, k, {n_dims}) with k >= 1,"
                f" got {tuple(obs.shape)}"
            )
        if not bool(torch.isfinite(obs).all()):
            raise ValueError("obs contain NaN or Inf")
        _check_noise(noise)
        n_frames = self._horizon(T)
        frames = _frame_indices(frames, obs.shape[-2], n_frames)
        batch = torch.broadcast_shapes(mean.shape[:-1], obs.shape[:-2])
        if len(batch) > 1:
            raise ValueError(f"at most one batch dimension is supported, got {batch}")
        basis_rows = self._basis(n_frames)[frames]
        design, projected, _ = _compress(basis_rows, obs)
        innovation = self._innovation(design, noise)
        residual = self._residual(design, projected, mean)
        update = innovation.gain_solve(residual.reshape(-1, residual.shape[-1]).T)
        new_mean = mean + update.T.reshape(*batch, -1)
        posterior = copy.copy(self)
        posterior._mean, posterior._cov, posterior._lowrank = new_mean, None, None
        posterior._pending = innovation
        return posterior

    def mean_predictor(
        self,
        frames: int | Sequence[int] | torch.Tensor | np.ndarray,
        noise: float = 1e-6,
        T: int | None = None,
    ) -> MeanPredictor:
        """The posterior mean trajectory as a precomputed function of the observations.

        The posterior mean of thesis eq. 2.14,
        ``mu' = mu + Sigma H^T (H Sigma H^T + noise I)^-1 (y - H mu)``, is affine in the
        observations ``y`` for fixed observed frames, noise and trajectory length ``T``
        (so is the lossless compression of ``k > n_basis`` frames). ``frames`` is a number
        ``k`` (the first ``k`` frames) or the observed frame indices; the returned
        :class:`MeanPredictor` maps ``obs`` ``(k, D)`` or ``(B, k, D)`` to what
        ``self.condition(obs, frames, noise, T).mean(T)`` gives, up to rounding.
        """
        if self.batch_shape:
            raise ValueError(
                f"mean_predictor needs an unbatched ProMP, got batch shape {self.batch_shape}"
            )
        _check_noise(noise)
        n_frames = self._horizon(T)
        phi = self._basis(n_frames)
        basis_rows = phi[_predictor_frames(frames, n_frames)]
        n_obs, n_dims = basis_rows.shape[0], self.n_dims
        # compression (r, k): the observations' (linear) map onto the design's rows
        design, compression, _ = _compress(basis_rows, torch.eye(n_obs, dtype=DTYPE))
        innovation = self._innovation(design, noise)
        zero_obs = design.new_zeros(design.shape[0], n_dims)
        offset = self.weight_mean + innovation.gain_solve(
            self._residual(design, zero_obs, self.weight_mean)[:, None]
        ).squeeze(1)
        own, left, right = innovation.gain_parts()
        right = right.reshape(-1, n_dims, design.shape[0]) @ compression  # (m, D, k)
        return MeanPredictor(
            offset=self._trajectories(phi, offset[:, None])[0],
            own=phi @ own @ compression,
            coupling_in=right.permute(2, 1, 0).reshape(n_obs * n_dims, -1),
            coupling_out=self._trajectories(phi, left).reshape(left.shape[1], -1),
        )

    def _trajectories(self, phi: torch.Tensor, weights: torch.Tensor) -> torch.Tensor:
        """``Psi^T w`` for the columns of ``weights`` ``(K, c)``: ``(c, T, D)``."""
        per_dim = phi @ weights.reshape(self.n_dims, self.n_basis, -1)  # (D, T, c)
        return per_dim.permute(2, 1, 0)

    def _innovation(
        self, design: torch.Tensor, noise: float
    ) -> _DenseInnovation | _LowRankInnovation:
        """``H Sigma H^T + noise I`` for ``H = I_D kron design``, ready to solve with."""
        if self._lowrank is not None:
            return _LowRankInnovation(*self._lowrank, design, noise)
        return _DenseInnovation(self.weight_cov, design, noise)

    def _residual(
        self, design: torch.Tensor, projected: torch.Tensor, mean: torch.Tensor
    ) -> torch.Tensor:
        """``y - H mu`` in the (compressed) observation space, ``(..., D r)`` dimension-major."""
        weights = mean.reshape(*mean.shape[:-1], self.n_dims, self.n_basis)
        residual = (projected - design @ weights.transpose(-1, -2)).transpose(-1, -2)
        return residual.reshape(*residual.shape[:-2], -1)

    # ------------------------------------------------------------------ evaluation

    def mean(self, T: int | None = None) -> torch.Tensor:
        """Mean trajectory ``Psi_t^T mu_w``: ``(T, D)``, or ``(B, T, D)`` for a batch."""
        phi = self._basis(T)
        weights = self.weight_mean.reshape(*self.batch_shape, self.n_dims, self.n_basis)
        return phi @ weights.transpose(-1, -2)

    def variance(self, T: int | None = None) -> torch.Tensor:
        """Marginal variance per frame and dimension, ``Psi_t^T Sigma_w Psi_t``: ``(T, D)``."""
        phi = self._basis(T)
        blocks = self._cov_blocks()
        diagonal = blocks[torch.arange(self.n_dims), :, torch.arange(self.n_dims), :]
        return torch.einsum("ti,dij,tj->td", phi, diagonal, phi)

    def cov(self, T: int | None = None) -> torch.Tensor:
        """Full trajectory covariance ``(T D, T D)``, time-major (index ``t * D + d``)."""
        phi = self._basis(T)
        full = torch.einsum("ti,diej,sj->tdse", phi, self._cov_blocks(), phi)
        size = phi.shape[0] * self.n_dims
        return full.reshape(size, size)

    def sample(
        self, n: int, T: int | None = None, generator: torch.Generator | None = None
    ) -> torch.Tensor:
        """``n`` trajectories drawn from the ProMP: ``(n, T, D)``, or ``(B, n, T, D)``."""
        if n < 1:
            raise ValueError(f"n must be >= 1, got {n}")
        size = self.weight_mean.shape[-1]
        noise = torch.randn(*self.batch_shape, n, size, dtype=DTYPE, generator=generator)
        if self._lowrank is not None:
            factor, iso = self._lowrank  # w = mu + F e1 + sqrt(s) e2, e1 ~ N(0, I_N)
            extra = torch.randn(*self.batch_shape, n, factor.shape[1], dtype=DTYPE,
                                generator=generator)  # fmt: skip
            draws = extra @ factor.T + math.sqrt(iso) * noise
        else:
            draws = noise @ robust_cholesky(self.weight_cov, "the weight covariance").T
        weights = self.weight_mean[..., None, :] + draws
        phi = self._basis(T)
        weights = weights.reshape(*weights.shape[:-1], self.n_dims, self.n_basis)
        return phi @ weights.transpose(-1, -2)

    def log_likelihood(self, traj: torch.Tensor | np.ndarray, noise: float = 1e-6) -> torch.Tensor:
        """Log density of trajectories under ``y ~ N(H mu_w, H Sigma_w H^T + noise I)``.

        ``traj`` is ``(T, D)`` (a scalar result) or ``(N, T, D)`` (shape ``(N,)``). Frames
        beyond ``n_basis`` are compressed exactly as in :meth:`condition`: the part of a
        trajectory outside the basis' span only meets the observation noise.
        """
        if self.batch_shape:
            raise ValueError("log_likelihood needs an unbatched ProMP")
        traj = _as_float64(traj, "traj")
        if traj.ndim not in (2, 3) or traj.shape[-1] != self.n_dims or traj.shape[-2] < 1:
            raise ValueError(
                f"traj must have shape (T, {self.n_dims}) or (N, T, {self.n_dims}),"
                f" got {tuple(traj.shape)}"
            )
        _check_noise(noise)
        n_frames = traj.shape[-2]
        design, projected, outside = _compress(self._basis(n_frames), traj)
        innovation = self._innovation(design, noise)
        residual = self._residual(design, projected, self.weight_mean)
        flat = residual.reshape(-1, residual.shape[-1])
        inside_dim = residual.shape[-1]
        outside_dim = (n_frames - design.shape[0]) * self.n_dims
        log_p = -0.5 * innovation.quad_form(flat.T) - 0.5 * innovation.log_det()
        log_p = log_p - 0.5 * inside_dim * math.log(2 * math.pi)
        log_p = log_p - 0.5 * outside_dim * math.log(2 * math.pi * noise)
        log_p = log_p - 0.5 * outside.reshape(-1) / noise
        return log_p.reshape(traj.shape[:-2])

    # ------------------------------------------------------------------ helpers

    def _fitted(self) -> torch.Tensor:
        if self._mean is None:
            raise ValueError("this ProMP has no weight distribution yet: call fit(demos) first")
        return self._mean

    def _cov_blocks(self) -> torch.Tensor:
        """``Sigma_w`` as ``(D, n_basis, D, n_basis)`` blocks."""
        shape = (self.n_dims, self.n_basis, self.n_dims, self.n_basis)
        return self.weight_cov.reshape(shape)

    def _horizon(self, n_frames: int | None) -> int:
        n_frames = self.n_frames if n_frames is None else n_frames
        if n_frames is None:
            raise ValueError("pass the trajectory length T (this ProMP has no default n_frames)")
        if int(n_frames) != n_frames or n_frames < 1:
            raise ValueError(f"the trajectory length T must be an integer >= 1, got {n_frames}")
        return int(n_frames)

    def __repr__(self) -> str:
        state = "unfitted" if self._mean is None else f"D={self.n_dims}, batch={self.batch_shape}"
        return (
            f"ProMP(n_basis={self.n_basis}, width={self.width:g}, basis={self.basis!r}, "
            f"{state}, n_frames={self.n_frames})"
        )


@dataclasses.dataclass(frozen=True, eq=False)
class MeanPredictor:
    """The posterior mean trajectory as an affine function of the observations (eq. 2.14).

    Built by :meth:`ProMP.mean_predictor` for fixed observed frames, noise and length
    ``T``. Calling it with ``obs`` ``(k, D)`` or ``(B, k, D)`` (numpy or torch) returns the
    posterior mean trajectory ``(T, D)`` or ``(B, T, D)`` (torch float64)::

        offset + own @ obs + (obs_flat @ coupling_in @ coupling_out) as (T, D)

    with ``obs_flat`` and the trajectory time-major (index ``t * D + d``). ``own``
    ``(T, k)`` maps each dimension's observations onto its own trajectory (the same for
    every dimension); ``coupling_in`` ``(k D, m)`` and ``coupling_out`` ``(m, T D)`` are the
    rest. For a fitted ProMP (``Sigma_w = F F^T + s I``) ``m`` is the number of
    demonstrations, so a prediction reads far less memory than the single dense
    ``(k D, T D)`` matrix (9 MB for D = 75, k = 4, T = 50); for any other covariance
    ``m = D min(k, n_basis)``.
    """

    offset: torch.Tensor
    own: torch.Tensor
    coupling_in: torch.Tensor
    coupling_out: torch.Tensor

    def __call__(self, obs: torch.Tensor | np.ndarray) -> torch.Tensor:
        obs = torch.as_tensor(obs, dtype=DTYPE)
        n_frames, n_dims = self.offset.shape
        if obs.ndim not in (2, 3) or obs.shape[-2:] != (self.own.shape[1], n_dims):
            raise ValueError(
                f"obs must have shape ({self.own.shape[1]}, {n_dims}) or"
                f" (B, {self.own.shape[1]}, {n_dims}), got {tuple(obs.shape)}"
            )
        batch = obs.shape[:-2]
        coupled = obs.reshape(*batch, -1) @ self.coupling_in @ self.coupling_out
        return self.offset + self.own @ obs + coupled.view(*batch, n_frames, n_dims)


class _DenseInnovation:
    """``S = H Sigma H^T + noise I`` for any ``Sigma``, factorised by Cholesky.

    ``H = I_D kron design`` with ``design`` ``(r, n_basis)``; ``Sigma H^T`` ``(K, D r)``
    and ``S`` use the block structure (cost ``K^2 r`` and ``(D r)^2 n_basis``), no dense H.
    """

    def __init__(self, cov: torch.Tensor, design: torch.Tensor, noise: float) -> None:
        self.prior_cov = cov
        size, n_basis = cov.shape[0], design.shape[1]
        n_dims, rows = size // n_basis, design.shape[0]
        self.design = design
        self.gain_t = (cov.reshape(size * n_dims, n_basis) @ design.T).reshape(size, -1)
        blocks = self.gain_t.reshape(n_dims, n_basis, n_dims * rows)
        matrix = torch.einsum("ri,dim->drm", design, blocks).reshape(n_dims * rows, -1)
        matrix = 0.5 * (matrix + matrix.T)
        matrix.diagonal().add_(noise)
        self.factor = robust_cholesky(matrix, "the innovation covariance H Sigma H^T + noise I")

    def gain_solve(self, rhs: torch.Tensor) -> torch.Tensor:
        """``Sigma H^T S^-1 rhs`` for ``rhs`` ``(D r, c)``: ``(K, c)``."""
        return self.gain_t @ torch.cholesky_solve(rhs, self.factor)

    def gain_parts(self) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """The gain ``Sigma H^T S^-1 = I_D kron own + left @ right`` (see the low-rank one).

        Without structure in ``Sigma``: ``own = 0``, ``left = Sigma H^T``, ``right = S^-1``
        (Cholesky solves of the identity).
        """
        eye = torch.eye(self.factor.shape[0], dtype=DTYPE)
        own = torch.zeros_like(self.design.T)
        return own, self.gain_t, torch.cholesky_solve(eye, self.factor)

    def quad_form(self, x: torch.Tensor) -> torch.Tensor:
        """``x^T S^-1 x`` per column of ``x``."""
        return torch.linalg.solve_triangular(self.factor, x, upper=False).square().sum(dim=0)

    def log_det(self) -> torch.Tensor:
        return 2.0 * torch.log(self.factor.diagonal()).sum()

    def posterior_cov(self) -> torch.Tensor:
        """``Sigma - Sigma H^T S^-1 H Sigma`` as ``Sigma - V^T V`` with ``V = L^-1 H Sigma``."""
        update = torch.linalg.solve_triangular(self.factor, self.gain_t.T, upper=False)
        return self.prior_cov - update.T @ update


class _LowRankInnovation:
    """``S = H Sigma H^T + noise I`` for a fitted ``Sigma = F F^T + s I`` (``F`` is ``(K, N)``).

    ``S = B + U U^T`` with the block-diagonal ``B = I_D kron (s A A^T + noise I)`` and
    ``U = H F``. One eigendecomposition ``A A^T = E diag(lambda) E^T`` (``r x r``, shared by
    all dimensions) gives the whitener ``M = diag(s lambda + noise)^-1/2 E^T`` with
    ``M B_d M^T = I``; in whitened coordinates ``V = (I_D kron M) U`` the Woodbury identity
    and the matrix determinant lemma read ``S^-1 = M^T (I - V C^-1 V^T) M`` (per block)
    and ``det S = det B det C`` with the capacitance ``C = I_N + V^T V`` (eigenvalues >= 1).
    Cost ``O(D r N^2)``: no ``K x K`` or ``D r x D r`` matrix is formed.
    """

    def __init__(
        self, factor: torch.Tensor, iso: float, design: torch.Tensor, noise: float
    ) -> None:
        size, n_basis = factor.shape[0], design.shape[1]
        self.n_dims, self.rows = size // n_basis, design.shape[0]
        self.factor, self.iso, self.design, self.noise = factor, iso, design, noise
        lam, vecs = torch.linalg.eigh(design @ design.T)
        scale = (iso * lam.clamp_min(0.0) + noise).rsqrt()
        self.whitener = scale[:, None] * vecs.T
        self.design_w = self.whitener @ design
        blocks = self.design_w @ factor.reshape(self.n_dims, n_basis, -1)
        self.v = blocks.reshape(self.n_dims * self.rows, -1)
        capacitance = self.v.T @ self.v
        capacitance.diagonal().add_(1.0)
        self.cap_factor = robust_cholesky(capacitance, "the capacitance I + V^T V")
        self.scale = scale

    def _whiten(self, x: torch.Tensor) -> torch.Tensor:
        """``(I_D kron M) x`` for ``x`` ``(D r, c)``."""
        return (self.whitener @ x.reshape(self.n_dims, self.rows, -1)).reshape(x.shape)

    def _core(self, w: torch.Tensor) -> torch.Tensor:
        """``L_C^-1 V^T w``: the part of a whitened ``w`` that the low-rank term explains."""
        return torch.linalg.solve_triangular(self.cap_factor, self.v.T @ w, upper=False)

    def gain_solve(self, rhs: torch.Tensor) -> torch.Tensor:
        """``Sigma H^T S^-1 rhs`` for ``rhs`` ``(D r, c)``: ``(K, c)``.

        With ``y = (I - V C^-1 V^T) (I_D kron M) rhs``, this is
        ``F V^T y + s (I_D kron (M A))^T y``.
        """
        w = self._whiten(rhs)
        y = w - self.v @ torch.cholesky_solve(self.v.T @ w, self.cap_factor)
        h_t = self.design_w.T @ y.reshape(self.n_dims, self.rows, -1)
        return self.factor @ (self.v.T @ y) + self.iso * h_t.reshape(-1, rhs.shape[1])

    def gain_parts(self) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """The gain ``Sigma H^T S^-1 = I_D kron own + left @ right`` (thesis eq. 2.14).

        Expanding :meth:`gain_solve` with ``F V^T (I - V C^-1 V^T) = F C^-1 V^T``:
        ``own = s (M A)^T M`` ``(n_basis, r)``, ``left = F - s (I_D kron (M A))^T V``
        ``(K, N)`` (that is ``(I_D kron Q) F``, ``Q`` as in :meth:`posterior_cov`) and
        ``right = C^-1 V^T (I_D kron M)`` ``(N, D r)``: rank ``N`` besides one block shared
        by all dimensions.
        """
        own = self.iso * self.design_w.T @ self.whitener
        blocks = self.v.reshape(self.n_dims, self.rows, -1)  # V per dimension, (D, r, N)
        left = self.factor - self.iso * (self.design_w.T @ blocks).reshape(self.factor.shape)
        v_t_whitener = (self.whitener.T @ blocks).permute(2, 0, 1).reshape(blocks.shape[2], -1)
        return own, left, torch.cholesky_solve(v_t_whitener, self.cap_factor)

    def quad_form(self, x: torch.Tensor) -> torch.Tensor:
        """``x^T S^-1 x`` per column of ``x``."""
        w = self._whiten(x)
        return w.square().sum(dim=0) - self._core(w).square().sum(dim=0)

    def log_det(self) -> torch.Tensor:
        log_det_block = -2.0 * torch.log(self.scale).sum()
        return 2.0 * torch.log(self.cap_factor.diagonal()).sum() + self.n_dims * log_det_block

    def posterior_cov(self) -> torch.Tensor:
        """The posterior ``Sigma_w``, positive semi-definite by construction.

        Split the prior as ``w = F e + u`` with ``e ~ N(0, I_N)``, ``u ~ N(0, s I)``. Given
        ``e``, the posterior of ``w`` has the block-diagonal covariance ``s Q`` with
        ``Q = (I + s A^T A / noise)^-1`` per dimension, and a mean linear in ``e`` with
        slope ``Q F``; the posterior of ``e`` has covariance ``C^-1``. Hence (law of total
        covariance) ``Sigma' = I_D kron (s Q) + X X^T`` with ``X = (I_D kron Q) F L_C^-T``:
        a sum of two positive semi-definite terms, without the cancellation of
        ``Sigma - Sigma H^T S^-1 H Sigma``. Cost ``O(K^2 N)``.
        """
        lam, vecs = torch.linalg.eigh(self.design.T @ self.design)
        shrink = 1.0 / (1.0 + self.iso * lam.clamp_min(0.0) / self.noise)
        q = (vecs * shrink) @ vecs.T
        n_basis = q.shape[0]
        slope = (q @ self.factor.reshape(self.n_dims, n_basis, -1)).reshape(self.factor.shape)
        x = torch.linalg.solve_triangular(self.cap_factor, slope.T, upper=False)
        return torch.block_diag(*[self.iso * q] * self.n_dims) + x.T @ x


def _compress(
    basis_rows: torch.Tensor, values: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Lossless compression of ``k`` observed frames onto at most ``n_basis`` rows.

    Returns ``(design, projected, outside)``: with ``k <= n_basis`` the design is the
    observed basis rows and the values are unchanged; otherwise a thin QR
    ``basis_rows = Q R`` gives the design ``R`` and the projected values ``Q^T y``
    (per dimension), and ``outside`` is the squared norm of the part of ``y`` outside the
    basis' span (per batch member), which only the observation noise explains.
    """
    k, n_basis = basis_rows.shape
    if k <= n_basis:
        return basis_rows, values, values.new_zeros(values.shape[:-2])
    q, r = torch.linalg.qr(basis_rows, mode="reduced")
    projected = q.T @ values
    outside = ((values - q @ projected) ** 2).sum(dim=(-1, -2))
    return r, projected, outside


def _frame_indices(frames: object, k: int, n_frames: int) -> slice | torch.Tensor:
    """The observed frames as an index into the basis rows (``slice(0, k)`` by default)."""
    if frames is None:
        if k > n_frames:
            raise ValueError(f"{k} observed frames do not fit a trajectory of T={n_frames} frames")
        return slice(0, k)
    index = np.asarray(frames.cpu() if isinstance(frames, torch.Tensor) else frames)
    if index.ndim != 1 or len(index) != k:
        raise ValueError(
            f"frames must list the {k} observed frame indices, got shape {index.shape}"
        )
    if not np.issubdtype(index.dtype, np.integer):
        raise ValueError(f"frames must be integer frame indices, got dtype {index.dtype}")
    if ((index < 0) | (index >= n_frames)).any():
        raise ValueError(
            f"frames must lie in [0, {n_frames}) for T={n_frames}, got {index.tolist()}"
        )
    return torch.from_numpy(index.astype(np.int64))


def _predictor_frames(frames: object, n_frames: int) -> slice | torch.Tensor:
    """The frames of :meth:`ProMP.mean_predictor`: a count ``k`` (the first ``k``) or indices."""
    if isinstance(frames, int | np.integer):
        count, indices = int(frames), None
    else:
        shape = np.shape(frames)
        count, indices = (shape[0] if len(shape) == 1 else 0), frames
    if count < 1:
        raise ValueError(
            "frames must be a number k >= 1 (the first k frames) or a non-empty 1-D sequence"
            f" of frame indices, got {frames!r}"
        )
    return _frame_indices(indices, count, n_frames)


def _check_basis(n_basis: int, width: float, basis: str) -> None:
    if basis not in BASES:
        raise ValueError(f"basis must be one of {', '.join(BASES)}, got {basis!r}")
    if int(n_basis) != n_basis or n_basis < 1:
        raise ValueError(f"n_basis must be an integer >= 1, got {n_basis}")
    if not (math.isfinite(width) and width > 0):
        raise ValueError(f"width must be a finite number > 0, got {width}")


def _check_noise(noise: float) -> None:
    if not (math.isfinite(noise) and noise > 0):
        raise ValueError(f"noise must be a finite number > 0, got {noise}")


def _as_float64(value: torch.Tensor | np.ndarray, name: str) -> torch.Tensor:
    try:
        return torch.as_tensor(value, dtype=DTYPE)
    except (TypeError, ValueError, RuntimeError) as err:
        raise ValueError(f"{name} must be a numeric array, got {type(value).__name__}") from err
