"""Fitting a ProMP's weight distribution to demonstrations (thesis section 2.6.4): the
ridge regression of every demonstration onto the basis, and the shrunk Gaussian of the
demonstrations' weights (Ledoit & Wolf 2004 motivate the form)."""

from __future__ import annotations

import math

import torch

from .linalg import DTYPE, robust_cholesky


def regress(
    phi: torch.Tensor, demos: torch.Tensor, ridge: float
) -> tuple[torch.Tensor, torch.Tensor]:
    """The ridge regression of every demonstration and dimension of ``demos`` ``(N, T, D)``
    onto the basis ``phi`` ``(T, n)``, ``w_d = (Phi^T Phi + lambda I)^-1 Phi^T y_d`` with
    ``lambda`` = ``ridge`` x the mean diagonal of ``Phi^T Phi``: weights ``(N, D, n)`` and
    the mean squared residual per dimension ``(D,)`` (``N (T - n)`` degrees of freedom)."""
    n_demos, n_frames, n_dims = demos.shape
    n_basis = phi.shape[1]
    gram = phi.T @ phi
    gram = gram + ridge * float(gram.diagonal().mean()) * torch.eye(n_basis, dtype=DTYPE)
    rhs = phi.T @ demos.permute(1, 0, 2).reshape(n_frames, n_demos * n_dims)
    coef = torch.cholesky_solve(rhs, robust_cholesky(gram, "the basis Gram matrix"))
    weights = coef.reshape(n_basis, n_demos, n_dims).permute(1, 2, 0)
    fitted = torch.einsum("ti,ndi->ntd", phi, weights)
    # degrees of freedom: T - n_basis residual frames per demonstration and dimension
    dof = n_demos * max(n_frames - n_basis, 1)
    return weights, (demos - fitted).square().sum(dim=(0, 1)) / dof


def shrunk_gaussian(
    weights: torch.Tensor, shrinkage: float, min_variance: float
) -> tuple[torch.Tensor, tuple[torch.Tensor, float]]:
    """The mean of the demonstrations' weights ``(N, K)`` and their sample covariance shrunk
    towards a scaled identity, ``Sigma_w = (1 - alpha) S + alpha nu I`` with ``alpha`` =
    ``shrinkage`` and ``nu = max(trace(S) / K, min_variance)``, kept as ``(F, s)`` with
    ``Sigma_w = F F^T + s I`` (``F`` the scaled, centred weights, rank <= N - 1)."""
    n_demos = weights.shape[0]
    mean = weights.mean(dim=0)
    # S = C^T C / (N - 1) is kept as its factor: Sigma_w = F F^T + s I
    centred = (weights - mean).T * math.sqrt((1.0 - shrinkage) / (n_demos - 1))
    nu = float((weights - mean).square().sum()) / ((n_demos - 1) * weights.shape[1])
    return mean, (centred, shrinkage * max(nu, min_variance))
