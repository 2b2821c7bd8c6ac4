"""Early stopping on a validation error (:mod:`aepromp.early_stopping`)."""

from __future__ import annotations

import math

import pytest
import torch

from aepromp.early_stopping import EarlyStopping, fit_early_stopping


def scripted(errors: list[float], stopping: EarlyStopping):
    """Fit a one-weight model whose epoch ``e`` sets the weight to ``e`` and whose validation
    error after epoch ``e`` is ``errors[e - 1]``; returns the history and the final weight."""
    model = torch.nn.Linear(1, 1, bias=False)
    torch.nn.init.constant_(model.weight, -1.0)
    epoch = iter(range(1, len(errors) + 1))

    def train_epoch() -> float:
        with torch.no_grad():
            model.weight.fill_(float(next(epoch)))
        return 10.0 * model.weight.item()

    def validation_error() -> float:
        return errors[int(model.weight.item()) - 1]

    history = fit_early_stopping(model, train_epoch, validation_error, stopping, desc="t",
                                 progress=False)  # fmt: skip
    return history, model.weight.item()


def test_training_stops_patience_epochs_after_the_best_and_keeps_its_weights() -> None:
    # best at epoch 3; epoch 6 only equals it (no improvement); stop after 3 + 3 epochs
    errors = [5.0, 3.0, 2.0, 2.5, 4.0, 2.0, 1.0, 0.5]
    history, weight = scripted(errors, EarlyStopping(max_epochs=20, patience=3))
    assert history["epoch"].tolist() == [1, 2, 3, 4, 5, 6]
    assert history["val_mse"].tolist() == errors[:6]
    assert history["train_mse"].tolist() == [10.0 * e for e in range(1, 7)]
    assert (history["best_epoch"] == 3).all() and weight == 3.0
    assert list(history.columns) == ["epoch", "train_mse", "val_mse", "seconds", "best_epoch"]


def test_max_epochs_caps_a_still_improving_run() -> None:
    history, weight = scripted([5.0, 4.0, 3.0, 2.0, 1.0], EarlyStopping(4, patience=2))
    assert len(history) == 4 and (history["best_epoch"] == 4).all() and weight == 4.0


def test_a_never_finite_validation_error_keeps_the_initial_weights(caplog) -> None:
    history, weight = scripted([math.nan] * 5, EarlyStopping(10, patience=2))
    assert len(history) == 2 and (history["best_epoch"] == 0).all() and weight == -1.0
    assert "no epoch gave a finite validation error" in caplog.text


@pytest.mark.parametrize("field", ["max_epochs", "patience"])
def test_the_settings_must_be_positive_integers(field: str) -> None:
    with pytest.raises(ValueError, match=field):
        EarlyStopping(**{"max_epochs": 5, "patience": 2, field: 0})
