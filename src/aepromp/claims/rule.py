"""A claim of the thesis and the one rule that turns its measurement into a verdict.

A claim's measure function returns one value per *unit*: per autoencoder seed wherever the
compared runs were trained with several seeds (the main setting, the KL grid, the
prediction and generation in their spaces), and per grid cell or space where the experiment
trains one seed (the latent/hidden and batch/sequence grids, the basis sweep, the timings;
the claim's ``quantity`` names its unit). Each value is signed so that the claim says it
lies on one side of a threshold (``value > threshold``, or ``<`` with ``greater=False``).

**The rule** (:func:`judge`): ``measured`` is the mean of the units' values and ``low`` /
``high`` their minimum and maximum (the range over the units: with the 3 seeds of the
default config a 95 % t-interval would reach 4.3 standard errors either side of the mean and
assume normal errors; the range assumes nothing). The claim **holds** when every unit lies on the
claimed side of the threshold, **does not hold** when none does, and is **inconclusive**
when the range straddles the threshold (the difference is inside the spread over the
units), when there is a single unit (no spread to compare with), or when the configured
experiments do not make the comparison (:class:`NotMeasured`).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

#: The verdicts of a claim.
HOLDS, DOES_NOT_HOLD, INCONCLUSIVE = "holds", "does not hold", "inconclusive"
VERDICTS: tuple[str, ...] = (HOLDS, DOES_NOT_HOLD, INCONCLUSIVE)

#: The result tables a claim may read, by their names in :data:`aepromp.tables.SCHEMAS`.
Tables = Mapping[str, pd.DataFrame]


class NotMeasured(Exception):
    """The configured experiments do not make the comparison that a claim needs (e.g. the
    batch grid has no batch size of 40): the claim is inconclusive, and this says why. A
    table that lacks a column or a metric is a ``ValueError`` instead."""


@dataclass(frozen=True)
class Measured:
    """A claim's measurement: the mean over its units, their range ``low`` - ``high``, the
    ``verdict`` of :func:`judge`, and every unit's value (``values``, by
    :func:`unit_label`)."""

    measured: float
    low: float
    high: float
    verdict: str
    values: tuple[tuple[str, float], ...]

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


def judge(values: pd.Series, threshold: float = 0.0, greater: bool = True) -> Measured:
    """The verdict of per-unit ``values`` (one per unit, finite) for a claim that they lie
    above ``threshold`` (below it with ``greater=False``): see the module docstring."""
    values = pd.Series(values, dtype="float64")
    if values.empty:
        raise NotMeasured("no unit to measure")
    bad = values[~np.isfinite(values.to_numpy())]
    if len(bad):
        raise ValueError(f"values that are not finite: {bad.to_dict()}")
    claimed = values > threshold if greater else values < threshold
    if len(values) < 2 or claimed.any() != claimed.all():
        verdict = INCONCLUSIVE
    else:
        verdict = HOLDS if claimed.all() else DOES_NOT_HOLD
    labelled = tuple((unit_label(values.index, key), float(value)) for key, value in values.items())
    return Measured(float(values.mean()), float(values.min()), float(values.max()), verdict,
                    labelled)  # fmt: skip


def claimed_side(
    measured: float, low: float, high: float, threshold: float, greater: bool
) -> tuple[float, float, float]:
    """``measured``, ``low`` and ``high`` relative to ``threshold``, the claimed side
    positive, scaled so that the farther end of the range is at 1 (for the claims figure:
    every claim on one axis whose 0 is its threshold)."""
    sign = 1.0 if greater else -1.0
    points = [sign * (value - threshold) for value in (measured, low, high)]
    scale = max(abs(points[1]), abs(points[2])) or 1.0
    middle, ends = points[0] / scale, sorted(points[1:])
    return middle, ends[0] / scale, ends[1] / scale


@dataclass(frozen=True)
class Claim:
    """One statement of the thesis and how it is checked.

    ``id``: a slug (the row of ``claims.parquet`` and of the README's list); ``claim``: the
    statement in one sentence; ``section``: the thesis section that makes it; ``quantity``:
    what is measured, from which table, per which unit, and the threshold; ``thesis``: the
    thesis' words; ``figure``: the id of the figure of :mod:`aepromp.figures.registry` that
    shows it; ``tables``: the tables ``measure`` reads; ``measure``: the per-unit values
    (:func:`judge`); ``threshold`` and ``greater``: the side of the threshold the claim
    puts them on.
    """

    id: str
    claim: str
    section: str
    quantity: str
    thesis: str
    figure: str
    tables: tuple[str, ...]
    measure: Callable[[Tables], pd.Series]
    threshold: float = 0.0
    greater: bool = True

    def evaluate(self, tables: Tables) -> Measured:
        """:func:`judge` of :attr:`measure` on ``tables``; ValueError naming the tables it
        reads that ``tables`` lacks."""
        missing = [name for name in self.tables if name not in tables]
        if missing:
            raise ValueError(f"claim {self.id} reads the tables {list(self.tables)}; "
                             f"missing {missing}")  # fmt: skip
        return judge(self.measure(tables), self.threshold, self.greater)
