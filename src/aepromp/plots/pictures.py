"""The pose strips of the prediction pictures (thesis figures 4.14-4.17): the ground truth and
the predicted trajectories of one test sample, from ``prediction_pictures`` rows
(:data:`aepromp.tables.PREDICTION_PICTURES`), drawn by
:func:`aepromp.plots.skeleton.strips_figure`."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..names import seconds_text
from ..skeleton import JOINT_NAMES
from ..tables import BAND_JOINTS, COORD_COLUMNS, PREDICTION_PICTURES
from .skeleton import PoseStrip
from .style import GROUND_TRUTH_COLOR, hue_palette

#: Poses per strip of the prediction pictures (figures 4.14-4.17).
PICTURE_POSES = 8


def _strip_title(label: str, strip: pd.DataFrame) -> str:
    """The label, and for a prediction ``"MSE x m², y ms"``."""
    mse, seconds = float(strip["mse"].iloc[0]), float(strip["seconds"].iloc[0])
    if np.isnan(mse):
        return label
    time = seconds_text(seconds)
    return f"{label}: MSE {mse:.3g} m²" + (f", {time}" if time else "")


def picture_strips(rows: pd.DataFrame) -> list[PoseStrip]:
    """Thesis figures 4.14-4.17: the ground truth and the predicted trajectories of one
    figure's ``prediction_pictures`` rows as pose strips (drawn by
    :func:`aepromp.plots.skeleton.strips_figure`).

    One strip per ``label`` in ``order``, titled with its MSE and time; the ground truth
    (whose ``mse`` is NaN) in :data:`GROUND_TRUTH_COLOR`, the predictions in the colorblind
    palette; ``observed`` frames grey; the hand joints' 95 % band (``band_<joint>``) as
    translucent discs. Raises unless the rows are one figure's and every
    strip has the frames 0..T-1 once and one observed count.
    """
    PREDICTION_PICTURES.require(rows)
    figures = sorted(rows["figure"].dropna().unique())
    if len(figures) != 1:
        raise ValueError(f"picture_strips: expected the rows of one figure, got {figures}")
    groups = list(rows.groupby(["order", "label"], sort=True))
    palette = hue_palette([label for (_, label), _ in groups])
    strips = []
    for (_, label), strip in groups:
        strip = strip.sort_values("frame")
        if (strip["frame"].to_numpy() != np.arange(len(strip))).any():
            raise ValueError(f"picture_strips: strip {label!r} lacks frames 0..T-1 once each")
        if strip["observed"].nunique() != 1:
            raise ValueError(f"picture_strips: strip {label!r} has several observed counts")
        color = GROUND_TRUTH_COLOR if strip["mse"].isna().all() else palette[label]
        joints = strip[COORD_COLUMNS].to_numpy(float).reshape(len(strip), -1, 3)
        strips.append(PoseStrip(_strip_title(label, strip), joints, color,
                                int(strip["observed"].iloc[0]), _band(strip)))  # fmt: skip
    return strips


def _band(strip: pd.DataFrame) -> np.ndarray:
    """The 95 % band radius ``(T, 25)`` of a strip's :data:`BAND_JOINTS` (NaN elsewhere)."""
    band = np.full((len(strip), len(JOINT_NAMES)), np.nan)
    for joint in BAND_JOINTS:
        band[:, JOINT_NAMES.index(joint)] = strip[f"band_{joint}"].to_numpy(float)
    return band
