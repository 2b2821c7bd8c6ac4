"""Dense references and helpers of the ProMP tests (tests/test_promp_*.py; thesis section 2.6,
eq. 2.9-2.15; Paraschos et al. 2013).

Every expected value is computed here independently with dense numpy: the normalised basis
from eq. 2.10-2.11, the block-diagonal observation matrix H (rows time-major t * D + d, columns
dimension-major d * n_basis + i), the Gaussian posterior of eq. 2.14-2.15 with np.linalg.solve,
and the multivariate normal density with slogdet.
"""

from __future__ import annotations

import numpy as np
import torch

from aepromp.promp import ProMP

BASES = ("gaussian", "vonmises")
# Widths where the basis over T = 50 frames is well conditioned (cond(Phi) < 30).
WIDTH = {"gaussian": 3e-3, "vonmises": 0.1}
# Widths of the conditioning cases.
COND_WIDTH = {"gaussian": 1e-2, "vonmises": 0.2}


# ----------------------------------------------------------------------------- references
def ref_basis(T: int, n_basis: int, width: float, basis: str) -> np.ndarray:
    """(T, n_basis) normalised basis of eq. 2.10-2.11, a softmax over log b_i(z_t)."""
    z = np.arange(T) / (T - 1)
    if basis == "gaussian":
        centres = np.linspace(0.0, 1.0, n_basis)
        log_b = -((z[:, None] - centres[None, :]) ** 2) / (2.0 * width)
    else:
        centres = np.linspace(0.0, 1.0, n_basis, endpoint=False)
        log_b = np.cos(2.0 * np.pi * (z[:, None] - centres[None, :])) / width
    log_b = log_b - log_b.max(axis=1, keepdims=True)
    b = np.exp(log_b)
    return b / b.sum(axis=1, keepdims=True)


def ref_H(phi: np.ndarray, D: int) -> np.ndarray:
    """(k * D, D * n_basis) stacked Psi_t^T of the frames whose basis rows are ``phi`` (k, n)."""
    k, n_basis = phi.shape
    H = np.zeros((k * D, D * n_basis))
    for t in range(k):
        for d in range(D):
            H[t * D + d, d * n_basis : (d + 1) * n_basis] = phi[t]
    return H


def ref_posterior(mu, Sigma, H, y, noise):
    """Eq. 2.14-2.15 with Sigma_y* = noise * I, dense."""
    G = H @ Sigma @ H.T + noise * np.eye(H.shape[0])
    SHt = Sigma @ H.T
    gain = np.linalg.solve(G, SHt.T).T  # Sigma H^T G^-1 (G is symmetric)
    return mu + gain @ (y - H @ mu), Sigma - gain @ SHt.T


def ref_logpdf(y, m, C):
    sign, logdet = np.linalg.slogdet(C)
    assert sign > 0
    r = y - m
    return -0.5 * (len(y) * np.log(2.0 * np.pi) + logdet + r @ np.linalg.solve(C, r))


def lstsq_weights(demos: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """(N, D * n_basis) per-demo least-squares weights, dimension-major."""
    return np.stack([np.linalg.lstsq(phi, demo, rcond=None)[0].T.reshape(-1) for demo in demos])


# ----------------------------------------------------------------------------- helpers
def np64(x) -> np.ndarray:
    assert isinstance(x, torch.Tensor), type(x)
    assert x.dtype == torch.float64, x.dtype
    return x.detach().cpu().numpy()


def random_prior(D, n_basis, width=1e-2, basis="gaussian", n_frames=None, seed=0, scale=1.0):
    """A well-conditioned random SPD prior (eigenvalues within [0.5, ~4.5] * scale)."""
    rng = np.random.default_rng(seed)
    K = D * n_basis
    A = rng.normal(size=(K, K))
    cov = scale * (A @ A.T / K + 0.5 * np.eye(K))
    mean = rng.normal(size=K)
    promp = ProMP.from_distribution(mean, cov, n_basis, width, basis=basis, n_frames=n_frames)
    return promp, mean, cov


def smooth_demos(N: int, T: int, D: int, seed: int = 0) -> np.ndarray:
    """(N, T, D) random but smooth demonstrations: per dimension a shared shape made of a few
    low-frequency sines, varied per demonstration in amplitude, phase and offset."""
    rng = np.random.default_rng(seed)
    z = np.linspace(0.0, 1.0, T)[None, :, None, None]
    freq = np.array([0.5, 1.0, 1.5])
    amp = rng.normal(size=(1, 1, D, 3)) + 0.3 * rng.normal(size=(N, 1, D, 3))
    phase = rng.uniform(0, 2 * np.pi, size=(1, 1, D, 3)) + 0.2 * rng.normal(size=(N, 1, D, 3))
    offset = rng.normal(size=(1, 1, D)) + 0.2 * rng.normal(size=(N, 1, D))
    return (amp * np.sin(2 * np.pi * freq * z + phase)).sum(axis=-1) + offset


def assert_finite_symmetric_psd(
    C: torch.Tensor, sym_rel: float = 1e-10, psd_rel: float = 1e-8
) -> None:
    """C (torch, square) is finite, symmetric to ``sym_rel`` relative and its symmetric part
    has min eigenvalue >= -psd_rel * max eigenvalue.

    The PSD check is first a Cholesky of sym(C) + psd_rel * max(diag C) I (cheap), which
    succeeds only if min eig > -psd_rel * max(diag C) >= -psd_rel * max eig, so success proves
    the claim; eigvalsh is the fallback when it fails, so the check never fails wrongly."""
    # few full-size temporaries: the grid's largest covariances are 3750 x 3750
    scale = torch.maximum(C.amax(), -C.amin())  # NaN propagates through both
    assert torch.isfinite(scale), "NaN/Inf in the covariance"
    asym = float(torch.sub(C, C.T).abs_().max())
    assert asym <= sym_rel * float(scale), f"asymmetric: {asym} vs max {float(scale)}"
    sym = torch.add(C, C.T).mul_(0.5)
    jitter = psd_rel * sym.diagonal().max()
    assert jitter > 0, "non-positive diagonal"
    sym.diagonal().add_(jitter)
    _, info = torch.linalg.cholesky_ex(sym)
    if int(info) == 0:
        return
    sym.diagonal().sub_(jitter)
    ev = torch.linalg.eigvalsh(sym)
    assert ev[-1] > 0, float(ev[-1])
    assert ev[0] >= -psd_rel * ev[-1], (float(ev[0]), float(ev[-1]))
