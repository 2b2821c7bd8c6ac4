"""The claims figure (:mod:`aepromp.plots.claims`, drawn by :mod:`aepromp.figures.claims`)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.colors import to_rgb

from aepromp.claims import CLAIMS
from aepromp.figures.draw import draw_figure
from aepromp.plots.claims import EDGE, VERDICT_COLORS, fig_claims, measurement_text
from aepromp.tables import CLAIMS as CLAIMS_SCHEMA
from figure_checks import legible, saves


def claims_rows() -> pd.DataFrame:
    """A claims table of every registered claim: holds, does not hold, no meaningful
    difference, inconclusive, one unit and not measured in turn (effects in margins)."""
    nan = np.nan
    cases = [(3.0, 2.0, 4.0, "holds"), (-2.0, -3.0, -1.5, "does not hold"),
             (0.1, -0.5, 0.6, "no meaningful difference"), (0.5, -2.0, 9.0, "inconclusive"),
             (1.0, nan, nan, "inconclusive"), (nan, nan, nan, "inconclusive")]  # fmt: skip
    rows = []
    for i, c in enumerate(CLAIMS.values()):
        effect, low, high, verdict = cases[i % len(cases)]
        sign, margin = (1.0 if c.greater else -1.0), c.margin.value
        values = [c.threshold + sign * margin * x for x in (effect, low, high)]
        rows.append({"claim_id": c.id, "claim": c.claim, "section": c.section,
                     "quantity": c.quantity, "thesis": c.thesis, "threshold": c.threshold,
                     "side": "above" if c.greater else "below", "measured": values[0],
                     "ci_low": min(values[1:]), "ci_high": max(values[1:]), "margin": margin,
                     "margin_reason": c.margin.reason, "p_improvement": 0.5,
                     "n_units": 0 if np.isnan(effect) else 1 if np.isnan(low) else 5,
                     "timed": c.timed,
                     "verdict": verdict, "figure": c.figure, "data_source": "synthetic",
                     "commit": "0123abc"})  # fmt: skip
    return CLAIMS_SCHEMA.conform(pd.DataFrame(rows))


def test_measurement_text() -> None:
    assert measurement_text(0.123456, -0.01, 2.0) == "+0.123 [-0.01, +2]"
    assert measurement_text(np.nan, np.nan, np.nan) == "not measured"


def test_every_claim_is_a_row_coloured_by_its_verdict_and_legible(tmp_path) -> None:
    rows = claims_rows()
    fig = fig_claims(rows)
    text_ax, range_ax = fig.axes
    texts = {t.get_text(): t for t in text_ax.texts}
    assert all(claim_id in texts for claim_id in rows["claim_id"])
    verdicts = [t for t in text_ax.texts if t.get_text() in VERDICT_COLORS]
    assert len(verdicts) == len(rows)
    assert all(to_rgb(t.get_color()) == to_rgb(VERDICT_COLORS[t.get_text()]) for t in verdicts)
    with_interval = rows["ci_low"].notna()
    ends = [(rows[end] - rows["threshold"]).abs() / rows["margin"] for end in ("ci_low", "ci_high")]
    clipped = (ends[0] > EDGE).astype(int) + (ends[1] > EDGE).astype(int)
    # the threshold, then per interval a line, a dot and an arrow where it leaves the panel
    assert len(range_ax.lines) == 1 + 2 * with_interval.sum() + clipped[with_interval].sum()
    assert (
        sum(t.get_text() == "not measured" for t in range_ax.texts) == (rows["n_units"] == 0).sum()
    )
    assert sum(t.get_text() == "one unit" for t in range_ax.texts) == (rows["n_units"] == 1).sum()
    # the intervals in margins from the threshold: the first claim's "holds" 2 to 4
    np.testing.assert_allclose(range_ax.lines[1].get_xdata(), [2.0, 4.0])
    drawn = np.concatenate([line.get_xdata() for line in range_ax.lines[1:]])
    assert (np.abs(drawn) <= EDGE).all()
    saves(fig_claims(rows), tmp_path, "claims")
    legible(fig)


def test_the_registered_figure_counts_the_verdicts_in_its_caption() -> None:
    rows = claims_rows()
    _, caption = draw_figure("claims", {"claims": rows}, {})
    counts = rows["verdict"].value_counts()
    assert f"{len(rows)} claims checked" in caption
    assert f"{counts['holds']} holds, {counts['does not hold']} does not hold" in caption
    assert f"({rows['measured'].isna().sum()} not measured)" in caption
