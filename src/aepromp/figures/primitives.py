"""The draw functions of the report's section on the movement primitives side by side
(ours; :mod:`aepromp.primitives`), and the start jumps that the horizon figure's caption
names too."""

from __future__ import annotations

from typing import Any

import pandas as pd

from ..names import METHOD_NAMES, join, method_label, ordered
from ..plots.primitives import JUMP_METRICS, fig_start_jump
from . import facts
from .draw import Drawn, FigureInputs
from .select import prediction_rows, reads


@reads("prediction", experiment="main", metric=tuple(JUMP_METRICS), estimate="mean")
def start_jump(inputs: FigureInputs) -> Drawn:
    """The start jump and the velocity jump of every method in every space."""
    rows = prediction_rows(inputs.tables["prediction"], inputs.figure)
    return Drawn(fig_start_jump(rows), {**facts.prediction_facts(rows), **jump_facts(rows)})


def jump_facts(rows: pd.DataFrame) -> dict[str, Any]:
    """``jumps``: per method its mean start jump (cm) and velocity jump (m/s) over the ok
    rows of ``rows`` (every space, seed and observed fraction) of the metrics of
    :data:`~aepromp.plots.primitives.JUMP_METRICS`, in method order."""
    ok = rows[rows["ok"] & rows["metric"].isin(list(JUMP_METRICS))]
    means = ok.groupby(["method", "metric"])["value"].mean().unstack("metric")
    parts = []
    for method in ordered(means.index, list(METHOD_NAMES)):
        name = method_label(method).replace("\n", " ")
        jump, velocity = means.loc[method, "start_jump"], means.loc[method, "velocity_jump"]
        parts.append(f"{name} {100 * jump:.2g} cm, {velocity:.2g} m/s")
    return {"jumps": join(parts) or "none"}
