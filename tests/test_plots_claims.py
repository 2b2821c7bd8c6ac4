"""The claims figure (:mod:`aepromp.plots.claims`, drawn by :mod:`aepromp.figures.claims`)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.colors import to_rgb

from aepromp.claims import CLAIMS
from aepromp.figures.draw import draw_figure
from aepromp.plots.claims import VERDICT_COLORS, fig_claims, measurement_text
from aepromp.tables import CLAIMS as CLAIMS_SCHEMA
from figure_checks import legible, saves


def claims_rows() -> pd.DataFrame:
    """A claims table of every registered claim: holds, does not hold, inconclusive and not
    measured in turn."""
    nan = np.nan
    cases = [(0.3, 0.1, 0.5, "holds"), (-0.2, -0.4, -0.1, "does not hold"),
             (0.1, -0.2, 0.3, "inconclusive"), (nan, nan, nan, "inconclusive")]  # fmt: skip
    rows = [{"claim_id": c.id, "claim": c.claim, "section": c.section, "quantity": c.quantity,
             "thesis": c.thesis, "measured": m, "low": lo, "high": hi,
             "n_units": 0 if np.isnan(m) else 3, "verdict": v, "figure": c.figure,
             "data_source": "synthetic", "commit": "0123abc"}
            for i, c in enumerate(CLAIMS.values())
            for m, lo, hi, v in [cases[i % len(cases)]]]  # fmt: skip
    return CLAIMS_SCHEMA.conform(pd.DataFrame(rows))


def test_measurement_text() -> None:
    assert measurement_text(0.123456, -0.01, 2.0) == "+0.123 [-0.01, +2]"
    assert measurement_text(np.nan, np.nan, np.nan) == "not measured"


def test_every_claim_is_a_row_coloured_by_its_verdict_and_legible(tmp_path) -> None:
    rows = claims_rows()
    sides = {c.id: (c.threshold, c.greater) for c in CLAIMS.values()}
    fig = fig_claims(rows, sides)
    text_ax, range_ax = fig.axes
    texts = {t.get_text(): t for t in text_ax.texts}
    assert all(claim_id in texts for claim_id in rows["claim_id"])
    verdicts = [t for t in text_ax.texts if t.get_text() in VERDICT_COLORS]
    assert len(verdicts) == len(rows)
    assert all(to_rgb(t.get_color()) == to_rgb(VERDICT_COLORS[t.get_text()]) for t in verdicts)
    measured = rows["measured"].notna().sum()
    assert len(range_ax.lines) == 1 + 2 * measured  # the threshold, a range and a dot each
    assert sum(t.get_text() == "not measured" for t in range_ax.texts) == len(rows) - measured
    ranges = [line.get_xdata() for line in range_ax.lines[1::2]]
    assert all(-1 <= min(x) <= max(x) <= 1 for x in ranges)
    saves(fig_claims(rows, sides), tmp_path, "claims")
    legible(fig)


def test_the_registered_figure_counts_the_verdicts_in_its_caption() -> None:
    rows = claims_rows()
    _, caption = draw_figure("claims", {"claims": rows}, {})
    counts = rows["verdict"].value_counts()
    assert f"{len(rows)} thesis claims" in caption
    assert f"{counts['holds']} holds, {counts['does not hold']} does not hold" in caption
    assert f"({rows['measured'].isna().sum()} not measured)" in caption
