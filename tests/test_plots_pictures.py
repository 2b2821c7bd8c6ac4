"""The pose strips of the prediction pictures (thesis figures 4.14-4.17):
:mod:`aepromp.plots.pictures`."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from matplotlib.colors import to_rgba

from aepromp.plots import pictures as pr
from aepromp.plots.style import GROUND_TRUTH_COLOR
from aepromp.skeleton import JOINT_NAMES
from aepromp.tables import COORD_COLUMNS
from prediction_tables import N_FRAMES, picture_table


def test_picture_strips():
    rows = picture_table(observed=4)
    strips = pr.picture_strips(rows.sample(frac=1, random_state=0))  # any row order
    assert [s.title for s in strips] == [
        "ground truth", "joint-space ProMP: MSE 0.0123 m², 5.2 s",
        "Linear AE: MSE 0.0456 m², 104 ms",
    ]  # fmt: skip
    assert [s.observed for s in strips] == [4, 4, 4]
    assert to_rgba(strips[0].color) == to_rgba(GROUND_TRUTH_COLOR)
    colours = {to_rgba(s.color) for s in strips[1:]}
    assert len(colours) == 2 and to_rgba(GROUND_TRUTH_COLOR) not in colours
    truth = rows[rows["order"] == 0].sort_values("frame")[COORD_COLUMNS].to_numpy()
    np.testing.assert_allclose(strips[0].joints, truth.reshape(N_FRAMES, 25, 3))
    assert pr.PICTURE_POSES == 8
    # the hands' band of a prediction's predicted frames, nothing for the truth or elsewhere
    assert np.isnan(strips[0].band).all()
    hands = [JOINT_NAMES.index("hand_left"), JOINT_NAMES.index("hand_right")]
    np.testing.assert_array_equal(strips[2].band[4:, hands], 0.1)
    assert np.isnan(strips[2].band[:4]).all()
    assert np.isnan(np.delete(strips[2].band, hands, axis=1)).all()


def test_picture_strips_reject_bad_rows():
    rows = picture_table()
    with pytest.raises(ValueError, match="one figure"):
        pr.picture_strips(pd.concat([rows, picture_table("fig4_17")]))
    with pytest.raises(ValueError, match="frames 0..T-1"):
        pr.picture_strips(rows[rows["frame"] != 10])
    with pytest.raises(ValueError, match="several observed counts"):
        pr.picture_strips(rows.assign(observed=np.where(rows["frame"] == 0, 5, 4)))
    with pytest.raises(ValueError, match="lacks column"):
        pr.picture_strips(rows.drop(columns="mse"))
