"""Conditioning a ProMP on observed frames (:mod:`aepromp.promp.conditioning`, thesis eq.
2.14-2.15): the posterior and the cached posterior mean against the dense references of
tests/promp_references.py, and its numerical stability."""

from __future__ import annotations

import dataclasses
import functools
import itertools

import numpy as np
import pytest
import torch

from aepromp.promp import ProMP
from promp_references import (
    BASES,
    COND_WIDTH,
    WIDTH,
    assert_finite_symmetric_psd,
    np64,
    random_prior,
    ref_basis,
    ref_H,
    ref_posterior,
    smooth_demos,
)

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
