"""One LSTM VAE per action (:mod:`aepromp.models.routed`, thesis chapter 5): each action's
motion is encoded, decoded and trained by its own model only."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp.ae_runs import train_per_action
from aepromp.models.autoencoders import AEConfig, build_autoencoder, load_model, save_model
from aepromp.models.routed import PerAction
from aepromp.prediction.cases import encode_cases
from aepromp.spaces import JointSpace, LatentSpace, decode_generator, for_action
from aepromp.train import TrainConfig, train_autoencoder
from conftest import pose

ACTIONS = ("A001", "A007")
CONFIG = AEConfig("lstm_vae_action", latent=3, hidden=6, actions=ACTIONS)
TRAIN_CFG = TrainConfig(epochs=2, batch_size=4, seq_len=8, seed=3)


def _motion(n: int, frames: int = 8, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    base = pose().reshape(-1)
    return (base + 0.05 * rng.normal(size=(n, frames, base.size))).astype(np.float32)


def _sets() -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    train = {"A001": _motion(6, seed=1), "A007": _motion(9, seed=2) + 0.3}
    test = {"A001": _motion(3, seed=3), "A007": _motion(5, seed=4) + 0.3}
    return train, test


def test_a_per_action_model_needs_its_actions_and_the_others_take_none():
    with pytest.raises(ValueError, match="needs the actions"):
        AEConfig("lstm_vae_action")
    with pytest.raises(ValueError, match="one model for all actions"):
        AEConfig("lstm_vae", actions=ACTIONS)
    model = build_autoencoder(CONFIG)
    assert isinstance(model, PerAction) and tuple(model.members) == ACTIONS
    assert model.member("A007").config == CONFIG and model.member("A007").variational


def test_a_per_action_model_routes_by_action_and_refuses_unrouted_motion():
    model = build_autoencoder(CONFIG)
    x = _motion(2)
    with pytest.raises(ValueError, match="one autoencoder per action"):
        model.encode(x)
    with pytest.raises(ValueError, match="no autoencoder of action A023; it has A001, A007"):
        model.member("A023")
    space = LatentSpace(model, seed=0)
    for action in ACTIONS:
        own = for_action(space, action)
        assert own.model is model.member(action) and own.name == "lstm_vae_action"
        np.testing.assert_array_equal(own.encode(x), model.member(action).encode(x).numpy())
    assert not np.allclose(for_action(space, "A001").encode(x), for_action(space, "A007").encode(x))
    assert for_action(JointSpace(), "A001") == JointSpace()


def test_each_model_trains_on_its_actions_motion_only():
    train, test = _sets()
    routed = train_per_action(CONFIG, TRAIN_CFG, train, test)
    for action in ACTIONS:
        alone = train_autoencoder(AEConfig("lstm_vae", latent=3, hidden=6), TRAIN_CFG,
                                  train[action], test[action])  # fmt: skip
        mine, theirs = routed.model.member(action).state_dict(), alone.model.state_dict()
        for name, tensor in theirs.items():
            torch.testing.assert_close(mine[name], tensor, rtol=0, atol=0)
    again = train_per_action(CONFIG, TRAIN_CFG, train, test)
    for name, tensor in routed.model.state_dict().items():
        torch.testing.assert_close(again.model.state_dict()[name], tensor, rtol=0, atol=0)


def test_pooled_metrics_are_those_of_all_test_trajectories_together():
    train, test = _sets()
    routed = train_per_action(CONFIG, TRAIN_CFG, train, test)
    metrics = routed.metrics.set_index(["metric", "joint"])["value"]
    errors = []
    for action in ACTIONS:
        member = routed.model.member(action)
        recon = member.reconstruct(test[action], decode_generator(TRAIN_CFG.seed, CONFIG.model))
        errors.append((recon.numpy().astype(np.float64) - test[action]) ** 2)
    err = np.concatenate(errors)
    assert metrics["mse", pd.NA] == pytest.approx(err.mean(), rel=1e-6)
    assert metrics["mse_first", pd.NA] == pytest.approx(err[:, :5].mean(), rel=1e-6)
    per_joint = 1000 * np.sqrt(err.reshape(*err.shape[:2], 25, 3).mean(axis=(0, 1, 3)))
    assert metrics["rmse_mm", "hand_right"] == pytest.approx(per_joint[11], rel=1e-6)
    assert metrics["rmse_mm", pd.NA] == pytest.approx(per_joint.mean(), rel=1e-6)
    history = routed.history
    first = [train_autoencoder(AEConfig("lstm_vae", latent=3, hidden=6), TRAIN_CFG, train[a],
                               test[a]).history for a in ACTIONS]  # fmt: skip
    weights = np.array([len(train[a]) for a in ACTIONS]) / sum(len(train[a]) for a in ACTIONS)
    expected = weights[0] * first[0]["train_mse"] + weights[1] * first[1]["train_mse"]
    np.testing.assert_allclose(history["train_mse"], expected, rtol=1e-9)


def test_the_pooled_training_time_is_that_of_every_model():
    train, test = _sets()
    routed = train_per_action(CONFIG, TRAIN_CFG, train, test)
    seconds = routed.metrics.query("metric == 'seconds'")["value"].iloc[0]
    assert seconds == pytest.approx(routed.history["seconds"].sum()) == routed.seconds
    with pytest.raises(ValueError, match=r"the motion of the actions \('A001', 'A007'\)"):
        train_per_action(CONFIG, TRAIN_CFG, {"A001": train["A001"]}, test)


def test_a_per_action_model_saves_and_loads_every_member(tmp_path):
    train, test = _sets()
    model = train_per_action(CONFIG, TRAIN_CFG, train, test).model
    save_model(model, tmp_path / "model.pt")
    loaded = load_model(tmp_path / "model.pt")
    assert isinstance(loaded, PerAction) and loaded.config == CONFIG
    x = _motion(2)
    for action in ACTIONS:
        np.testing.assert_array_equal(loaded.member(action).encode(x).numpy(),
                                      model.member(action).encode(x).numpy())  # fmt: skip


def test_prediction_cases_encode_each_action_in_its_own_space():
    model = build_autoencoder(CONFIG)
    ids = [f"S001C001P00{p}R001{a}" for a in ACTIONS for p in range(1, 5)]
    data = np.concatenate([_motion(4, seed=1), _motion(4, seed=2) + 0.3])
    split = pd.DataFrame(
        {
            "sample_id": ids,
            "action": [i[-4:] for i in ids],
            "split": ["train", "train", "train", "test"] * 2,
            "validation": False,
            "promp_demo": [True, True, False, False] * 2,
        }
    )
    cases = encode_cases(LatentSpace(model, seed=0), ids, data, split, [0.5])
    for case in cases:
        member = model.member(case.batch.action)
        assert case.space.model is member
        np.testing.assert_allclose(case.truth, member.encode(case.batch.trajectories).numpy(),
                                   rtol=1e-6)  # fmt: skip
