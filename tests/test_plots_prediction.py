"""Tests of the movement-prediction figures (thesis figures 4.9-4.13, the rows of 4.14-4.17 and
the horizon): :mod:`aepromp.plots.prediction` (the calibration figures:
``test_plots_calibration.py``)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import LineCollection, PathCollection

from aepromp.names import space_label
from aepromp.plots import prediction as pr
from aepromp.plots.style import seed_interval
from figure_checks import legible, panels, saves
from prediction_tables import (
    ACTIONS,
    METHODS,
    N_FRAMES,
    OBSERVED,
    SPACES,
    ok_mean,
    prediction_table,
    selected,
    spoil,
)

pytestmark = pytest.mark.usefixtures("close_figures")


def _diamonds(ax) -> list:
    return [line for line in ax.lines if line.get_marker() == "D"]


def _diamond_values(ax) -> np.ndarray:
    """The y values of the pointplot diamonds of an axis (the means over seeds)."""
    ys = [ln.get_ydata() for ln in _diamonds(ax)]
    return np.concatenate(ys) if ys else np.array([])


def _one_line(text: str) -> str:
    """``text`` with its line breaks (of wrapped titles) as spaces."""
    return " ".join(text.split())


def _common(table: pd.DataFrame) -> pd.DataFrame:
    """The rows of the trajectories without a row that is not ok: an independent version of
    the figures' common trajectories (every group of the table scores every trajectory)."""
    bad = table.loc[table["status"] != "ok", ["sample_id", "observed"]].drop_duplicates()
    keys = pd.MultiIndex.from_frame(table[["sample_id", "observed"]])
    return table[~keys.isin(pd.MultiIndex.from_frame(bad))]


def _vertical_segments(ax) -> set[tuple[float, float]]:
    return {
        tuple(np.round(line.get_ydata(), 12))
        for line in ax.lines
        if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1]
    }


# ---------------------------------------------------------------- figure 4.9


def test_prediction_per_action_two_stage_mean_over_the_common_trajectories(tmp_path):
    table = prediction_table(seeds=(0, 1))
    # one joint-space prediction of A001 from 4 frames failed: that trajectory leaves every
    # space's mean
    table = spoil(table, table.index[:1], "nan")
    fig = pr.fig4_9_prediction(selected(table))
    axes = panels(fig)
    assert [ax.get_title().split("\n")[:2] for ax in axes] == [
        ["posterior mean (ours)", "8 % observed (4 frames)"],
        ["posterior mean (ours)", "60 % observed (30 frames)"],
    ]  # fmt: skip
    assert axes[0].get_title().endswith("failed: Joint space 17 %")  # 1 of 6 predictions
    assert axes[1].get_title().endswith("no failed predictions")
    assert "the 11 of 12 trajectories that every space and estimate scored" in fig.get_suptitle()
    common = _common(table)
    per_seed = common.groupby(["observed", "space", "action", "seed"], dropna=False)["value"].mean()
    for ax, k in zip(axes, OBSERVED, strict=True):
        diamonds = _diamonds(ax)
        assert len(diamonds) == 3  # one per space, joint first
        for line, space in zip(diamonds, ["joint", "linear", "lstm_vae"], strict=True):
            seeds = per_seed[k][space]
            expected = seeds.groupby("action").mean().reindex(["A001", "A007"])
            np.testing.assert_allclose(line.get_ydata(), expected.to_numpy())
        # fewer than 3 seeds: the interval is the seeds' min-max
        linear = per_seed[k]["linear"]["A001"]
        assert (round(linear.min(), 12), round(linear.max(), 12)) in _vertical_segments(ax)
        dots = sum(len(c.get_offsets()) for c in ax.collections if isinstance(c, PathCollection))
        assert dots == len(per_seed[k])  # one per space, action and seed
        assert [t.get_text() for t in ax.get_xticklabels()] == ["A001\ndrink water",
                                                                "A007\nthrow"]  # fmt: skip
    # the fractions are stacked: one column
    assert axes[0].get_position().x0 == pytest.approx(axes[1].get_position().x0)
    assert axes[0].get_position().y0 > axes[1].get_position().y0
    saves(fig, tmp_path, "fig4_9")


def test_prediction_per_action_shows_the_sampled_estimate_beside_the_posterior_mean():
    mean = prediction_table(seeds=(0,), spaces=("linear", "lstm_vae"))
    sample = mean.assign(estimate="sample", value=mean["value"] * 3)
    # a sample that diverged takes its trajectory out of both estimates' means
    sample = spoil(sample, sample.index[:1], "diverged")
    table = pd.concat([mean, sample], ignore_index=True)
    axes = panels(pr.fig4_9_prediction(selected(table)))
    assert [ax.get_title().split("\n")[0] for ax in axes] == [
        "sampled estimate (thesis)", "posterior mean (ours)"] * 2  # fmt: skip
    assert "failed: Linear AE 17 %" in axes[0].get_title()  # 1 of 6 sampled predictions
    assert "no failed predictions" in axes[1].get_title()
    common = _common(table)
    for ax, estimate, k in zip(axes, ["sample", "mean"] * 2, [4, 4, 30, 30], strict=True):
        part = common[(common["estimate"] == estimate) & (common["observed"] == k)]
        expected = part.groupby(["space", "action"])["value"].mean()
        drawn = np.concatenate([line.get_ydata() for line in _diamonds(ax)])
        np.testing.assert_allclose(drawn, expected.to_numpy())  # spaces, then actions


def test_prediction_per_action_bootstrap_from_three_seeds_is_deterministic():
    table = prediction_table(seeds=(0, 1, 2, 3), spaces=("lstm",), actions=("A007",),
                             observed=(30,))  # fmt: skip
    rows = selected(table)
    segments = [_vertical_segments(panels(pr.fig4_9_prediction(rows))[0]) for _ in range(2)]
    assert segments[0] == segments[1]
    ((low, high),) = segments[0]
    seeds = table.groupby("seed")["value"].mean()
    assert seeds.min() <= low < seeds.mean() < high <= seeds.max()
    assert seed_interval([1.0, 3.0]) == (1.0, 3.0)
    assert seed_interval([2.0]) == (2.0, 2.0)


def test_prediction_per_action_log_scale_only_if_wide():
    table = prediction_table(spaces=("joint", "linear"))
    assert panels(pr.fig4_9_prediction(selected(table)))[0].get_yscale() == "linear"
    wide = table.assign(value=table["value"].where(table["space"] == "joint",
                                                   table["value"] * 1e3))  # fmt: skip
    assert all(ax.get_yscale() == "log" for ax in panels(pr.fig4_9_prediction(selected(wide))))


def test_prediction_per_action_is_legible_for_every_space_and_action():
    table = prediction_table(spaces=SPACES, actions=tuple(ACTIONS), samples=1)
    legible(pr.fig4_9_prediction(selected(table)))


# ---------------------------------------------------------------- 4.10, 4.11, A.4-A.7


def test_method_comparison_over_the_actions_and_per_action(tmp_path):
    table = prediction_table(spaces=("lstm", "lstm_vae"), methods=METHODS)
    rows = selected(table)
    fig = pr.fig_method_comparison(rows, ["lstm", "lstm_vae"])
    axes = panels(fig)
    assert len(axes) == len(OBSERVED)
    for ax, k in zip(axes, OBSERVED, strict=True):
        part = table[table["observed"] == k]
        expected = ok_mean(part, ["space", "method", "seed"]).groupby(["space", "method"]).mean()
        np.testing.assert_allclose(np.sort(_diamond_values(ax)), np.sort(expected.to_numpy()))
        assert [t.get_text() for t in ax.get_xticklabels()] == ["LSTM AE", "LSTM VAE"]
    per_action = pr.fig_method_comparison(rows, ["lstm", "lstm_vae"], per_action=True)
    axes = panels(per_action)
    assert [ax.get_title().split(":")[0] for ax in axes] == ["LSTM AE"] * 2 + ["LSTM VAE"] * 2
    lstm = table[(table["space"] == "lstm") & (table["observed"] == 30)]
    expected = ok_mean(lstm, ["action", "method", "seed"]).groupby(["action", "method"]).mean()
    np.testing.assert_allclose(np.sort(_diamond_values(axes[1])), np.sort(expected.to_numpy()))
    saves(per_action, tmp_path, "figA_4")


def test_method_comparison_on_the_trajectories_every_method_scored_with_both_estimates():
    promp = prediction_table(spaces=("lstm_vae_linear",), seeds=(0,), observed=(30,))
    sample = promp.assign(estimate="sample", value=promp["value"] * 2)
    gru = prediction_table(spaces=("lstm_vae_linear",), seeds=(0,), observed=(30,),
                           methods=("gru",), seed=1)  # fmt: skip
    gru = spoil(gru, gru.index[:2], "diverged")  # GRU diverges on two of six trajectories
    table = pd.concat([promp, sample, gru], ignore_index=True)
    fig = pr.fig_method_comparison(selected(table), ["lstm_vae_linear"])
    sampled, posterior = panels(fig)
    assert sampled.get_title().startswith("sampled estimate (thesis)")
    assert posterior.get_title().startswith("posterior mean (ours)")
    assert sampled.get_title().endswith("failed: GRU 33 %")
    assert posterior.get_title().endswith("failed: GRU 33 %")  # the baseline in both panels
    assert _one_line(fig.get_suptitle()).endswith("the trajectories that every method and estimate "
                                       "scored with the same space and seed: LSTM VAE Linear "
                                       "4 of 6")  # fmt: skip
    common = _common(table)
    for ax, estimate in [(sampled, "sample"), (posterior, "mean")]:
        promp_mean = common[(common["method"] == "promp") & (common["estimate"] == estimate)]
        gru_mean = common[common["method"] == "gru"]
        expected = [promp_mean["value"].mean(), gru_mean["value"].mean()]
        np.testing.assert_allclose(_diamond_values(ax), expected)  # ProMP, then GRU
    # the ProMP's mean leaves out the trajectories GRU failed on (4 of 6, not 6)
    assert not np.isclose(_diamond_values(posterior)[0], promp["value"].mean())


def test_method_comparison_compares_the_methods_within_one_autoencoder():
    """A method that fails on every trajectory of one space and seed leaves that space and
    seed without points; the other seed and space keep their trajectories."""
    table = prediction_table(spaces=("lstm", "lstm_vae"), methods=("promp", "gru"),
                             observed=(30,))  # fmt: skip
    lstm_0 = (table["space"] == "lstm") & (table["seed"] == 0)
    table = spoil(table, (table["method"] == "gru") & lstm_0, "diverged")
    fig = pr.fig_method_comparison(selected(table), ["lstm", "lstm_vae"])
    (ax,) = panels(fig)
    assert "failed: GRU 25 %" in ax.get_title()  # LSTM AE seed 0 of 2 spaces x 2 seeds
    assert _one_line(fig.get_suptitle()).endswith(
        "space and seed: LSTM AE 6 of 12, LSTM VAE 12 of 12"
    )
    kept = table[~lstm_0]  # per space and method the mean of the seeds left
    expected = kept.groupby(["space", "method", "seed"])["value"].mean().groupby(
        ["space", "method"]).mean()  # fmt: skip
    np.testing.assert_allclose(np.sort(_diamond_values(ax)), np.sort(expected.to_numpy()))
    per_action = panels(pr.fig_method_comparison(selected(table), ["lstm", "lstm_vae"], True))
    lstm = [ax for ax in per_action if ax.get_title().startswith("LSTM AE:")]
    assert [t.get_text() for ax in lstm for t in ax.texts] == []  # seed 1 is left
    gone = spoil(table, (table["method"] == "gru") & (table["space"] == "lstm"), "nan")
    (lstm, vae) = panels(pr.fig_method_comparison(selected(gone), ["lstm", "lstm_vae"], True))
    assert [t.get_text() for t in lstm.texts] == ["no trajectory that every\nmethod and "
                                                  "estimate scored"]  # fmt: skip
    assert len(vae.texts) == 0 and _diamond_values(vae).size == 4  # ProMP, GRU x 2 actions
    everywhere = spoil(table, table["method"] == "gru", "nan")
    with pytest.raises(ValueError, match="no test trajectory that every method x Estimate "
                                         "scored with the same space and seed"):  # fmt: skip
        pr.fig_method_comparison(selected(everywhere), ["lstm", "lstm_vae"])


def test_method_comparison_refuses_rows_of_other_spaces():
    rows = selected(prediction_table(spaces=("lstm", "linear"), methods=METHODS[:2]))
    with pytest.raises(ValueError, match=r"rows of the spaces \['linear'\], not among"):
        pr.fig_method_comparison(rows, ["lstm"])


@pytest.mark.parametrize("per_action", [False, True])
def test_method_comparison_is_legible_for_many_spaces_and_actions(per_action):
    spaces = SPACES[1:] if not per_action else ("lstm", "lstm_vae")
    table = prediction_table(spaces=spaces, methods=METHODS, actions=tuple(ACTIONS), samples=1)
    legible(pr.fig_method_comparison(selected(table), spaces, per_action=per_action))


# ---------------------------------------------------------------- figures 4.12, 4.13


@pytest.mark.parametrize("model", ["lstm_vae", "lstm_vae_linear"])
def test_kl_prediction_one_line_per_action(model, tmp_path):
    factors = (0.0, 1e-6, 1e-4, 1e-2, 1.0)
    table = prediction_table("kl", spaces=(model,), kl_factors=factors)
    fig = pr.fig_kl_prediction(selected(table), model)
    axes = panels(fig)
    assert len(axes) == 2
    per_seed = table.groupby(["observed", "action", "kl_factor", "seed"])["value"].mean()
    for ax, k in zip(axes, OBSERVED, strict=True):
        lines = [ln for ln in ax.lines if ln.get_marker() == "o"]
        assert len(lines) == 2  # one per action
        for line, action in zip(lines, ["A001", "A007"], strict=True):
            expected = per_seed[k][action].groupby("kl_factor").mean()
            np.testing.assert_allclose(line.get_xdata(), expected.index)
            np.testing.assert_allclose(line.get_ydata(), expected.to_numpy())
        assert ax.get_xscale() == "symlog"
        assert ax.get_xlim()[0] < 0.0
        assert "$0$" in [t.get_text() for t in ax.get_xticklabels()]
        dashed = [ln for ln in ax.lines if ln.get_ls() == "--"]
        assert len(dashed) == 1 and np.allclose(dashed[0].get_xdata(), 1e-6)
    assert space_label(model) in fig.get_suptitle()
    legend = [t.get_text() for t in fig.legends[0].get_texts()]
    assert legend == ["A001 drink water", "A007 throw", "one seed", "thesis choice $10^{-6}$"]
    # a dot per seed, action and factor with its mean over the test trajectories
    dots = np.concatenate([c.get_offsets()[:, 1] for c in axes[1].collections
                           if isinstance(c, PathCollection)])  # fmt: skip
    np.testing.assert_allclose(np.sort(dots), np.sort(per_seed[30].to_numpy()))
    saves(fig, tmp_path, f"kl_{model}")


def test_kl_prediction_means_over_seeds_on_the_trajectories_every_factor_scored():
    factors = (0.0, 1e-6, 1.0)
    mean = prediction_table("kl", spaces=("lstm_vae",), kl_factors=factors, seeds=(0, 1, 2),
                            actions=("A007",), observed=(4,))  # fmt: skip
    table = pd.concat([mean, mean.assign(estimate="sample", value=mean["value"] * 2)])
    table = spoil(table.reset_index(drop=True), [0], "diverged")  # KL 0, seed 0, sample 0
    fig = pr.fig_kl_prediction(selected(table), "lstm_vae")
    sampled, posterior = panels(fig)
    assert "failed: KL 0 11 %" in posterior.get_title()  # 1 of 3 seeds x 3 trajectories
    assert "failed: KL 0" not in sampled.get_title()
    common = _common(table)
    for ax, estimate in [(sampled, "sample"), (posterior, "mean")]:
        part = common[common["estimate"] == estimate]
        expected = part.groupby(["kl_factor", "seed"])["value"].mean().groupby("kl_factor")
        (line,) = [ln for ln in ax.lines if ln.get_marker() == "o"]
        np.testing.assert_allclose(line.get_ydata(), expected.mean().to_numpy())
        # three seeds: a bootstrap interval per factor, inside the range of its seeds
        for x in line.get_xdata():
            seeds = expected.get_group(x)
            bars = [
                segment[:, 1]
                for c in ax.collections
                if isinstance(c, LineCollection)
                for segment in c.get_segments()
                if np.isclose(segment[0, 0], x)
            ]
            ((low, high),) = bars  # seaborn's error bar at this factor
            assert seeds.min() - 1e-12 <= low < high <= seeds.max() + 1e-12
    assert "mean over 3 seed(s), 95 % bootstrap CI" in fig.get_suptitle()


def test_kl_prediction_single_seed_factor_and_fraction():
    table = prediction_table("kl", spaces=("lstm_vae",), seeds=(0,), kl_factors=(1e-6,),
                             actions=("A001",), observed=(4,))  # fmt: skip
    (ax,) = panels(pr.fig_kl_prediction(selected(table), "lstm_vae"))
    (line,) = [ln for ln in ax.lines if ln.get_marker() == "o"]
    assert line.get_ydata() == pytest.approx([table["value"].mean()])


def test_kl_prediction_refuses_rows_of_another_space():
    rows = selected(prediction_table("kl", spaces=("lstm_vae",)))
    with pytest.raises(ValueError, match="not 'lstm_vae_linear'"):
        pr.fig_kl_prediction(rows, "lstm_vae_linear")


def test_kl_prediction_is_legible_for_every_action():
    table = prediction_table("kl", spaces=("lstm_vae",), actions=tuple(ACTIONS), samples=1,
                             kl_factors=(0.0, 1e-6, 1e-4, 1e-2, 1.0))  # fmt: skip
    legible(pr.fig_kl_prediction(selected(table), "lstm_vae"))


# ---------------------------------------------------------------- MSE per predicted frame


def test_prediction_horizon_lines_per_space(tmp_path):
    table = prediction_table(metric="mse_frame", samples=2)
    table = spoil(table, (table["space"] == "linear") & table["sample_id"].str.contains("R001"),
                  "diverged")  # fmt: skip
    fig = pr.fig_prediction_horizon(selected(table))
    axes = panels(fig)
    assert len(axes) == 2
    ok = table[table["status"] == "ok"].assign(horizon=lambda r: r["frame"] - r["observed"] + 1)
    for ax, k in zip(axes, OBSERVED, strict=True):
        lines = [ln for ln in ax.lines if len(ln.get_xdata()) == N_FRAMES - k]
        assert len(lines) == 3
        for line, space in zip(lines, ["joint", "linear", "lstm_vae"], strict=True):
            expected = ok[(ok["observed"] == k) & (ok["space"] == space)]
            expected = expected.groupby("horizon")["value"].mean()
            np.testing.assert_allclose(line.get_xdata(), expected.index)
            assert line.get_xdata()[0] == 1
            np.testing.assert_allclose(line.get_ydata(), expected.to_numpy())
        assert ax.get_yscale() == "log"
        (top,) = ax.child_axes
        assert "ms" in top.get_xlabel()
        assert "4 of 20 predictions not ok" in ax.get_title()
    legend = [t.get_text() for t in axes[-1].get_legend().get_texts()]
    assert legend == ["Joint space", "Linear AE", "LSTM VAE"]
    saves(fig, tmp_path, "horizon")


def test_prediction_horizon_compares_the_methods_in_a_second_row():
    table = prediction_table(metric="mse_frame", spaces=("joint", "lstm"), seeds=(0,), samples=1,
                             methods=("promp", "gru", "zero_velocity"), observed=(30,))  # fmt: skip
    table = table[(table["method"] == "promp") | (table["space"] == "lstm")]  # baselines: lstm
    promp_row, methods_row = panels(pr.fig_prediction_horizon(selected(table)))
    frames = N_FRAMES - 30
    per_space = [ln for ln in promp_row.lines if len(ln.get_xdata()) == frames]
    per_method = [ln for ln in methods_row.lines if len(ln.get_xdata()) == frames]
    assert len(per_space) == 2 and len(per_method) == 3
    assert "every method in LSTM AE" in methods_row.get_title()
    legend = [t.get_text() for t in methods_row.get_legend().get_texts()]
    assert {"ProMP", "GRU", "zero velocity"} <= set(legend)
    lstm_promp = table[(table["space"] == "lstm") & (table["method"] == "promp")]
    expected = ok_mean(lstm_promp.assign(h=lstm_promp["frame"] - 30 + 1), ["h"])
    promp_line = per_method[legend.index("ProMP")]
    np.testing.assert_allclose(promp_line.get_ydata(), expected.to_numpy())


def test_prediction_horizon_is_legible_for_every_space_and_method():
    table = prediction_table(metric="mse_frame", spaces=SPACES, methods=METHODS, seeds=(0,),
                             samples=1)  # fmt: skip
    legible(pr.fig_prediction_horizon(selected(table)))


# ---------------------------------------------------------------- errors and robustness


def test_the_rows_are_checked():
    main = prediction_table()
    rows = selected(main)
    with pytest.raises(ValueError, match="lacks column.*'status'"):
        pr.fig4_9_prediction(rows.drop(columns="status"))
    with pytest.raises(ValueError, match="lack the column 'ok'.*prediction_rows"):
        pr.fig4_9_prediction(main)
    with pytest.raises(ValueError, match="no prediction rows to draw"):
        pr.fig4_9_prediction(rows.iloc[:0])
    broken = selected(main.assign(status="failed: LinAlgError", value=np.nan))
    with pytest.raises(ValueError, match="no test trajectory that every space x Estimate"):
        pr.fig4_9_prediction(broken)
    # a row with status ok but no value is not ok either
    with pytest.raises(ValueError, match="no test trajectory that every"):
        pr.fig4_9_prediction(selected(main.assign(value=np.inf)))


def test_rows_of_several_selections_are_refused():
    mixed = selected(prediction_table(methods=("promp", "gru")))
    with pytest.raises(ValueError, match=r"several values of 'method' \(\['gru', 'promp'\]\)"):
        pr.fig4_9_prediction(mixed)
    other = selected(pd.concat([prediction_table(), prediction_table(estimate="predictive")]))
    with pytest.raises(ValueError, match=r"estimates \['predictive'\], expected some of"):
        pr.fig_method_comparison(other, ["joint", "linear", "lstm_vae"])
    sampled_gru = selected(prediction_table(methods=("gru",), estimate="sample"))
    with pytest.raises(ValueError, match="deterministic method with an estimate other than"):
        pr.fig_method_comparison(sampled_gru, ["joint", "linear", "lstm_vae"])


def test_mixed_settings_raise():
    main = prediction_table()
    other = prediction_table(bases=(("gaussian", 7, 0.05),))
    with pytest.raises(ValueError, match=r"\['n_basis', 'width'\]"):
        pr.fig4_9_prediction(selected(pd.concat([main, other])))


def test_not_ok_text_counts_predictions_not_rows():
    table = prediction_table(metric="mse_frame", spaces=("joint",), observed=(30,), samples=2,
                             actions=("A001",))  # fmt: skip
    assert pr.not_ok_text(selected(table)) == ""
    one = table.index[(table["sample_id"] == table["sample_id"].iloc[0]) & (table["frame"] > 40)]
    assert pr.not_ok_text(selected(spoil(table, one, "nan"))) == "1 of 2 predictions not ok"


@pytest.mark.parametrize(
    ("func", "experiment", "metric"),
    [
        (pr.fig4_9_prediction, "main", "mse"),
        (lambda rows: pr.fig_kl_prediction(rows, "lstm_vae"), "kl", "mse"),
        (pr.fig_prediction_horizon, "main", "mse_frame"),
        (lambda rows: pr.fig_method_comparison(rows, ["lstm_vae"]), "main", "mse"),
    ],
)
def test_single_seed_action_and_fraction_draw(func, experiment, metric, tmp_path):
    table = prediction_table(experiment, spaces=("lstm_vae",), seeds=(0,), actions=("A007",),
                             observed=(30,), samples=1, metric=metric)  # fmt: skip
    fig = func(selected(table))
    assert len(panels(fig)) == 1
    saves(fig, tmp_path, experiment)
