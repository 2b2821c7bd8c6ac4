"""Tests of the calibration figures (:mod:`aepromp.plots.calibration`): the ProMP's raw
predictive distribution, the reliability diagram of its variants and the sharpness of every
method's intervals."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aepromp.names import space_label
from aepromp.plots import calibration as cal
from aepromp.plots.style import seed_interval
from aepromp.prediction.calibration import LEVELS
from calibration_tables import LEVEL_OF, seed_then_mean, variant_table
from figure_checks import legible, panels, saves
from prediction_tables import METHODS, SPACES, ok_mean, selected, spoil

pytestmark = pytest.mark.usefixtures("close_figures")


def _diamonds(ax) -> list:
    return [line for line in ax.lines if line.get_marker() == "D"]


def _bars(ax) -> dict:
    """The errorbar containers of a panel by label."""
    return {c.get_label(): c for c in ax.containers}


# ---------------------------------------------------------------- the raw distribution


def test_calibration_panels_with_nominal_lines(tmp_path):
    table = variant_table(variants=("raw",))
    axes = panels(cal.fig_calibration(selected(table)))
    # the coverages, NLL and CRPS; not the widths, the other levels or the (NaN) band
    metrics = ["coverage_50", "coverage_95", "nll", "crps"]
    assert [ax.get_title() for ax in axes] == [cal.CALIBRATION_LABELS[m] for m in metrics]
    # spaces on y, the nominal coverage a dashed vertical line
    assert [t.get_text() for t in axes[0].get_yticklabels()] == ["Joint space", "LSTM VAE"]
    nominal = [{ln.get_xdata()[0] for ln in ax.lines if ln.get_ls() == "--"} for ax in axes]
    assert nominal == [{0.5}, {0.95}, set(), set()]
    for ax, metric in zip(axes[2:], metrics[2:], strict=True):
        rows = table[table["metric"] == metric].assign(seed=lambda r: r["seed"].fillna(-1))
        expected = ok_mean(rows, ["space", "observed", "seed"]).groupby(["space", "observed"])
        means = np.concatenate([ln.get_xdata() for ln in _diamonds(ax)])
        np.testing.assert_allclose(np.sort(means), np.sort(expected.mean().to_numpy()))
    saves(axes[0].figure, tmp_path, "calibration")


def test_calibration_refuses_several_variants():
    with pytest.raises(ValueError, match=r"fig_calibration: .*several values of 'variant'"):
        cal.fig_calibration(selected(variant_table()))
    widths = variant_table(variants=("raw",), metrics=("width_50", "width_95"))
    with pytest.raises(ValueError, match=r"fig_calibration: no rows of the metrics \['cov"):
        cal.fig_calibration(selected(widths))


def test_calibration_is_legible_for_every_space():
    legible(cal.fig_calibration(selected(variant_table(SPACES, variants=("raw",), samples=1))))


# ---------------------------------------------------------------- reliability diagram


def test_reliability_one_line_per_space_in_a_panel_per_variant_and_fraction(tmp_path):
    table = variant_table(seeds=(0, 1, 2))
    # one raw coverage of the LSTM VAE failed: it leaves that cell's mean
    spoilt = table.index[(table["variant"] == "raw") & (table["space"] == "lstm_vae")
                         & (table["metric"] == "coverage_50")][:1]  # fmt: skip
    table = spoil(table, spoilt, "nan")
    fig = cal.fig_reliability(selected(table))
    axes = panels(fig)
    titles = [ax.get_title().split("\n") for ax in axes]
    assert [t[0] for t in titles] == [cal.VARIANTS[v] for v in ["raw", "model", "conformal"]] * 2
    assert [t[1].split(",")[0] for t in titles] == ["8 % observed (4 frames)"] * 3 + [
        "60 % observed (30 frames)"] * 3  # fmt: skip
    # of (joint space + 3 LSTM VAE seeds) x 2 actions x 3 samples
    assert titles[0][1].endswith("1 of 24 predictions not ok")
    assert "not ok" not in titles[1][1]
    coverage = table[table["metric"].isin(list(LEVEL_OF))]
    expected = seed_then_mean(coverage.assign(level=coverage["metric"].map(LEVEL_OF)),
                              ["variant", "observed", "space", "level"])  # fmt: skip
    panel_keys = [(k, v) for k in (4, 30) for v in ("raw", "model", "conformal")]
    for ax, (k, variant) in zip(axes, panel_keys, strict=True):
        diagonal = [ln for ln in ax.lines if ln.get_ls() == "--"]
        assert [list(ln.get_xdata()) for ln in diagonal] == [[0, 1]]
        bars = _bars(ax)
        assert list(bars) == ["Joint space", "LSTM VAE"]
        for space in ("joint", "lstm_vae"):
            line = bars[space_label(space)].lines[0]
            np.testing.assert_allclose(line.get_xdata(), LEVELS)
            np.testing.assert_allclose(line.get_ydata(), expected[variant, k, space].to_numpy())
    # the error bars are the interval over the seeds' means (joint space: one "seed")
    raw = coverage[
        (coverage["variant"] == "raw")
        & (coverage["observed"] == 4)
        & (coverage["space"] == "lstm_vae")
        & (coverage["metric"] == "coverage_95")
    ]
    per_seed = raw.groupby("seed")["value"].mean().to_numpy()
    (segments,) = _bars(axes[0])["LSTM VAE"].lines[2]
    np.testing.assert_allclose(segments.get_segments()[-1][:, 1], seed_interval(per_seed))
    (joint,) = _bars(axes[0])["Joint space"].lines[2]
    assert all(np.ptp(s[:, 1]) == 0 for s in joint.get_segments())
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert legend[:2] == ["Joint space", "LSTM VAE"]
    assert "mean over seeds, 95 % bootstrap CI, min-max below 3 seeds" in legend
    saves(fig, tmp_path, "reliability")


def test_reliability_draws_the_variants_present():
    fig = cal.fig_reliability(selected(variant_table(variants=("raw", "conformal"))))
    titles = [ax.get_title().split("\n")[0] for ax in panels(fig)]
    assert titles == [cal.VARIANTS["raw"], cal.VARIANTS["conformal"]] * 2


def test_reliability_names_what_is_missing():
    nll = selected(variant_table(metrics=("nll",)))
    with pytest.raises(ValueError, match=r"fig_reliability: no rows of the metrics \['covera"):
        cal.fig_reliability(nll)
    table = variant_table()
    failed = selected(spoil(table, table.index, "failed: LinAlgError"))
    with pytest.raises(ValueError, match="fig_reliability: none of the selected predictions"):
        cal.fig_reliability(failed)
    two = selected(variant_table(methods=("promp", "gru")))
    with pytest.raises(ValueError, match=r"fig_reliability: .*several values of 'method'"):
        cal.fig_reliability(two)
    with pytest.raises(ValueError, match=r"fig_reliability: unknown variants \['bayes'\]"):
        cal.fig_reliability(selected(table.assign(variant="bayes")))


def test_reliability_is_legible_for_every_space():
    legible(cal.fig_reliability(selected(variant_table(SPACES, seeds=(0,), samples=1))))


# ---------------------------------------------------------------- sharpness


def test_sharpness_a_point_per_method_variant_and_space(tmp_path):
    table = variant_table(methods=("promp", "gru", "zero_velocity"))
    fig = cal.fig_sharpness(selected(table))
    axes = panels(fig)
    # the baselines' deterministic raw rows are left out, not counted as failures
    assert [ax.get_title() for ax in axes] == ["8 % observed (4 frames)",
                                               "60 % observed (30 frames)"]  # fmt: skip
    predictors = ["ProMP raw", "ProMP model", "ProMP conformal", "GRU conformal",
                  "zero velocity conformal"]  # fmt: skip
    labels = [f"{p}, {s}" for p in predictors for s in ("Joint space", "LSTM VAE")]
    rows = table.assign(metric=table["metric"].astype(str))
    expected = {metric: seed_then_mean(rows[rows["metric"] == metric],
                                       ["method", "variant", "space", "observed"])
                for metric in ("width_95", "coverage_95")}  # fmt: skip
    names = {"promp": "ProMP", "gru": "GRU", "zero_velocity": "zero velocity"}
    for ax, k in zip(axes, (4, 30), strict=True):
        bars = _bars(ax)
        assert list(bars) == labels
        for (method, variant, space, observed), width in expected["width_95"].items():
            if observed != k:
                continue
            line = bars[f"{names[method]} {variant}, {space_label(space)}"].lines[0]
            assert line.get_xdata()[0] == pytest.approx(width)
            coverage = expected["coverage_95"][method, variant, space, observed]
            assert line.get_ydata()[0] == pytest.approx(coverage)
        nominal = [ln.get_ydata()[0] for ln in ax.lines if ln.get_ls() == "--"]
        assert nominal == [0.95]
        assert ax.get_xscale() == "linear"  # the widths span less than a factor 10
    saves(fig, tmp_path, "sharpness")


def test_sharpness_log_width_if_wide():
    table = variant_table()
    wide = (table["variant"] == "conformal") & (table["metric"] == "width_95")
    table.loc[wide, "value"] *= 100
    assert {ax.get_xscale() for ax in panels(cal.fig_sharpness(selected(table)))} == {"log"}


def test_sharpness_names_what_is_missing():
    table = variant_table(methods=("gru",), variants=("raw",))
    with pytest.raises(ValueError, match="fig_sharpness: every row is of status deterministic"):
        cal.fig_sharpness(selected(table))
    coverage = selected(variant_table(metrics=("coverage_95",)))
    with pytest.raises(ValueError, match=r"fig_sharpness: no rows of the metrics \['width_95"):
        cal.fig_sharpness(coverage)
    mixed = pd.concat([variant_table(), variant_table().assign(experiment="kl")])
    with pytest.raises(ValueError, match=r"fig_sharpness: .*several values of 'experiment'"):
        cal.fig_sharpness(selected(mixed))


def test_sharpness_is_legible_for_every_space_and_method():
    table = variant_table(SPACES, seeds=(0,), methods=METHODS, samples=1,
                          metrics=("width_95", "coverage_95"))  # fmt: skip
    legible(cal.fig_sharpness(selected(table)))
