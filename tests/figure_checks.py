"""Checks of a drawn figure shared by the plot and figure tests: data panels, legibility, saving."""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from aepromp import plots


def saves(fig: Figure, tmp_path, name: str) -> None:
    path = tmp_path / f"{name}.png"
    plots.save_figure(fig, path)
    assert path.exists() and path.stat().st_size > 0


def legible(fig: Figure) -> None:
    """``fig`` has no :func:`aepromp.plots.legibility_problems` (and is closed)."""
    problems = plots.legibility_problems(plots.legibility(fig))
    plt.close(fig)
    assert problems == []


def panels(fig: Figure) -> list:
    """The data axes (not colorbars, secondary axes or empty grid cells)."""
    return [ax for ax in fig.axes if ax.get_label() != "<colorbar>" and ax.axison]
