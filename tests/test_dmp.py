"""The DMP (aepromp.primitives.dmp) against movement_primitives' integration of the same
system, and its own invariants: it converges to its goal, a prediction starts at the last
observed frame, and it is deterministic."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from movement_primitives.dmp import DMP as LibraryDMP
from movement_primitives.dmp._dmp import DMP_STEP_FUNCTIONS, dmp_open_loop

from aepromp.primitives.dmp import DMP, DmpSettings

T, N_BASIS = 50, 10


def library_rollout(weights: np.ndarray, goal, start, velocity, int_dt: float) -> np.ndarray:
    """movement_primitives' Euler integration (its compiled step) of the DMP of forcing
    ``weights`` ``(D, n_basis)`` from ``start``, ``velocity`` to ``goal`` on [0, 1] s,
    sampled at the ``T`` frames. (``DMP.open_loop`` starts at rest; ``dmp_open_loop`` takes
    the start velocity.)"""
    library = LibraryDMP(len(goal), execution_time=1.0, dt=1 / (T - 1),
                         n_weights_per_dim=N_BASIS, int_dt=int_dt)  # fmt: skip
    library.forcing_term.weights_[:] = weights
    step = DMP_STEP_FUNCTIONS["euler-cython"]
    _, rollout = dmp_open_loop(1.0, 0.0, 1 / (T - 1), start.copy(), goal, library.alpha_y,
                               library.beta_y, library.forcing_term, None, None, int_dt, step,
                               start_yd=velocity.copy())  # fmt: skip
    return rollout[:T]


def test_the_closed_form_agrees_with_movement_primitives_integration():
    """Same basis (movement_primitives' RBFs: overlap 0.8, phase 0.01 at the end), weights,
    start state and time constants (alpha 25, beta 25 / 4, 1 s). Its Euler integration is of
    first order, so the reference is the Richardson extrapolation of int_dt 2e-5 and 1e-5
    (their difference is 5e-5 here, the extrapolation's error below 1e-7)."""
    rng = np.random.default_rng(0)
    weights, goal = rng.normal(0, 50, (3, N_BASIS)), rng.normal(0, 1, 3)
    start, velocity = rng.normal(0, 1, 3), rng.normal(0, 1, 3)
    coarse, fine = (library_rollout(weights, goal, start, velocity, h) for h in (2e-5, 1e-5))
    state = torch.as_tensor(start), torch.as_tensor(velocity)
    ours = DMP(N_BASIS).trajectory(torch.as_tensor(np.column_stack([weights, goal])), *state, T)
    np.testing.assert_allclose(ours.numpy(), 2 * fine - coarse, rtol=0, atol=1e-6)


def test_a_dmp_converges_to_its_goal():
    """Whatever its start state and (bounded) forcing, the critically damped system ends at
    the goal: the forcing has decayed with the phase (to 0.01) by the last frame."""
    generator = torch.Generator().manual_seed(1)
    weights = torch.randn(20, 2, N_BASIS + 1, dtype=torch.float64, generator=generator)
    start, velocity = torch.randn(2, 20, 2, dtype=torch.float64, generator=generator)
    rollout = DMP(N_BASIS).trajectory(weights, start, velocity, 400)
    error = (rollout[:, -1] - weights[..., -1]).abs()
    assert float(error.max()) < 1e-3 < float((rollout[:, 0] - weights[..., -1]).abs().min())


def demos(count: int, seed: int) -> torch.Tensor:
    """DMP trajectories ``(count, T, 2)`` of random weights, start and goal near a mean."""
    generator = torch.Generator().manual_seed(seed)
    weights = 2.0 * torch.randn(count, 2, N_BASIS + 1, dtype=torch.float64, generator=generator)
    weights[..., -1] = torch.tensor([0.5, -0.3]) + 0.05 * weights[..., -1]
    start = 0.1 * torch.randn(count, 2, dtype=torch.float64, generator=generator)
    return DMP(N_BASIS).trajectory(weights, start, torch.zeros_like(start), T)


@pytest.mark.parametrize("k", [1, 4, 30])
def test_a_prediction_starts_at_the_last_observed_frame_and_is_deterministic(k):
    dmp = DmpSettings(n_basis=N_BASIS).fit(demos(25, seed=2).numpy())
    observed = demos(5, seed=3)[:, :k]
    predict = dmp.mean_predictor(k, T=T)
    first = predict(observed)
    assert first.shape == (5, T, 2) and torch.equal(first, predict(observed.clone()))
    assert torch.allclose(first[:, k - 1], observed[:, -1], rtol=0, atol=1e-9)
    # it rolls out to the demonstrations' mean goal
    assert torch.allclose(first[:, -1], torch.tensor([[0.5, -0.3]], dtype=torch.float64),
                          rtol=0, atol=0.05)  # fmt: skip


def test_generation_draws_weights_goal_and_start_together():
    dmp = DMP(N_BASIS).fit(demos(25, seed=4))
    first = dmp.sample(300, T, generator=torch.Generator().manual_seed(5))
    assert torch.equal(first, dmp.sample(300, T, generator=torch.Generator().manual_seed(5)))
    assert first.shape == (300, T, 2)
    assert torch.allclose(first[:, -1].mean(dim=0), torch.tensor([0.5, -0.3],
                          dtype=torch.float64), atol=0.03)  # fmt: skip


def test_bad_settings_are_named():
    with pytest.raises(ValueError, match=r"goal_phase must lie in \(0, 1\)"):
        DMP(goal_phase=1.5)
    with pytest.raises(ValueError, match=r"overlap must lie in \(0, 1\)"):
        DMP(overlap=0.0)


def test_the_schemas_extreme_settings_give_finite_predictions():
    """The narrowest and sharpest bases the config schema accepts (phase 1e-6 at the end,
    overlap 1e-3; ProDMP: phase decay 20, bandwidth factor 1e3) stay finite: the bases are
    normalised in log space."""
    from aepromp.primitives.prodmp import ProDMP

    observed = demos(3, seed=7)[:, :4]
    sharpest = ProDMP(N_BASIS, alpha=100.0, alpha_phase=20.0, bandwidth=1e3, substeps=5)
    for model in (DMP(N_BASIS, goal_phase=1e-6, overlap=1e-3, substeps=5), sharpest):
        model.fit(demos(10, seed=6))
        assert bool(torch.isfinite(model.mean_predictor(4, T=T)(observed)).all())
        assert bool(torch.isfinite(model.sample(3, T, torch.Generator().manual_seed(0))).all())
