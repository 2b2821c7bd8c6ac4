"""Tests of the ProMP basis sweep figure (thesis figure 4.7): :mod:`aepromp.plots.sweep`."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import QuadMesh
from matplotlib.colors import LogNorm

from aepromp.names import BASIS_NAMES
from aepromp.plots import sweep
from figure_checks import legible, panels, saves
from prediction_tables import SPACES, ok_mean, prediction_table, selected, spoil

N_BASIS, WIDTHS = (7, 25, 50), (1e-4, 1e-3, 5e-2)

pytestmark = pytest.mark.usefixtures("close_figures")


@pytest.fixture
def table() -> pd.DataFrame:
    bases = [(b, n, w) for b in BASIS_NAMES for n in N_BASIS for w in WIDTHS]
    table = prediction_table("basis_sweep", spaces=("joint", "lstm"), seeds=(0,), bases=bases,
                             samples=2)  # fmt: skip
    cell = (table["space"] == "joint") & (table["promp_basis"] == "gaussian")
    # two unstable predictions in (50, 5e-2); none ok in (50, 1e-3)
    some = table.index[cell & (table["n_basis"] == 50) & (table["width"] == 5e-2)][:2]
    table = spoil(table, some, "diverged")
    return spoil(table, cell & (table["n_basis"] == 50) & (table["width"] == 1e-3), "nan")


def _mesh_values(ax, shape=(3, 3)) -> np.ndarray:
    """The heat map's cell values (NaN where masked), n_basis x width."""
    mesh = next(c for c in ax.collections if isinstance(c, QuadMesh))
    return np.ma.filled(np.asarray(mesh.get_array(), dtype=float), np.nan).reshape(shape)


def _tick_texts(axis) -> list[str]:
    """The tick labels of ``axis``, also where they are hidden."""
    return [tick.label1.get_text() for tick in axis.get_major_ticks()]


def test_basis_sweep_cells_are_ok_means_with_marked_unstable_cells(table, tmp_path):
    fig = sweep.fig4_7_basis_sweep(selected(table))
    axes = panels(fig)
    assert [ax.get_title() for ax in axes] == [
        f"{title}\nposterior mean (ours)" for title in ("Joint space, Gaussian",
                                                        "Joint space, Von Mises",
                                                        "LSTM AE, Gaussian", "LSTM AE, Von Mises")
    ]  # fmt: skip
    expected = ok_mean(table, ["space", "promp_basis", "n_basis", "width"])
    for ax, (space, basis) in zip(
        axes, itertools.product(["joint", "lstm"], BASIS_NAMES), strict=True
    ):
        cells = expected[space][basis].unstack("width").sort_index(ascending=False)
        cells = cells.reindex([50, 25, 7])  # the cell without ok rows is NaN
        np.testing.assert_allclose(_mesh_values(ax), cells.to_numpy())
        assert _tick_texts(ax.xaxis) == ["1e-4", "1e-3", "5e-2"]
        assert _tick_texts(ax.yaxis) == ["50", "25", "7"]
    norms = {id(c.norm) for ax in axes for c in ax.collections if isinstance(c, QuadMesh)}
    assert len(norms) == 1 and isinstance(axes[0].collections[0].norm, LogNorm)
    joint = axes[0]
    hatched = [p for p in joint.patches if p.get_hatch() == sweep.UNSTABLE_HATCH]
    no_ok = [p for p in joint.patches if p.get_hatch() == sweep.NO_OK_HATCH]
    # row 0 is n_basis 50; columns are the widths 1e-4, 1e-3, 5e-2
    assert [p.get_xy() for p in hatched] == [(2, 0)]
    assert [p.get_xy() for p in no_ok] == [(1, 0)]
    texts = [t.get_text() for t in joint.texts]
    assert any(t.endswith("\n25%") for t in texts)  # 2 of 8 predictions failed
    assert "100%" in texts  # 2 actions x 2 observed fractions x 2 samples, all failed
    assert all(t.get_fontsize() >= 7 for t in joint.texts)
    assert not any(p.get_hatch() for ax in axes[1:] for p in ax.patches)
    outlines = [p for p in joint.patches if p.get_label().startswith("thesis")]
    assert sorted(p.get_xy() for p in outlines) == [(1, 1), (2, 2)]  # (25, 1e-3), (7, 0.05)
    assert fig.get_suptitle().endswith("failed: posterior mean (ours) 3.5 %")  # 10 of 288
    saves(fig, tmp_path, "fig4_7")


def test_basis_sweep_ignores_values_of_rows_that_are_not_ok(table):
    # a non-ok row with a (bogus) value must not enter the mean
    bogus = selected(table).assign(value=table["value"].fillna(1e6))
    values = [_mesh_values(ax) for ax in panels(sweep.fig4_7_basis_sweep(bogus))]
    reference = [_mesh_values(ax) for ax in panels(sweep.fig4_7_basis_sweep(selected(table)))]
    np.testing.assert_allclose(values, reference)


def test_basis_sweep_shows_both_estimates_on_the_trajectories_both_scored_per_setting():
    bases = [("gaussian", n, 1e-3) for n in (7, 25)]
    mean = prediction_table("basis_sweep", spaces=("joint",), seeds=(0,), bases=bases,
                            actions=("A001",), observed=(4,))  # fmt: skip
    sample = mean.assign(estimate="sample", value=mean["value"] * 2)
    # one sample of the 25-basis setting diverged: its trajectory leaves that setting's cells
    first = sample.index[sample["n_basis"] == 25][0]
    table = pd.concat([mean, spoil(sample, [first], "diverged")], ignore_index=True)
    axes = panels(sweep.fig4_7_basis_sweep(selected(table)))
    assert [ax.get_title().split("\n")[1] for ax in axes] == [
        "sampled estimate (thesis)", "posterior mean (ours)"]  # fmt: skip
    dropped = sample.loc[first, "sample_id"]
    for ax, part in zip(axes, [sample, mean], strict=True):
        expected = [part.loc[(part["n_basis"] == 25) & (part["sample_id"] != dropped),
                             "value"].mean(),
                    part.loc[part["n_basis"] == 7, "value"].mean()]  # fmt: skip
        np.testing.assert_allclose(_mesh_values(ax, (2, 1))[:, 0], expected)
    hatched = [[p.get_xy() for p in ax.patches if p.get_hatch() == sweep.UNSTABLE_HATCH]
               for ax in axes]  # fmt: skip
    assert hatched == [[(0, 0)], []]  # the sampled estimate's 25-basis cell: 1 of 3 failed
    assert "\n33%" in [t.get_text() for t in axes[0].texts][0]


def test_basis_sweep_single_cell_and_space():
    table = prediction_table("basis_sweep", spaces=("joint",), actions=("A001",), observed=(4,))
    axes = panels(sweep.fig4_7_basis_sweep(selected(table)))
    assert len(axes) == 1
    assert _mesh_values(axes[0], (1, 1)) == pytest.approx(table["value"].mean())


def test_basis_sweep_wraps_two_spaces_a_row_with_outer_labels():
    bases = [(b, n, w) for b in BASIS_NAMES for n in N_BASIS for w in WIDTHS]
    table = prediction_table("basis_sweep", spaces=("joint", "linear", "lstm"), seeds=(0,),
                             bases=bases, samples=1, actions=("A001",), observed=(4,))  # fmt: skip
    axes = panels(sweep.fig4_7_basis_sweep(selected(table)))
    rows = [round(ax.get_position().y0, 3) for ax in axes]
    assert rows[:4] == [rows[0]] * 4 and rows[4:] == [rows[4]] * 2 and rows[4] < rows[0]
    # tick labels on the left column and above no other heat map
    left = [ax.yaxis.get_major_ticks()[0].label1.get_visible() for ax in axes]
    bottom = [ax.xaxis.get_major_ticks()[0].label1.get_visible() for ax in axes]
    assert left == [True, False, False, False, True, False]
    assert bottom == [False, False, True, True, True, True]
    assert [ax.get_xlabel() for ax in axes] == ["", ""] + ["basis width"] * 4


def test_basis_sweep_checks_its_rows(table):
    with pytest.raises(ValueError, match="lack the column 'ok'"):
        sweep.fig4_7_basis_sweep(table)
    with pytest.raises(ValueError, match=r"estimates \['predictive'\]"):
        sweep.fig4_7_basis_sweep(selected(pd.concat([table, table.assign(estimate="predictive")])))
    mixed = selected(pd.concat([table, table.assign(latent=8)]))
    with pytest.raises(ValueError, match=r"\['latent'\]"):
        sweep.fig4_7_basis_sweep(mixed)


def test_basis_sweep_is_legible_for_the_default_grid():
    # 7 spaces x 2 bases x 8 n_basis x 7 widths, as config/config.yaml sweeps them
    widths = (1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 5e-2, 0.1)
    bases = list(itertools.product(BASIS_NAMES, (3, 5, 7, 10, 15, 25, 35, 50), widths))
    table = prediction_table("basis_sweep", spaces=SPACES, seeds=(0,), bases=bases, samples=1,
                             actions=("A001",), observed=(4,))  # fmt: skip
    table = spoil(table, table.index[(table["n_basis"] == 50) & (table["width"] == 0.1)], "nan")
    table = pd.concat([table, table.assign(estimate="sample")])
    fig = sweep.fig4_7_basis_sweep(selected(table.assign(value=table["value"] * 1234.5)))
    assert len(panels(fig)) == 28  # and both estimates of each
    legible(fig)


def test_cell_numbers_are_short():
    assert [sweep._cell_number(v) for v in (0.0123, 0.00123, 1.23e-5, 123.0, 2.5e12)] == [
        "0.012", "0.0012", "1.2e-5", "1.2e2", "2.5e12"
    ]  # fmt: skip


def test_cell_failure_rates_are_short():
    assert [sweep._rate_text(r) for r in (0.001, 0.25, 1.0)] == ["<1%", "25%", "100%"]
