"""The interval of a mean over seeds, the same in every table and figure: a 95 % percentile
bootstrap confidence interval (seaborn's bootstrap, seed :data:`BOOT_SEED`, so tables and
figures are deterministic) from :data:`MIN_SEEDS_FOR_CI` values on, the min-max range
below."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

#: Seed of seaborn's bootstrap for the 95 % confidence intervals (deterministic figures).
BOOT_SEED = 0
#: Fewer seeds than this get a min-max interval instead of a bootstrap CI.
MIN_SEEDS_FOR_CI = 3


def seed_interval(values: Sequence[float]) -> tuple[float, float]:
    """Interval of a mean over seeds: the 95 % bootstrap CI (seed :data:`BOOT_SEED`) from
    :data:`MIN_SEEDS_FOR_CI` seeds on, the min-max range below."""
    values = np.asarray(values, dtype=float)
    if len(values) < MIN_SEEDS_FOR_CI:
        return float(values.min()), float(values.max())
    from seaborn.algorithms import bootstrap  # here: seaborn takes 0.5 s to import

    means = bootstrap(values, func=np.mean, n_boot=1000, seed=BOOT_SEED)
    low, high = np.percentile(means, [2.5, 97.5])
    return float(low), float(high)
