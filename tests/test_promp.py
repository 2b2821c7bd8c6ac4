"""Tests of aepromp.promp: Probabilistic Movement Primitives (thesis section 2.6, eq. 2.9-2.15;
Paraschos et al. 2013).

Every expected value is computed here independently with dense numpy: the normalised basis
from eq. 2.10-2.11, the block-diagonal observation matrix H (rows time-major t * D + d, columns
dimension-major d * n_basis + i), the Gaussian posterior of eq. 2.14-2.15 with np.linalg.solve,
and the multivariate normal density with slogdet.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools

import numpy as np
import pytest
import torch

from aepromp.promp import ProMP, robust_cholesky

BASES = ("gaussian", "vonmises")
# Widths where the basis over T = 50 frames is well conditioned (cond(Phi) < 30).
WIDTH = {"gaussian": 3e-3, "vonmises": 0.1}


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
    scale = C.abs().max()  # NaN propagates through max
    assert torch.isfinite(scale), "NaN/Inf in the covariance"
    Ct = C.T.contiguous()
    asym = float((C - Ct).abs().max())
    assert asym <= sym_rel * float(scale), f"asymmetric: {asym} vs max {float(scale)}"
    sym = C + Ct
    sym *= 0.5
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


# ----------------------------------------------------------------------------- 1. basis
@pytest.mark.parametrize("basis", BASES)
@pytest.mark.parametrize("n_basis,width,T", [(5, 1e-2, 50), (25, 1e-3, 50), (10, 0.3, 17)])
def test_basis_matches_reference(basis, n_basis, width, T):
    promp = ProMP(n_basis=n_basis, width=width, basis=basis)
    phi = np64(promp.basis_matrix(T))
    assert phi.shape == (T, n_basis)
    np.testing.assert_allclose(phi.sum(axis=1), 1.0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(phi, ref_basis(T, n_basis, width, basis), rtol=0, atol=1e-12)


@pytest.mark.parametrize("basis", BASES)
@pytest.mark.parametrize("width", [1e-4, 1.0])
def test_basis_finite_and_normalised_for_extreme_widths(basis, width):
    for n_basis in range(3, 51):
        phi = np64(ProMP(n_basis=n_basis, width=width, basis=basis).basis_matrix(50))
        assert phi.shape == (50, n_basis)
        assert np.all(np.isfinite(phi)), n_basis
        assert np.all(phi >= 0), n_basis
        np.testing.assert_allclose(phi.sum(axis=1), 1.0, rtol=0, atol=1e-12, err_msg=n_basis)
        np.testing.assert_allclose(
            phi, ref_basis(50, n_basis, width, basis), rtol=0, atol=1e-12, err_msg=n_basis
        )


@pytest.mark.parametrize("width", [1e-4, 1e-2, 0.5, 1.0])
@pytest.mark.parametrize("n_basis,T", [(3, 10), (8, 50), (25, 37)])
def test_vonmises_basis_is_periodic(width, n_basis, T):
    phi = np64(ProMP(n_basis=n_basis, width=width, basis="vonmises").basis_matrix(T))
    np.testing.assert_allclose(phi[0], phi[-1], rtol=0, atol=1e-9)
    # ... and it is not trivially constant: the centres are linspace(0, 1, endpoint=False)
    assert np.argmax(phi[0]) == 0


def test_gaussian_basis_is_not_periodic():
    phi = np64(ProMP(n_basis=10, width=1e-2, basis="gaussian").basis_matrix(50))
    assert np.argmax(phi[0]) == 0 and np.argmax(phi[-1]) == 9


# ----------------------------------------------------------------------------- attributes
def test_from_distribution_attributes_and_moments_match_dense():
    D, n_basis, T = 3, 6, 12
    promp, mean, cov = random_prior(D, n_basis, width=2e-2, n_frames=T, seed=1)
    assert (promp.n_basis, promp.width, promp.basis, promp.n_dims, promp.n_frames) == (
        n_basis,
        2e-2,
        "gaussian",
        D,
        T,
    )
    np.testing.assert_array_equal(np64(promp.weight_mean), mean)
    np.testing.assert_array_equal(np64(promp.weight_cov), cov)
    H = ref_H(ref_basis(T, n_basis, 2e-2, "gaussian"), D)
    m = np64(promp.mean())
    assert m.shape == (T, D)
    np.testing.assert_allclose(m.reshape(-1), H @ mean, rtol=1e-12, atol=1e-12)
    C = np64(promp.cov())
    assert C.shape == (T * D, T * D)
    np.testing.assert_allclose(C, H @ cov @ H.T, rtol=1e-12, atol=1e-12)
    v = np64(promp.variance())
    assert v.shape == (T, D)
    np.testing.assert_allclose(v, np.diag(H @ cov @ H.T).reshape(T, D), rtol=1e-12, atol=1e-12)
    # an explicit T overrides n_frames
    H7 = ref_H(ref_basis(7, n_basis, 2e-2, "gaussian"), D)
    np.testing.assert_allclose(np64(promp.mean(7)).reshape(-1), H7 @ mean, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(np64(promp.cov(7)), H7 @ cov @ H7.T, rtol=1e-12, atol=1e-12)


def test_from_distribution_accepts_torch_and_defaults_n_frames_to_none():
    _, mean, cov = random_prior(2, 4, seed=2)
    promp = ProMP.from_distribution(torch.from_numpy(mean), torch.from_numpy(cov), 4, 1e-2)
    assert promp.n_frames is None and promp.n_dims == 2 and promp.basis == "gaussian"
    np.testing.assert_array_equal(np64(promp.weight_mean), mean)
    H = ref_H(ref_basis(5, 4, 1e-2, "gaussian"), 2)
    np.testing.assert_allclose(np64(promp.mean(5)).reshape(-1), H @ mean, rtol=1e-12, atol=1e-12)


# ----------------------------------------------------------------------------- fit
@pytest.mark.parametrize("basis", BASES)
@pytest.mark.parametrize("as_torch", [False, True])
def test_fit_mean_is_mean_of_lstsq_weights(basis, as_torch):
    N, T, D, n_basis = 12, 50, 4, 8
    width = WIDTH[basis]
    demos = smooth_demos(N, T, D, seed=3)
    promp = ProMP(n_basis=n_basis, width=width, basis=basis, ridge=1e-12)
    out = promp.fit(torch.from_numpy(demos) if as_torch else demos)
    assert out is promp
    assert (promp.n_dims, promp.n_frames, promp.n_basis, promp.basis) == (D, T, n_basis, basis)
    W = lstsq_weights(demos, ref_basis(T, n_basis, width, basis))
    ref = W.mean(axis=0)
    mean = np64(promp.weight_mean)
    assert mean.shape == (D * n_basis,)
    np.testing.assert_allclose(mean, ref, rtol=1e-6, atol=1e-6 * np.max(np.abs(ref)))
    cov = np64(promp.weight_cov)
    assert cov.shape == (D * n_basis, D * n_basis)
    assert np.max(np.abs(cov - cov.T)) <= 1e-12 * np.max(np.abs(cov))
    ev = np.linalg.eigvalsh(cov)
    assert ev[0] > 0, ev[0]  # positive definite although N - 1 < K
    np.linalg.cholesky(cov)


@pytest.mark.parametrize("basis", BASES)
def test_fit_covariance_is_sample_covariance_when_shrinkage_negligible(basis):
    """Not a test of the regularisation numbers: with shrinkage 1e-6 the regularised
    covariance must be the (N - 1) sample covariance of the dimension-major weights to 1e-3."""
    N, T, D, n_basis = 30, 50, 2, 6
    width = WIDTH[basis]
    demos = smooth_demos(N, T, D, seed=4)
    promp = ProMP(n_basis=n_basis, width=width, basis=basis, ridge=1e-12, shrinkage=1e-6)
    promp.fit(demos)
    S = np.cov(lstsq_weights(demos, ref_basis(T, n_basis, width, basis)), rowvar=False, ddof=1)
    np.testing.assert_allclose(np64(promp.weight_cov), S, rtol=0, atol=1e-3 * np.max(np.abs(S)))


def test_fit_encodes_coupling_between_dimensions():
    """Dimension 1 mirrors dimension 0 (section 2.6.3): the fitted trajectory distribution
    correlates them at -1 at every frame; dimension 2 barely varies."""
    rng = np.random.default_rng(5)
    base = smooth_demos(20, 40, 1, seed=5)[..., 0]
    demos = np.stack([base, 3.0 - base, 0.5 + 1e-3 * rng.normal(size=(20, 1)) + 0 * base], -1)
    promp = ProMP(n_basis=10, width=3e-3, ridge=1e-12, shrinkage=1e-6).fit(demos)
    C = np64(promp.cov()).reshape(40, 3, 40, 3)
    t = np.arange(40)
    corr = C[t, 0, t, 1] / np.sqrt(C[t, 0, t, 0] * C[t, 1, t, 1])
    assert np.all(corr < -0.999), corr
    var = np64(promp.variance())
    assert np.all(var[:, 2] < 1e-3 * var[:, 0])
    # the fitted mean is the mean of the demonstrations' projections onto the basis
    phi = ref_basis(40, 10, 3e-3, "gaussian")
    proj = np.einsum("ts,nsd->ntd", phi @ np.linalg.pinv(phi), demos).mean(axis=0)
    np.testing.assert_allclose(np64(promp.mean()), proj, rtol=0, atol=1e-6)


# ----------------------------------------------------------------------------- 2. conditioning
COND_CASES = [
    # (basis, D, n_basis, T, frames)   frames None: the default 0..k-1 with k = 3
    ("gaussian", 3, 6, 20, [7]),
    ("gaussian", 3, 6, 20, None),
    ("gaussian", 2, 10, 50, list(range(30))),  # more frames than basis functions
    ("gaussian", 2, 10, 50, [0, 3, 4, 17, 31, 49]),  # non-contiguous
    ("gaussian", 2, 10, 50, [40, 2, 25, 11]),  # unsorted
    ("vonmises", 3, 6, 20, [19]),
    ("vonmises", 3, 6, 20, None),
    ("vonmises", 2, 10, 50, list(range(30))),
    ("vonmises", 2, 10, 50, sorted(np.random.default_rng(0).choice(50, 30, replace=False))),
    ("vonmises", 2, 10, 50, [49, 0, 12, 33]),
]
COND_WIDTH = {"gaussian": 1e-2, "vonmises": 0.2}


@pytest.mark.parametrize("noise", [1e-2, 1e-5])
@pytest.mark.parametrize("batch", [None, 4])
@pytest.mark.parametrize("basis,D,n_basis,T,frames", COND_CASES)
def test_condition_equals_dense_posterior(basis, D, n_basis, T, frames, batch, noise):
    width = COND_WIDTH[basis]
    promp, mu, Sigma = random_prior(D, n_basis, width, basis, n_frames=T, seed=6)
    k = 3 if frames is None else len(frames)
    rng = np.random.default_rng(7)
    obs = rng.normal(size=(k, D) if batch is None else (batch, k, D))
    post = promp.condition(obs, frames=frames, noise=noise)
    assert isinstance(post, ProMP) and post is not promp
    np.testing.assert_array_equal(np64(promp.weight_mean), mu)  # the prior is untouched
    np.testing.assert_array_equal(np64(promp.weight_cov), Sigma)

    rows = np.arange(k) if frames is None else np.asarray(frames)
    H = ref_H(ref_basis(T, n_basis, width, basis)[rows], D)
    K = D * n_basis
    mean, cov = np64(post.weight_mean), np64(post.weight_cov)
    assert cov.shape == (K, K)
    members = [obs] if batch is None else list(obs)
    assert mean.shape == ((K,) if batch is None else (batch, K))
    for b, y in enumerate(members):
        ref_mean, ref_cov = ref_posterior(mu, Sigma, H, y.reshape(-1), noise)
        got = mean if batch is None else mean[b]
        scale = max(np.max(np.abs(ref_mean)), np.max(np.abs(y)))
        np.testing.assert_allclose(got, ref_mean, rtol=1e-8, atol=1e-8 * scale)
        np.testing.assert_allclose(cov, ref_cov, rtol=1e-8, atol=1e-8 * np.max(np.abs(Sigma)))
        # the posterior trajectory mean
        Hall = ref_H(ref_basis(T, n_basis, width, basis), D)
        traj = np64(post.mean(T))
        got_traj = traj if batch is None else traj[b]
        np.testing.assert_allclose(
            got_traj.reshape(-1), Hall @ ref_mean, rtol=1e-8, atol=1e-8 * scale
        )


@pytest.mark.parametrize("basis", BASES)
@pytest.mark.parametrize("batch", [None, 3])
@pytest.mark.parametrize("k", [4, 30])
def test_condition_fitted_prior_equals_dense_posterior(basis, batch, k):
    N, T, D, n_basis, noise = 25, 50, 3, 10, 1e-4
    width = WIDTH[basis]
    demos = smooth_demos(N + 3, T, D, seed=8)
    promp = ProMP(n_basis=n_basis, width=width, basis=basis).fit(demos[:N])
    mu, Sigma = np64(promp.weight_mean), np64(promp.weight_cov)
    obs = demos[N, :k] if batch is None else demos[N : N + batch, :k]
    post = promp.condition(torch.from_numpy(obs), noise=noise)  # default frames 0..k-1
    H = ref_H(ref_basis(T, n_basis, width, basis)[:k], D)
    mean, cov = np64(post.weight_mean), np64(post.weight_cov)
    members = [obs] if batch is None else list(obs)
    assert mean.shape == ((D * n_basis,) if batch is None else (batch, D * n_basis))
    for b, y in enumerate(members):
        ref_mean, ref_cov = ref_posterior(mu, Sigma, H, y.reshape(-1), noise)
        got = mean if batch is None else mean[b]
        np.testing.assert_allclose(got, ref_mean, rtol=1e-8, atol=1e-8 * np.max(np.abs(ref_mean)))
        np.testing.assert_allclose(cov, ref_cov, rtol=1e-8, atol=1e-8 * np.max(np.abs(Sigma)))


def test_condition_explicit_T_and_default_frames():
    D, n_basis = 2, 7
    promp, mu, Sigma = random_prior(D, n_basis, n_frames=None, seed=9)
    obs = np.random.default_rng(10).normal(size=(3, D))
    post = promp.condition(obs, frames=[0, 20, 39], noise=1e-3, T=40)
    H = ref_H(ref_basis(40, n_basis, 1e-2, "gaussian")[[0, 20, 39]], D)
    ref_mean, ref_cov = ref_posterior(mu, Sigma, H, obs.reshape(-1), 1e-3)
    np.testing.assert_allclose(np64(post.weight_mean), ref_mean, rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(np64(post.weight_cov), ref_cov, rtol=1e-8, atol=1e-8)
    # default frames are the first k, whatever T is
    promp50 = ProMP.from_distribution(mu, Sigma, n_basis, 1e-2, n_frames=50)
    a = promp50.condition(obs, noise=1e-3)
    b = promp50.condition(obs, frames=[0, 1, 2], noise=1e-3)
    np.testing.assert_array_equal(np64(a.weight_mean), np64(b.weight_mean))
    H50 = ref_H(ref_basis(50, n_basis, 1e-2, "gaussian")[:3], D)
    np.testing.assert_allclose(
        np64(a.weight_mean), ref_posterior(mu, Sigma, H50, obs.reshape(-1), 1e-3)[0], atol=1e-8
    )
    # an explicit T overrides n_frames (frame 39 of 40 is phase 1, frame 39 of 50 is not)
    c = promp50.condition(obs, frames=[0, 20, 39], noise=1e-3, T=40)
    np.testing.assert_allclose(np64(c.weight_mean), ref_mean, rtol=1e-8, atol=1e-8)


def test_condition_shrinks_variance_at_observed_frames():
    promp, _, _ = random_prior(2, 8, n_frames=30, seed=11)
    obs = np.random.default_rng(12).normal(size=(5, 2))
    post = promp.condition(obs, frames=[0, 7, 14, 21, 29], noise=1e-6)
    var = np64(post.variance())
    assert np.all(var[[0, 7, 14, 21, 29]] < 1e-5)
    np.testing.assert_allclose(np64(post.mean())[[0, 7, 14, 21, 29]], obs, atol=1e-4)
    assert np.all(var <= np64(promp.variance()) + 1e-12)


# ----------------------------------------------------------------------------- 2b. cached mean
PREDICTOR_CASES = [
    # (basis, D, n_basis, T, frames)   an int k is the first k frames
    ("gaussian", 1, 6, 20, 3),
    ("gaussian", 3, 6, 20, [7]),
    ("gaussian", 3, 6, 20, [15, 2, 9]),  # unsorted
    ("gaussian", 16, 10, 50, 4),
    ("gaussian", 16, 10, 50, 30),  # more frames than basis functions: compressed
    ("gaussian", 4, 10, 50, [0, 3, 4, 17, 31, 49, 20, 8, 11, 12, 40, 41]),  # k > n_basis
    ("vonmises", 3, 6, 20, 4),
    ("vonmises", 2, 10, 50, 30),
]
PREDICTOR_PATHS = ("fitted", "dense", "posterior")


def predictor_prior(path: str, basis: str, D: int, n_basis: int, T: int) -> ProMP:
    """A ProMP whose covariance takes the low-rank (``fitted``) or the dense path."""
    width = COND_WIDTH[basis]
    if path == "dense":
        return random_prior(D, n_basis, width, basis, n_frames=T, seed=30)[0]
    fitted = ProMP(n_basis=n_basis, width=width, basis=basis).fit(smooth_demos(12, T, D, seed=31))
    if path == "fitted":
        return fitted
    last = smooth_demos(1, T, D, seed=32)[0, [T - 1]]
    return fitted.condition(last, frames=[T - 1], noise=1e-3)  # its covariance is dense


@pytest.mark.parametrize("path", PREDICTOR_PATHS)
@pytest.mark.parametrize("batch", [None, 5])
@pytest.mark.parametrize("basis,D,n_basis,T,frames", PREDICTOR_CASES)
def test_mean_predictor_equals_condition_mean(basis, D, n_basis, T, frames, batch, path):
    promp = predictor_prior(path, basis, D, n_basis, T)
    indices = list(range(frames)) if isinstance(frames, int) else frames
    rng = np.random.default_rng(33)
    obs = rng.normal(size=(len(indices), D) if batch is None else (batch, len(indices), D))
    predictor = promp.mean_predictor(frames, noise=1e-5)
    got = predictor(obs)
    assert got.dtype == torch.float64
    assert got.shape == ((T, D) if batch is None else (batch, T, D))
    want = np64(promp.condition(obs, frames=indices, noise=1e-5).mean())
    np.testing.assert_allclose(np64(got), want, rtol=0, atol=1e-9 * np.max(np.abs(want)))
    np.testing.assert_array_equal(np64(predictor(torch.from_numpy(obs))), np64(got))


@pytest.mark.parametrize("basis", BASES)
@pytest.mark.parametrize("frames", [[0, 20, 39], list(range(12)), [39, 1, 5, 30, 2, 3, 4, 8, 9]])
def test_mean_predictor_equals_dense_posterior(basis, frames):
    """Against eq. 2.14 in dense numpy, with T = 40 overriding the ProMP's n_frames."""
    D, n_basis, noise = 3, 7, 1e-2
    width = COND_WIDTH[basis]
    promp, mu, Sigma = random_prior(D, n_basis, width, basis, n_frames=50, seed=34)
    obs = np.random.default_rng(35).normal(size=(4, len(frames), D))
    got = np64(promp.mean_predictor(frames, noise=noise, T=40)(obs))
    phi = ref_basis(40, n_basis, width, basis)
    H = ref_H(phi[frames], D)
    for b in range(len(obs)):
        ref_mean, _ = ref_posterior(mu, Sigma, H, obs[b].reshape(-1), noise)
        ref_traj = (ref_H(phi, D) @ ref_mean).reshape(40, D)
        np.testing.assert_allclose(got[b], ref_traj, rtol=1e-8, atol=1e-8)


def test_mean_predictor_parts():
    promp = predictor_prior("fitted", "gaussian", 5, 8, 30)
    predictor = promp.mean_predictor(np.array([2, 9, 5]), T=30)
    assert predictor.offset.shape == (30, 5) and predictor.own.shape == (30, 3)
    # a fitted ProMP's coupling has the size of its demonstrations (N = 12), not k D = 15
    assert predictor.coupling_in.shape == (15, 12) and predictor.coupling_out.shape == (12, 150)
    np.testing.assert_allclose(
        np64(predictor(np.zeros((3, 5)))), np64(predictor.offset), rtol=0, atol=1e-12
    )
    with pytest.raises(dataclasses.FrozenInstanceError):
        predictor.offset = predictor.offset * 0
    # the same frames as a tensor, a list or (for the first k) a count give the same map
    first = promp.mean_predictor(torch.arange(3))
    obs = np.random.default_rng(36).normal(size=(3, 5))
    np.testing.assert_array_equal(np64(first(obs)), np64(promp.mean_predictor(3)(obs)))
    np.testing.assert_array_equal(np64(first(obs)), np64(promp.mean_predictor([0, 1, 2])(obs)))


# ----------------------------------------------------------------------------- 3. stability grid
GRID_N_BASIS = (3, 5, 7, 10, 15, 25, 35, 50)
GRID_WIDTH = (1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 5e-2, 0.1, 0.5, 1.0)
GRID = list(itertools.product(BASES, (16, 75), GRID_N_BASIS, GRID_WIDTH, (4, 30)))


@functools.lru_cache(maxsize=2)
def grid_demos(D: int) -> np.ndarray:
    return smooth_demos(26, 50, D, seed=100 + D)


@functools.lru_cache(maxsize=1)  # GRID varies the observed count fastest: one fit serves both
def grid_fit(basis: str, D: int, n_basis: int, width: float) -> ProMP:
    return ProMP(n_basis=n_basis, width=width, basis=basis).fit(grid_demos(D)[:25])


@pytest.mark.parametrize(
    "basis,D,n_basis,width,k", GRID, ids=[f"{b}-D{d}-n{n}-w{w:g}-k{k}" for b, d, n, w, k in GRID]
)
def test_condition_stability_grid(basis, D, n_basis, width, k):
    promp = grid_fit(basis, D, n_basis, width)
    assert torch.isfinite(promp.weight_cov).all() and torch.isfinite(promp.weight_mean).all()
    post = promp.condition(grid_demos(D)[25, :k])  # the held-out demo's first 8% / 60%
    mean, cov = post.weight_mean, post.weight_cov
    assert mean.dtype == cov.dtype == torch.float64
    assert mean.shape == (D * n_basis,) and cov.shape == (D * n_basis, D * n_basis)
    assert torch.isfinite(mean).all(), "NaN/Inf in the posterior mean"
    assert torch.isfinite(post.mean(50)).all()
    assert_finite_symmetric_psd(cov, sym_rel=1e-10, psd_rel=1e-8)


# ----------------------------------------------------------------------------- 4. reproduction
@pytest.mark.parametrize("basis,width", [("gaussian", 1e-3), ("vonmises", 0.03)])
def test_condition_on_a_whole_demo_reproduces_it(basis, width):
    N, T, D, n_basis = 25, 50, 3, 25
    demos = smooth_demos(N, T, D, seed=13)
    promp = ProMP(n_basis=n_basis, width=width, basis=basis).fit(demos)
    post = promp.condition(demos[0], frames=np.arange(T), noise=1e-8)
    phi = ref_basis(T, n_basis, width, basis)
    projection = phi @ np.linalg.lstsq(phi, demos[0], rcond=None)[0]
    scale = np.max(np.abs(demos[0]))
    got = np64(post.mean())
    assert np.max(np.abs(got - projection)) < 1e-5 * scale
    if basis == "gaussian":  # the (non-periodic) demo is smooth: the projection fits it well
        assert np.max(np.abs(projection - demos[0])) < 1e-2 * scale
    assert np.max(np.abs(got - demos[0])) < np.max(np.abs(projection - demos[0])) + 1e-5 * scale
    assert np.all(np64(post.variance()) < 1e-6 * np.max(np64(promp.variance())))


# ----------------------------------------------------------------------------- 5. sampling
def test_samples_match_mean_and_cov():
    D, n_basis, T, n = 2, 5, 10, 20000
    promp, mu, Sigma = random_prior(D, n_basis, width=3e-2, n_frames=T, seed=14)
    H = ref_H(ref_basis(T, n_basis, 3e-2, "gaussian"), D)
    ref_m, ref_C = H @ mu, H @ Sigma @ H.T
    samples = np64(promp.sample(n, generator=torch.Generator().manual_seed(0)))
    assert samples.shape == (n, T, D)
    flat = samples.reshape(n, T * D)  # time-major, like cov()
    sd = np.sqrt(np.diag(ref_C))
    assert np.all(np.abs(flat.mean(axis=0) - ref_m) < 5 * sd / np.sqrt(n))
    emp_C = np.cov(flat, rowvar=False)
    se = np.sqrt((np.outer(sd**2, sd**2) + ref_C**2) / n)
    assert np.all(np.abs(emp_C - ref_C) < 6 * se), np.max(np.abs(emp_C - ref_C) / se)
    # the model's own moments are the same dense quantities
    np.testing.assert_allclose(np64(promp.mean()).reshape(-1), ref_m, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(np64(promp.cov()), ref_C, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(
        np64(promp.variance()), np.diag(np64(promp.cov())).reshape(T, D), rtol=1e-12, atol=0
    )
    assert np64(promp.sample(3, T=7)).shape == (3, 7, D)


def test_sample_generator_reproducible():
    promp, _, _ = random_prior(2, 5, n_frames=10, seed=15)
    torch.manual_seed(1)
    a = np64(promp.sample(6, generator=torch.Generator().manual_seed(42)))
    torch.manual_seed(2)  # the global generator must not matter
    b = np64(promp.sample(6, generator=torch.Generator().manual_seed(42)))
    c = np64(promp.sample(6, generator=torch.Generator().manual_seed(43)))
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)


def test_batched_posterior_samples():
    D, n_basis, T, B, n = 2, 5, 10, 3, 4000
    promp, mu, Sigma = random_prior(D, n_basis, width=3e-2, n_frames=T, seed=16)
    obs = np.random.default_rng(17).normal(size=(B, 2, D)) * np.array([1, 5, -5])[:, None, None]
    post = promp.condition(obs, frames=[1, 6], noise=1e-2)
    samples = np64(post.sample(n, T=T, generator=torch.Generator().manual_seed(3)))
    assert samples.shape == (B, n, T, D)
    means = np64(post.mean(T))
    assert means.shape == (B, T, D)
    var = np64(post.variance(T))
    assert var.shape == (T, D)
    H = ref_H(ref_basis(T, n_basis, 3e-2, "gaussian")[[1, 6]], D)
    Hall = ref_H(ref_basis(T, n_basis, 3e-2, "gaussian"), D)
    for b in range(B):
        ref_mean, ref_cov = ref_posterior(mu, Sigma, H, obs[b].reshape(-1), 1e-2)
        np.testing.assert_allclose(means[b].reshape(-1), Hall @ ref_mean, rtol=1e-8, atol=1e-8)
        ref_var = np.diag(Hall @ ref_cov @ Hall.T).reshape(T, D)
        np.testing.assert_allclose(var, ref_var, rtol=1e-8, atol=1e-10)
        err = np.abs(samples[b].mean(axis=0) - means[b])
        assert np.all(err < 5 * np.sqrt(ref_var / n)), b


# ----------------------------------------------------------------------------- 6. periodicity
@pytest.mark.parametrize("width", [1e-3, 0.05, 0.5])
@pytest.mark.parametrize("T", [10, 50])
def test_vonmises_promp_mean_is_periodic(width, T):
    promp, _, _ = random_prior(3, 7, width=width, basis="vonmises", n_frames=T, seed=18)
    m = np64(promp.mean())
    np.testing.assert_allclose(m[0], m[-1], rtol=0, atol=1e-9 * np.max(np.abs(m)))
    assert not np.allclose(m[0], m[T // 2])
    v = np64(promp.variance())
    np.testing.assert_allclose(v[0], v[-1], rtol=1e-9)
    s = np64(promp.sample(4, generator=torch.Generator().manual_seed(0)))
    np.testing.assert_allclose(s[:, 0], s[:, -1], rtol=0, atol=1e-9 * np.max(np.abs(s)))


# ----------------------------------------------------------------------------- 7. likelihood
@pytest.mark.parametrize("noise", [1e-6, 1e-2, 0.5])
@pytest.mark.parametrize("basis", BASES)
def test_log_likelihood_equals_dense_mvn(noise, basis):
    D, n_basis, T = 2, 5, 12
    width = COND_WIDTH[basis]
    promp, mu, Sigma = random_prior(D, n_basis, width, basis, n_frames=T, seed=19, scale=0.5)
    H = ref_H(ref_basis(T, n_basis, width, basis), D)
    m, C = H @ mu, H @ Sigma @ H.T + noise * np.eye(T * D)
    rng = np.random.default_rng(20)
    weights = rng.multivariate_normal(mu, Sigma, size=3)
    typical = (weights @ H.T + np.sqrt(noise) * rng.normal(size=(3, T * D))).reshape(3, T, D)
    arbitrary = rng.normal(size=(2, T, D))
    trajs = np.concatenate([typical, arbitrary])
    ref = np.array([ref_logpdf(y.reshape(-1), m, C) for y in trajs])
    for y, r in zip(trajs, ref, strict=True):
        got = promp.log_likelihood(y, noise=noise)
        assert isinstance(got, torch.Tensor) and got.shape == ()
        np.testing.assert_allclose(np64(got), r, rtol=1e-8)
    batch = np64(promp.log_likelihood(torch.from_numpy(trajs), noise=noise))
    assert batch.shape == (len(trajs),)
    np.testing.assert_allclose(batch, ref, rtol=1e-8)


def test_log_likelihood_default_noise_and_ranking():
    promp, mu, Sigma = random_prior(2, 5, n_frames=10, seed=21)
    H = ref_H(ref_basis(10, 5, 1e-2, "gaussian"), 2)
    y = H @ mu
    ref = ref_logpdf(y, H @ mu, H @ Sigma @ H.T + 1e-6 * np.eye(20))
    np.testing.assert_allclose(np64(promp.log_likelihood(y.reshape(10, 2))), ref, rtol=1e-8)
    far = promp.log_likelihood(y.reshape(10, 2) + 0.1)
    assert float(far) < ref


# ----------------------------------------------------------------------------- 8. temporal
@pytest.mark.parametrize("basis", BASES)
def test_temporal_modulation_same_function_of_phase(basis):
    promp, _, _ = random_prior(3, 8, width=COND_WIDTH[basis], basis=basis, seed=22)
    m11, m21 = np64(promp.mean(11)), np64(promp.mean(21))
    np.testing.assert_allclose(m11[[0, 5, 10]], m21[[0, 10, 20]], rtol=1e-12, atol=1e-12)
    v11, v21 = np64(promp.variance(11)), np64(promp.variance(21))
    np.testing.assert_allclose(v11[[0, 5, 10]], v21[[0, 10, 20]], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(m11[::2], np64(promp.mean(6)), rtol=1e-12, atol=1e-12)
    assert not np.allclose(m11[1], m21[1])  # frame 1 is a different phase


# ----------------------------------------------------------------------------- 9. bad input
def small_prior() -> ProMP:
    return random_prior(3, 5, n_frames=10, seed=23)[0]


GOOD_DEMOS = smooth_demos(4, 10, 3, seed=24)
K15 = np.eye(15)
POSITIVE = r"(?i)(>\s*0|positive|greater than (0|zero))"
BAD_INPUTS = {
    "obs-wrong-D": (lambda: small_prior().condition(np.zeros((2, 4))), [r"(?i)obs|dim|shape"]),
    "obs-batch-wrong-D": (
        lambda: small_prior().condition(np.zeros((2, 2, 2))),
        [r"(?i)obs|dim|shape"],
    ),
    "demos-2d": (lambda: ProMP(n_basis=5).fit(np.zeros((10, 3))), [r"(?i)demo", r"(?i)3|dim"]),
    "demos-4d": (
        lambda: ProMP(n_basis=5).fit(np.zeros((4, 10, 3, 1))),
        [r"(?i)demo", r"(?i)3|dim"],
    ),
    "one-demo": (
        lambda: ProMP(n_basis=5).fit(GOOD_DEMOS[:1]),
        [r"(?i)demo", r"(?i)2|two|at least|fewer"],
    ),
    "mean-wrong-size": (
        lambda: ProMP.from_distribution(np.zeros(14), np.eye(14), 5, 1e-2),
        [r"(?i)mean|shape|n_basis"],
    ),
    "cov-wrong-shape": (
        lambda: ProMP.from_distribution(np.zeros(15), np.eye(10), 5, 1e-2),
        [r"(?i)cov|shape"],
    ),
    "cov-not-square": (
        lambda: ProMP.from_distribution(np.zeros(15), np.zeros((15, 16)), 5, 1e-2),
        [r"(?i)cov|shape"],
    ),
    "frame-too-large": (
        lambda: small_prior().condition(np.zeros((2, 3)), frames=[0, 10]),
        [r"(?i)frame", r"(?i)10|\bT\b|range"],
    ),
    "frame-negative": (
        lambda: small_prior().condition(np.zeros((2, 3)), frames=[-1, 3]),
        [r"(?i)frame"],
    ),
    "frame-beyond-explicit-T": (
        lambda: small_prior().condition(np.zeros((1, 3)), frames=[8], T=8),
        [r"(?i)frame"],
    ),
    "frames-length": (
        lambda: small_prior().condition(np.zeros((2, 3)), frames=[0, 1, 2]),
        [r"(?i)frame"],
    ),
    "width-zero": (lambda: ProMP(n_basis=5, width=0.0).fit(GOOD_DEMOS), [r"(?i)width", POSITIVE]),
    "width-negative": (
        lambda: ProMP(n_basis=5, width=-1e-3).fit(GOOD_DEMOS),
        [r"(?i)width", POSITIVE],
    ),
    "width-zero-from-distribution": (
        lambda: ProMP.from_distribution(np.zeros(15), K15, 5, 0.0),
        [r"(?i)width", POSITIVE],
    ),
    "noise-zero": (
        lambda: small_prior().condition(np.zeros((2, 3)), noise=0.0),
        [r"(?i)noise", POSITIVE],
    ),
    "noise-negative": (
        lambda: small_prior().condition(np.zeros((2, 3)), noise=-1e-6),
        [r"(?i)noise", POSITIVE],
    ),
    "loglik-noise-zero": (
        lambda: small_prior().log_likelihood(np.zeros((10, 3)), noise=0.0),
        [r"(?i)noise", POSITIVE],
    ),
    "basis-unknown": (
        lambda: ProMP(n_basis=5, basis="fourier").fit(GOOD_DEMOS),
        [r"(?i)basis", r"(?i)gaussian", r"(?i)von"],
    ),
    "basis-unknown-from-distribution": (
        lambda: ProMP.from_distribution(np.zeros(15), K15, 5, 1e-2, basis="rbf"),
        [r"(?i)basis", r"(?i)gaussian"],
    ),
    "predictor-unfitted": (lambda: ProMP(n_basis=5).mean_predictor(2), [r"fit\(demos\)"]),
    "predictor-batched-promp": (
        lambda: small_prior().condition(np.zeros((2, 1, 3)), frames=[4]).mean_predictor(2),
        [r"unbatched ProMP", r"\(2,\)"],
    ),
    "predictor-frames-zero": (
        lambda: small_prior().mean_predictor(0),
        [r"frames must be a number k >= 1", r"got 0"],
    ),
    "predictor-frames-empty": (lambda: small_prior().mean_predictor([]), [r"non-empty 1-D"]),
    "predictor-frames-2d": (lambda: small_prior().mean_predictor([[0, 1]]), [r"1-D sequence"]),
    "predictor-frames-float-count": (lambda: small_prior().mean_predictor(2.0), [r"got 2.0"]),
    "predictor-frames-float-indices": (
        lambda: small_prior().mean_predictor([0.0, 1.5]),
        [r"integer frame indices"],
    ),
    "predictor-frame-too-large": (
        lambda: small_prior().mean_predictor([0, 10]),
        [r"frames must lie in \[0, 10\)"],
    ),
    "predictor-count-beyond-T": (
        lambda: small_prior().mean_predictor(9, T=8),
        [r"9 observed frames do not fit a trajectory of T=8"],
    ),
    "predictor-no-T": (
        lambda: random_prior(3, 5, seed=23)[0].mean_predictor(2),
        [r"pass the trajectory length T"],
    ),
    "predictor-noise-zero": (
        lambda: small_prior().mean_predictor(2, noise=0.0),
        [r"(?i)noise", POSITIVE],
    ),
    "predictor-obs-wrong-k": (
        lambda: small_prior().mean_predictor(2)(np.zeros((3, 3))),
        [r"obs must have shape \(2, 3\) or \(B, 2, 3\), got \(3, 3\)"],
    ),
    "predictor-obs-wrong-D": (
        lambda: small_prior().mean_predictor(2)(np.zeros((4, 2, 2))),
        [r"got \(4, 2, 2\)"],
    ),
    "predictor-obs-flat": (
        lambda: small_prior().mean_predictor(2)(np.zeros(6)),
        [r"obs must have shape", r"got \(6,\)"],
    ),
}


@pytest.mark.parametrize("case", list(BAD_INPUTS))
def test_bad_input_raises_value_error(case):
    call, patterns = BAD_INPUTS[case]
    with pytest.raises(ValueError, match=patterns[0]) as excinfo:
        call()
    for pattern in patterns[1:]:
        excinfo.match(pattern)


def test_good_inputs_next_to_the_bad_ones_work():
    """The calls of BAD_INPUTS with the mistake removed succeed (so the errors are specific)."""
    small_prior().condition(np.zeros((2, 3)), frames=[0, 9])
    small_prior().condition(np.zeros((1, 3)), frames=[7], T=8)
    small_prior().condition(np.zeros((2, 2, 3)), noise=1e-9)
    small_prior().log_likelihood(np.zeros((10, 3)), noise=1e-9)
    ProMP(n_basis=5, width=1e-2).fit(GOOD_DEMOS[:2])
    ProMP(n_basis=5, width=1e-2, basis="vonmises").fit(GOOD_DEMOS)
    ProMP.from_distribution(np.zeros(15), K15, 5, 1e-2, basis="vonmises")
    small_prior().condition(np.zeros((1, 3)), frames=[4]).mean_predictor(2)(np.zeros((2, 3)))
    small_prior().mean_predictor(np.int64(1), noise=1e-9)(np.zeros((7, 1, 3)))
    small_prior().mean_predictor([0, 9])
    small_prior().mean_predictor(8, T=8)
    random_prior(3, 5, seed=23)[0].mean_predictor(2, T=6)


def test_robust_cholesky_adds_jitter_only_when_needed() -> None:
    spd = torch.tensor([[4.0, 2.0], [2.0, 3.0]], dtype=torch.float64)
    np.testing.assert_allclose(robust_cholesky(spd).numpy(), np.linalg.cholesky(spd.numpy()))
    singular = torch.ones(3, 3, dtype=torch.float64)  # rank 1, PSD
    factor = robust_cholesky(singular)
    assert torch.isfinite(factor).all()
    np.testing.assert_allclose((factor @ factor.T).numpy(), singular.numpy(), atol=1e-6)
    with pytest.raises(ValueError, match="the test matrix is not positive definite"):
        robust_cholesky(-torch.eye(3, dtype=torch.float64), "the test matrix")
