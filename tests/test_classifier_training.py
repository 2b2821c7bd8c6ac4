"""Training of the evaluation action classifier (:mod:`aepromp.classifier_training`): early
stopping on held-out motion, label smoothing, determinism, the accuracy table and bad input."""

from __future__ import annotations

import logging

import numpy as np
import pytest
import torch

from aepromp.classifier_training import (
    Labelled,
    accuracy_rows,
    train_action_classifier,
    train_classifier,
)
from aepromp.models.classifier import ClassifierConfig, classifier_features, predicted_labels
from aepromp.train import TrainConfig
from model_helpers import ACTIONS
from model_helpers import SMALL as CLASSIFIER_SMALL

T = 20


@pytest.fixture
def one_thread():
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def sinusoids(per_class: int, seed: int, noise: float = 0.1) -> Labelled:
    """Class k: sinusoids of frequency k + 1 (random phase, amplitude 1) on the first 6
    coordinates; noise (sd ``noise``) on all 75."""
    rng = np.random.default_rng(seed)
    labels = np.repeat(np.arange(len(ACTIONS)), per_class)
    phase = rng.uniform(0, 2 * np.pi, (len(labels), 1, 1))
    t = np.arange(T)[None, :, None] / T
    x = noise * rng.standard_normal((len(labels), T, 75))
    x[:, :, :6] += np.sin(2 * np.pi * (labels[:, None, None] + 1) * t + phase)
    return Labelled(x.astype(np.float32), labels)


@pytest.fixture(scope="module")
def labelled() -> Labelled:
    return sinusoids(per_class=20, seed=0)


@pytest.fixture(scope="module")
def held_out() -> Labelled:
    return sinusoids(per_class=6, seed=5)


def fit_classifier(data, validation, seed=0, epochs=3, patience=50, smoothing=0.0, **config):
    cfg = TrainConfig(epochs=epochs, lr=1e-2, batch_size=10, seed=seed, threads=1)
    model = ClassifierConfig(ACTIONS, **{**CLASSIFIER_SMALL, **config})
    return train_classifier(model, cfg, data, validation, patience=patience,
                            label_smoothing=smoothing, progress=False)  # fmt: skip


def with_nan(x: np.ndarray) -> np.ndarray:
    x = x.copy()
    x[3, 4, 5] = np.nan
    return x


@pytest.mark.usefixtures("one_thread")
def test_classifier_same_seed_same_result_different_seed_different(labelled, held_out, caplog):
    with caplog.at_level(logging.INFO, logger="aepromp.train"):
        runs = [fit_classifier(labelled, held_out, seed=seed) for seed in (0, 0, 1)]
    assert sum("val_loss" in r.getMessage() for r in caplog.records) == 9
    history = runs[0].history
    assert list(history.columns) == ["epoch", "train_loss", "val_loss", "val_accuracy", "seconds",
                                     "best_epoch"]  # fmt: skip
    assert history["epoch"].tolist() == [1, 2, 3]
    assert history["val_accuracy"].between(0, 1).all()
    assert runs[0].history["train_loss"].tolist() == runs[1].history["train_loss"].tolist()
    same = zip(*(run.model.state_dict().values() for run in runs[:2]), strict=True)
    assert all(torch.equal(u, v) for u, v in same)
    assert runs[0].history["train_loss"].tolist() != runs[2].history["train_loss"].tolist()
    assert not runs[0].model.training


@pytest.mark.usefixtures("one_thread")
def test_the_validation_columns_are_the_kept_models_loss_and_accuracy(labelled, held_out):
    result = fit_classifier(labelled, held_out, epochs=6)
    best = result.history["best_epoch"].iloc[0]
    row = result.history.set_index("epoch").loc[best]
    assert row["val_loss"] == result.history["val_loss"].min()
    hits = predicted_labels(result.model, held_out.x) == held_out.y
    assert row["val_accuracy"] == pytest.approx(hits.mean())
    with torch.no_grad():
        logits = result.model(torch.as_tensor(held_out.x))
    loss = torch.nn.functional.cross_entropy(logits, torch.as_tensor(held_out.y))
    assert row["val_loss"] == pytest.approx(float(loss), rel=1e-5)


@pytest.mark.usefixtures("one_thread")
def test_training_stops_when_the_validation_loss_stops_falling(labelled):
    # validation labels that contradict the training labels: the held-out loss rises as
    # the classifier learns, so the first epoch stays the best and training stops at 1 + 2
    contradicting = Labelled(labelled.x, (labelled.y + 1) % len(ACTIONS))
    result = fit_classifier(labelled, contradicting, epochs=30, patience=2)
    assert result.history["epoch"].max() < 30
    assert result.history["epoch"].max() == result.history["best_epoch"].iloc[0] + 2


@pytest.mark.usefixtures("one_thread")
def test_label_smoothing_keeps_the_features_from_saturating(labelled, held_out):
    hard = fit_classifier(labelled, held_out, epochs=25, smoothing=0.0)
    smooth = fit_classifier(labelled, held_out, epochs=25, smoothing=0.3)
    for result in (hard, smooth):
        accuracy = np.mean(predicted_labels(result.model, held_out.x) == held_out.y)
        assert accuracy >= 0.8, accuracy  # chance: 1/3
    saturation = [np.abs(classifier_features(r.model, labelled.x)).mean() for r in (hard, smooth)]
    assert saturation[1] < saturation[0], saturation


@pytest.mark.usefixtures("one_thread")
def test_dropout_changes_training_but_not_evaluation(labelled, held_out):
    result = fit_classifier(labelled, held_out, epochs=2, layers=2, dropout=0.5)
    assert result.model.rnn.dropout == 0.5
    first = classifier_features(result.model, labelled.x)
    assert np.array_equal(first, classifier_features(result.model, labelled.x))
    plain = fit_classifier(labelled, held_out, epochs=2, layers=2)
    assert plain.history["train_loss"].tolist() != result.history["train_loss"].tolist()


@pytest.mark.usefixtures("one_thread")
@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: Labelled(d.x, d.y[:-1]), r"labels must be an \(60,\) array, one per trajectory"),
        (lambda d: Labelled(d.x, d.y[:, None]), r"labels must be an \(60,\) array"),
        (lambda d: Labelled(d.x, np.where(d.y == 2, 3, d.y)),
         r"labels must lie in \[0, 3\), got .* \[0, 3\]"),
        (lambda d: Labelled(d.x, d.y - 1), r"labels must lie in \[0, 3\)"),
        (lambda d: Labelled(d.x, d.y.astype(float)), "labels must be integer class indices"),
        (lambda d: Labelled(d.x[..., :74], d.y), r"fit must be an \(N, T, 75\) array"),
        (lambda d: Labelled(d.x[0], d.y), r"fit must be an \(N, T, 75\) array"),
        (lambda d: Labelled(with_nan(d.x), d.y), "fit trajectories must be finite"),
    ],
)  # fmt: skip
def test_bad_classifier_input_raises(labelled, held_out, change, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        fit_classifier(change(labelled), held_out, epochs=1)


def test_bad_settings_raise(labelled, held_out) -> None:
    with pytest.raises(ValueError, match=r"label_smoothing must be in \[0, 1\), got 1.0"):
        fit_classifier(labelled, held_out, epochs=1, smoothing=1.0)
    with pytest.raises(ValueError, match="dropout must be in .* with 1 layer"):
        ClassifierConfig(ACTIONS, layers=1, dropout=0.2)
    with pytest.raises(ValueError, match="validation trajectories must be finite"):
        fit_classifier(labelled, Labelled(with_nan(held_out.x), held_out.y), epochs=1)


def by_action(data: Labelled) -> dict[str, np.ndarray]:
    return {action: data.x[data.y == i] for i, action in enumerate(ACTIONS)}


@pytest.mark.usefixtures("one_thread")
def test_the_action_classifier_of_the_config_section_and_its_accuracy_rows(labelled, held_out):
    settings = {**CLASSIFIER_SMALL, "dropout": 0.0, "velocity_scale": 0, "max_epochs": 4,
                "patience": 2, "label_smoothing": 0.1, "lr": 1e-2, "batch_size": 10,
                "seed": 0}  # fmt: skip
    parts = {"fit": by_action(labelled), "validation": by_action(held_out),
             "test": by_action(sinusoids(per_class=4, seed=9))}  # fmt: skip
    result = train_action_classifier(parts, settings)
    assert result.model.config.actions == ACTIONS
    rows = accuracy_rows(result.model, parts).set_index(["part", "metric"])
    test = sinusoids(per_class=4, seed=9)
    hits = predicted_labels(result.model, test.x) == test.y
    assert rows.loc[("test", "accuracy"), "value"] == pytest.approx(hits.mean())
    assert rows.loc[("test", "accuracy"), "n"] == 12
    saturated = np.abs(classifier_features(result.model, test.x)) > 0.99
    assert rows.loc[("test", "saturated"), "value"] == pytest.approx(saturated.mean())
    with pytest.raises(ValueError, match=r"actions \['A999'\] are not classes"):
        accuracy_rows(result.model, {"test": {"A999": test.x}})
