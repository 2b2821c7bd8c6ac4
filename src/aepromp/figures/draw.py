"""Drawing a figure of the registry: its draw function on its tables and settings, and its
caption filled from the facts the draw function returns."""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pandas as pd

from ..actions import action_name
from ..names import join
from ..tables import SCHEMAS, condition_values, read_table
from .registry import FIGURES, FigureSpec

if TYPE_CHECKING:
    from matplotlib.figure import Figure

#: The seed of NumPy's global random state before each figure: seaborn's strip-plot jitter
#: draws from it, so without it a figure's pixels would change from run to run and with what
#: the same process drew before (``aepromp each`` draws several figures in one process).
JITTER_SEED = 0


@dataclass(frozen=True)
class FigureInputs:
    """What a draw function gets: the ``figure`` id, the ``tables`` it declared (by name),
    the config ``settings`` it declared (by dotted key) and, for a single-action figure, its
    ``action``."""

    figure: str
    tables: Mapping[str, pd.DataFrame]
    settings: Mapping[str, Any] = field(default_factory=dict)
    action: str | None = None


@dataclass(frozen=True)
class Drawn:
    """A drawn figure and the values that fill its caption template."""

    figure: Figure
    facts: Mapping[str, Any]


def draw_function(spec: FigureSpec) -> Callable[..., Drawn]:
    """The draw function that ``spec.draw`` names (``"<module>.<function>"`` of
    :mod:`aepromp.figures`)."""
    module, _, name = spec.draw.rpartition(".")
    return getattr(importlib.import_module(f"{__package__}.{module}"), name)


def draw_figure(
    figure_id: str, tables: Mapping[str, pd.DataFrame], settings: Mapping[str, Any]
) -> tuple[Figure, str]:
    """The figure ``figure_id`` drawn from its ``tables`` and ``settings``, and its caption.

    A single-action figure whose action is not among ``settings["data.actions"]`` becomes
    a placeholder whose caption says so. NumPy's global random state is reset to
    :data:`JITTER_SEED` first.
    """
    spec = FIGURES[figure_id]
    missing = sorted(set(spec.tables) - set(tables))
    if missing:
        raise ValueError(
            f"figure {figure_id} reads the tables {list(spec.tables)}; missing {missing}"
        )
    np.random.seed(JITTER_SEED)  # noqa: NPY002 (the legacy global state is what seaborn draws from)
    action = settings.get("action") if spec.single_action else None
    if spec.single_action and action not in settings.get("data.actions", []):
        return _placeholder(spec, action, settings.get("data.actions", []))
    drawn = draw_function(spec)(FigureInputs(figure_id, tables, settings, action), **spec.params)
    facts = dict(drawn.facts)
    if action:
        facts.update(action=action, action_name=action_name(action))
    return drawn.figure, spec.caption.format(**facts)


def _placeholder(
    spec: FigureSpec, action: str | None, actions: Sequence[str]
) -> tuple[Figure, str]:
    import matplotlib.pyplot as plt

    from .. import plots  # noqa: F401  (the Agg backend)

    reason = (
        f"Not drawn: figure {spec.id} shows action {action}, which is not among data.actions"
        f" ({join(actions)}); set figures.actions.{spec.id} to one of them."
    )
    fig, ax = plt.subplots(figsize=(6, 1.2))
    ax.text(0.5, 0.5, reason, ha="center", va="center", wrap=True, fontsize=8)
    ax.set_axis_off()
    return fig, reason


def figure_reads(figure_id: str) -> dict[str, Mapping[str, object]]:
    """The rows that figure ``figure_id`` reads of its tables: table -> column -> value
    (declared by :func:`aepromp.figures.select.reads`; a table not named: every row)."""
    return dict(getattr(draw_function(FIGURES[figure_id]), "reads", {}))


def read_tables(
    paths: Mapping[str, str | Path], rows: Mapping[str, Mapping[str, object]] | None = None
) -> dict[str, pd.DataFrame]:
    """The tables named in ``paths`` (name -> Parquet file), each checked against its
    schema; of a table named in ``rows`` (:func:`figure_reads`) only the rows whose columns
    equal its values (the prediction table has millions of rows, a figure reads a few)."""
    rows = rows or {}
    wanted = {name: {c: condition_values(v) for c, v in rows.get(name, {}).items()}
              for name in paths}  # fmt: skip
    return {name: read_table(path, SCHEMAS[name], where=wanted[name])
            for name, path in paths.items()}  # fmt: skip
