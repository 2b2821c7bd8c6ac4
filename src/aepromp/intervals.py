"""The interval of a mean over seeds, the same in every table and figure: a 95 % percentile
bootstrap confidence interval (the resamples of seaborn's bootstrap, seed :data:`BOOT_SEED`,
so tables and figures are deterministic) from :data:`MIN_SEEDS_FOR_CI` values on, the
min-max range below."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

#: Seed of seaborn's bootstrap for the 95 % confidence intervals (deterministic figures).
BOOT_SEED = 0
#: Fewer seeds than this get a min-max interval instead of a bootstrap CI.
MIN_SEEDS_FOR_CI = 3
#: Bootstrap resamples of one interval.
N_BOOT = 1000


def seed_interval(values: Sequence[float]) -> tuple[float, float]:
    """Interval of a mean over seeds: the 95 % bootstrap CI (:func:`bootstrap_means`) from
    :data:`MIN_SEEDS_FOR_CI` seeds on, the min-max range below."""
    values = np.asarray(values, dtype=float)
    if len(values) < MIN_SEEDS_FOR_CI:
        return float(values.min()), float(values.max())
    low, high = np.percentile(bootstrap_means(values), [2.5, 97.5])
    return float(low), float(high)


def bootstrap_means(values: np.ndarray, n_boot: int = N_BOOT) -> np.ndarray:
    """The means of ``n_boot`` resamples of ``values`` with replacement (Efron 1979): those of
    seaborn's ``bootstrap(values, func=np.mean, n_boot=n_boot, seed=BOOT_SEED)``, value for
    value (the same generator draws the same indices, row after row), in one draw instead of
    a Python loop over the resamples (a table of a thousand intervals took 12 s)."""
    rng = np.random.default_rng(BOOT_SEED)
    resamples = rng.integers(0, len(values), (n_boot, len(values)), dtype=np.intp)
    return values[resamples].mean(axis=1)
