"""The draw function of the claims figure: the thesis' statements and their verdicts
(:mod:`aepromp.claims`)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..claims.rule import VERDICTS
from ..plots.claims import fig_claims
from .draw import Drawn, FigureInputs


def claims_facts(rows: pd.DataFrame) -> dict[str, object]:
    """The caption's numbers: claims, how many of each verdict, how many not measured."""
    counts = rows["verdict"].value_counts()
    verdicts = "Verdicts: " + ", ".join(f"{int(counts.get(v, 0))} {v}" for v in VERDICTS)
    return {"n_claims": len(rows), "verdicts": verdicts,
            "n_not_measured": int((~np.isfinite(rows["measured"])).sum())}  # fmt: skip


def claims(inputs: FigureInputs) -> Drawn:
    """Every claim of the claims table with its interval and verdict."""
    rows = inputs.tables["claims"]
    return Drawn(fig_claims(rows), claims_facts(rows))
