"""The interval of a mean over seeds (:mod:`aepromp.intervals`): the bootstrap resamples
checked value for value against seaborn's bootstrap, which they replace."""

from __future__ import annotations

import numpy as np
import pytest
from seaborn.algorithms import bootstrap

from aepromp.intervals import BOOT_SEED, N_BOOT, bootstrap_means, seed_interval


@pytest.mark.parametrize("n", [3, 4, 7, 9, 16, 50, 1001])
def test_the_bootstrap_means_are_seaborns_value_for_value(n: int) -> None:
    values = np.random.default_rng(n).lognormal(size=n)
    expected = bootstrap(values, func=np.mean, n_boot=N_BOOT, seed=BOOT_SEED)
    assert np.array_equal(bootstrap_means(values), expected)


def test_a_missing_value_makes_the_resamples_that_draw_it_missing_as_in_seaborn() -> None:
    values = np.array([1.0, np.nan, 3.0, 4.0])
    expected = bootstrap(values, func=np.mean, n_boot=N_BOOT, seed=BOOT_SEED)
    got = bootstrap_means(values)
    assert np.array_equal(np.isnan(got), np.isnan(expected)) and 0 < np.isnan(got).sum() < N_BOOT
    assert np.array_equal(got[~np.isnan(got)], expected[~np.isnan(expected)])


def test_below_three_seeds_the_interval_is_the_range_and_from_three_a_ci_of_the_mean() -> None:
    assert seed_interval([2.0, 5.0]) == (2.0, 5.0)
    values = [1.0, 2.0, 4.0, 8.0]
    low, high = seed_interval(values)
    assert min(values) <= low < np.mean(values) < high <= max(values)
    assert seed_interval(values) == (low, high)  # deterministic
