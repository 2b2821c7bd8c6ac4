"""The figure of the realism statistics (:mod:`aepromp.plots.realism`)."""

from __future__ import annotations

import pandas as pd
import pytest
from matplotlib.figure import Figure

from aepromp import realism
from aepromp.plots.realism import data_realism_figure
from realism_helpers import REFERENCE, realism_inputs


@pytest.fixture(scope="module")
def table_inputs() -> tuple[pd.DataFrame, pd.DataFrame, dict[str, bool]]:
    """A frames table of 10 main bodies (at least one sitting) and their samples table."""
    return realism_inputs()


def test_data_realism_figure_has_a_panel_and_a_band_per_metric(table_inputs) -> None:
    kept, samples, _ = table_inputs
    fig = data_realism_figure(realism.realism_table(kept, samples, REFERENCE))
    assert isinstance(fig, Figure)
    panels = [ax for ax in fig.axes if ax.get_visible() and ax.axison]
    assert len(panels) == len(realism.METRICS)
    for ax in panels:
        assert ax.patches, "the reference band"
        assert ax.get_xticklabels()[0].get_text().startswith("A0")
    assert "synthetic (10 samples)" in fig.get_suptitle()
