"""The normalised Gaussian and Von Mises bases of a ProMP (:mod:`aepromp.promp.bases`, thesis
eq. 2.10-2.11), against the dense reference of tests/promp_references.py."""

from __future__ import annotations

import numpy as np
import pytest

from aepromp.promp import ProMP
from promp_references import BASES, np64, ref_basis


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
