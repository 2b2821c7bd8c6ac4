"""The learned next-frame baselines (:mod:`aepromp.models.baselines`): LSTM-3LR, the
residual GRU and the action-conditioned LSTM-3LR."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from aepromp.models.baselines import (
    BaselineConfig,
    NextFramePredictor,
    build_baseline,
    load_baseline,
    rollout,
    save_baseline,
)
from aepromp.prediction.predictors import learned_predictor, zero_velocity


def test_the_rollout_feeds_back_its_own_outputs() -> None:
    def plus_one(frames, state):  # predicts "the input + 1"
        calls = (state or 0) + 1
        return frames + 1.0, calls

    observed = torch.zeros((2, 3, 1))
    observed[:, :, 0] = torch.tensor([-2.0, -1.0, 0.0])
    frames = rollout(plus_one, observed, 4)
    np.testing.assert_array_equal(frames[:, :, 0].numpy(), [[1, 2, 3, 4]] * 2)


def test_the_residual_gru_is_zero_velocity_at_zero_weights() -> None:
    model = build_baseline(BaselineConfig("gru", latent=3, hidden=5, layers=1))
    torch.nn.init.zeros_(model.head.weight)
    torch.nn.init.zeros_(model.head.bias)
    observed = np.random.default_rng(4).normal(size=(2, 4, 3))
    predicted = learned_predictor(model, 10)(observed)
    still = zero_velocity(10)(observed)
    np.testing.assert_allclose(predicted, still, atol=1e-6)
    assert predicted.shape == (2, 6, 3)


def test_the_next_frame_loss_is_the_teacher_forced_mse() -> None:
    # the zero-weight residual GRU predicts each frame as the one before it
    model = build_baseline(BaselineConfig("gru", latent=2, hidden=3, layers=1))
    torch.nn.init.zeros_(model.head.weight)
    torch.nn.init.zeros_(model.head.bias)
    frames = torch.as_tensor(np.random.default_rng(5).normal(size=(3, 6, 2)), dtype=torch.float32)
    expected = torch.mean((frames[:, 1:] - frames[:, :-1]) ** 2)
    assert torch.allclose(model.next_frame_loss(frames), expected)
    assert model.next_frame_mse(frames) == pytest.approx(float(expected))
    assert not model.training


# ---------------------------------------------------------------- the action-conditioned LSTM-3LR

ACTIONS = ("A007", "A023", "A038")


def conditioned(seed: int = 0, **sizes: int) -> NextFramePredictor:
    """An action-conditioned LSTM-3LR with random weights from ``seed``."""
    torch.manual_seed(seed)
    config = BaselineConfig("lstm3lr_action", latent=3, actions=ACTIONS,
                            **{"hidden": 6, "layers": 3, **sizes})  # fmt: skip
    return build_baseline(config).eval()


def test_the_conditioned_lstm3lr_reads_the_frame_and_the_one_hot_and_predicts_frames() -> None:
    model = conditioned()
    assert model.config.n_actions == 3 and model.rnn.input_size == 3 + 3
    assert model.rnn.num_layers == 3 and model.head.out_features == 3 and not model.residual
    frames = torch.randn(4, 5, 3)
    actions = torch.tensor([0, 2, 1, 0])
    out, _ = model(frames, None, actions)
    assert out.shape == (4, 5, 3)
    assert model.predict(frames[:, :2], 7, actions=actions).shape == (4, 7, 3)
    assert model.next_frame_loss(frames, actions).shape == ()
    assert BaselineConfig("lstm3lr", latent=3).n_actions == 0


def test_the_conditioned_prediction_depends_on_the_action() -> None:
    model = conditioned(seed=1)
    first = torch.randn(1, 1, 3).expand(3, 1, 3)  # one first frame, three actions
    frames = model.predict(first, 10, actions=torch.arange(3))
    for i, j in [(0, 1), (0, 2), (1, 2)]:
        assert (frames[i] - frames[j]).abs().max() > 1e-3
    # the one-hot is fed at every step: each action's rollout is its own single rollout
    for i in range(3):
        alone = model.predict(first[:1], 10, actions=torch.tensor([i]))
        torch.testing.assert_close(alone[0], frames[i])


def test_the_conditioned_rollout_is_the_generic_rollout_of_a_step_with_the_action() -> None:
    model = conditioned(seed=2)
    observed, actions = torch.randn(2, 3, 3), torch.tensor([2, 0])
    step = lambda frames, state: model(frames, state, actions)  # noqa: E731
    with torch.no_grad():
        torch.testing.assert_close(model.predict(observed, 6, actions=actions),
                                   rollout(step, observed, 6))  # fmt: skip


def test_an_unconditioned_baseline_rejects_actions_and_the_conditioned_one_requires_them() -> None:
    frames, actions = torch.randn(2, 4, 3), torch.tensor([0, 1])
    for method in ("lstm3lr", "gru"):
        model = build_baseline(BaselineConfig(method, latent=3, hidden=4, layers=1))
        with pytest.raises(ValueError, match=f"{method} has no action input"):
            model.predict(frames, 3, actions=actions)
        with pytest.raises(ValueError, match="no action input"):
            model.next_frame_loss(frames, actions)
        assert model.predict(frames, 3).shape == (2, 3, 3)
    model = conditioned()
    with pytest.raises(ValueError, match=r"actions: lstm3lr_action is action-conditioned; give"):
        model.predict(frames, 3)
    with pytest.raises(ValueError, match="action-conditioned"):
        model.next_frame_loss(frames)
    with pytest.raises(ValueError, match=r"\(2,\) integer class indices"):
        model.predict(frames, 3, actions=torch.tensor([0, 1, 2]))
    with pytest.raises(ValueError, match=r"\(2,\) integer class indices"):
        model.predict(frames, 3, actions=torch.tensor([0.0, 1.0]))
    with pytest.raises(ValueError, match=r"must lie in \[0, 3\)"):
        model.predict(frames, 3, actions=torch.tensor([0, 3]))


@pytest.mark.parametrize(
    ("method", "actions", "message"),
    [
        ("lstm3lr_action", (), "action-conditioned: actions must name"),
        ("lstm3lr", ("A001",), "has no action input: actions must be empty"),
        ("gru", ["A001", "A002"], "has no action input"),
        ("lstm3lr_action", ("A001", "A001"), "actions must be unique"),
        ("lstm3lr_action", ("A001", ""), "non-empty strings"),
        ("lstm3lr_action", "A001", "a sequence of action ids"),
    ],
)
def test_the_config_validates_the_actions(method: str, actions, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        BaselineConfig(method, latent=3, actions=actions)


def test_the_config_maps_action_ids_to_class_indices() -> None:
    config = conditioned().config
    assert config.action_indices(["A038", "A007", "A038"]).tolist() == [2, 0, 2]
    assert config.action_indices(["A023"]).dtype == torch.long
    with pytest.raises(ValueError, match=r"trained on the actions \['A007', 'A023', 'A038'\]"):
        config.action_indices(["A001"])


def test_save_and_load_keep_the_action_order_and_the_predictions(tmp_path: Path) -> None:
    model = conditioned(seed=3)
    path = tmp_path / "lstm3lr_action" / "model.pt"
    save_baseline(model, path)
    assert json.loads(path.with_suffix(".json").read_text())["actions"] == list(ACTIONS)
    loaded = load_baseline(path)
    assert loaded.config == model.config and loaded.config.actions == ACTIONS
    observed, actions = torch.randn(2, 2, 3), torch.tensor([1, 2])
    torch.testing.assert_close(loaded.predict(observed, 5, actions=actions),
                               model.predict(observed, 5, actions=actions))  # fmt: skip
    # an unconditioned baseline round-trips with no actions
    gru = build_baseline(BaselineConfig("gru", latent=3, hidden=4, layers=1))
    save_baseline(gru, tmp_path / "gru" / "model.pt")
    assert load_baseline(tmp_path / "gru" / "model.pt").config.actions == ()


def test_a_model_json_written_before_the_actions_existed_still_loads(tmp_path: Path) -> None:
    model = build_baseline(BaselineConfig("lstm3lr", latent=3, hidden=4, layers=1))
    path = tmp_path / "model.pt"
    save_baseline(model, path)
    old = {"hidden": 4, "latent": 3, "layers": 1, "method": "lstm3lr"}
    path.with_suffix(".json").write_text(json.dumps(old))
    assert load_baseline(path).config == model.config


def test_the_conditioned_weights_are_determined_by_the_seed() -> None:
    same = [conditioned(seed=5).state_dict() for _ in range(2)]
    other = conditioned(seed=6).state_dict()
    assert all(torch.equal(same[0][k], same[1][k]) for k in same[0])
    assert not torch.equal(same[0]["rnn.weight_ih_l0"], other["rnn.weight_ih_l0"])
