"""The training loop and the evaluation metrics of the autoencoders (section 4.3)."""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp.models import AEConfig, Autoencoder, build_autoencoder, load_model, save_model
from aepromp.skeleton import JOINT_NAMES
from aepromp.train import HISTORY_COLUMNS, TrainConfig, evaluate, train_autoencoder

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


def test_same_seed_same_result_different_seed_different(data) -> None:
    train, test = data
    model_cfg = AEConfig("lstm_vae", **SMALL)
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
    monkeypatch.setattr(model, "reconstruct", lambda x: torch.as_tensor(recon))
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


def test_evaluate_uses_deterministic_reconstruction(data) -> None:
    _, test = data
    torch.manual_seed(0)
    model = build_autoencoder(AEConfig("lstm_vae", **SMALL))
    with torch.no_grad():
        recon = model.decode(model.encode(test)).numpy()
    table = evaluate(model, test)
    mse = table.loc[table["metric"] == "mse", "value"].item()
    np.testing.assert_allclose(mse, ((recon.astype(np.float64) - test) ** 2).mean(), rtol=1e-6)
    pd.testing.assert_frame_equal(table, evaluate(model, test))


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
    save_model(result.model, tmp_path)
    assert load_model(tmp_path).config == AEConfig("lstm", **SMALL)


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


def test_unknown_model_raises() -> None:
    with pytest.raises(ValueError, match="model"):
        AEConfig("transformer")
