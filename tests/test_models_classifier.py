"""The GRU action classifier of Action2Motion / ACTOR (:mod:`aepromp.models.classifier`; its
training: tests/test_train.py)."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from aepromp.models.classifier import (
    ActionClassifier,
    ClassifierConfig,
    build_classifier,
    classifier_features,
    feature_labels,
    load_classifier,
    predicted_labels,
    save_classifier,
)
from model_helpers import ACTIONS, SMALL


@pytest.fixture(autouse=True)
def one_thread():
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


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
    save_classifier(model, tmp_path / "clf" / "model.pt")
    assert json.loads((tmp_path / "clf/model.json").read_text())["actions"] == list(ACTIONS)
    loaded = load_classifier(tmp_path / "clf" / "model.pt")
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


def test_the_labels_of_the_features_are_the_predicted_labels() -> None:
    torch.manual_seed(3)
    model = build_classifier(ClassifierConfig(actions=ACTIONS, hidden=8, features=4))
    with torch.no_grad():
        model.head.weight.normal_(0.0, 5.0)  # weights that tell random features apart
    x = np.random.default_rng(0).normal(0, 1, (40, 12, 75)).astype(np.float32)
    np.testing.assert_array_equal(feature_labels(model, classifier_features(model, x)),
                                  predicted_labels(model, x))  # fmt: skip
    features = np.random.default_rng(1).uniform(-1, 1, (200, 4))
    weight, bias = (p.detach().numpy().astype(np.float64) for p in model.head.parameters())
    expected = np.argmax(features @ weight.T + bias, axis=1)
    assert len(set(expected.tolist())) == len(ACTIONS)
    np.testing.assert_array_equal(feature_labels(model, features), expected)


def test_with_a_velocity_scale_the_gru_reads_the_scaled_frame_differences_too() -> None:
    torch.manual_seed(0)
    model = build_classifier(ClassifierConfig(ACTIONS, hidden=8, features=4, velocity_scale=30))
    assert model.rnn.input_size == 150
    x = torch.as_tensor(np.random.default_rng(0).normal(0, 1, (3, 6, 75)), dtype=torch.float32)
    velocity = torch.zeros_like(x)
    velocity[:, 1:] = 30 * (x[:, 1:] - x[:, :-1])
    with torch.no_grad():
        _, state = model.rnn(torch.cat([x, velocity], dim=-1))
        expected = torch.tanh(model.embed(state[-1]))
        np.testing.assert_allclose(model.features(x).numpy(), expected.numpy(), rtol=1e-6)
    assert build_classifier(ClassifierConfig(ACTIONS, hidden=8)).rnn.input_size == 75
    with pytest.raises(ValueError, match="velocity_scale must be a number >= 0, got -1"):
        ClassifierConfig(ACTIONS, velocity_scale=-1)
