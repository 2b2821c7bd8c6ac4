"""The linear algebra of the ProMP (:mod:`aepromp.promp.linalg`)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from aepromp.promp import robust_cholesky


def test_robust_cholesky_adds_jitter_only_when_needed() -> None:
    spd = torch.tensor([[4.0, 2.0], [2.0, 3.0]], dtype=torch.float64)
    np.testing.assert_allclose(robust_cholesky(spd).numpy(), np.linalg.cholesky(spd.numpy()))
    singular = torch.ones(3, 3, dtype=torch.float64)  # rank 1, PSD
    factor = robust_cholesky(singular)
    assert torch.isfinite(factor).all()
    np.testing.assert_allclose((factor @ factor.T).numpy(), singular.numpy(), atol=1e-6)
    with pytest.raises(ValueError, match="the test matrix is not positive definite"):
        robust_cholesky(-torch.eye(3, dtype=torch.float64), "the test matrix")
