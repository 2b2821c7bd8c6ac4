"""Tests of the movement-prediction figures (thesis figures 4.7-4.9, 4.12-4.17)."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import LineCollection, PathCollection, QuadMesh
from matplotlib.colors import LogNorm, to_rgba
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from aepromp import plots
from aepromp.plots import prediction as pr
from aepromp.skeleton import BONES
from aepromp.tables import COORD_COLUMNS

ACTIONS = {"A001": "drink water", "A007": "throw"}
N_FRAMES = 50
OBSERVED = (4, 30)
AE = {"latent": 16, "hidden": 60, "batch_size": 10, "seq_len": 50, "init_state": "zeros",
      "epochs": 5}  # fmt: skip
# the column types of the pipeline's prediction table
TEXT = ("experiment", "space", "method", "model", "init_state", "action", "action_name",
        "sample_id", "estimate", "promp_basis", "metric", "status")  # fmt: skip
DTYPES = {**dict.fromkeys(TEXT, "string"), "latent": "Int64", "hidden": "Int64",
          "batch_size": "Int64", "seq_len": "Int64", "kl_factor": "Float64", "seed": "Int64",
          "epochs": "Int64", "frame": "Int64", "value": float}  # fmt: skip


def _prediction_rows(
    experiment: str = "main",
    spaces=("joint", "linear", "lstm_vae"),
    seeds=(0, 1),
    actions=tuple(ACTIONS),
    observed=OBSERVED,
    samples=3,
    bases=(("gaussian", 25, 1e-3),),
    kl_factors=(1e-6,),
    methods=("promp",),
    metric="mse",
    seed=0,
) -> pd.DataFrame:
    """A ``prediction`` table: every combination of the arguments, all status ok.

    The joint space has no AE run (NA parameters, one NA seed); ``metric="mse_frame"`` gives
    one row per predicted frame k <= t < T.
    """
    rng = np.random.default_rng(seed)
    records = []
    for space, method, (basis, n_basis, width), kl in itertools.product(
        spaces, methods, bases, kl_factors
    ):
        run = {"model": None, **dict.fromkeys(AE), "kl_factor": None}
        if space != "joint":
            run = {"model": space, **AE, "kl_factor": kl}
        for s, action, k, sample in itertools.product(
            [None] if space == "joint" else seeds, actions, observed, range(samples)
        ):
            base = {"experiment": experiment, "space": space, "method": method, **run, "seed": s,
                    "action": action, "action_name": ACTIONS[action],
                    "sample_id": f"S001C001P001R{sample + 1:03d}{action}", "observed": k,
                    "observed_fraction": round(k / N_FRAMES, 2), "estimate": "mean",
                    "promp_basis": basis, "n_basis": n_basis, "width": width,
                    "status": "ok"}  # fmt: skip
            frames = range(k, N_FRAMES) if metric == "mse_frame" else [None]
            for frame in frames:
                value = float(rng.lognormal(np.log(0.01), 0.5))
                records.append({**base, "metric": metric, "frame": frame, "value": value})
    return pd.DataFrame(records)[list(pr.PREDICTION_COLUMNS)].astype(DTYPES)


def _timing_rows() -> pd.DataFrame:
    records = [
        {"method": method, "space": space, "mode": mode, "observed": k,
         "seconds": seconds * (1 if mode == "single" else 0.1) * (1 + k / 100),
         "repeats": 5, "n_trajectories": 1 if mode == "single" else 40, "threads": 1}
        for (method, space, seconds), mode, k in itertools.product(
            [("promp", "linear", 0.02), ("promp", "joint", 0.5), ("promp", "lstm", 0.03),
             ("movement_primitives", "joint", 4.0)], pr.MODES, OBSERVED)
    ]  # fmt: skip
    return pd.DataFrame(records)


def _picture_rows(figure: str = "fig4_16", observed: int = 4) -> pd.DataFrame:
    """Ground truth and two predictions of one sample: a skeleton moving right over time."""
    rng = np.random.default_rng(3)
    pose = rng.normal(scale=0.3, size=(25, 3))
    records = []
    for order, label, mse, seconds in [(0, "ground truth", np.nan, np.nan),
                                       (1, "joint-space ProMP", 0.0123, 5.2),
                                       (2, "Linear AE", 0.0456, 0.104)]:  # fmt: skip
        for frame in range(N_FRAMES):
            coords = (pose + [0.01 * frame, 0, 0]).reshape(-1)
            records.append({"figure": figure, "label": label, "order": order,
                            "sample_id": "S001C001P001R001A007", "action": "A007",
                            "observed": observed, "mse": mse, "seconds": seconds,
                            "frame": frame,
                            **dict(zip(COORD_COLUMNS, coords, strict=True))})  # fmt: skip
    return pd.DataFrame(records)


def _saves(fig: Figure, tmp_path, name: str) -> None:
    path = tmp_path / f"{name}.png"
    plots.save_figure(fig, path)
    assert path.exists() and path.stat().st_size > 0


def _panels(fig: Figure) -> list:
    """The data axes (not colorbars, secondary axes or empty grid cells)."""
    return [ax for ax in fig.axes if ax.get_label() != "<colorbar>" and ax.axison]


def _ok_mean(rows: pd.DataFrame, keys: list[str]) -> pd.Series:
    """Mean of the ok values per keys: an independent aggregation of the figures' cells."""
    return rows[rows["status"] == "ok"].groupby(keys)["value"].mean()


# ---------------------------------------------------------------- figure 4.7


@pytest.fixture
def sweep() -> pd.DataFrame:
    bases = [(b, n, w) for b in ("gaussian", "vonmises") for n in (7, 25, 50)
             for w in (1e-4, 1e-3, 5e-2)]  # fmt: skip
    rows = _prediction_rows("basis_sweep", spaces=("joint", "lstm"), seeds=(0,), bases=bases,
                            samples=2)  # fmt: skip
    cell = (rows["space"] == "joint") & (rows["promp_basis"] == "gaussian")
    # two unstable predictions in (50, 5e-2); none ok in (50, 1e-3)
    some = rows.index[cell & (rows["n_basis"] == 50) & (rows["width"] == 5e-2)][:2]
    rows.loc[some, ["status", "value"]] = ["diverged", np.nan]
    none = cell & (rows["n_basis"] == 50) & (rows["width"] == 1e-3)
    rows.loc[none, "status"] = "nan"
    rows.loc[none, "value"] = np.nan
    return rows


def _mesh_values(ax, shape=(3, 3)) -> np.ndarray:
    """The heat map's cell values (NaN where masked), n_basis x width."""
    mesh = next(c for c in ax.collections if isinstance(c, QuadMesh))
    return np.ma.filled(np.asarray(mesh.get_array(), dtype=float), np.nan).reshape(shape)


def test_basis_sweep_cells_are_ok_means_with_marked_unstable_cells(sweep, tmp_path):
    fig = pr.fig4_7_basis_sweep(sweep)
    axes = _panels(fig)
    assert [ax.get_title() for ax in axes] == [
        "Joint space, Gaussian", "Joint space, Von Mises", "LSTM AE, Gaussian",
        "LSTM AE, Von Mises",
    ]  # fmt: skip
    expected = _ok_mean(sweep, ["space", "promp_basis", "n_basis", "width"])
    for ax, (space, basis) in zip(
        axes, itertools.product(["joint", "lstm"], pr.BASIS_NAMES), strict=True
    ):
        cells = expected[space][basis].unstack("width").sort_index(ascending=False)
        cells = cells.reindex([50, 25, 7])  # the cell without ok rows is NaN
        np.testing.assert_allclose(_mesh_values(ax), cells.to_numpy())
        assert [t.get_text() for t in ax.get_xticklabels()] == ["1e-4", "1e-3", "5e-2"]
        assert [t.get_text() for t in ax.get_yticklabels()] == ["50", "25", "7"]
    norms = {id(c.norm) for ax in axes for c in ax.collections if isinstance(c, QuadMesh)}
    assert len(norms) == 1 and isinstance(axes[0].collections[0].norm, LogNorm)
    joint = axes[0]
    hatched = [p for p in joint.patches if p.get_hatch() == pr.UNSTABLE_HATCH]
    no_ok = [p for p in joint.patches if p.get_hatch() == pr.NO_OK_HATCH]
    # row 0 is n_basis 50; columns are the widths 1e-4, 1e-3, 5e-2
    assert [p.get_xy() for p in hatched] == [(2, 0)]
    assert [p.get_xy() for p in no_ok] == [(1, 0)]
    texts = [t.get_text() for t in joint.texts]
    assert any(t.endswith("\n×2") for t in texts)
    assert "×8" in texts  # 2 actions x 2 observed fractions x 2 samples, all not ok
    assert not any(p.get_hatch() for ax in axes[1:] for p in ax.patches)
    outlines = [p for p in joint.patches if p.get_label().startswith("thesis")]
    assert sorted(p.get_xy() for p in outlines) == [(1, 1), (2, 2)]  # (25, 1e-3), (7, 0.05)
    assert "10 of 288 predictions not ok" in fig.get_suptitle()
    _saves(fig, tmp_path, "fig4_7")


def test_basis_sweep_ignores_values_of_rows_that_are_not_ok(sweep):
    # a non-ok row with a (bogus) value must not enter the mean
    bogus = sweep.assign(value=sweep["value"].where(sweep["status"] == "ok", 1e6))
    values = [_mesh_values(ax) for ax in _panels(pr.fig4_7_basis_sweep(bogus))]
    reference = [_mesh_values(ax) for ax in _panels(pr.fig4_7_basis_sweep(sweep))]
    np.testing.assert_allclose(values, reference)


def test_basis_sweep_single_cell_and_space():
    rows = _prediction_rows("basis_sweep", spaces=("joint",), actions=("A001",), observed=(4,))
    axes = _panels(pr.fig4_7_basis_sweep(rows))
    assert len(axes) == 1
    assert _mesh_values(axes[0], (1, 1)) == pytest.approx(rows["value"].mean())


# ---------------------------------------------------------------- figure 4.9


def _diamonds(ax) -> list:
    return [line for line in ax.lines if line.get_marker() == "D"]


def _vertical_segments(ax) -> set[tuple[float, float]]:
    return {
        tuple(np.round(line.get_ydata(), 12))
        for line in ax.lines
        if len(line.get_xdata()) == 2 and line.get_xdata()[0] == line.get_xdata()[1]
    }


def test_prediction_per_action_two_stage_mean(tmp_path):
    rows = _prediction_rows(seeds=(0, 1))
    # all joint-space predictions of A001 from 4 frames are not ok: no diamond there
    rows.loc[rows.index[:3], ["status", "value"]] = ["nan", np.nan]
    fig = pr.fig4_9_prediction(rows)
    axes = _panels(fig)
    assert [ax.get_title().split("\n")[0] for ax in axes] == [
        "8 % observed (4 frames)", "60 % observed (30 frames)"
    ]  # fmt: skip
    assert "3 of" in axes[0].get_title() and "not ok" in axes[0].get_title()
    ok = rows[rows["status"] == "ok"]
    per_seed = ok.groupby(["observed", "space", "action", "seed"], dropna=False)["value"].mean()
    for ax, k in zip(axes, OBSERVED, strict=True):
        diamonds = _diamonds(ax)
        assert len(diamonds) == 3  # one per space, joint first
        for line, space in zip(diamonds, ["joint", "linear", "lstm_vae"], strict=True):
            seeds = per_seed[k][space]
            expected = seeds.groupby("action").mean().reindex(sorted(ACTIONS))
            np.testing.assert_allclose(line.get_ydata(), expected.to_numpy())
        # fewer than 3 seeds: the interval is the seeds' min-max
        linear = per_seed[k]["linear"]["A001"]
        assert (round(linear.min(), 12), round(linear.max(), 12)) in _vertical_segments(ax)
        dots = sum(len(c.get_offsets()) for c in ax.collections if isinstance(c, PathCollection))
        assert dots == len(per_seed[k])  # one per space, action and seed with an ok prediction
    assert [t.get_text() for t in axes[0].get_xticklabels()] == ["A001\ndrink water",
                                                                  "A007\nthrow"]  # fmt: skip
    _saves(fig, tmp_path, "fig4_9")


def test_prediction_per_action_bootstrap_from_three_seeds_is_deterministic():
    rows = _prediction_rows(seeds=(0, 1, 2, 3), spaces=("lstm",), actions=("A007",),
                            observed=(30,))  # fmt: skip
    segments = [_vertical_segments(_panels(pr.fig4_9_prediction(rows))[0]) for _ in range(2)]
    assert segments[0] == segments[1]
    ((low, high),) = segments[0]
    seeds = rows.groupby("seed")["value"].mean()
    assert seeds.min() <= low < seeds.mean() < high <= seeds.max()
    assert pr._seed_interval([1.0, 3.0]) == (1.0, 3.0)
    assert pr._seed_interval([2.0]) == (2.0, 2.0)


def test_prediction_per_action_log_scale_only_if_wide():
    rows = _prediction_rows(spaces=("joint", "linear"))
    assert _panels(pr.fig4_9_prediction(rows))[0].get_yscale() == "linear"
    wide = rows.assign(value=rows["value"].where(rows["space"] == "joint", rows["value"] * 1e3))
    assert all(ax.get_yscale() == "log" for ax in _panels(pr.fig4_9_prediction(wide)))


def test_prediction_per_action_ignores_other_methods():
    rows = _prediction_rows(methods=("promp", "gru"))
    promp = rows[rows["method"] == "promp"]
    drawn = [ln.get_ydata() for ax in _panels(pr.fig4_9_prediction(rows)) for ln in _diamonds(ax)]
    alone = [ln.get_ydata() for ax in _panels(pr.fig4_9_prediction(promp)) for ln in _diamonds(ax)]
    np.testing.assert_allclose(drawn, alone)


# ---------------------------------------------------------------- figures 4.12, 4.13


@pytest.mark.parametrize("model", ["lstm_vae", "lstm_vae_linear"])
def test_kl_prediction_one_line_per_action(model, tmp_path):
    factors = (0.0, 1e-6, 1e-4, 1e-2, 1.0)
    rows = _prediction_rows("kl", spaces=("lstm_vae", "lstm_vae_linear"), kl_factors=factors)
    fig = pr.fig_kl_prediction(rows, model)
    axes = _panels(fig)
    assert len(axes) == 2
    ok = rows[rows["space"] == model]
    per_seed = ok.groupby(["observed", "action", "kl_factor", "seed"])["value"].mean()
    for ax, k in zip(axes, OBSERVED, strict=True):
        lines = [ln for ln in ax.lines if ln.get_marker() == "o"]
        assert len(lines) == len(ACTIONS)
        for line, action in zip(lines, sorted(ACTIONS), strict=True):
            expected = per_seed[k][action].groupby("kl_factor").mean()
            np.testing.assert_allclose(line.get_xdata(), expected.index)
            np.testing.assert_allclose(line.get_ydata(), expected.to_numpy())
        assert ax.get_xscale() == "symlog"
        assert ax.get_xlim()[0] < 0.0
        assert "$0$" in [t.get_text() for t in ax.get_xticklabels()]
        assert any(np.allclose(ln.get_xdata(), 1e-6) for ln in ax.lines if ln.get_ls() == "--")
    assert pr.space_label(model) in fig.get_suptitle()
    _saves(fig, tmp_path, f"kl_{model}")


def test_kl_prediction_single_seed_factor_and_fraction():
    rows = _prediction_rows("kl", spaces=("lstm_vae",), seeds=(0,), kl_factors=(1e-6,),
                            actions=("A001",), observed=(4,))  # fmt: skip
    (ax,) = _panels(pr.fig_kl_prediction(rows, "lstm_vae"))
    (line,) = [ln for ln in ax.lines if ln.get_marker() == "o"]
    assert line.get_ydata() == pytest.approx([rows["value"].mean()])


# ---------------------------------------------------------------- MSE per predicted frame


def test_prediction_horizon_lines_per_space(tmp_path):
    rows = _prediction_rows(metric="mse_frame", samples=2)
    diverged = (rows["space"] == "linear") & (rows["sample_id"].str.contains("R001"))
    rows.loc[diverged, "status"] = "diverged"
    rows.loc[diverged, "value"] = np.nan
    fig = pr.fig_prediction_horizon(rows)
    axes = _panels(fig)
    assert len(axes) == 2
    ok = rows[rows["status"] == "ok"].assign(horizon=lambda r: r["frame"] - r["observed"] + 1)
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
    _saves(fig, tmp_path, "horizon")


def test_prediction_horizon_compares_the_methods_in_a_second_row():
    rows = _prediction_rows(metric="mse_frame", spaces=("joint", "lstm"), seeds=(0,), samples=1,
                            methods=("promp", "gru", "zero_velocity"), observed=(30,))  # fmt: skip
    rows = rows[(rows["method"] == "promp") | (rows["space"] == "lstm")]  # baselines: lstm only
    promp_row, methods_row = _panels(pr.fig_prediction_horizon(rows))
    frames = N_FRAMES - 30
    per_space = [ln for ln in promp_row.lines if len(ln.get_xdata()) == frames]
    per_method = [ln for ln in methods_row.lines if len(ln.get_xdata()) == frames]
    assert len(per_space) == 2 and len(per_method) == 3
    assert "every method in LSTM AE" in methods_row.get_title()
    legend = [t.get_text() for t in methods_row.get_legend().get_texts()]
    assert {"ProMP", "GRU", "zero velocity"} <= set(legend)
    lstm_promp = rows[(rows["space"] == "lstm") & (rows["method"] == "promp")]
    expected = _ok_mean(lstm_promp.assign(h=lstm_promp["frame"] - 30 + 1), ["h"])
    promp_line = per_method[[t.get_text() for t in methods_row.get_legend().get_texts()]
                            .index("ProMP")]  # fmt: skip
    np.testing.assert_allclose(promp_line.get_ydata(), expected.to_numpy())


# ---------------------------------------------------------------- figure 4.8


def test_timing_bars_references_and_log_scale(tmp_path):
    timing = _timing_rows()
    references = {"thesis: joint space": 5.0, "thesis: AE-ProMP": 0.1}
    fig = pr.fig4_8_timing(timing, references)
    axes = _panels(fig)
    assert [ax.get_title() for ax in axes] == ["4 observed frames", "30 observed frames"]
    for ax, k in zip(axes, OBSERVED, strict=True):
        assert ax.get_yscale() == "log"
        labels = [t.get_text() for t in ax.get_xticklabels()]
        assert labels == ["Joint space", "Linear AE", "LSTM AE"]
        heights = sorted(p.get_height() for p in ax.patches if isinstance(p, Rectangle))
        expected = sorted(timing.loc[timing["observed"] == k, "seconds"])
        np.testing.assert_allclose(heights, expected)
        levels = {ln.get_ydata()[0] for ln in ax.lines if ln.get_ls() != "-"}
        assert levels == {5.0, 0.1}
        assert any(t.get_text().endswith(" ms") for t in ax.texts)
    _saves(fig, tmp_path, "fig4_8")


def test_timing_without_references_and_one_mode():
    timing = _timing_rows()
    single = timing[(timing["mode"] == "single") & (timing["observed"] == 4)]
    (ax,) = _panels(pr.fig4_8_timing(single))
    bars = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_height() > 0]
    assert len(bars) == 4  # three ProMP bars and the reference
    with pytest.raises(ValueError, match="several timing rows"):
        pr.fig4_8_timing(pd.concat([single, single]))
    with pytest.raises(ValueError, match="lacks column"):
        pr.fig4_8_timing(single.drop(columns="threads"))


# ---------------------------------------------------------------- figures 4.14-4.17


def test_prediction_strips(tmp_path):
    rows = _picture_rows(observed=4)
    fig = pr.prediction_strips_figure(rows, n_poses=8)
    axes = fig.axes
    assert len(axes) == 3
    assert axes[0].get_title(loc="left") == "ground truth"
    assert axes[1].get_title(loc="left") == "joint-space ProMP: MSE 0.0123 m², 5.2 s"
    assert axes[2].get_title(loc="left") == "Linear AE: MSE 0.0456 m², 104 ms"
    frames = pr._pose_frames(N_FRAMES, 4, 8)
    assert frames == [0, 3, 4, 7, 14, 21, 28, 35, 42, 49]
    grey = to_rgba(pr.OBSERVED_COLOR)
    for ax in axes:
        poses = [c for c in ax.collections if isinstance(c, LineCollection)]
        assert len(poses) == len(frames)
        observed = [tuple(c.get_colors()[0]) == grey for c in poses]
        assert observed == [t < 4 for t in frames]
        (start,) = [ln for ln in ax.lines if ln.get_ls() == "--"]
        assert start.get_xdata()[0] == pytest.approx(1.5 * 0.6)  # between t=3 and t=4
    # the first pose of the ground truth is its frame-0 skeleton, front view (x, y)
    first = rows[(rows["order"] == 0) & (rows["frame"] == 0)][COORD_COLUMNS].to_numpy()
    pose = first.reshape(25, 3)[:, :2]
    segments = next(c for c in axes[0].collections if isinstance(c, LineCollection))
    np.testing.assert_allclose(segments.get_segments(), [pose[[a, b]] for a, b in BONES])
    assert "A007 throw" in fig.get_suptitle() and "4 of 50" in fig.get_suptitle()
    _saves(fig, tmp_path, "fig4_16")


def test_prediction_strips_reject_bad_rows():
    rows = _picture_rows()
    with pytest.raises(ValueError, match="one figure"):
        pr.prediction_strips_figure(pd.concat([rows, _picture_rows("fig4_17")]))
    with pytest.raises(ValueError, match="frames 0..T-1"):
        pr.prediction_strips_figure(rows[rows["frame"] != 10])
    with pytest.raises(ValueError, match="lacks column"):
        pr.prediction_strips_figure(rows.drop(columns="mse"))


# ---------------------------------------------------------------- errors and robustness


def test_missing_rows_raise_naming_what_is_missing():
    main = _prediction_rows()
    with pytest.raises(ValueError, match="experiment 'basis_sweep'"):
        pr.fig4_7_basis_sweep(main)
    with pytest.raises(ValueError, match=r"metric 'mse_frame' among the rows with experiment"):
        pr.fig_prediction_horizon(main)
    with pytest.raises(ValueError, match="experiment 'kl'"):
        pr.fig_kl_prediction(main, "lstm_vae")
    kl = _prediction_rows("kl", spaces=("lstm_vae",))
    with pytest.raises(ValueError, match=r"space 'lstm_vae_linear'.*present: \['lstm_vae'\]"):
        pr.fig_kl_prediction(kl, "lstm_vae_linear")
    with pytest.raises(ValueError, match="estimate 'sample'"):
        pr.fig4_9_prediction(main, estimate="sample")
    with pytest.raises(ValueError, match="lacks column"):
        pr.fig4_9_prediction(main.drop(columns="status"))
    broken = main.assign(status="failed: LinAlgError", value=np.nan)
    with pytest.raises(ValueError, match="none of the selected predictions is ok"):
        pr.fig4_9_prediction(broken)


def test_mixed_settings_raise():
    main = _prediction_rows()
    other = _prediction_rows(bases=(("gaussian", 7, 0.05),))
    with pytest.raises(ValueError, match=r"\['n_basis', 'width'\]"):
        pr.fig4_9_prediction(pd.concat([main, other]))


@pytest.mark.parametrize(
    ("func", "experiment", "metric"),
    [
        (pr.fig4_7_basis_sweep, "basis_sweep", "mse"),
        (pr.fig4_9_prediction, "main", "mse"),
        (lambda rows: pr.fig_kl_prediction(rows, "lstm_vae"), "kl", "mse"),
        (pr.fig_prediction_horizon, "main", "mse_frame"),
    ],
)
def test_single_seed_action_and_fraction_draw(func, experiment, metric, tmp_path):
    rows = _prediction_rows(experiment, spaces=("lstm_vae",), seeds=(0,), actions=("A007",),
                            observed=(30,), samples=1, metric=metric)  # fmt: skip
    fig = func(rows)
    assert len(_panels(fig)) == 1
    _saves(fig, tmp_path, experiment)


# ---------------------------------------------------------------- 4.10, 4.11, A.4-A.7, calibration


def _diamond_values(ax) -> np.ndarray:
    """The y values of the pointplot diamonds of an axis (the means over seeds)."""
    ys = [ln.get_ydata() for ln in ax.lines if ln.get_marker() == "D"]
    return np.concatenate(ys) if ys else np.array([])


def test_method_comparison_over_the_actions_and_per_action(tmp_path):
    methods = ("promp", "lstm3lr", "gru", "zero_velocity", "constant_velocity")
    rows = _prediction_rows(spaces=("lstm", "lstm_vae", "linear"), methods=methods)
    fig = pr.fig_method_comparison(rows, ["lstm", "lstm_vae"])
    axes = _panels(fig)
    assert len(axes) == len(OBSERVED)
    chosen = rows[rows["space"].isin(["lstm", "lstm_vae"])]
    for ax, k in zip(axes, OBSERVED, strict=True):
        part = chosen[chosen["observed"] == k]
        expected = _ok_mean(part, ["space", "method", "seed"]).groupby(["space", "method"]).mean()
        np.testing.assert_allclose(np.sort(_diamond_values(ax)), np.sort(expected.to_numpy()))
        assert [t.get_text() for t in ax.get_xticklabels()] == ["LSTM AE", "LSTM VAE"]
    per_action = pr.fig_method_comparison(rows, ["lstm", "lstm_vae"], per_action=True)
    assert len(_panels(per_action)) == 2 * len(OBSERVED)
    _saves(per_action, tmp_path, "figA_4")
    with pytest.raises(ValueError, match="no main mse rows of the spaces"):
        pr.fig_method_comparison(rows, ["rnn"])


def test_calibration_panels_with_nominal_lines(tmp_path):
    rows = pd.concat([
        _prediction_rows(spaces=("joint", "lstm_vae"), metric=metric).assign(estimate="predictive")
        for metric in ("coverage_50", "coverage_95", "nll")
    ], ignore_index=True)  # fmt: skip
    axes = _panels(pr.fig_calibration(rows))
    assert [ax.get_title() for ax in axes] == [pr.CALIBRATION_LABELS[m] for m in
                                               ("coverage_50", "coverage_95", "nll")]  # fmt: skip
    nominal = [{ln.get_ydata()[0] for ln in ax.lines if ln.get_ls() == "--"} for ax in axes]
    assert nominal == [{0.5}, {0.95}, set()]
    nll = rows[rows["metric"] == "nll"].assign(seed=lambda r: r["seed"].fillna(-1))
    expected = _ok_mean(nll, ["space", "observed", "seed"]).groupby(["space", "observed"]).mean()
    np.testing.assert_allclose(np.sort(_diamond_values(axes[2])), np.sort(expected.to_numpy()))
    _saves(axes[0].figure, tmp_path, "calibration")
