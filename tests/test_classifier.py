"""The GRU action classifier of Action2Motion / ACTOR and its training."""

from __future__ import annotations

import json
import logging
import time

import numpy as np
import pytest
import torch

from aepromp.models.classifier import (
    ActionClassifier,
    ClassifierConfig,
    build_classifier,
    classifier_features,
    load_classifier,
    predicted_labels,
    save_classifier,
)
from aepromp.train import TrainConfig, train_classifier

ACTIONS = ("A001", "A007", "A023")
T = 20
#: Small enough to train in about a second on one thread.
SMALL = {"hidden": 16, "layers": 2, "features": 8}


@pytest.fixture(autouse=True)
def one_thread():
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def sinusoids(per_class: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Class k: sinusoids of frequency k + 1 (random phase, amplitude 1) on the first 6
    coordinates; noise (sd 0.1) on all 75."""
    rng = np.random.default_rng(seed)
    labels = np.repeat(np.arange(len(ACTIONS)), per_class)
    phase = rng.uniform(0, 2 * np.pi, (len(labels), 1, 1))
    t = np.arange(T)[None, :, None] / T
    x = 0.1 * rng.standard_normal((len(labels), T, 75))
    x[:, :, :6] += np.sin(2 * np.pi * (labels[:, None, None] + 1) * t + phase)
    return x.astype(np.float32), labels


@pytest.fixture(scope="module")
def data() -> tuple[np.ndarray, np.ndarray]:
    return sinusoids(per_class=20, seed=0)


def fit(data, seed: int = 0, epochs: int = 3):
    x, y = data
    cfg = TrainConfig(epochs=epochs, lr=1e-2, batch_size=10, seed=seed, threads=1)
    return train_classifier(ClassifierConfig(ACTIONS, **SMALL), cfg, x, y, progress=False)


def with_nan(x: np.ndarray) -> np.ndarray:
    x = x.copy()
    x[3, 4, 5] = np.nan
    return x


# ------------------------------------------------------------------------------ the model


def test_default_architecture_and_shapes() -> None:
    config = ClassifierConfig(list(ACTIONS))
    assert config.actions == ACTIONS and config.n_classes == 3
    assert (config.n_input, config.hidden, config.layers, config.features) == (75, 128, 2, 30)
    model = build_classifier(config)
    assert isinstance(model, ActionClassifier) and model.config is config
    assert (model.rnn.input_size, model.rnn.hidden_size, model.rnn.num_layers) == (75, 128, 2)
    x = torch.randn(4, 7, 75)
    assert model.features(x).shape == (4, 30)
    assert model(x).shape == (4, 3)


def test_features_are_tanh_bounded_and_logits_are_their_linear_map() -> None:
    model = build_classifier(ClassifierConfig(ACTIONS, **SMALL))
    with torch.no_grad():
        model.embed.weight.mul_(100.0)  # saturate the tanh
        x = 10 * torch.randn(16, 5, 75)
        features = model.features(x)
        assert features.abs().max() <= 1 and features.abs().max() > 0.99
        torch.testing.assert_close(model(x), model.head(features))


def test_numpy_helpers_match_the_module_in_chunks() -> None:
    model = build_classifier(ClassifierConfig(ACTIONS, **SMALL)).train()
    x = np.random.default_rng(1).standard_normal((7, 6, 75))
    features = classifier_features(model, x, chunk=3)
    assert features.shape == (7, 8) and features.dtype == np.float64
    assert np.all(np.abs(features) < 1)
    with torch.no_grad():
        logits = model(torch.as_tensor(x, dtype=torch.float32))
        np.testing.assert_allclose(features, model.features(torch.as_tensor(x).float()), atol=1e-6)
    labels = predicted_labels(model, x, chunk=2)
    assert labels.dtype == np.int64
    np.testing.assert_array_equal(labels, logits.argmax(dim=1).numpy())
    assert model.training  # mode restored
    with pytest.raises(ValueError, match=r"joints must be a non-empty \(N, T, 75\) array"):
        predicted_labels(model, x[..., :74])
    with pytest.raises(ValueError, match="joints must be a non-empty"):
        classifier_features(model, x[:0])


def test_save_load_round_trip(tmp_path) -> None:
    model = build_classifier(ClassifierConfig(ACTIONS, **SMALL))
    save_classifier(model, tmp_path / "clf")
    assert json.loads((tmp_path / "clf/model.json").read_text())["actions"] == list(ACTIONS)
    loaded = load_classifier(tmp_path / "clf")
    assert loaded.config == model.config and not loaded.training
    x = torch.randn(5, 9, 75)
    with torch.no_grad():
        assert torch.equal(loaded(x), model(x))
        assert torch.equal(loaded.features(x), model.features(x))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"actions": ("A001",)}, "at least 2 classes"),
        ({"actions": ("A001", "A001")}, "unique"),
        ({"actions": "A001A007"}, "sequence of class names"),
        ({"actions": ("A001", 7)}, "non-empty strings"),
        ({"actions": ACTIONS, "hidden": 0}, "hidden must be a positive integer"),
        ({"actions": ACTIONS, "features": 2.5}, "features must be a positive integer"),
    ],
)
def test_bad_config_raises(kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        ClassifierConfig(**kwargs)


def test_numpy_integers_are_stored_as_int() -> None:
    config = ClassifierConfig(ACTIONS, hidden=np.int64(8))
    assert type(config.hidden) is int


# ------------------------------------------------------------------------------ training


def test_same_seed_same_result_different_seed_different(data, caplog) -> None:
    with caplog.at_level(logging.INFO, logger="aepromp.train"):
        runs = [fit(data, seed=seed) for seed in (0, 0, 1)]
    assert sum("train_accuracy" in r.getMessage() for r in caplog.records) == 9
    history = runs[0].history
    assert list(history.columns) == ["epoch", "train_loss", "train_accuracy", "seconds"]
    assert history["epoch"].tolist() == [1, 2, 3]
    assert history["train_accuracy"].between(0, 1).all()
    assert runs[0].history["train_loss"].tolist() == runs[1].history["train_loss"].tolist()
    same = zip(*(run.model.state_dict().values() for run in runs[:2]), strict=True)
    assert all(torch.equal(u, v) for u, v in same)
    assert runs[0].history["train_loss"].tolist() != runs[2].history["train_loss"].tolist()
    first, other = runs[0].model.state_dict(), runs[2].model.state_dict()
    assert not torch.equal(first["embed.weight"], other["embed.weight"])
    metrics = runs[0].metrics
    assert metrics["metric"].tolist() == ["train_accuracy", "seconds"]
    assert metrics["frame"].isna().all() and metrics["joint"].isna().all()
    x, y = data
    accuracy = np.mean(predicted_labels(runs[0].model, x) == y)
    assert metrics["value"].iloc[0] == pytest.approx(accuracy)
    assert metrics["value"].iloc[1] == pytest.approx(runs[0].seconds)
    assert not runs[0].model.training


def test_learns_a_tiny_problem_well_above_chance(data) -> None:
    tic = time.perf_counter()
    result = fit(data, epochs=25)
    seconds = time.perf_counter() - tic
    test_x, test_y = sinusoids(per_class=10, seed=1)
    accuracy = np.mean(predicted_labels(result.model, test_x) == test_y)
    assert accuracy >= 0.8, accuracy  # chance: 1/3
    assert result.history["train_loss"].iloc[-1] < 0.5 * result.history["train_loss"].iloc[0]
    assert seconds < 30, seconds


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda x, y: (x, y[:-1]), r"labels must be an \(60,\) array, one per trajectory"),
        (lambda x, y: (x, y[:, None]), r"labels must be an \(60,\) array"),
        (lambda x, y: (x, np.where(y == 2, 3, y)), r"labels must lie in \[0, 3\), got .* \[0, 3\]"),
        (lambda x, y: (x, y - 1), r"labels must lie in \[0, 3\)"),
        (lambda x, y: (x, y.astype(float)), "labels must be integer class indices"),
        (lambda x, y: (x[..., :74], y), r"trajectories must be an \(N, T, 75\) array"),
        (lambda x, y: (x[0], y), r"trajectories must be an \(N, T, 75\) array"),
        (lambda x, y: (with_nan(x), y), "trajectories must be finite"),
    ],
)
def test_bad_input_raises(data, change, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        fit(change(*data), epochs=1)
