"""The ProMP (:mod:`aepromp.promp.model`, thesis section 2.6, eq. 2.9-2.15): its distribution,
fit, samples, likelihood and input checks, against the dense references of
tests/promp_references.py."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from aepromp.promp import ProMP
from promp_references import (
    BASES,
    COND_WIDTH,
    WIDTH,
    lstsq_weights,
    np64,
    random_prior,
    ref_basis,
    ref_H,
    ref_logpdf,
    ref_posterior,
    smooth_demos,
)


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


@pytest.mark.parametrize("basis", BASES)
def test_residual_variance_is_the_lstsq_residual_per_dimension(basis):
    """Sigma_y of eq. 2.13 from the demos: the squared residual of each dimension's basis
    regression over N (T - n_basis) degrees of freedom, recovering a planted noise level."""
    N, T, D, n_basis = 40, 50, 3, 20
    width = WIDTH[basis]
    sd = np.array([0.03, 0.1, 0.3])
    demos = smooth_demos(N, T, D, seed=24) + sd * np.random.default_rng(25).normal(size=(N, T, D))
    promp = ProMP(n_basis=n_basis, width=width, basis=basis, ridge=1e-12).fit(demos)
    phi = ref_basis(T, n_basis, width, basis)
    weights = lstsq_weights(demos, phi).reshape(N, D, n_basis)
    residual = demos - np.einsum("ti,ndi->ntd", phi, weights)
    expected = (residual**2).sum(axis=(0, 1)) / (N * (T - n_basis))
    np.testing.assert_allclose(np64(promp.residual_variance), expected, rtol=1e-6)
    if basis == "gaussian":  # the smooth signal is in the span: the planted noise remains
        np.testing.assert_allclose(np.sqrt(expected), sd, rtol=0.1)


def test_the_observation_term_adds_to_variance_and_samples():
    """Eq. 2.13: y_t = Psi_t^T w + eps, eps ~ N(0, Sigma_y) with a diagonal Sigma_y."""
    D, n_basis, T, n = 2, 5, 10, 40000
    promp, _, _ = random_prior(D, n_basis, width=3e-2, n_frames=T, seed=26)
    noise = np.array([0.5, 2.0])
    np.testing.assert_allclose(np64(promp.variance(noise=noise)),
                               np64(promp.variance()) + noise, rtol=1e-12)  # fmt: skip
    np.testing.assert_allclose(np64(promp.variance(noise=0.5)),
                               np64(promp.variance()) + 0.5, rtol=1e-12)  # fmt: skip
    flat = np64(promp.sample(n, generator=torch.Generator().manual_seed(5), noise=noise))
    ref_C = np64(promp.cov()) + np.diag(np.tile(noise, T))
    emp_C = np.cov(flat.reshape(n, -1), rowvar=False)
    sd = np.sqrt(np.diag(ref_C))
    assert np.all(np.abs(emp_C - ref_C) < 6 * np.sqrt((np.outer(sd**2, sd**2) + ref_C**2) / n))
    for bad in (np.ones(3), -1.0, np.nan):
        with pytest.raises(ValueError, match="noise"):
            promp.variance(noise=bad)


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


def _fitted_prior(D: int, n_basis: int, T: int) -> tuple[ProMP, np.ndarray, np.ndarray]:
    """A fitted (low-rank plus isotropic) ProMP and its dense weight mean and covariance."""
    promp = ProMP(n_basis, 3e-2, shrinkage=0.2).fit(smooth_demos(12, T, D, seed=21))
    return promp, np64(promp.weight_mean), np64(promp.weight_cov)


@pytest.mark.parametrize("prior", ["dense", "fitted"])
@pytest.mark.parametrize("frames", [[1, 6], list(range(8))])  # k < and k > n_basis
def test_pathwise_posterior_samples_have_the_posterior_mean_and_covariance(prior, frames):
    """Matheron's rule gives the dense posterior of eq. 2.14-2.15 (``ref_posterior``), with
    and without the compression of more frames than basis functions."""
    D, n_basis, T, n, noise = 2, 5, 10, 40000, 1e-2
    if prior == "dense":
        promp, mu, Sigma = random_prior(D, n_basis, width=3e-2, n_frames=T, seed=22)
    else:
        promp, mu, Sigma = _fitted_prior(D, n_basis, T)
    obs = np.random.default_rng(23).normal(size=(len(frames), D))
    post = promp.condition(obs, frames=frames, noise=noise)
    flat = np64(post.sample(n, T=T, generator=torch.Generator().manual_seed(4))).reshape(n, -1)
    basis = ref_basis(T, n_basis, 3e-2, "gaussian")
    ref_mean, ref_cov = ref_posterior(mu, Sigma, ref_H(basis[frames], D), obs.reshape(-1), noise)
    H = ref_H(basis, D)
    ref_m, ref_C = H @ ref_mean, H @ ref_cov @ H.T
    sd = np.sqrt(np.diag(ref_C))
    assert np.all(np.abs(flat.mean(axis=0) - ref_m) < 5 * sd / np.sqrt(n))
    se = np.sqrt((np.outer(sd**2, sd**2) + ref_C**2) / n)
    emp_C = np.cov(flat, rowvar=False)
    assert np.all(np.abs(emp_C - ref_C) < 6 * se), np.max(np.abs(emp_C - ref_C) / se)
    assert not np.allclose(ref_C, H @ Sigma @ H.T, rtol=0.1)  # the observations do inform


@pytest.mark.parametrize("frames", [[1, 6], list(range(8))])  # k < and k > n_basis
def test_variance_of_a_low_rank_prior_and_posterior_without_the_full_covariance(frames):
    """The marginal variances from the diagonal blocks alone (no ``K x K`` matrix formed)
    are those of the dense prior and of the dense posterior of eq. 2.15 (``ref_posterior``)."""
    D, n_basis, T, noise = 3, 5, 10, 1e-2
    _, mu, Sigma = _fitted_prior(D, n_basis, T)  # the same fit, its covariance formed
    prior = ProMP(n_basis, 3e-2, shrinkage=0.2).fit(smooth_demos(12, T, D, seed=21))
    obs = np.random.default_rng(24).normal(size=(len(frames), D))
    post = prior.condition(obs, frames=frames, noise=noise)
    prior_var, post_var = np64(prior.variance(T)), np64(post.variance(T))
    assert prior._cov is None and post._cov is None  # neither formed Sigma_w
    basis = ref_basis(T, n_basis, 3e-2, "gaussian")
    H = ref_H(basis, D)
    _, ref_cov = ref_posterior(mu, Sigma, ref_H(basis[frames], D), obs.reshape(-1), noise)
    np.testing.assert_allclose(prior_var, np.diag(H @ Sigma @ H.T).reshape(T, D), rtol=1e-10)
    np.testing.assert_allclose(post_var, np.diag(H @ ref_cov @ H.T).reshape(T, D), rtol=1e-8,
                               atol=1e-12)  # fmt: skip
    np.testing.assert_allclose(post_var, np64(post.variance(T)), rtol=0)  # the same again
    np.testing.assert_allclose(np.diag(np64(post.cov(T))).reshape(T, D), post_var, rtol=1e-10)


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
