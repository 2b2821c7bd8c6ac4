"""Adversarial fine-tuning of the linear AE's decoder (:mod:`aepromp.adversarial`, thesis
section 6.1): what it changes, what it keeps, and that it is deterministic."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from aepromp.adversarial import AdversarialConfig, discriminator, fine_tune
from aepromp.ae_runs import train_ae_run
from aepromp.models.autoencoders import AEConfig, build_autoencoder
from conftest import pose

RUN = {"model": "linear_adv", "latent": 3, "hidden": 8, "batch_size": 4, "seq_len": 10,
       "kl_factor": 0.0, "init_state": "zeros", "seed": 1}  # fmt: skip
SETTINGS = {"epochs": 2, "lr": 1e-3, "test_every": 1,
            "adversarial": {"epochs": 2, "batch_size": 4, "hidden": 4, "lr": 1e-3}}  # fmt: skip


def _by_action() -> dict[str, np.ndarray]:
    rng = np.random.default_rng(0)
    base = pose().reshape(-1)
    return {action: (base + shift + 0.03 * rng.normal(size=(5, 10, base.size))).astype(np.float32)
            for action, shift in (("A001", 0.0), ("A007", 0.2))}  # fmt: skip


def _trained(model: str, settings=SETTINGS):
    by_action = _by_action()
    train = np.concatenate(list(by_action.values()))
    return train_ae_run({**RUN, "model": model}, settings, train, train[:3],
                        by_action=by_action)  # fmt: skip


def test_the_config_names_a_bad_key_and_value():
    with pytest.raises(ValueError, match=r"unknown keys \['epoch'\]"):
        AdversarialConfig.of({"epoch": 3})
    with pytest.raises(ValueError, match="autoencoders.adversarial.lr must be a positive"):
        AdversarialConfig(lr=0)
    with pytest.raises(ValueError, match="weight must be a non-negative"):
        AdversarialConfig(weight=-1.0)
    assert discriminator(AdversarialConfig(hidden=4), 75).config.actions == ("real", "generated")


def test_fine_tuning_starts_from_the_linear_ae_and_changes_its_decoder_only():
    linear, tuned = _trained("linear").model, _trained("linear_adv").model
    for name, tensor in linear.encoder.state_dict().items():
        torch.testing.assert_close(tuned.encoder.state_dict()[name], tensor, rtol=0, atol=0)
    changed = [not torch.equal(tuned.decoder.state_dict()[name], tensor)
               for name, tensor in linear.decoder.state_dict().items()]  # fmt: skip
    assert all(changed)


def test_fine_tuning_is_deterministic_and_finite():
    first, second = _trained("linear_adv"), _trained("linear_adv")
    for name, tensor in first.model.state_dict().items():
        torch.testing.assert_close(second.model.state_dict()[name], tensor, rtol=0, atol=0)
    model = build_autoencoder(AEConfig("linear_adv", latent=3, hidden=8))
    history = fine_tune(model, _by_action(), AdversarialConfig(epochs=2, batch_size=4, hidden=4),
                        seed=0)  # fmt: skip
    assert len(history) == 2 and all(np.isfinite(list(row.values())).all() for row in history)
    assert set(history[0]) == {"mse", "generator", "discriminator"}


def test_a_zero_weight_fine_tunes_on_the_reconstruction_alone():
    """With weight 0 the discriminator cannot move the decoder: the reconstruction MSE of
    the training motion does not get worse (the decoder takes Adam steps on it alone)."""
    settings = {**SETTINGS, "adversarial": {**SETTINGS["adversarial"], "weight": 0.0}}
    linear, tuned = _trained("linear"), _trained("linear_adv", settings)
    train = np.concatenate(list(_by_action().values()))
    errors = [float(((m.model.reconstruct(train).numpy() - train) ** 2).mean())
              for m in (linear, tuned)]  # fmt: skip
    assert errors[1] < errors[0]


def test_an_adversarial_run_needs_its_settings_and_the_motion_by_action():
    by_action = _by_action()
    train = np.concatenate(list(by_action.values()))
    with pytest.raises(ValueError, match="fine-tuned adversarially: give the training motion"):
        train_ae_run(RUN, {k: v for k, v in SETTINGS.items() if k != "adversarial"}, train,
                     train, by_action=by_action)  # fmt: skip
    with pytest.raises(ValueError, match="fine-tuned adversarially"):
        train_ae_run(RUN, SETTINGS, train, train)
