"""The prediction pictures of thesis figures 4.14-4.17 (:mod:`aepromp.prediction.pictures`)."""

from __future__ import annotations

import pytest

from aepromp.prediction.pictures import choose_sample
from prediction_cases import split_table


def test_the_picture_sample_is_chosen_by_the_seed_among_the_test_samples() -> None:
    _, split = split_table({"A007": (3, 6)})
    tests = set(split.loc[split["split"] == "test", "sample_id"])
    chosen = {choose_sample(split, "A007", seed) for seed in range(20)}
    assert chosen <= tests and len(chosen) > 1
    assert choose_sample(split, "A007", 4) == choose_sample(split, "A007", 4)
    with pytest.raises(ValueError, match="A001 has no test sample"):
        choose_sample(split, "A001", 0)
