"""Drawing a figure of the registry and filling its caption (:mod:`aepromp.figures.draw`)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

from aepromp import realism
from aepromp.figures.draw import draw_figure
from aepromp.tables import COORD_COLUMNS
from realism_helpers import REFERENCE, realism_inputs


def test_a_figure_of_an_unconfigured_action_is_a_placeholder_that_says_why() -> None:
    settings = {"action": "A038", "data.actions": ["A003", "A058"]}
    figure, caption = draw_figure("fig4_6", {"ae_latent2d": pd.DataFrame()}, settings)
    assert caption.startswith("Not drawn: figure fig4_6 shows action A038")
    assert "(A003, A058); set figures.actions.fig4_6" in caption
    assert figure.axes


def trajectory_tables(actions: list[str], n_frames: int) -> dict[str, pd.DataFrame]:
    rng = np.random.default_rng(0)
    ids = [f"S001C001P00{k}R001{action}" for action in actions for k in (1, 2)]
    values = rng.normal(size=(len(ids) * n_frames, len(COORD_COLUMNS))).astype(np.float32)
    trajectories = pd.DataFrame(values, columns=COORD_COLUMNS)
    trajectories.insert(0, "frame", np.tile(np.arange(n_frames, dtype=np.int32), len(ids)))
    trajectories.insert(0, "sample_id", np.repeat(ids, n_frames))
    split = pd.DataFrame({"sample_id": ids, "action": [i[-4:] for i in ids], "split": "train",
                          "promp_demo": [True, False] * len(actions)})  # fmt: skip
    return {"trajectories": trajectories, "split": split}


@pytest.mark.parametrize(("poses", "n_frames"), [(5, 40), (7, 50)])
def test_captions_are_filled_from_the_settings_and_the_data(poses: int, n_frames: int) -> None:
    tables = trajectory_tables(["A003", "A058"], n_frames)
    _, caption = draw_figure("figA_1", tables, {"figures.poses_per_strip": poses})
    assert f"{n_frames}-frame sample per action (A003 brushing teeth, A058 handshaking" in caption
    assert f"shown as {poses} poses" in caption
    assert "S001C001P001R001A003, S001C001P001R001A058" in caption


def test_missing_tables_are_named() -> None:
    with pytest.raises(ValueError, match=r"reads the tables \['trajectories', 'split'\]"):
        draw_figure("figA_1", {"split": pd.DataFrame()}, {})


def _pixels(figure) -> np.ndarray:
    figure.canvas.draw()
    pixels = np.asarray(figure.canvas.buffer_rgba()).copy()
    plt.close(figure)
    return pixels


def test_a_figure_does_not_depend_on_what_the_process_drew_before() -> None:
    """The realism figure's strip plots jitter their dots with NumPy's global random state;
    drawn twice with that state moved on in between (as the figures before it in one
    ``aepromp each`` job move it), the pixels are equal."""
    kept, samples, _ = realism_inputs()
    tables = {"data_realism": realism.realism_table(kept, samples, REFERENCE)}
    first = _pixels(draw_figure("data_realism", tables, {})[0])
    np.random.uniform(size=17)  # noqa: NPY002 (the global state that seaborn draws from)
    assert np.array_equal(first, _pixels(draw_figure("data_realism", tables, {})[0]))
