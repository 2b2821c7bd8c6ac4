"""Linear algebra and input checks shared by the ProMP files (float64 throughout).

Every linear system is solved with a Cholesky factorisation, with growing jitter if a
factorisation fails (:func:`robust_cholesky`); no matrix is ever inverted explicitly.
"""

from __future__ import annotations

import math

import numpy as np
import torch

DTYPE = torch.float64
_JITTER_START = 1e-12  # relative to the mean diagonal
_JITTER_STEPS = 12  # up to 1e-1 of the mean diagonal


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


def dense_draws(cov: torch.Tensor, count: int, generator: torch.Generator | None) -> torch.Tensor:
    """``count`` draws from ``N(0, cov)``: ``(count, K)``, as ``L e`` with ``cov = L L^T``."""
    noise = torch.randn(count, cov.shape[0], dtype=DTYPE, generator=generator)
    return noise @ robust_cholesky(cov, "the weight covariance").T


def low_rank_draws(
    factor: torch.Tensor, iso: float, count: int, generator: torch.Generator | None
) -> torch.Tensor:
    """``count`` draws from ``N(0, F F^T + s I)``: ``(count, K)``, as ``F e1 + sqrt(s) e2``
    with ``e1 ~ N(0, I_N)``, ``e2 ~ N(0, I_K)`` (no ``K x K`` matrix is formed)."""
    isotropic = torch.randn(count, factor.shape[0], dtype=DTYPE, generator=generator)
    low_rank = torch.randn(count, factor.shape[1], dtype=DTYPE, generator=generator)
    return low_rank @ factor.T + math.sqrt(iso) * isotropic


def check_noise(noise: float) -> None:
    """ValueError unless the observation noise ``noise`` is a finite number > 0."""
    if not (math.isfinite(noise) and noise > 0):
        raise ValueError(f"noise must be a finite number > 0, got {noise}")


def as_float64(value: torch.Tensor | np.ndarray, name: str) -> torch.Tensor:
    """``value`` as a float64 tensor; ValueError naming ``name`` if it is not numeric."""
    try:
        return torch.as_tensor(value, dtype=DTYPE)
    except (TypeError, ValueError, RuntimeError) as err:
        raise ValueError(f"{name} must be a numeric array, got {type(value).__name__}") from err
