"""Conditioning a ProMP on observed frames (thesis eq. 2.14-2.15): the innovation step.

- when more frames are observed than there are basis functions, the observations are
  first compressed without loss onto the basis (a thin QR of the observed basis rows,
  :func:`compress`): ``k`` frames of isotropic noise carry exactly the information of
  ``n_basis`` projected ones, so the system to factorise never exceeds the weight
  dimension;
- for a fitted ProMP, whose covariance is ``F F^T + s I`` (``F`` the scaled, centred
  demonstration weights, rank <= N - 1), :class:`LowRankInnovation` works with Woodbury's
  identity on an ``N x N`` capacitance matrix and never forms a ``K x K`` or ``kD x kD``
  system (the weight-space form's saving without an inverse of the prior covariance); the
  small ``r x r`` blocks that all dimensions share are solved with a symmetric
  eigendecomposition, and the posterior covariance is assembled as a sum of positive
  semi-definite terms;
- any other covariance (``from_distribution``, a posterior) takes the general path,
  :class:`DenseInnovation`: a Cholesky factorisation of ``H Sigma H^T + noise I`` with the
  block structure of ``H``;
- for fixed observed frames the posterior mean is affine in the observations: a
  :class:`MeanPredictor` holds that map.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import torch

from .linalg import DTYPE, dense_draws, low_rank_draws, robust_cholesky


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


class DenseInnovation:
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
        self.noise = noise

    def prior_draws(self, count: int, generator: torch.Generator | None) -> torch.Tensor:
        """``count`` draws of ``w - mu`` from the prior ``N(0, Sigma)``: ``(count, K)``."""
        return dense_draws(self.prior_cov, count, generator)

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


class LowRankInnovation:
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

    def prior_draws(self, count: int, generator: torch.Generator | None) -> torch.Tensor:
        """``count`` draws of ``w - mu`` from the prior ``N(0, F F^T + s I)``: ``(count, K)``."""
        return low_rank_draws(self.factor, self.iso, count, generator)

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
        q, x = self._posterior_parts()
        return torch.block_diag(*[self.iso * q] * self.n_dims) + x.T @ x

    def posterior_diagonal_blocks(self) -> torch.Tensor:
        """The ``D`` diagonal blocks of :meth:`posterior_cov`, ``(D, n_basis, n_basis)``:
        ``s Q + X_d X_d^T`` with ``X_d`` the rows of dimension ``d`` of ``X``. Cost
        ``O(D n_basis^2 N)``: the marginal variances need no ``K x K`` matrix."""
        q, x = self._posterior_parts()
        per_dim = x.reshape(x.shape[0], self.n_dims, -1).permute(1, 2, 0)  # (D, n_basis, N)
        return self.iso * q + per_dim @ per_dim.transpose(-1, -2)

    def _posterior_parts(self) -> tuple[torch.Tensor, torch.Tensor]:
        """``Q`` ``(n_basis, n_basis)`` and ``X^T = L_C^-1 ((I_D kron Q) F)^T`` ``(N, K)``
        of :meth:`posterior_cov`."""
        lam, vecs = torch.linalg.eigh(self.design.T @ self.design)
        shrink = 1.0 / (1.0 + self.iso * lam.clamp_min(0.0) / self.noise)
        q = (vecs * shrink) @ vecs.T
        n_basis = q.shape[0]
        slope = (q @ self.factor.reshape(self.n_dims, n_basis, -1)).reshape(self.factor.shape)
        return q, torch.linalg.solve_triangular(self.cap_factor, slope.T, upper=False)


def compress(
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


def frame_indices(frames: object, k: int, n_frames: int) -> slice | torch.Tensor:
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


def predictor_frames(frames: object, n_frames: int) -> slice | torch.Tensor:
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
    return frame_indices(indices, count, n_frames)
