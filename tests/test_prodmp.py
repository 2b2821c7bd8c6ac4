"""The ProDMP (aepromp.primitives.prodmp) against the authors' library, mp_pytorch 0.1.4,
and its own invariants: the boundary condition, the cached mean, the fit, determinism."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from mp_pytorch.mp import MPFactory

from aepromp.primitives.prodmp import ProDMP

T, N_BASIS, SUBSTEPS = 50, 10, 10


def library_prodmp(n_dims: int) -> object:
    """mp_pytorch's ProDMP on the time [0, 1] with our settings (tau 1, its integration
    step one substep of a frame, no basis scaling, absolute goal)."""
    args = {"num_basis": N_BASIS, "basis_bandwidth_factor": 3, "num_basis_outside": 0,
            "alpha": 25, "alpha_phase": 3, "dt": 1.0 / ((T - 1) * SUBSTEPS),
            "weights_scale": 1, "goal_scale": 1, "relative_goal": False,
            "auto_scale_basis": False}  # fmt: skip
    return MPFactory.init_mp(mp_type="prodmp", num_dof=n_dims, tau=1.0, learn_tau=False,
                             learn_delay=False, mp_args=args, dtype=torch.float64,
                             device="cpu")  # fmt: skip


@pytest.mark.parametrize("boundary", [0, 3, 29, T - 1])
def test_trajectories_agree_with_mp_pytorch(boundary):
    """Same basis, weights, boundary state and time constants: the same positions."""
    generator = torch.Generator().manual_seed(boundary)
    n_dims = 3
    weights = torch.randn(n_dims, N_BASIS + 1, dtype=torch.float64, generator=generator)
    position, velocity = torch.randn(2, n_dims, dtype=torch.float64, generator=generator)
    times = torch.linspace(0, 1, T, dtype=torch.float64)[None]
    library = library_prodmp(n_dims)
    library.update_inputs(times=times, params=weights.reshape(1, -1),
                          init_time=times[:, boundary], init_pos=position[None],
                          init_vel=velocity[None])  # fmt: skip
    expected = library.get_traj_pos()[0]
    ours = ProDMP(N_BASIS, substeps=SUBSTEPS).trajectory(weights, position, velocity, T, boundary)
    assert torch.allclose(ours, expected, rtol=0, atol=1e-6)
    assert torch.allclose(ours[boundary], position, rtol=0, atol=1e-9)


def dmp_demos(count: int, seed: int, noise: float = 0.0) -> torch.Tensor:
    """Trajectories ``(count, T, 2)`` of one ProDMP with random weights, start and goal."""
    generator = torch.Generator().manual_seed(seed)
    prodmp = ProDMP(N_BASIS, substeps=SUBSTEPS)
    weights = 0.02 * torch.randn(count, 2, N_BASIS + 1, dtype=torch.float64, generator=generator)
    weights[..., -1] += torch.tensor([0.5, -0.3], dtype=torch.float64)
    start = 0.1 * torch.randn(count, 2, dtype=torch.float64, generator=generator)
    demos = prodmp.trajectory(weights, start, torch.zeros_like(start), T)
    return demos + noise * torch.randn(demos.shape, dtype=torch.float64, generator=generator)


@pytest.fixture(scope="module")
def fitted() -> ProDMP:
    return ProDMP(N_BASIS, substeps=SUBSTEPS).fit(dmp_demos(25, seed=0))


@pytest.mark.parametrize("k", [1, 4, 30])
def test_prediction_starts_where_the_observation_ends(fitted, k):
    """The posterior mean and every posterior sample pass through the last observed frame."""
    observed = dmp_demos(6, seed=1, noise=1e-3)[:, :k]
    posterior = fitted.condition(observed, noise=1e-6, T=T)
    assert torch.allclose(posterior.mean(T)[:, k - 1], observed[:, -1], rtol=0, atol=1e-9)
    draws = posterior.sample(3, T, generator=torch.Generator().manual_seed(0))
    assert draws.shape == (6, 3, T, 2)
    assert torch.allclose(draws[:, :, k - 1], observed[:, None, -1].expand(-1, 3, -1),
                          rtol=0, atol=1e-9)  # fmt: skip
    assert float(posterior.variance(T)[k - 1].abs().max()) < 1e-12


@pytest.mark.parametrize("k", [2, 4, 30])
def test_cached_mean_is_the_posterior_mean(fitted, k):
    observed = dmp_demos(5, seed=2, noise=1e-3)[:, :k]
    cached = fitted.mean_predictor(k, noise=1e-6, T=T)(observed)
    assert torch.allclose(cached, fitted.condition(observed, noise=1e-6, T=T).mean(T),
                          rtol=0, atol=1e-7)  # fmt: skip


def test_fit_reproduces_its_demonstrations():
    """Trajectories of the model class itself: the fit leaves little residual (the start
    velocity is a finite difference, so not none), the mean trajectory is the
    demonstrations' mean, and conditioning on most of a held-out trajectory predicts the
    rest of it."""
    demos = dmp_demos(25, seed=3)
    prodmp = ProDMP(N_BASIS, substeps=SUBSTEPS).fit(demos)
    assert float(prodmp.residual_variance.max()) < 1e-5
    assert torch.allclose(prodmp.mean(T), demos.mean(dim=0), rtol=0, atol=1e-3)
    held_out = dmp_demos(3, seed=4)
    for k in (4, 30):
        predicted = prodmp.mean_predictor(k, noise=1e-8, T=T)(held_out[:, :k])
        assert float((predicted - held_out).abs().max()) < 5e-3


def test_generation_samples_weights_and_start_together(fitted):
    """Samples are reproducible from their generator and spread like the demonstrations
    (start positions included: they are part of the Gaussian)."""
    first = fitted.sample(400, T, generator=torch.Generator().manual_seed(5))
    again = fitted.sample(400, T, generator=torch.Generator().manual_seed(5))
    assert torch.equal(first, again) and first.shape == (400, T, 2)
    demos = dmp_demos(25, seed=0)
    assert torch.allclose(first[:, 0].std(dim=0), demos[:, 0].std(dim=0), rtol=0.35)
    assert torch.allclose(first.mean(dim=0), demos.mean(dim=0), rtol=0, atol=0.03)


def test_bad_settings_and_inputs_are_named():
    with pytest.raises(ValueError, match="alpha must be a finite number > 0"):
        ProDMP(alpha=0.0)
    with pytest.raises(ValueError, match="n_basis must be an integer >= 1"):
        ProDMP(n_basis=0)
    with pytest.raises(ValueError, match="call fit"):
        ProDMP().sample(1, T)
    with pytest.raises(ValueError, match="fit needs at least 2 demos to estimate a covariance"):
        ProDMP().fit(np.zeros((1, T, 2)))
    with pytest.raises(ValueError, match="NaN or Inf"):
        ProDMP().fit(np.full((3, T, 2), np.nan))
    fitted = ProDMP(N_BASIS).fit(dmp_demos(3, seed=6))
    with pytest.raises(ValueError, match=r"1 <= k <= T = 50, got \(2, 51, 2\)"):
        fitted.condition(np.zeros((2, T + 1, 2)))
