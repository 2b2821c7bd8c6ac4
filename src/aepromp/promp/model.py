"""The ProMP model: a weight distribution over basis weights, fitted or given.

A trajectory ``y_t`` of ``D`` dimensions at phase ``z_t = t / (T - 1)`` is
``y_t = Psi_t^T w`` (eq. 2.9), with ``Psi_t`` block diagonal over the dimensions and the
normalised basis ``phi(z_t)`` of ``n_basis`` functions in each block (eq. 2.10-2.11). The
weights are ordered dimension-major, ``w[d * n_basis + i]``, and distributed as
``N(mu_w, Sigma_w)`` with a full covariance that couples the dimensions (eq. 2.12).

Numerics (float64 throughout):

- the structure of ``Psi`` is exploited: products with it cost ``O(D * n_basis)`` per row,
  never a dense ``(k D) x (D n_basis)`` matrix product;
- a fitted ProMP keeps its covariance as ``F F^T + s I`` (``F`` the scaled, centred
  demonstration weights, rank <= N - 1), which conditioning exploits
  (:mod:`aepromp.promp.conditioning`);
- for fixed observed frames the posterior mean is affine in the observations:
  :meth:`ProMP.mean_predictor` computes that map once (:class:`MeanPredictor`), so that a
  prediction is three small matrix products.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Sequence

import numpy as np
import torch

from .bases import cached_basis, check_basis
from .conditioning import (
    DenseInnovation,
    LowRankInnovation,
    MeanPredictor,
    compress,
    frame_indices,
    predictor_frames,
)
from .fitting import regress, shrunk_gaussian
from .linalg import (
    DTYPE,
    as_float64,
    check_noise,
    dense_draws,
    low_rank_draws,
)

#: An observation noise variance ``Sigma_y`` (eq. 2.13): one for every dimension, one per
#: dimension ``(D,)``, or None (no observation term).
NoiseVariance = float | np.ndarray | torch.Tensor | None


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
        check_basis(n_basis, width, basis)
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
        #: Per dimension, the variance of the demonstrations around their basis regression
        #: (``(D,)``, set by :meth:`fit`): an estimate of the observation noise ``Sigma_y``.
        self.residual_variance: torch.Tensor | None = None
        self._mean: torch.Tensor | None = None
        self._cov: torch.Tensor | None = None
        #: ``(F, s)`` with ``Sigma_w = F F^T + s I`` for a fitted ProMP (low rank + isotropic).
        self._lowrank: tuple[torch.Tensor, float] | None = None
        #: The conditioning step of a posterior whose ``Sigma_w`` is not formed yet.
        self._pending: DenseInnovation | LowRankInnovation | None = None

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
        mean = as_float64(mean, "mean")
        cov = as_float64(cov, "cov")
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
        ``mu_w`` is their mean and ``Sigma_w`` their shrunk sample covariance. The mean squared
        residual of the regression per dimension (``N (T - n_basis)`` degrees of freedom) is
        kept as :attr:`residual_variance`, the estimate of ``Sigma_y`` in eq. 2.13.
        """
        demos = as_float64(demos, "demos")
        if demos.ndim != 3:
            raise ValueError(f"demos must have shape (N, T, D), got {tuple(demos.shape)}")
        n_demos, n_frames, n_dims = demos.shape
        if n_demos < 2:
            raise ValueError(f"fit needs at least 2 demos to estimate a covariance, got {n_demos}")
        if n_frames < 2 or n_dims < 1:
            raise ValueError(f"demos need T >= 2 frames and D >= 1, got {tuple(demos.shape)}")
        if not bool(torch.isfinite(demos).all()):
            raise ValueError("demos contain NaN or Inf")
        weights, residual = regress(self._basis(n_frames), demos, self.ridge)
        weights = weights.reshape(n_demos, -1)
        mean, lowrank = shrunk_gaussian(weights, self.shrinkage, self.min_variance)
        self._set(mean, None, n_frames, lowrank=lowrank)
        self.residual_variance = residual.clamp_min(self.min_variance)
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
        return cached_basis(self._horizon(n_frames), self.n_basis, self.width, self.basis)

    def _output_basis(self, n_frames: int | None) -> torch.Tensor:
        """The basis of the trajectories that the moments, the samples and the mean
        predictor give: the observations' own (:meth:`_basis`; a subclass may roll the
        weights out on another, :mod:`aepromp.primitives.prodmp`)."""
        return self._basis(n_frames)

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
        obs = as_float64(obs, "obs")
        n_dims = self.n_dims
        if obs.ndim not in (2, 3) or obs.shape[-1] != n_dims or obs.shape[-2] == 0:
            raise ValueError(
                f"obs must have shape (k, {n_dims}) or (B, k, {n_dims}) with k >= 1,"
                f" got {tuple(obs.shape)}"
            )
        if not bool(torch.isfinite(obs).all()):
            raise ValueError("obs contain NaN or Inf")
        check_noise(noise)
        n_frames = self._horizon(T)
        frames = frame_indices(frames, obs.shape[-2], n_frames)
        batch = torch.broadcast_shapes(mean.shape[:-1], obs.shape[:-2])
        if len(batch) > 1:
            raise ValueError(f"at most one batch dimension is supported, got {batch}")
        basis_rows = self._basis(n_frames)[frames]
        design, projected, _ = compress(basis_rows, obs)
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
        check_noise(noise)
        n_frames = self._horizon(T)
        basis_rows = self._basis(n_frames)[predictor_frames(frames, n_frames)]
        phi = self._output_basis(n_frames)
        n_obs, n_dims = basis_rows.shape[0], self.n_dims
        # compression (r, k): the observations' (linear) map onto the design's rows
        design, compression, _ = compress(basis_rows, torch.eye(n_obs, dtype=DTYPE))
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
    ) -> DenseInnovation | LowRankInnovation:
        """``H Sigma H^T + noise I`` for ``H = I_D kron design``, ready to solve with."""
        if self._lowrank is not None:
            return LowRankInnovation(*self._lowrank, design, noise)
        return DenseInnovation(self.weight_cov, design, noise)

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
        phi = self._output_basis(T)
        weights = self.weight_mean.reshape(*self.batch_shape, self.n_dims, self.n_basis)
        return phi @ weights.transpose(-1, -2)

    def variance(self, T: int | None = None, noise: NoiseVariance = None) -> torch.Tensor:
        """Marginal variance per frame and dimension, ``Psi_t^T Sigma_w Psi_t``: ``(T, D)``;
        with ``noise`` (a variance, or one per dimension ``(D,)``) the observation term of
        eq. 2.13 is added, ``Psi_t^T Sigma_w Psi_t + Sigma_y``."""
        phi = self._output_basis(T)
        return torch.einsum("ti,dij,tj->td", phi, self._diagonal_blocks(), phi) + self._noise(noise)

    def cov(self, T: int | None = None) -> torch.Tensor:
        """Full trajectory covariance ``(T D, T D)``, time-major (index ``t * D + d``)."""
        phi = self._output_basis(T)
        full = torch.einsum("ti,diej,sj->tdse", phi, self._cov_blocks(), phi)
        size = phi.shape[0] * self.n_dims
        return full.reshape(size, size)

    def sample(
        self,
        n: int,
        T: int | None = None,
        generator: torch.Generator | None = None,
        noise: NoiseVariance = None,
    ) -> torch.Tensor:
        """``n`` trajectories drawn from the ProMP: ``(n, T, D)``, or ``(B, n, T, D)``; with
        ``noise`` (as in :meth:`variance`) every frame gets its ``N(0, Sigma_y)`` draw too.

        A posterior (:meth:`condition`) is sampled pathwise, by Matheron's rule (Wilson et
        al., "Efficiently sampling functions from Gaussian process posteriors", ICML 2020):
        ``w' = mu' + d - G (H d + e)`` with a prior draw ``d ~ N(0, Sigma_w)``, observation
        noise ``e ~ N(0, noise I)`` and the gain ``G = Sigma_w H^T (H Sigma_w H^T +
        noise I)^-1`` of eq. 2.14. Its covariance is exactly the posterior's (eq. 2.15),
        ``(I - G H) Sigma_w (I - G H)^T + noise G G^T = Sigma_w - G H Sigma_w``, and no
        ``K x K`` matrix is formed or factorised for a fitted prior.
        """
        if n < 1:
            raise ValueError(f"n must be >= 1, got {n}")
        count = math.prod(self.batch_shape) * n
        if self._pending is not None:
            draws = self._pathwise_draws(self._pending, count, generator)
        elif self._lowrank is not None:
            draws = low_rank_draws(*self._lowrank, count, generator)
        else:
            draws = dense_draws(self.weight_cov, count, generator)
        weights = self.weight_mean[..., None, :] + draws.reshape(*self.batch_shape, n, -1)
        phi = self._output_basis(T)
        weights = weights.reshape(*weights.shape[:-1], self.n_dims, self.n_basis)
        trajectories = phi @ weights.transpose(-1, -2)
        if noise is None:
            return trajectories
        scale = self._noise(noise).sqrt()
        return trajectories + scale * torch.randn(
            trajectories.shape, dtype=DTYPE, generator=generator
        )

    def _noise(self, noise: NoiseVariance) -> torch.Tensor:
        """The observation noise variance ``Sigma_y`` as a ``(D,)`` tensor (0 for None)."""
        if noise is None:
            return torch.zeros(self.n_dims, dtype=DTYPE)
        variance = as_float64(noise, "noise").reshape(-1)
        if variance.shape[0] not in (1, self.n_dims):
            raise ValueError(f"noise must be a variance or {self.n_dims} variances, got "
                             f"{tuple(variance.shape)}")  # fmt: skip
        if not bool((torch.isfinite(variance) & (variance >= 0)).all()):
            raise ValueError("noise variances must be finite and >= 0")
        return variance.expand(self.n_dims)

    def _pathwise_draws(
        self,
        innovation: DenseInnovation | LowRankInnovation,
        count: int,
        generator: torch.Generator | None,
    ) -> torch.Tensor:
        """``count`` draws of ``w' - mu'`` from a posterior, ``d - G (H d + e)``: ``(count, K)``."""
        prior = innovation.prior_draws(count, generator)
        weights = prior.reshape(count, self.n_dims, self.n_basis)
        observed = (weights @ innovation.design.T).reshape(count, -1)  # H d, dimension-major
        noise = torch.randn(observed.shape, dtype=DTYPE, generator=generator)
        observed = observed + math.sqrt(innovation.noise) * noise
        return prior - innovation.gain_solve(observed.T).T

    def log_likelihood(self, traj: torch.Tensor | np.ndarray, noise: float = 1e-6) -> torch.Tensor:
        """Log density of trajectories under ``y ~ N(H mu_w, H Sigma_w H^T + noise I)``.

        ``traj`` is ``(T, D)`` (a scalar result) or ``(N, T, D)`` (shape ``(N,)``). Frames
        beyond ``n_basis`` are compressed exactly as in :meth:`condition`: the part of a
        trajectory outside the basis' span only meets the observation noise.
        """
        if self.batch_shape:
            raise ValueError("log_likelihood needs an unbatched ProMP")
        traj = as_float64(traj, "traj")
        if traj.ndim not in (2, 3) or traj.shape[-1] != self.n_dims or traj.shape[-2] < 1:
            raise ValueError(
                f"traj must have shape (T, {self.n_dims}) or (N, T, {self.n_dims}),"
                f" got {tuple(traj.shape)}"
            )
        check_noise(noise)
        n_frames = traj.shape[-2]
        design, projected, outside = compress(self._basis(n_frames), traj)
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

    def _diagonal_blocks(self) -> torch.Tensor:
        """``Sigma_w``'s diagonal blocks ``(D, n_basis, n_basis)``, all that :meth:`variance`
        needs: of a low-rank prior or pending posterior without the ``K x K`` matrix."""
        self._fitted()
        if self._cov is None and isinstance(self._pending, LowRankInnovation):
            return self._pending.posterior_diagonal_blocks()
        if self._cov is None and self._lowrank is not None:
            factor, iso = self._lowrank
            per_dim = factor.reshape(self.n_dims, self.n_basis, -1)
            eye = torch.eye(self.n_basis, dtype=factor.dtype, device=factor.device)
            return per_dim @ per_dim.transpose(-1, -2) + iso * eye
        blocks = self._cov_blocks()
        return blocks[torch.arange(self.n_dims), :, torch.arange(self.n_dims), :]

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
