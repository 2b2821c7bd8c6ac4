"""The phase and the normalised basis functions of a ProMP (thesis eq. 2.10-2.11).

The basis is normalised in log space (a softmax of the log basis values), so no width
underflows or overflows: the thesis' instability with small widths and with the Von
Mises basis came from normalising raw exponentials.
"""

from __future__ import annotations

import functools
import math

import torch

from .linalg import DTYPE

BASES = ("gaussian", "vonmises")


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
    check_basis(n_basis, width, basis)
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
def cached_basis(n_frames: int, n_basis: int, width: float, basis: str) -> torch.Tensor:
    """:func:`basis_functions` at the phases of ``n_frames`` frames, cached (read only)."""
    return basis_functions(phase(n_frames), n_basis, width, basis)


def check_basis(n_basis: int, width: float, basis: str) -> None:
    """Check the basis settings: ValueError unless they are valid.

    ``basis`` must be one of :data:`BASES`, ``n_basis`` an integer >= 1 and ``width`` a
    finite number > 0.
    """
    if basis not in BASES:
        raise ValueError(f"basis must be one of {', '.join(BASES)}, got {basis!r}")
    if int(n_basis) != n_basis or n_basis < 1:
        raise ValueError(f"n_basis must be an integer >= 1, got {n_basis}")
    if not (math.isfinite(width) and width > 0):
        raise ValueError(f"width must be a finite number > 0, got {width}")
