"""Predictive rows of every variant for the calibration figures' tests, as the pipeline writes
them (:mod:`aepromp.prediction.uncertainty`)."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from aepromp.prediction.calibration import CALIBRATION_METRICS, LEVELS, coverage_metric
from prediction_tables import prediction_table

#: The empirical coverage of a variant's interval of level l is about ``FACTORS[v] * l``.
FACTORS = {"raw": 0.5, "model": 0.9, "conformal": 1.0}
#: The nominal level of each coverage metric.
LEVEL_OF = {coverage_metric(level): level for level in LEVELS}


def variant_table(
    spaces=("joint", "lstm_vae"),
    seeds=(0, 1),
    methods=("promp",),
    variants=tuple(FACTORS),
    metrics=CALIBRATION_METRICS,
    seed=0,
    **kwargs,
) -> pd.DataFrame:
    """``predictive`` rows of ``metrics`` per variant of ``variants``: the ProMP's of every
    variant; a deterministic method's "raw" rows of status deterministic without a value, its
    "conformal" rows real and no "model" rows. A coverage of level l is ``FACTORS[variant] *
    l`` plus noise (clipped to [0, 1]); widths are log-normal (raw narrower); NLL and CRPS are
    NaN for conformal, the whole-trajectory band (0 or 1) NaN but for conformal; all ok."""
    rng = np.random.default_rng(seed)
    parts = []
    for number, (variant, metric) in enumerate(itertools.product(variants, metrics)):
        chosen = tuple(m for m in methods if m == "promp" or variant != "model")
        if not chosen:
            continue
        table = prediction_table(spaces=spaces, seeds=seeds, methods=chosen, metric=metric,
                                 estimate="predictive", variant=variant, seed=seed + number,
                                 **kwargs)  # fmt: skip
        n = len(table)
        if metric in LEVEL_OF:
            values = FACTORS[variant] * LEVEL_OF[metric] + rng.normal(0, 0.03, n)
            table["value"] = np.clip(values, 0, 1)
        elif metric.startswith("width_"):
            table["value"] = rng.lognormal(np.log(0.05 if variant == "raw" else 0.2), 0.3, n)
        elif metric == "band_95":
            table["value"] = rng.integers(0, 2, n) if variant == "conformal" else np.nan
        elif variant == "conformal":  # nll, crps
            table["value"] = np.nan
        deterministic = (table["method"] != "promp") & (variant == "raw")
        table.loc[deterministic, "status"] = "deterministic"
        table.loc[deterministic, "value"] = np.nan
        parts.append(table)
    return pd.concat(parts, ignore_index=True)


def seed_then_mean(rows: pd.DataFrame, keys: list[str]) -> pd.Series:
    """The mean over seeds of the seeds' means of the ok rows with a value, per ``keys``: an
    independent version of the calibration figures' two-stage mean."""
    ok = rows[(rows["status"] == "ok") & np.isfinite(rows["value"].astype(float))]
    ok = ok.assign(seed=ok["seed"].astype(float).fillna(-1))
    per_seed = ok.groupby([*keys, "seed"])["value"].mean()
    return per_seed.groupby(keys).mean()
