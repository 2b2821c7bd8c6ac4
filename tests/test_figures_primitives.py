"""The figures of the primitives side by side (aepromp.figures.primitives): the start jump."""

from __future__ import annotations

import pandas as pd
import pytest

from aepromp.figures.draw import draw_figure
from aepromp.figures.primitives import jump_facts
from figure_checks import panels
from prediction_tables import prediction_table, selected

METHODS = ("promp", "prodmp", "zero_velocity")


def jump_table() -> pd.DataFrame:
    """Start and velocity jumps of three methods in two spaces, with other rows beside."""
    parts = [prediction_table(spaces=("joint", "linear"), methods=METHODS, metric=metric, seed=i)
             for i, metric in enumerate(("start_jump", "velocity_jump", "mse"))]  # fmt: skip
    return pd.concat([*parts, prediction_table(metric="start_jump", estimate="sample")],
                     ignore_index=True)  # fmt: skip


def test_the_caption_gives_each_methods_mean_jumps_of_the_posterior_mean():
    table = jump_table()
    figure, caption = draw_figure("fig_start_jump", {"prediction": table}, {})
    assert len(panels(figure)) == 4  # two metrics x two observed fractions
    mean = table[(table["estimate"] == "mean") & table["metric"].str.endswith("_jump")]
    means = mean.groupby(["method", "metric"])["value"].mean()
    expected = (f"ProDMP {100 * means['prodmp', 'start_jump']:.2g} cm, "
                f"{means['prodmp', 'velocity_jump']:.2g} m/s")  # fmt: skip
    jumps = caption.rsplit("fractions: ", 1)[1]  # the facts, in method order
    assert expected in jumps and jumps.index("ProMP ") < jumps.index("ProDMP ")
    assert jump_facts(selected(table[table["metric"] == "mse"])) == {"jumps": "none"}


def test_a_table_without_jumps_names_what_is_missing():
    with pytest.raises(ValueError, match="no prediction rows with metric"):
        draw_figure("fig_start_jump", {"prediction": prediction_table()}, {})
