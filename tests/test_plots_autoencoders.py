"""Tests of the autoencoder figures (thesis figures 4.2-4.6, A.2, A.3 and fig_init_state), drawn
from the rows the figures layer selects (:func:`aepromp.figures.select.ae_rows`)."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest
from matplotlib.collections import LineCollection, QuadMesh
from matplotlib.figure import Figure

from aepromp import plots
from aepromp.grid import RUN_PARAMS
from aepromp.models.registry import RECURRENT_DECODERS
from aepromp.names import MODEL_NAMES, model_label, ordered
from aepromp.plots import autoencoders as ae
from aepromp.plots.style import MIN_FONT_PT

MAIN = {"latent": 16, "hidden": 60, "batch_size": 10, "seq_len": 50, "kl_factor": 0.0,
        "init_state": "zeros", "epochs": 5}  # fmt: skip
SEEDS = (0, 1)


def _rows(runs: list[dict], rng: np.random.Generator, n_frames: int = 6) -> pd.DataFrame:
    """Tidy ae_grid rows (all metrics) for ``runs`` (dicts of run parameters)."""
    records = []
    for run in runs:
        base = {**MAIN, **run}
        mse = float(rng.uniform(0.01, 1.0))
        for metric, value in [("mse", mse), ("mse_first", 3 * mse), ("mse_rest", 0.9 * mse),
                              ("train_mse", 0.8 * mse), ("seconds", 12.0)]:  # fmt: skip
            records.append({**base, "metric": metric, "frame": None, "joint": None,
                            "value": value})  # fmt: skip
        for joint in ("head", "hand_right"):
            records.append({**base, "metric": "rmse_mm", "frame": None, "joint": joint,
                            "value": 40.0})  # fmt: skip
        records.append({**base, "metric": "rmse_mm", "frame": None, "joint": None, "value": 35.0})
        boost = {"random": 30.0, "zeros": 10.0}.get(base["init_state"], 2.0)
        for frame in range(n_frames):
            value = mse * (1 + boost * np.exp(-frame)) * rng.uniform(0.9, 1.1)
            records.append({**base, "metric": "mse_frame", "frame": frame, "joint": None,
                            "value": value})  # fmt: skip
    table = pd.DataFrame(records)
    dtypes = {"latent": int, "hidden": int, "batch_size": int, "seq_len": int,
              "kl_factor": float, "seed": int, "epochs": int, "frame": "Int64",
              "joint": "string", "value": float}  # fmt: skip
    return table[[*RUN_PARAMS, "epochs", "metric", "frame", "joint", "value"]].astype(dtypes)


def metric(grid: pd.DataFrame, name: str, models=None) -> pd.DataFrame:
    """The rows of metric ``name`` per run (no joint; per frame only for ``mse_frame``), as
    the figures layer selects them."""
    rows = grid[(grid["metric"] == name) & grid["joint"].isna()]
    rows = rows[rows["frame"].notna()] if name == "mse_frame" else rows[rows["frame"].isna()]
    return rows if models is None else rows[rows["model"].isin(models)]


def _runs(models, seeds=SEEDS, **grid) -> list[dict]:
    keys = list(grid)
    return [
        {"model": m, "seed": s, **dict(zip(keys, values, strict=True)),
         **({"kl_factor": 1e-6} if "vae" in m and "kl_factor" not in keys else {})}
        for m in models for s in seeds for values in itertools.product(*grid.values())
    ]  # fmt: skip


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(7)


@pytest.fixture
def grid_latent_hidden(rng) -> pd.DataFrame:
    return _rows(_runs(list(MODEL_NAMES), latent=[2, 8, 16], hidden=[30, 60]), rng)


@pytest.fixture
def grid_batch_seq(rng) -> pd.DataFrame:
    return _rows(_runs(["rnn", "lstm", "linear"], batch_size=[5, 10, 40], seq_len=[25, 50]), rng)


@pytest.fixture
def grid_kl(rng) -> pd.DataFrame:
    return _rows(_runs(["lstm_vae", "lstm_vae_linear"], kl_factor=[0.0, 1e-6, 1e-4, 1e-2]), rng)


@pytest.fixture
def grid_init(rng) -> pd.DataFrame:
    return _rows(_runs(["rnn", "lstm", "lstm_vae", "linear"],
                       init_state=["learned", "random", "zeros"]), rng)  # fmt: skip


@pytest.fixture
def latent(rng) -> pd.DataFrame:
    records = []
    actions = {"A038": "salute", "A007": "throw"}
    for model, (action, name), sample in itertools.product(
        ["linear", "lstm", "lstm_vae"], actions.items(), range(30)
    ):
        z = np.cumsum(rng.normal(size=(8, 2)), axis=0)
        for frame, (z0, z1) in enumerate(z):
            records.append({"model": model, "action": action, "action_name": name,
                            "sample_id": f"S{sample:03d}", "frame": frame,
                            "z0": z0, "z1": z1})  # fmt: skip
    return pd.DataFrame(records)


def _heatmaps(fig: Figure) -> list:
    return [
        ax for ax in fig.axes
        if ax.get_label() != "<colorbar>" and any(isinstance(c, QuadMesh) for c in ax.collections)
    ]  # fmt: skip


def _seed_mean(grid: pd.DataFrame, model: str, x: str, y: str) -> np.ndarray:
    rows = grid[(grid["metric"] == "mse") & (grid["model"] == model)]
    pivot = rows.groupby([y, x])["value"].mean().unstack(x)
    return pivot.sort_index(ascending=False).sort_index(axis=1).to_numpy()


@pytest.mark.parametrize(
    ("func", "fixture", "x", "y", "n_panels"),
    [
        (ae.fig4_2_latent_hidden, "grid_latent_hidden", "latent", "hidden", len(MODEL_NAMES)),
        (ae.fig4_3_batch_seq, "grid_batch_seq", "seq_len", "batch_size", 3),
    ],
)
def test_heatmap_figures_show_seed_means(func, fixture, x, y, n_panels, request, tmp_path):
    grid = request.getfixturevalue(fixture)
    fig = func(metric(grid, "mse"))
    assert isinstance(fig, Figure)
    axes = _heatmaps(fig)
    assert len(axes) == n_panels
    models = ordered(grid["model"].unique(), list(MODEL_NAMES))
    assert [ax.get_title() for ax in axes] == [model_label(m) for m in models]
    for ax, model in zip(axes, models, strict=True):
        expected = _seed_mean(grid, model, x, y)
        mesh = next(c for c in ax.collections if isinstance(c, QuadMesh))
        drawn = np.asarray(mesh.get_array()).reshape(expected.shape)
        np.testing.assert_allclose(drawn, expected)
        # annotated with mean ± sd over the two seeds, legibly
        assert all("±" in t.get_text() for t in ax.texts)
        assert min(t.get_fontsize() for t in ax.texts) >= MIN_FONT_PT
    path = tmp_path / f"{func.__name__}.png"
    plots.save_figure(fig, path)
    assert path.exists() and path.stat().st_size > 0


@pytest.mark.parametrize("model", ["lstm_vae", "lstm_vae_linear"])
def test_kl_figures_show_mean_per_factor_including_zero(model, grid_kl, tmp_path):
    fig = ae.fig_kl(metric(grid_kl, "mse", [model]), model)
    assert isinstance(fig, Figure)
    (ax,) = [a for a in fig.axes if a.lines]
    rows = grid_kl[(grid_kl["metric"] == "mse") & (grid_kl["model"] == model)]
    expected = rows.groupby("kl_factor")["value"].mean()
    mean_line = next(ln for ln in ax.lines if len(ln.get_xdata()) == len(expected))
    np.testing.assert_allclose(mean_line.get_xdata(), expected.index)
    np.testing.assert_allclose(mean_line.get_ydata(), expected.to_numpy())
    assert 0.0 in mean_line.get_xdata()
    assert ax.get_xscale() == "symlog"
    left, right = ax.get_xlim()
    assert left < 0.0 < min(f for f in expected.index if f > 0)
    assert "$0$" in [t.get_text() for t in ax.get_xticklabels()]
    assert model_label(model) in ax.get_title()
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "thesis choice $10^{-6}$" in labels and "single seed" in labels
    path = tmp_path / f"kl_{model}.png"
    plots.save_figure(fig, path)
    assert path.exists() and path.stat().st_size > 0


def test_kl_figures_draw_the_interval_over_every_seed(rng):
    """The KL runs exist for every seed of autoencoders.seeds: dots per seed, the mean with
    a min-max range below three seeds and a bootstrap interval from three on."""
    for seeds, interval in [((0, 1), "min-max"), ((0, 1, 2, 3), "95 % bootstrap CI")]:
        grid = _rows(_runs(["lstm_vae"], seeds=seeds, kl_factor=[0.0, 1e-6, 1e-2]), rng)
        rows = metric(grid, "mse", ["lstm_vae"])
        fig = ae.fig_kl(rows, "lstm_vae")
        (ax,) = [a for a in fig.axes if a.lines]
        dots = np.concatenate([c.get_offsets()[:, 1] for c in ax.collections
                               if not isinstance(c, LineCollection)])  # fmt: skip
        np.testing.assert_allclose(np.sort(dots), np.sort(rows["value"].to_numpy()))
        bars = {seg[0, 0]: sorted(seg[:, 1]) for c in ax.collections
                if isinstance(c, LineCollection) for seg in c.get_segments()}  # fmt: skip
        per_factor = rows.groupby("kl_factor")["value"]
        assert sorted(bars) == sorted(per_factor.groups)  # an error bar at every factor
        for factor, values in per_factor:
            low, high = bars[factor]
            assert values.min() - 1e-12 <= low < high <= values.max() + 1e-12
            if len(seeds) < 3:
                assert (low, high) == pytest.approx((values.min(), values.max()))
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert f"mean over seeds, {interval}" in labels
        assert f"{len(seeds)} seeds" in ax.get_title()


def test_latent2d_draws_every_trajectory_with_rising_alpha(latent, tmp_path):
    salute = latent[latent["action"] == "A038"].sort_values(["model", "sample_id", "frame"])
    fig = ae.fig_latent2d(salute)
    axes = [a for a in fig.axes if any(isinstance(c, LineCollection) for c in a.collections)]
    assert len(axes) == 3
    assert [a.get_title() for a in axes] == ["Linear AE", "LSTM AE", "LSTM VAE"]
    rows = latent[(latent["action"] == "A038") & (latent["model"] == "lstm")]
    lc = next(c for c in axes[1].collections if isinstance(c, LineCollection))
    segments = lc.get_segments()
    assert len(segments) == 30 * 7
    first = rows[rows["sample_id"] == "S000"].sort_values("frame")[["z0", "z1"]].to_numpy()
    np.testing.assert_allclose(np.array(segments[:7])[:, 0], first[:-1])
    alphas = lc.get_colors()[:7, 3]
    assert alphas[0] == pytest.approx(0.1) and alphas[-1] == pytest.approx(1.0)
    assert np.all(np.diff(alphas) > 0)
    assert "salute (A038)" in fig.get_suptitle()
    path = tmp_path / "fig4_6.png"
    plots.save_figure(fig, path)
    assert path.exists() and path.stat().st_size > 0


def test_init_state_per_frame_lines(grid_init, tmp_path):
    models = RECURRENT_DECODERS
    fig = ae.fig_init_state(metric(grid_init, "mse_frame", models),
                            metric(grid_init, "mse_first", models))  # fmt: skip
    axes = [a for a in fig.axes if a.lines]
    assert [a.get_title().split("\n")[0] for a in axes] == ["RNN AE", "LSTM AE", "LSTM VAE"]
    frames = grid_init[(grid_init["metric"] == "mse_frame") & (grid_init["model"] == "rnn")]
    # random (the thesis' state, the main setting) first, then zeros and learned
    for state, line in zip(("random", "zeros", "learned"), axes[0].lines[:3], strict=True):
        expected = frames[frames["init_state"] == state].groupby("frame")["value"].mean()
        np.testing.assert_allclose(line.get_ydata(), expected.to_numpy())
    assert all(a.get_yscale() == "log" for a in axes)
    first = grid_init[(grid_init["metric"] == "mse_first") & (grid_init["model"] == "rnn")]
    means = first.groupby("init_state")["value"].mean()
    gap = ", ".join(f"{s} {means[s]:.2g}" for s in ("random", "zeros", "learned"))
    assert axes[0].get_title().endswith("\n" + gap)
    assert "(mse_first)" in axes[0].get_title()
    labels = [t.get_text() for t in axes[0].get_legend().get_texts()]
    assert labels == ["random", "zeros", "learned"]
    # without mse_first rows of every state the gap is that of the first frames
    no_random = metric(grid_init, "mse_first", models)
    fig = ae.fig_init_state(metric(grid_init, "mse_frame", models),
                            no_random[no_random["init_state"] != "random"])  # fmt: skip
    assert f"frames 0-{ae.FIRST_FRAMES - 1}" in fig.axes[0].get_title()
    path = tmp_path / "fig_init_state.png"
    plots.save_figure(fig, path)
    assert path.exists() and path.stat().st_size > 0


def test_mixed_settings_raise(grid_latent_hidden, grid_kl):
    # a KL figure given runs of two latent sizes would silently average them
    other = grid_kl.assign(latent=8)
    with pytest.raises(ValueError, match="latent"):
        ae.fig_kl(metric(pd.concat([grid_kl, other]), "mse", ["lstm_vae"]), "lstm_vae")
    with pytest.raises(ValueError, match="batch_size"):
        mixed = pd.concat([grid_latent_hidden, grid_latent_hidden.assign(batch_size=40)])
        ae.fig4_2_latent_hidden(metric(mixed, "mse"))


def test_main_seeds_shows_every_seed_and_the_mean(grid_latent_hidden, tmp_path):
    main = grid_latent_hidden[
        (grid_latent_hidden["latent"] == 16) & (grid_latent_hidden["hidden"] == 60)
    ]
    fig = ae.fig_main_seeds(metric(main, "mse"))
    (ax,) = fig.axes
    mse = main[main["metric"] == "mse"]
    dots = np.concatenate([c.get_offsets()[:, 1] for c in ax.collections])
    np.testing.assert_allclose(np.sort(dots), np.sort(mse["value"].to_numpy()))
    order = [model_label(m) for m in MODEL_NAMES]
    means = mse.groupby("model")["value"].mean().rename(model_label).reindex(order)
    drawn = [line.get_ydata() for line in ax.lines if len(line.get_ydata()) == len(order)]
    assert any(np.allclose(y, means.to_numpy()) for y in drawn)
    plots.save_figure(fig, tmp_path / "seeds.png")
    assert (tmp_path / "seeds.png").stat().st_size > 0
    with pytest.raises(ValueError, match=r"mix several values of \['hidden', 'latent'\]"):
        ae.fig_main_seeds(metric(grid_latent_hidden, "mse"))
