"""Training (:mod:`aepromp.train`): the loop and the evaluation metrics of the autoencoders
(section 4.3) and the learned baselines (of prediction, and the action-conditioned one of
generation)."""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp.ae_runs import train_ae_run
from aepromp.baseline_training import train_baseline, train_latent_baseline
from aepromp.models.autoencoders import (
    AEConfig,
    Autoencoder,
    build_autoencoder,
    load_model,
    save_model,
)
from aepromp.models.baselines import BaselineConfig
from aepromp.skeleton import JOINT_NAMES
from aepromp.spaces import decode_generator
from aepromp.train import (
    HISTORY_COLUMNS,
    TrainConfig,
    evaluate,
    train_autoencoder,
)

T = 20
SMALL = {"latent": 4, "hidden": 16}
FAST = TrainConfig(epochs=2, lr=1e-2, batch_size=4, seq_len=T)


def smooth_data(n: int, seed: int) -> np.ndarray:
    """Learnable trajectories: a fixed pose plus 3 smooth signals through a fixed 75 x 3 map."""
    basis = np.random.default_rng(42).normal(scale=0.1, size=(3, 75))
    pose = np.random.default_rng(43).normal(scale=0.3, size=75)
    rng = np.random.default_rng(seed)
    t = np.linspace(0.0, 1.0, T)[None, :, None]
    freq = rng.uniform(0.5, 1.5, size=(n, 1, 3))
    phase = rng.uniform(0.0, 2.0 * np.pi, size=(n, 1, 3))
    signals = np.sin(2.0 * np.pi * freq * t + phase)
    return (pose + signals @ basis).astype(np.float32)


@pytest.fixture(scope="module")
def data() -> tuple[np.ndarray, np.ndarray]:
    return smooth_data(12, seed=0), smooth_data(6, seed=1)


@pytest.mark.parametrize("model", ["linear", "lstm", "lstm_vae"])
def test_training_lowers_the_loss(model: str, data) -> None:
    train, test = data
    cfg = TrainConfig(epochs=8, lr=1e-2, batch_size=4, seq_len=T)
    result = train_autoencoder(AEConfig(model, **SMALL), cfg, train, test, progress=False)
    history = result.history
    assert list(history.columns) == list(HISTORY_COLUMNS)
    assert history["epoch"].tolist() == list(range(1, 9))
    assert history["train_loss"].iloc[-1] < 0.5 * history["train_loss"].iloc[0]
    assert history["test_mse"].iloc[-1] < history["test_mse"].iloc[0]
    assert (history["seconds"] > 0).all()
    assert not result.model.training


@pytest.mark.parametrize("model", ["lstm_vae", "rnn"])  # both from the random state
def test_the_test_mse_every_few_epochs_leaves_the_training_unchanged(model: str, data) -> None:
    train, test = data
    cfg = TrainConfig(epochs=8, lr=1e-2, batch_size=4, seq_len=T, seed=2)
    every, sparse = (
        train_autoencoder(
            AEConfig(model, **SMALL), cfg, train, test, test_every=n, progress=False
        )  # fmt: skip
        for n in (1, 3)
    )
    tested = sparse.history["test_mse"].notna()
    assert sparse.history["epoch"][tested].tolist() == [3, 6, 8]  # and the last epoch
    np.testing.assert_array_equal(sparse.history["test_mse"][tested],
                                  every.history["test_mse"][tested])  # fmt: skip
    keep = every.metrics["metric"] != "seconds"
    pd.testing.assert_frame_equal(every.metrics[keep], sparse.metrics[keep])
    weights = [run.model.state_dict().values() for run in (every, sparse)]
    assert all(torch.equal(a, b) for a, b in zip(*weights, strict=True))
    assert sparse.seconds == pytest.approx(sparse.history["seconds"].sum())
    with pytest.raises(ValueError, match="test_every"):
        train_autoencoder(AEConfig(model, **SMALL), cfg, train, test, test_every=0)


def test_train_ae_run_names_missing_settings(data) -> None:
    run = {"model": "linear", "latent": 4, "hidden": 16, "batch_size": 4, "seq_len": T,
           "kl_factor": 0.0, "init_state": "zeros", "seed": 0}  # fmt: skip
    with pytest.raises(ValueError, match=r"lack \['test_every'\]"):
        train_ae_run(run, {"epochs": 1, "lr": 0.01}, *data)


@pytest.mark.parametrize("model", ["lstm_vae", "rnn"])  # both from the random state
def test_same_seed_same_result_different_seed_different(model: str, data) -> None:
    train, test = data
    model_cfg = AEConfig(model, **SMALL)
    assert model_cfg.init_state == "random"
    runs = [
        train_autoencoder(
            model_cfg, TrainConfig(epochs=2, batch_size=4, seq_len=8, seed=s), train, test
        )
        for s in (0, 0, 1)
    ]
    keep = runs[0].metrics["metric"] != "seconds"
    pd.testing.assert_frame_equal(runs[0].metrics[keep], runs[1].metrics[keep])
    pd.testing.assert_frame_equal(
        runs[0].history.drop(columns="seconds"), runs[1].history.drop(columns="seconds")
    )
    weights = [run.model.state_dict().values() for run in runs[:2]]
    assert all(torch.equal(a, b) for a, b in zip(*weights, strict=True))
    assert not np.allclose(runs[0].metrics["value"][keep], runs[2].metrics["value"][keep])


def test_random_crops_when_seq_len_is_shorter(data, monkeypatch) -> None:
    train, test = data
    seen: list[torch.Tensor] = []
    original = Autoencoder.loss

    def spy(self, x, kl_factor=0.0):
        seen.append(torch.as_tensor(x).clone())
        return original(self, x, kl_factor)

    monkeypatch.setattr(Autoencoder, "loss", spy)
    cfg = TrainConfig(epochs=2, lr=1e-2, batch_size=5, seq_len=8)
    result = train_autoencoder(AEConfig("rnn", **SMALL), cfg, train, test, progress=False)
    assert [len(b) for b in seen] == [5, 5, 2] * 2
    windows = {
        (i, s): torch.as_tensor(train[i, s : s + 8])
        for i in range(len(train))
        for s in range(T - 7)
    }
    starts, rows = set(), set()
    for sample in torch.cat(seen):
        assert sample.shape == (8, 75)
        match = [key for key, w in windows.items() if torch.equal(w, sample)]
        assert len(match) == 1
        rows.add(match[0][0])
        starts.add(match[0][1])
    assert rows == set(range(len(train)))
    assert len(starts) > 3
    frames = result.metrics.loc[result.metrics["metric"] == "mse_frame", "frame"]
    assert frames.tolist() == list(range(T))


def test_evaluate_metric_definitions(data, monkeypatch) -> None:
    _, test = data
    torch.manual_seed(0)
    model = build_autoencoder(AEConfig("linear", **SMALL))
    noise = np.random.default_rng(7).normal(scale=0.01, size=test.shape)
    noise *= np.linspace(2.0, 1.0, T)[None, :, None]
    recon = (test + noise).astype(np.float32)
    monkeypatch.setattr(model, "reconstruct", lambda x, generator: torch.as_tensor(recon))
    table = evaluate(model, test, n_first=3)
    err = (recon.astype(np.float64) - test) ** 2

    assert list(table.columns) == ["metric", "frame", "joint", "value"]
    assert table["frame"].dtype == "Int64"
    assert table["joint"].dtype == "string"

    def scalar(metric: str) -> float:
        rows = table[(table["metric"] == metric) & table["joint"].isna()]
        assert len(rows) == 1 and rows["frame"].isna().all()
        return float(rows["value"].iloc[0])

    np.testing.assert_allclose(scalar("mse"), err.mean(), rtol=1e-12)
    np.testing.assert_allclose(scalar("mse_first"), err[:, :3].mean(), rtol=1e-12)
    np.testing.assert_allclose(scalar("mse_rest"), err[:, 3:].mean(), rtol=1e-12)

    joints = table[(table["metric"] == "rmse_mm") & table["joint"].notna()]
    assert len(table[table["metric"] == "rmse_mm"]) == len(JOINT_NAMES) + 1
    assert joints["joint"].tolist() == list(JOINT_NAMES)
    by_joint = 1000 * np.sqrt(err.reshape(*test.shape[:2], 25, 3).mean(axis=(0, 1, 3)))
    np.testing.assert_allclose(joints["value"], by_joint, rtol=1e-12)
    np.testing.assert_allclose(scalar("rmse_mm"), by_joint.mean(), rtol=1e-12)

    frames = table[table["metric"] == "mse_frame"]
    assert frames["frame"].tolist() == list(range(T))
    assert frames["joint"].isna().all()
    np.testing.assert_allclose(frames["value"], err.mean(axis=(0, 2)), rtol=1e-12)
    assert scalar("decode_spread") == 0.0  # a linear decoder draws nothing


@pytest.mark.parametrize("seed", [0, 3])
def test_evaluate_uses_deterministic_reconstruction(data, seed: int) -> None:
    _, test = data
    torch.manual_seed(0)
    model = build_autoencoder(AEConfig("lstm_vae", **SMALL))
    with torch.no_grad():  # the random state of the space's decoding of the run's seed
        recon = model.decode(model.encode(test), decode_generator(seed, "lstm_vae")).numpy()
    table = evaluate(model, test, seed=seed)
    mse = table.loc[table["metric"] == "mse", "value"].item()
    np.testing.assert_allclose(mse, ((recon.astype(np.float64) - test) ** 2).mean(), rtol=1e-6)
    pd.testing.assert_frame_equal(table, evaluate(model, test, seed=seed))
    assert not table["value"].equals(evaluate(model, test, seed=seed + 1)["value"])


@pytest.mark.parametrize(
    ("model", "init_state"),
    [("rnn", "random"), ("lstm", "random"), ("lstm_vae", "random"), ("rnn", "zeros"),
     ("lstm", "learned"), ("linear", "zeros"), ("lstm_ae_linear", "zeros")],
)  # fmt: skip
def test_decode_spread_is_zero_without_a_random_state(data, model: str, init_state: str) -> None:
    _, test = data
    torch.manual_seed(0)
    ae = build_autoencoder(AEConfig(model, init_state=init_state, **SMALL))
    table = evaluate(ae, test).set_index("metric")
    spread = table.loc["decode_spread"]
    assert pd.isna(spread["frame"]) and pd.isna(spread["joint"])
    if init_state == "random":  # thesis 4.4.7: two decodings differ (here by about 0.1 m)
        assert spread["value"] > 1e-3
    else:
        assert spread["value"] == 0.0


def test_result_metrics_and_logging(data, caplog) -> None:
    train, test = data
    with caplog.at_level(logging.INFO, logger="aepromp.train"):
        result = train_autoencoder(AEConfig("linear", **SMALL), FAST, train, test, progress=False)
    lines = [r.getMessage() for r in caplog.records if r.name == "aepromp.train"]
    assert [line.split(" train_loss")[0] for line in lines] == ["epoch 1/2", "epoch 2/2"]
    assert all("test_mse" in line for line in lines)
    metrics = result.metrics
    expected = evaluate(result.model, test)
    pd.testing.assert_frame_equal(metrics.iloc[: len(expected)], expected)
    extra = metrics.iloc[len(expected) :].set_index("metric")["value"]
    assert list(extra.index) == ["train_mse", "seconds"]
    train_mse = evaluate(result.model, train).set_index("metric").loc["mse", "value"]
    assert extra["train_mse"] == pytest.approx(train_mse)
    assert extra["seconds"] == pytest.approx(result.seconds)
    assert result.history["test_mse"].iloc[-1] == pytest.approx(expected["value"].iloc[0])


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"batch_size": 0}, "batch_size"),
        ({"epochs": 0}, "epochs"),
        ({"seq_len": 2.5}, "seq_len"),
        ({"threads": 0}, "threads"),
        ({"lr": 0.0}, "lr"),
        ({"kl_factor": -1.0}, "kl_factor"),
        ({"seed": 1.5}, "seed"),
    ],
)
def test_bad_train_config_raises_naming_field(kwargs: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        TrainConfig(**kwargs)


def test_numpy_scalars_are_accepted(data, tmp_path) -> None:
    train, test = data
    model_cfg = AEConfig("lstm", latent=np.int64(4), hidden=np.int64(16))
    train_cfg = TrainConfig(epochs=np.int64(1), batch_size=np.int64(4), seq_len=np.int64(T))
    assert type(model_cfg.latent) is int and type(train_cfg.epochs) is int
    result = train_autoencoder(model_cfg, train_cfg, train, test, progress=False)
    save_model(result.model, tmp_path / "model.pt")
    assert load_model(tmp_path / "model.pt").config == AEConfig("lstm", **SMALL)


@pytest.mark.parametrize(
    ("which", "field"),
    [("seq_len", "seq_len"), ("2d", "train"), ("features", "test"), ("list", "train")],
)
def test_invalid_inputs_raise(which: str, field: str, data) -> None:
    train, test = data
    cfg = TrainConfig(seq_len=T + 1 if which == "seq_len" else T)
    if which == "2d":
        train = train[0]
    elif which == "features":
        test = test[..., :74]
    elif which == "list":
        train = train.tolist()
    with pytest.raises(ValueError, match=field):
        train_autoencoder(AEConfig("linear", **SMALL), cfg, train, test, progress=False)


# ---------------------------------------------------------------- the learned baselines


def circles(n: int, seed: int) -> np.ndarray:
    """``n`` latent trajectories (20 frames, 2-d) on the unit circle from random phases."""
    t = np.linspace(0, 2 * np.pi, 20)
    phases = np.random.default_rng(seed).uniform(0, 2 * np.pi, size=(n, 1))
    return np.stack([np.sin(t + phases), np.cos(t + phases)], axis=-1).astype(np.float32)


def test_baseline_training_is_deterministic_for_a_seed_and_learns() -> None:
    latent, validation = circles(24, 7), circles(8, 8)
    config = BaselineConfig("lstm3lr", latent=2, hidden=16, layers=3)
    settings = TrainConfig(epochs=30, lr=0.01, batch_size=8, seq_len=20, seed=3)
    first, again = (
        train_baseline(config, settings, latent, validation, 5, progress=False) for _ in range(2)
    )
    for a, b in zip(first.model.state_dict().values(), again.model.state_dict().values(),
                    strict=True):  # fmt: skip
        assert torch.equal(a, b)
    pd.testing.assert_frame_equal(first.history.drop(columns="seconds"),
                                  again.history.drop(columns="seconds"))  # fmt: skip
    history = first.history
    assert history["val_mse"].min() < 0.2 * history["val_mse"].iloc[0]
    other = train_baseline(
        config, TrainConfig(epochs=1, seed=4, seq_len=20), latent, validation, 1, progress=False
    )
    assert not torch.equal(next(iter(other.model.state_dict().values())),
                           next(iter(first.model.state_dict().values())))  # fmt: skip


def test_baseline_training_stops_early_and_keeps_the_best_epoch() -> None:
    # a GRU trained at a high learning rate: the validation error stops improving long before
    # 200 epochs; the kept weights score the best epoch's validation MSE
    latent, validation = circles(16, 1), circles(8, 2)
    config = BaselineConfig("gru", latent=2, hidden=8, layers=1)
    settings = TrainConfig(epochs=200, lr=0.05, batch_size=8, seq_len=20, seed=0)
    result = train_baseline(config, settings, latent, validation, 3, progress=False)
    history = result.history
    best = int(history["best_epoch"].iloc[0])
    assert (history["best_epoch"] == best).all() and 1 <= best
    assert len(history) == best + 3 < 200
    assert history["val_mse"].idxmin() == best - 1
    assert history["val_mse"].iloc[best:].min() >= history["val_mse"].iloc[best - 1]
    kept = result.model.next_frame_mse(torch.as_tensor(validation))
    assert kept == pytest.approx(history["val_mse"].iloc[best - 1], rel=1e-6)
    assert result.metrics.set_index("metric").loc["val_mse", "value"] == pytest.approx(kept)
    capped = train_baseline(config, TrainConfig(epochs=2, lr=0.05, batch_size=8, seq_len=20),
                            latent, validation, 3, progress=False)  # fmt: skip
    assert len(capped.history) == 2


def turning(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """``n`` latent circles (:func:`circles`) and their class indices: class 0 turns one way,
    class 1 the other, from the same kind of first frames."""
    latent = circles(n, seed)
    labels = np.arange(n) % 2
    latent[labels == 1, :, 0] *= -1  # mirrored: the same first frames' x flipped
    return latent, labels


def test_the_conditioned_baseline_learns_to_turn_the_way_its_action_says() -> None:
    (latent, labels), (validation, held_out) = turning(32, 1), turning(8, 2)
    config = BaselineConfig("lstm3lr_action", latent=2, hidden=16, layers=3, actions=("a", "b"))
    settings = TrainConfig(epochs=40, lr=0.01, batch_size=8, seq_len=20, seed=0)
    result, again = (
        train_baseline(config, settings, latent, validation, 5, actions=labels,
                       validation_actions=held_out, progress=False)
        for _ in range(2)
    )  # fmt: skip
    for a, b in zip(result.model.state_dict().values(), again.model.state_dict().values(),
                    strict=True):  # fmt: skip
        assert torch.equal(a, b)
    first = torch.tensor([[[0.0, 1.0]]]).expand(2, 1, 2)  # the same first frame, both actions
    frames = result.model.predict(first, 4, actions=torch.tensor([0, 1])).numpy()
    # class 0 moves from (0, 1) towards +x (sin), class 1 towards -x
    assert frames[0, -1, 0] > 0.5 and frames[1, -1, 0] < -0.5
    with pytest.raises(ValueError, match="action-conditioned; give the class index"):
        train_baseline(config, settings, latent, validation, 5, progress=False)
    with pytest.raises(ValueError, match=r"validation_actions must be \(8,\) integer"):
        train_baseline(config, settings, latent, validation, 5, actions=labels,
                       validation_actions=held_out[:3], progress=False)  # fmt: skip
    with pytest.raises(ValueError, match=r"must lie in \[0, 2\)"):
        train_baseline(config, settings, latent, validation, 5, actions=labels + 1,
                       validation_actions=held_out, progress=False)  # fmt: skip
    plain = BaselineConfig("lstm3lr", latent=2, hidden=4, layers=1)
    with pytest.raises(ValueError, match="lstm3lr has no action input"):
        train_baseline(plain, settings, latent, validation, 5, actions=labels, progress=False)


def test_a_latent_baseline_conditioned_on_the_action_stores_the_sorted_training_actions(
    data,
) -> None:
    train, validation = data
    autoencoder = build_autoencoder(AEConfig("linear", latent=2, hidden=8))
    settings = {"lstm3lr_action": {"hidden": 4, "layers": 1}, "lstm3lr": {"hidden": 4, "layers": 1},
                "max_epochs": 2, "patience": 1, "lr": 0.01, "batch_size": 4}  # fmt: skip
    run = {"model": "linear", "latent": 2, "hidden": 8, "batch_size": 4, "seq_len": T,
           "kl_factor": 0.0, "init_state": "zeros", "seed": 0}  # fmt: skip
    fit_actions = np.array(["A038", "A007", "A023"] * 4)
    held_out = np.array(["A007", "A038"] * 3)
    result = train_latent_baseline("lstm3lr_action", autoencoder, train, validation, settings,
                                   run, train_actions=fit_actions,
                                   validation_actions=held_out)  # fmt: skip
    assert result.model.config.actions == ("A007", "A023", "A038")
    assert set(result.history["method"]) == {"lstm3lr_action"}
    with pytest.raises(ValueError, match="give train_actions and validation_actions"):
        train_latent_baseline("lstm3lr_action", autoencoder, train, validation, settings, run)
    with pytest.raises(ValueError, match="lstm3lr has no action input"):
        train_latent_baseline("lstm3lr", autoencoder, train, validation, settings, run,
                              train_actions=fit_actions,
                              validation_actions=held_out)  # fmt: skip
