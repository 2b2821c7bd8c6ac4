"""Tests of aepromp.reference: movement_primitives' ProMP conditioned frame by frame."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from aepromp import reference
from aepromp.promp import ProMP


def smooth_demos(n: int, T: int, D: int, seed: int) -> np.ndarray:
    """(n, T, D) smooth demonstrations: per dimension two sines, varied per demonstration."""
    rng = np.random.default_rng(seed)
    z = np.linspace(0.0, 1.0, T)[None, :, None, None]
    amp = rng.normal(size=(1, 1, D, 2)) + 0.3 * rng.normal(size=(n, 1, D, 2))
    phase = rng.uniform(0.0, 2.0 * np.pi, (1, 1, D, 2)) + 0.2 * rng.normal(size=(n, 1, D, 2))
    return (amp * np.sin(2.0 * np.pi * np.array([0.5, 1.0]) * z + phase)).sum(axis=-1)


def fitted_promp(D: int = 3, n_basis: int = 8, width: float = 1e-2, T: int = 30) -> ProMP:
    return ProMP(n_basis=n_basis, width=width).fit(smooth_demos(12, T, D, seed=0))


def rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(values))))


@pytest.fixture
def library_missing(monkeypatch: pytest.MonkeyPatch) -> None:
    """Make ``import movement_primitives`` fail, whether it is installed or not."""
    for name in [name for name in sys.modules if name.startswith("movement_primitives")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "movement_primitives", None)


# ----------------------------------------------------------------------------- availability
def test_available_and_version_agree() -> None:
    assert reference.available() == (reference.version() is not None)
    if reference.available():
        import movement_primitives

        assert reference.version() == movement_primitives.__version__


def test_missing_library_is_reported(library_missing: None) -> None:
    assert reference.available() is False
    assert reference.version() is None
    with pytest.raises(reference.MovementPrimitivesMissingError) as excinfo:
        reference.MovementPrimitivesProMP.from_promp(fitted_promp())
    assert isinstance(excinfo.value, ImportError)
    excinfo.match(r"movement_primitives is not installed: install the bench extra")
    excinfo.match(r"pip install -e '\.\[bench\]'")
    with pytest.raises(reference.MovementPrimitivesMissingError):
        reference.MovementPrimitivesProMP.fit(smooth_demos(4, 10, 2, seed=1), 5, 1e-2)


# ----------------------------------------------------------------------------- agreement
@pytest.mark.parametrize("k", [1, 5, 12])  # 12 frames > 8 basis functions
@pytest.mark.parametrize("noise", [1e-6, 1e-3])
def test_prediction_agrees_with_condition_mean(k: int, noise: float) -> None:
    pytest.importorskip("movement_primitives")
    promp = fitted_promp()
    obs = smooth_demos(1, 30, 3, seed=2)[0, :k]
    got = reference.MovementPrimitivesProMP.from_promp(promp, noise=noise).predict(obs)
    assert isinstance(got, np.ndarray) and got.shape == (30 - k, 3)
    want = promp.condition(obs, noise=noise).mean().numpy()[k:]
    assert rms(got - want) < 1e-8 * rms(smooth_demos(12, 30, 3, seed=0))


def test_basis_matches_aepromp_and_explicit_T() -> None:
    pytest.importorskip("movement_primitives")
    promp = fitted_promp(n_basis=25, width=1e-3, T=50)
    ref = reference.MovementPrimitivesProMP.from_promp(promp)
    np.testing.assert_allclose(ref.basis_matrix(), promp.basis_matrix().numpy(), atol=1e-12)
    np.testing.assert_allclose(ref.basis_matrix(17), promp.basis_matrix(17).numpy(), atol=1e-12)
    obs = smooth_demos(1, 40, 3, seed=3)[0, :4]
    want = promp.condition(obs, T=40).mean(40).numpy()[4:]
    assert rms(ref.predict(obs, T=40) - want) < 1e-8 * rms(obs)


def test_fit_is_the_library_regression() -> None:
    """Mean and sample covariance of least-squares weights: aepromp's with negligible ridge
    and shrinkage."""
    pytest.importorskip("movement_primitives")
    demos = smooth_demos(12, 30, 2, seed=4)
    ref = reference.MovementPrimitivesProMP.fit(demos, 8, 1e-2, noise=1e-4)
    assert (ref.n_frames, ref.noise) == (30, 1e-4)
    promp = ProMP(n_basis=8, width=1e-2, ridge=1e-12, shrinkage=1e-9).fit(demos)
    mean, cov = ref.library_promp.weight_mean, ref.library_promp.weight_cov
    np.testing.assert_allclose(mean, promp.weight_mean.numpy(), atol=1e-6 * np.abs(mean).max())
    np.testing.assert_allclose(cov, promp.weight_cov.numpy(), atol=1e-6 * np.abs(cov).max())


# ----------------------------------------------------------------------------- bad input
def test_bad_input_raises_value_error() -> None:
    pytest.importorskip("movement_primitives")
    MpProMP = reference.MovementPrimitivesProMP
    vonmises = ProMP(n_basis=5, width=0.1, basis="vonmises").fit(smooth_demos(4, 10, 2, seed=5))
    with pytest.raises(ValueError, match=r"only Gaussian bases, got a 'vonmises' ProMP"):
        MpProMP.from_promp(vonmises)
    batched = fitted_promp().condition(np.zeros((2, 1, 3)))
    with pytest.raises(ValueError, match=r"unbatched ProMP, got \(2,\)"):
        MpProMP.from_promp(batched)
    with pytest.raises(ValueError, match=r"noise must be a finite number > 0"):
        MpProMP.from_promp(fitted_promp(), noise=0.0)
    with pytest.raises(ValueError, match=r"demos must have shape"):
        MpProMP.fit(np.zeros((1, 10, 2)), 5, 1e-2)
    ref = MpProMP.from_promp(fitted_promp())
    with pytest.raises(ValueError, match=r"obs must have shape \(k, 3\) with 1 <= k <= T = 30"):
        ref.predict(np.zeros((2, 4)))
    with pytest.raises(ValueError, match=r"got \(31, 3\)"):
        ref.predict(np.zeros((31, 3)))
    with pytest.raises(ValueError, match=r"integer >= 2, got 1"):
        ref.predict(np.zeros((1, 3)), T=1)
    no_length = ProMP.from_distribution(np.zeros(6), np.eye(6), 3, 1e-2)
    with pytest.raises(ValueError, match=r"pass the trajectory length T"):
        MpProMP.from_promp(no_length).predict(np.zeros((1, 2)))
    assert MpProMP.from_promp(no_length).predict(np.zeros((1, 2)), T=5).shape == (4, 2)
