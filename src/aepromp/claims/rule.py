"""A claim of the thesis and the one rule that turns its measurement into a verdict.

A claim's measure function returns values indexed by the **unit** (the index level
:attr:`Claim.unit` names, ``seed`` by default: the autoencoder seed) and the claim's
conditions (its other levels: spaces, observed fractions, model pairs). The conditions are
averaged within each unit first, so that the units are independent replicates of the whole
experiment (Agarwal et al., "Deep reinforcement learning at the edge of the statistical
precipice", NeurIPS 2021: intervals over runs, not over the tasks within a run). Each value
is signed so that the claim says it lies on one side of a threshold (``value > threshold``,
or ``<`` with ``greater=False``); its *effect* is its distance from the threshold, positive
on the claimed side.

Where an experiment trains one seed per cell (the latent/hidden and batch/sequence grids,
the basis sweep) the unit is the cell of the claim (its ``unit`` names the levels), and the
timing claims' unit is the timed model (at AE seed 0). The interval over cells that differ
in setting holds each cell's seed noise as well as the cells' differences, so it is wider
than an interval over seeds would be: a verdict there is conservative. A timing's rerun
noise is what the wall times' margin (:data:`TIME`) is sized by.

**The rule** (:func:`judge`), Kruschke's decision rule of an interval against a region of
practical equivalence (Kruschke, "Rejecting or accepting parameter values in Bayesian
estimation", AMPPS 2018), with a frequentist interval: every claim states in its registry
entry the smallest effect that matters, its :class:`Margin`, before it is measured. The
95 % Student-t interval of the mean effect over the units (t because there are five to
ten units: a bootstrap of five values has only 126 distinct resamples and is too narrow)
decides:

- entirely beyond ``+margin`` (on the claimed side): **holds**;
- entirely beyond ``-margin`` (on the other side): **does not hold**;
- entirely within ``[-margin, +margin]``: **no meaningful difference**;
- otherwise, or with fewer than two units, or when the configured experiments do not make
  the comparison (:class:`NotMeasured`): **inconclusive**.

The probability of improvement (Agarwal et al. 2021) is the share of units on the claimed
side of the threshold (ties count half): P(A better than B) over seeds.

An **equivalence** claim (``equivalent``: the thesis says two things are alike, "pretty
comparable", "negligible") is Kruschke's acceptance of the null: it holds when the interval
lies within the margin, does not hold when it lies beyond the margin on either side, and is
inconclusive otherwise; its probability of improvement is the share of units within the
margin.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np
import pandas as pd
from scipy import stats

#: The verdicts of a claim.
HOLDS, DOES_NOT_HOLD = "holds", "does not hold"
NO_DIFFERENCE, INCONCLUSIVE = "no meaningful difference", "inconclusive"
VERDICTS: tuple[str, ...] = (HOLDS, DOES_NOT_HOLD, NO_DIFFERENCE, INCONCLUSIVE)
#: The confidence of the interval of the mean effect.
CONFIDENCE = 0.95

#: The result tables a claim may read, by their names in :data:`aepromp.tables.SCHEMAS`.
Tables = Mapping[str, pd.DataFrame]
#: The tables of wall times.
TIMING_TABLES = ("prediction_timing", "generation_timing")


@dataclass(frozen=True)
class Margin:
    """The smallest effect that matters (``value`` > 0, on the scale of the claim's
    measure) and why (``reason``, one line): the half-width of the region of practical
    equivalence around the claim's threshold."""

    value: float
    reason: str

    def __post_init__(self) -> None:
        if not (np.isfinite(self.value) and self.value > 0):
            raise ValueError(f"a margin must be finite and > 0, got {self.value}")


#: The margin of a log10 ratio of errors or metrics: 10 %.
RATIO = Margin(float(np.log10(1.1)), "10 %: a smaller difference of an error or a metric "
                                     "would not change which model a reader picks")  # fmt: skip
#: The margin of a log10 ratio of wall times: 50 %.
TIME = Margin(float(np.log10(1.5)), "50 %: between two default runs (issue 30) one "
                                    "timing's median moved by 1.17x (median), 1.5x (3rd "
                                    "quartile)")  # fmt: skip
#: The margin of an equivalence of errors, "pretty comparable": 25 %.
COMPARABLE = Margin(float(np.log10(1.25)), "25 %: what a reader of the thesis' "
                                           "log-scaled error figures calls comparable "
                                           "(our reading)")  # fmt: skip
#: The margin of a share of frames: 0.05.
FRAMES = Margin(0.05, "one frame in twenty: less is a pose or two of a 50-frame motion")
#: The margin of a rank correlation: 0.3.
RANK = Margin(0.3, "a rank correlation below 0.3 in size is no trend that a reader would "
                   "see in the figure (Cohen's small-to-medium boundary)")  # fmt: skip
#: The margin of a difference of shares of cells: 0.1.
SHARE = Margin(0.1, "one cell in ten of the sweep: fewer is within what one setting's "
                    "rerun changes")  # fmt: skip
#: The margin of a difference of decode spreads: 1 mm.
MILLIMETRE = Margin(1.0, "1 mm RMS is below the Kinect's joint noise (a few mm)")


class NotMeasured(Exception):
    """The configured experiments do not make the comparison that a claim needs (e.g. the
    batch grid has no batch size of 40): the claim is inconclusive, and this says why. A
    table that lacks a column or a metric is a ``ValueError`` instead."""


@dataclass(frozen=True)
class Measured:
    """A claim's measurement: the mean over its units (``measured``, on the measure's
    scale), the 95 % interval of that mean (``ci_low``, ``ci_high``; NaN with one unit),
    the :func:`judge` ``verdict`` by the claim's ``margin``, the probability of improvement
    ``p_improvement``, every unit's value (``values``) and every condition's mean over the
    units (``conditions``), each labelled by :func:`unit_label`."""

    measured: float
    ci_low: float
    ci_high: float
    margin: float
    verdict: str
    p_improvement: float
    values: tuple[tuple[str, float], ...]
    conditions: tuple[tuple[str, float], ...] = ()

    @property
    def units(self) -> int:
        """How many units the measurement rests on."""
        return len(self.values)


def unit_label(index: pd.Index, key: object) -> str:
    """The unit ``key`` of a measure's ``index`` as ``name=value`` of its levels
    (``model=lstm, seed=0``); a level without a name gives its value alone."""
    keys = key if isinstance(key, tuple) else (key,)
    names = index.names if len(index.names) == len(keys) else [None] * len(keys)
    return ", ".join(str(k) if name is None else f"{name}={k}"
                     for name, k in zip(names, keys, strict=True))  # fmt: skip


def _labelled(values: pd.Series) -> tuple[tuple[str, float], ...]:
    return tuple((unit_label(values.index, key), float(v)) for key, v in values.items())


def per_unit(values: pd.Series, unit: Sequence[str]) -> tuple[pd.Series, pd.Series]:
    """``values`` averaged over the conditions within each unit (the levels ``unit``), and
    over the units within each condition (the other levels; empty when there is one
    condition only). A condition without a unit (NaN in every ``unit`` level: a velocity
    baseline of the joint space, which draws nothing and has no replicate) enters every
    unit."""
    missing = [level for level in unit if level not in values.index.names]
    if missing:
        raise ValueError(f"the measure's index has no level {missing} (it has "
                         f"{list(values.index.names)})")  # fmt: skip
    values = _shared_by_every_unit(values, unit)
    units = values.groupby(level=list(unit), sort=True, dropna=False).mean()
    others = [i for i, name in enumerate(values.index.names) if name not in unit]
    conditions = pd.Series(dtype="float64")
    if others:
        conditions = values.groupby(level=others, sort=True, dropna=False).mean()
    return units, conditions if len(conditions) > 1 else pd.Series(dtype="float64")


def _shared_by_every_unit(values: pd.Series, unit: Sequence[str]) -> pd.Series:
    """``values`` with each of its rows without a unit (NaN in every ``unit`` level) repeated
    for every unit that the other rows have."""
    keys = values.index.to_frame(index=False)
    shared = keys[list(unit)].isna().all(axis=1).to_numpy()
    if not shared.any() or shared.all():
        return values
    units = keys.loc[~shared, list(unit)].drop_duplicates()
    copies = [keys[~shared].assign(value=values.to_numpy()[~shared])]
    for _, row in units.iterrows():
        copies.append(keys[shared].assign(**row.to_dict(), value=values.to_numpy()[shared]))
    both = pd.concat(copies, ignore_index=True)
    return both.set_index(list(keys.columns))["value"]


def mean_interval(effects: np.ndarray) -> tuple[float, float]:
    """The 95 % Student-t interval of the mean of ``effects`` (n >= 2; a point when they
    are all equal)."""
    mean, sem = float(effects.mean()), float(stats.sem(effects))
    if sem == 0:
        return mean, mean
    low, high = stats.t.interval(CONFIDENCE, len(effects) - 1, loc=mean, scale=sem)
    return float(low), float(high)


def decide(low: float, high: float, margin: float) -> str:
    """The verdict of the interval ``[low, high]`` of a mean effect (claimed side positive)
    against the region of practical equivalence ``[-margin, margin]``: see the module."""
    if not (np.isfinite(low) and np.isfinite(high)):
        return INCONCLUSIVE
    if low > margin:
        return HOLDS
    if high < -margin:
        return DOES_NOT_HOLD
    if -margin <= low and high <= margin:
        return NO_DIFFERENCE
    return INCONCLUSIVE


def judge(
    values: pd.Series,
    threshold: float = 0.0,
    greater: bool = True,
    margin: float = RATIO.value,
    unit: Sequence[str] = ("seed",),
) -> Measured:
    """The verdict of a claim that ``values`` (finite; indexed by ``unit`` and the
    conditions) lie above ``threshold`` (below it with ``greater=False``), by ``margin``:
    see the module docstring."""
    values = pd.Series(values, dtype="float64")
    if values.empty:
        raise NotMeasured("no unit to measure")
    bad = values[~np.isfinite(values.to_numpy())]
    if len(bad):
        raise ValueError(f"values that are not finite: {bad.to_dict()}")
    units, conditions = per_unit(values, list(unit))
    sign = 1.0 if greater else -1.0
    effects = sign * (units.to_numpy() - threshold)
    low = high = np.nan
    if len(effects) >= 2:
        low, high = mean_interval(effects)
    ends = sorted(threshold + sign * np.array([low, high]))
    wins = float(((effects > 0).sum() + 0.5 * (effects == 0).sum()) / len(effects))
    return Measured(float(units.mean()), ends[0], ends[1], margin, decide(low, high, margin),
                    wins, _labelled(units), _labelled(conditions))  # fmt: skip


#: The verdict of an equivalence claim by that of :func:`decide`.
EQUIVALENCE_VERDICTS = {NO_DIFFERENCE: HOLDS, HOLDS: DOES_NOT_HOLD, DOES_NOT_HOLD: DOES_NOT_HOLD,
                        INCONCLUSIVE: INCONCLUSIVE}  # fmt: skip


def equivalence(measured: Measured, threshold: float) -> Measured:
    """``measured`` read as an equivalence claim (see the module docstring): its verdict by
    :data:`EQUIVALENCE_VERDICTS`, its probability of improvement the share of units within
    the margin of ``threshold``."""
    values = np.array([value for _, value in measured.values])
    within = float(np.mean(np.abs(values - threshold) <= measured.margin))
    return replace(measured, verdict=EQUIVALENCE_VERDICTS[measured.verdict],
                   p_improvement=within)  # fmt: skip


def claimed_side(
    measured: float, low: float, high: float, threshold: float, greater: bool, margin: float
) -> tuple[float, float, float]:
    """``measured`` and its interval ``low`` - ``high`` as effects in units of ``margin``
    (the threshold at 0, the margin at +-1, the claimed side positive; for the claims
    figure: every claim on one axis)."""
    sign = 1.0 if greater else -1.0
    points = [sign * (value - threshold) / margin for value in (measured, low, high)]
    ends = sorted(points[1:])
    return points[0], ends[0], ends[1]


@dataclass(frozen=True)
class Claim:
    """One statement of the thesis and how it is checked.

    ``id``: a slug (the row of ``claims.parquet`` and of the README's list); ``claim``: the
    statement in one sentence; ``section``: the thesis section that makes it; ``quantity``:
    what is measured, from which table, per which unit, and the threshold; ``thesis``: the
    thesis' words; ``figure``: the id of the figure of :mod:`aepromp.figures.registry` that
    shows it; ``tables``: the tables ``measure`` reads; ``measure``: the values by unit and
    condition (:func:`judge`); ``margin``: the smallest effect that matters, stated before
    measuring; ``threshold`` and ``greater``: the side of the threshold the claim puts them
    on; ``unit``: the index levels of a unit (the AE seed where the experiment has seeds);
    ``ours``: the claim is ours, beside the thesis' statements (not in the catalogue of
    :mod:`aepromp.claims.catalogue`); ``equivalent``: the claim is that the effect lies
    within the margin of the threshold (:func:`equivalence`).
    """

    id: str
    claim: str
    section: str
    quantity: str
    thesis: str
    figure: str
    tables: tuple[str, ...]
    measure: Callable[[Tables], pd.Series]
    margin: Margin
    threshold: float = 0.0
    greater: bool = True
    unit: tuple[str, ...] = ("seed",)
    ours: bool = False
    equivalent: bool = False

    @property
    def timed(self) -> bool:
        """Whether the claim measures wall times (which differ between runs)."""
        return any(name in TIMING_TABLES for name in self.tables)

    def evaluate(self, tables: Tables) -> Measured:
        """:func:`judge` of :attr:`measure` on ``tables``; ValueError naming the tables it
        reads that ``tables`` lacks."""
        missing = [name for name in self.tables if name not in tables]
        if missing:
            raise ValueError(f"claim {self.id} reads the tables {list(self.tables)}; "
                             f"missing {missing}")  # fmt: skip
        measured = judge(self.measure(tables), self.threshold, self.greater,
                         self.margin.value, self.unit)  # fmt: skip
        return equivalence(measured, self.threshold) if self.equivalent else measured
