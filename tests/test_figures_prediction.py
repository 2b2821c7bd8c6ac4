"""The movement-prediction section of the figures layer: the rows
:func:`aepromp.figures.select.prediction_rows` selects and the draw functions of
:mod:`aepromp.figures.prediction`, which hand them to the plots."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgba

from aepromp.figures import prediction as fp
from aepromp.figures.draw import FigureInputs, draw_figure
from aepromp.figures.select import action_half, prediction_rows
from aepromp.methods import THESIS_COMPARISON
from aepromp.plots.skeleton import SPACING
from aepromp.plots.style import OBSERVED_COLOR
from aepromp.skeleton import BONES
from aepromp.tables import COORD_COLUMNS
from calibration_tables import seed_then_mean, variant_table
from figure_checks import panels
from prediction_tables import (
    METHODS,
    N_FRAMES,
    picture_table,
    prediction_table,
    prediction_timing,
    spoil,
)

pytestmark = pytest.mark.usefixtures("close_figures")


def inputs(figure: str, **tables: pd.DataFrame) -> FigureInputs:
    return FigureInputs(figure, tables)


def _diamond_values(fig) -> list[np.ndarray]:
    return [ln.get_ydata() for ax in panels(fig) for ln in ax.lines if ln.get_marker() == "D"]


# ---------------------------------------------------------------- prediction_rows


def test_prediction_rows_adds_ok_and_keeps_only_the_conditions():
    table = prediction_table(methods=("promp", "gru"))
    table.loc[table.index[:2], "status"] = "diverged"
    table.loc[table.index[2], "value"] = np.nan  # status ok, but no value
    rows = prediction_rows(table, "fig", experiment="main", method="promp")
    assert set(rows["method"]) == {"promp"}
    assert len(rows) == (table["method"] == "promp").sum()
    assert rows["value"].dtype == float
    assert rows["ok"].tolist()[:4] == [False, False, False, True]
    assert rows["ok"].sum() == len(rows) - 3


def test_prediction_rows_name_what_is_missing():
    main = prediction_table()
    with pytest.raises(ValueError, match="fig4_7: no prediction rows with experiment 'basis"):
        prediction_rows(main, "fig4_7", experiment="basis_sweep")
    with pytest.raises(ValueError, match=r"metric 'mse_frame' among the rows with experiment"):
        prediction_rows(main, "horizon", experiment="main", metric="mse_frame")
    with pytest.raises(ValueError, match="estimate 'sample'"):
        prediction_rows(main, "fig4_9", experiment="main", estimate="sample")
    kl = prediction_table("kl", spaces=("lstm_vae",))
    with pytest.raises(ValueError, match=r"space 'lstm_vae_linear'.*present: \['lstm_vae'\]"):
        prediction_rows(kl, "fig4_13", experiment="kl", space="lstm_vae_linear")
    with pytest.raises(ValueError, match="lacks column"):
        prediction_rows(main.drop(columns="status"), "fig4_9")


# ---------------------------------------------------------------- draw functions


def test_the_draw_functions_select_their_experiment():
    table = pd.concat([prediction_table(), prediction_table("kl", spaces=("lstm_vae",)),
                       prediction_table("basis_sweep", spaces=("joint",), seeds=(0,))])  # fmt: skip
    assert len(panels(fp.basis_sweep(inputs("fig4_7", prediction=table)).figure)) == 1
    per_action = fp.per_action(inputs("fig4_9", prediction=table))
    assert per_action.facts["spaces"] == "joint space, Linear AE, LSTM VAE"
    drawn = fp.kl(inputs("fig4_12", prediction=table), "lstm_vae")
    assert drawn.facts["spaces"] == "LSTM VAE"
    with pytest.raises(ValueError, match=r"space 'lstm_vae_linear'.*present: \['lstm_vae'\]"):
        fp.kl(inputs("fig4_13", prediction=table), "lstm_vae_linear")
    with pytest.raises(ValueError, match=r"metric \('mse_frame', .*\) among the rows with"):
        fp.horizon(inputs("fig_prediction_horizon", prediction=table))
    with pytest.raises(ValueError, match="fig4_7: no prediction rows with experiment 'basis"):
        fp.basis_sweep(inputs("fig4_7", prediction=prediction_table()))


def test_per_action_draws_the_promp_estimates_only():
    table = prediction_table(methods=("promp", "gru"))
    promp = table[table["method"] == "promp"]
    drawn = _diamond_values(fp.per_action(inputs("fig4_9", prediction=table)).figure)
    alone = _diamond_values(fp.per_action(inputs("fig4_9", prediction=promp)).figure)
    np.testing.assert_allclose(drawn, alone)
    predictive = table.assign(estimate="predictive", value=table["value"] * 100)
    sample = pd.concat([table, table.assign(estimate="sample", value=table["value"] * 10),
                        predictive])  # fmt: skip
    both = fp.per_action(inputs("fig4_9", prediction=sample))
    # per fraction a panel of the sampled estimate, then one of the posterior mean, a line of
    # diamonds per space in each; the predictive rows are not drawn
    values = np.reshape(_diamond_values(both.figure), (2, 2, 3, -1))
    alone = np.reshape(alone, (2, 3, -1))
    np.testing.assert_allclose(values[:, 0], alone * 10)
    np.testing.assert_allclose(values[:, 1], alone)
    assert both.facts["failure_rates"] == "none"
    assert both.facts["common"] == "12 of 12"


def test_comparison_facts_count_the_common_trajectories_and_name_the_failures():
    table = prediction_table(spaces=("lstm", "lstm_vae"), methods=("promp", "gru"), seeds=(0,))
    gru = table.index[(table["method"] == "gru") & (table["space"] == "lstm")][:3]
    table = spoil(table, gru, "diverged")
    drawn = fp.comparison(inputs("fig4_10", prediction=table), ["lstm", "lstm_vae"], False, None)
    assert drawn.facts["common"] == "LSTM AE 9 of 12, LSTM VAE 12 of 12"  # per space, seed
    assert drawn.facts["failure_rates"] == "GRU 12 % (the others none)"  # 3 of 24
    kl = prediction_table("kl", spaces=("lstm_vae",), kl_factors=(0.0, 1e-6), seeds=(0,))
    kl = spoil(kl, kl.index[:1], "nan")
    facts = fp.kl(inputs("fig4_12", prediction=kl), "lstm_vae").facts
    assert facts["failure_rates"] == "KL factor 0 posterior mean 8.3 % (the others none)"


def test_comparison_draws_its_spaces_and_half_of_the_actions():
    actions = ("A001", "A007", "A023")
    table = prediction_table(spaces=("lstm", "lstm_vae", "linear"), methods=METHODS,
                             actions=actions)  # fmt: skip
    drawn = fp.comparison(inputs("fig4_10", prediction=table), ["lstm", "lstm_vae"], False, None)
    ticks = [t.get_text() for t in panels(drawn.figure)[0].get_xticklabels()]
    assert ticks == ["LSTM AE", "LSTM VAE"]
    assert drawn.facts["methods"] == "ProMP, LSTM-3LR, GRU, zero velocity, constant velocity"
    first = fp.comparison(inputs("figA_4", prediction=table), ["lstm", "lstm_vae"], True, 0)
    second = fp.comparison(inputs("figA_5", prediction=table), ["lstm", "lstm_vae"], True, 1)
    assert first.facts["actions"] == "A001 drink water, A007 throw"
    assert second.facts["actions"] == "A023 hand waving"
    assert len(panels(first.figure)) == 4  # 2 spaces x 2 observed fractions
    ticks = [t.get_text() for t in panels(second.figure)[-1].get_xticklabels()]
    assert ticks == ["A023\nhand waving"]
    assert sorted(action_half(table, None)["action"].unique()) == list(actions)
    with pytest.raises(ValueError, match="no main mse rows of the spaces"):
        fp.comparison(inputs("fig4_11", prediction=table), ["rnn"], False, None)


def test_calibration_draws_the_promps_raw_variant_and_names_the_deterministic_methods():
    metrics = ("coverage_50", "coverage_95", "nll", "crps")
    table = pd.concat([variant_table(("joint", "lstm"), methods=("promp", "zero_velocity"),
                                     metrics=metrics),
                       prediction_table(spaces=("joint", "lstm"))], ignore_index=True)  # fmt: skip
    drawn = fp.calibration(inputs("fig_calibration", prediction=table))
    assert drawn.facts["deterministic"] == "zero_velocity"
    axes = panels(drawn.figure)
    assert len(axes) == 4
    raw = table[(table["variant"] == "raw") & (table["method"] == "promp")]
    means = np.concatenate([ln.get_xdata() for ln in axes[2].lines if ln.get_marker() == "D"])
    expected = seed_then_mean(raw[raw["metric"] == "nll"], ["space", "observed"])
    np.testing.assert_allclose(np.sort(means), np.sort(expected.to_numpy()))
    # the caption's means are over the raw rows only
    joint = raw[raw["space"] == "joint"].groupby("metric")["value"].mean()
    assert drawn.facts["joint"] == ", ".join(f"{m} {joint[m]:.3g}" for m in metrics)
    with pytest.raises(ValueError, match="fig_calibration: no prediction rows with variant 'raw"):
        fp.calibration(inputs("fig_calibration", prediction=table[table["variant"] != "raw"]))


def test_reliability_facts_state_each_variants_coverage_and_farthest_space():
    table = variant_table(("joint", "linear", "lstm_vae"), methods=("promp", "gru"))
    drawn = fp.reliability(inputs("fig_reliability", prediction=table))
    assert len(panels(drawn.figure)) == 6  # the ProMP's 3 variants x 2 observed fractions
    promp = table[table["method"] == "promp"]
    expected = []
    for variant in ("raw", "model", "conformal"):
        stated = []
        for level, metric in ((0.5, "coverage_50"), (0.95, "coverage_95")):
            rows = promp[(promp["variant"] == variant) & (promp["metric"] == metric)]
            cells = seed_then_mean(rows, ["space", "observed"])
            per_space = cells.groupby("space").mean()
            worst = (per_space - level).abs().sort_values().index[-1]
            name = {"joint": "joint space", "linear": "Linear AE", "lstm_vae": "LSTM VAE"}[worst]
            stated.append(f"{100 * level:g} % interval {cells.mean():.3f} (farthest: {name} "
                          f"{per_space[worst]:.3f})")  # fmt: skip
        expected.append(f"{variant} " + ", ".join(stated))
    assert drawn.facts["coverage"] == "; ".join(expected)
    assert drawn.facts["levels"] == "0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95"
    assert drawn.facts["interval"] == "min-max"  # 2 seeds (and the joint space's one)
    assert drawn.facts["spaces"] == "joint space, Linear AE, LSTM VAE"
    with pytest.raises(ValueError, match="fig_reliability: no prediction rows with estimate 'p"):
        fp.reliability(inputs("fig_reliability", prediction=prediction_table()))
    with pytest.raises(ValueError, match="fig_reliability: no prediction rows with method 'pro"):
        fp.reliability(inputs("fig_reliability", prediction=table[table["method"] == "gru"]))


def test_sharpness_facts_name_the_narrowest_interval_within_the_band_per_fraction():
    table = variant_table(("joint", "lstm_vae"), methods=("promp", "gru", "zero_velocity"),
                          metrics=("width_95", "coverage_95"))  # fmt: skip
    # conformal: calibrated at 8 % observed; at 60 % only the GRU's in the LSTM VAE space
    coverage = (table["metric"] == "coverage_95") & (table["variant"] == "conformal")
    late = table["observed"] == 30
    table.loc[coverage, "value"] = 0.95 + 0.005 * table.loc[coverage, "value"]
    table.loc[coverage & late & ~((table["method"] == "gru") & (table["space"] == "lstm_vae")),
              "value"] = 0.9  # fmt: skip
    drawn = fp.sharpness(inputs("fig_sharpness", prediction=table))
    assert len(panels(drawn.figure)) == 2
    rows = table[table["status"] != "deterministic"]
    keys = ["observed", "method", "variant", "space"]
    cells = pd.DataFrame({m: seed_then_mean(rows[rows["metric"] == m], keys)
                          for m in ("width_95", "coverage_95")})  # fmt: skip
    within = cells[(cells["coverage_95"] - 0.95).abs() <= 0.02]
    names = {"promp": "ProMP", "gru": "GRU", "zero_velocity": "zero velocity",
             "joint": "joint space", "lstm_vae": "LSTM VAE"}  # fmt: skip
    texts = []
    for k, fraction in ((4, "8 %"), (30, "60 %")):
        part = within.loc[k]
        method, variant, space = part["width_95"].idxmin()
        best = part.loc[(method, variant, space)]
        texts.append(f"{fraction} observed: {names[method]} {variant} in {names[space]} "
                     f"({best['width_95']:.3g} m, coverage {best['coverage_95']:.3f}; "
                     f"{len(part)} of {len(cells.loc[k])} points within)")  # fmt: skip
    assert drawn.facts["narrowest"] == "; ".join(texts)
    assert "60 % observed: GRU conformal in LSTM VAE" in drawn.facts["narrowest"]
    assert drawn.facts["baselines"] == "GRU, zero velocity"
    assert drawn.facts["band"] == "[0.93, 0.97]"
    far = table.assign(value=np.where(table["metric"] == "coverage_95", 0.5, table["value"]))
    facts = fp.sharpness(inputs("fig_sharpness", prediction=far)).facts
    assert facts["narrowest"] == ("8 % observed: none of 10 points within; "
                                  "60 % observed: none of 10 points within")  # fmt: skip


@pytest.mark.parametrize("figure", ["fig_calibration", "fig_reliability", "fig_sharpness"])
def test_calibration_captions_are_filled(figure):
    table = variant_table(methods=("promp", "gru"))
    _, caption = draw_figure(figure, {"prediction": table}, {})
    assert caption.startswith("Not a thesis figure") and "{" not in caption


def test_timing_draws_the_thesis_references():
    drawn = fp.timing(inputs("fig4_8", prediction_timing=prediction_timing()))
    for ax in panels(drawn.figure):
        levels = {ln.get_ydata()[0] for ln in ax.lines if ln.get_ls() != "-"}
        assert levels == set(fp.THESIS_PREDICTION_SECONDS.values())
    assert drawn.facts["k"] == 4
    # the full path (the thesis') and the cached map (ours) of the fewest observed frames
    assert drawn.facts["medians"] == "Linear AE 20.8 ms, joint space 520 ms, LSTM AE 31.2 ms"
    assert drawn.facts["cached"] == "Linear AE 4.16 ms, joint space 104 ms, LSTM AE 6.24 ms"


def test_pictures_draw_the_strips_of_the_figure():
    rows = pd.concat([picture_table("fig4_16", observed=4), picture_table("fig4_17")])
    drawn = fp.pictures(inputs("fig4_16", prediction_pictures=rows), ["joint", "linear"])
    fig = drawn.figure
    assert "A007 throw" in fig.get_suptitle() and "4 of 50" in fig.get_suptitle()
    axes = fig.axes
    assert [ax.get_title(loc="left") for ax in axes] == [
        "ground truth", "joint-space ProMP: MSE 0.0123 m², 5.2 s",
        "Linear AE: MSE 0.0456 m², 104 ms",
    ]  # fmt: skip
    frames = [0, 3, 4, 7, 14, 21, 28, 35, 42, 49]  # 8 poses, the last observed, the first not
    grey = to_rgba(OBSERVED_COLOR)
    for ax in axes:
        poses = [c for c in ax.collections if isinstance(c, LineCollection)]
        assert len(poses) == len(frames)
        assert [tuple(c.get_colors()[0]) == grey for c in poses] == [t < 4 for t in frames]
        (start,) = [ln for ln in ax.lines if ln.get_ls() == "--"]
        assert start.get_xdata()[0] == pytest.approx(1.5 * SPACING)  # between t=3 and t=4
    # the first pose of the ground truth is its frame-0 skeleton, front view (x, y)
    first = rows[(rows["figure"] == "fig4_16") & (rows["order"] == 0) & (rows["frame"] == 0)]
    pose = first[COORD_COLUMNS].to_numpy().reshape(25, 3)[:, :2]
    segments = next(c for c in axes[0].collections if isinstance(c, LineCollection))
    np.testing.assert_allclose(segments.get_segments(), [pose[[a, b]] for a, b in BONES])
    assert drawn.facts["n_frames"] == N_FRAMES
    with pytest.raises(ValueError, match="no rows of figure fig4_15"):
        fp.pictures(inputs("fig4_15", prediction_pictures=rows), ["lstm_vae@kl"])


# ---------------------------------------------------------------- the rows a figure reads


def test_the_plot_command_reads_only_the_declared_rows_and_draws_the_same(tmp_path):
    from aepromp.figures.draw import figure_reads, read_tables
    from aepromp.tables import PREDICTION, write_table

    horizon = prediction_table(metric="mse_frame")
    others = [prediction_table(metric="mse"), prediction_table("kl", metric="mse_frame"),
              prediction_table(metric="mse_frame", estimate="sample")]  # fmt: skip
    table = pd.concat([horizon, *others], ignore_index=True)
    write_table(table, tmp_path / "prediction.parquet", PREDICTION)
    reads = figure_reads("fig_prediction_horizon")
    metrics = ("mse_frame", "start_jump", "velocity_jump")
    assert reads == {"prediction": {"experiment": "main", "metric": metrics, "estimate": "mean"}}
    read = read_tables({"prediction": tmp_path / "prediction.parquet"}, reads)["prediction"]
    assert len(read) == len(horizon) < len(table)
    assert set(zip(read["experiment"], read["metric"], read["estimate"], strict=True)) == {
        ("main", "mse_frame", "mean")}  # fmt: skip
    whole = draw_figure("fig_prediction_horizon", {"prediction": table}, {})[1]
    assert draw_figure("fig_prediction_horizon", {"prediction": read}, {})[1] == whole
    # the timing table: the thesis' methods (not our primitives)
    assert figure_reads("fig4_8") == {"prediction_timing": {"method": THESIS_COMPARISON}}
    assert "prodmp" not in THESIS_COMPARISON and "movement_primitives" in THESIS_COMPARISON


def test_a_declared_selection_that_leaves_nothing_names_it():
    with pytest.raises(
        ValueError,
        match="fig_sharpness: no prediction rows with estimate "
        "'predictive' among the rows with experiment 'main'",
    ):
        fp.sharpness(inputs("fig_sharpness", prediction=prediction_table()))
