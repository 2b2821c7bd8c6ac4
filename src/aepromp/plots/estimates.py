"""The rules of the comparison figures of thesis section 4.4 (figures 4.7 and 4.9-4.13): the
estimates they show side by side, the trajectories they average over and the failure rates
they state.

The thesis predicts by sampling ("to predict future movement using a ProMP we condition it
on the first n frames and then sample from it", section 4.4): its estimate is the error of
posterior samples (``estimate`` "sample"); the posterior mean ("mean", thesis eq. 2.14) is
our addition. The baselines are deterministic: their one estimate ("mean") is drawn beside
each of the ProMP's. Every mean of a comparison is over the test trajectories that all its
compared groups scored (:func:`aepromp.prediction.compare.common_trajectories`; not in the
thesis, which averaged each method over what it scored) and each group's failure rate is
shown beside it (:func:`aepromp.prediction.compare.failure_rates`).
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable, Sequence

import pandas as pd

from ..methods import SAMPLED
from ..names import distinct
from ..prediction.compare import TRAJECTORY, common_trajectories, failure_rates

#: The estimates of the comparison figures in panel order, with their labels.
ESTIMATES: dict[str, str] = {
    "sample": "sampled estimate (thesis)",
    "mean": "posterior mean (ours)",
}


def with_estimates(rows: pd.DataFrame, what: str) -> pd.DataFrame:
    """``rows`` with the column ``Estimate`` (a label of :data:`ESTIMATES`): the rows of a
    method with sampled estimates (:data:`aepromp.methods.SAMPLED`: the ProMP) under their
    own estimate, the rows of every other (deterministic) method once under each estimate
    the sampled methods have (``mean`` alone if they have none). Raises ValueError naming an
    estimate outside :data:`ESTIMATES` or a deterministic method with another estimate than
    ``mean``."""
    unknown = sorted({str(v) for v in distinct(rows["estimate"])} - set(ESTIMATES))
    if unknown:
        raise ValueError(f"{what}: estimates {unknown}, expected some of {list(ESTIMATES)}")
    sampled = rows["method"].isin(SAMPLED)
    promp, others = rows[sampled], rows[~sampled]
    if (others["estimate"] != "mean").any():
        raise ValueError(f"{what}: a deterministic method with an estimate other than 'mean'")
    estimates = distinct(promp["estimate"])
    present = [e for e in ESTIMATES if e in estimates] or ["mean"]
    parts = [promp.assign(Estimate=promp["estimate"].map(ESTIMATES))]
    parts += [others.assign(Estimate=ESTIMATES[estimate]) for estimate in present]
    return pd.concat(parts, ignore_index=True)


def estimate_labels(rows: pd.DataFrame) -> list[str]:
    """The labels of the estimates in ``rows`` (:func:`with_estimates`), in panel order."""
    present = distinct(rows["Estimate"])
    return [label for label in ESTIMATES.values() if label in present]


#: What the comparison figures (4.10, 4.11, A.4-A.7) compare the methods within: one trained
#: autoencoder (space and seed; the learned baselines are trained per autoencoder run).
SAME_AUTOENCODER: tuple[str, ...] = ("space", "seed")


def common_within(
    rows: pd.DataFrame, compared: Sequence[str], within: Sequence[str] = ()
) -> pd.DataFrame:
    """:func:`common_trajectories` of ``compared`` over all ``rows``, or separately within
    each group of the ``within`` columns (possibly none)."""
    if not within:
        return common_trajectories(rows, compared)
    parts = [common_trajectories(part, compared)
             for _, part in rows.groupby(list(within), sort=False, dropna=False)]  # fmt: skip
    return pd.concat(parts)


def common_rows(
    rows: pd.DataFrame, compared: Sequence[str], what: str, within: Sequence[str] = ()
) -> pd.DataFrame:
    """The rows of the trajectories that every group of the ``compared`` columns scored
    (:func:`common_trajectories`), over all ``rows`` or separately within each group of the
    ``within`` columns (e.g. :data:`SAME_AUTOENCODER`: a trajectory that one method fails
    on in one autoencoder's space leaves that space and seed only); ValueError naming the
    groups' failure rates if there are none at all."""
    common = common_within(rows, compared, within)
    if common.empty:
        rates = failure_rates(rows, [*within, *compared])
        shown = rates.assign(failure_rate=rates["failure_rate"].round(3)).to_dict("records")
        scope = f" with the same {' and '.join(within)}" if within else ""
        raise ValueError(
            f"{what}: no test trajectory that every {' x '.join(compared)} scored{scope} "
            f"(failure rates: {shown})"
        )
    return common


def common_count(rows: pd.DataFrame, common: pd.DataFrame, within: Sequence[str] = ()) -> str:
    """``"80 of 96"``: the trajectories of ``common`` among those of ``rows`` (a trajectory
    is a test trajectory with a number of observed frames; with ``within``, counted once per
    group of those columns, e.g. per seed)."""
    keys = [*TRAJECTORY, *within]
    n_all = len(rows[keys].drop_duplicates())
    return f"{len(common[keys].drop_duplicates())} of {n_all}"


def common_text(
    rows: pd.DataFrame,
    common: pd.DataFrame,
    scorers: str,
    within: Sequence[str] = (),
    label: Callable[[object], str] = str,
    width: int = 100,
) -> str:
    """``"means over the 80 of 96 trajectories that every method scored"``; with ``within``
    (whose first column groups the counts, named by ``label``): ``"means over the
    trajectories that every method scored with the same space and seed: LSTM AE 150 of
    192, LSTM VAE 192 of 192"`` (trajectories x the other columns of ``within``), wrapped
    at ``width`` characters."""
    if not within:
        return (
            f"means over the {common_count(rows, common)} trajectories that every {scorers} scored"
        )
    first, rest = within[0], list(within[1:])
    counts = ", ".join(
        f"{label(value)} {common_count(part, common[common[first] == value], rest)}"
        for value, part in rows.groupby(first, sort=False)
    )
    return textwrap.fill(
        f"means over the trajectories that every {scorers} scored with the same "
        f"{' and '.join(within)}: {counts}",
        width,
    )


def percent(rate: float) -> str:
    """A failure rate as text: ``"43 %"``, ``"4.3 %"``, ``"<0.1 %"``, ``"0 %"``."""
    if rate >= 0.1 or rate == 0:
        return f"{100 * rate:.0f} %"
    return f"{100 * rate:.1f} %" if rate >= 0.001 else "<0.1 %"


def failure_text(
    rows: pd.DataFrame, by: str, label: Callable[[object], str], width: int = 56
) -> str:
    """``"failed: GRU 4.3 %, constant velocity 0.2 %"``: the failure rate of every group of
    ``by`` (named by ``label``) with failures, wrapped at ``width`` characters; ``"no
    failed predictions"`` if none."""
    rates = failure_rates(rows, [by])
    failed = rates[rates["failures"] > 0]
    if failed.empty:
        return "no failed predictions"
    text = "failed: " + ", ".join(f"{label(value)} {percent(rate)}" for value, rate in
                                  zip(failed[by], failed["failure_rate"], strict=True))  # fmt: skip
    return textwrap.fill(text, width)
