"""The demonstrations and test batches per action (:mod:`aepromp.prediction.cases`)."""

from __future__ import annotations

import pytest

from aepromp.prediction.cases import observed_frames


def test_observed_frames_round_the_fractions() -> None:
    assert observed_frames([0.08, 0.6], 50) == [4, 30]
    assert observed_frames([0.001], 50) == [1]
    with pytest.raises(ValueError, match="leave no frame"):
        observed_frames([0.99], 50)
