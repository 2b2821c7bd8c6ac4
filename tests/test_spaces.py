"""Where a ProMP lives (:mod:`aepromp.spaces`)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from aepromp.models.autoencoders import AEConfig, build_autoencoder, save_model
from aepromp.spaces import (
    JointSpace,
    LatentSpace,
    decode,
    decode_generator,
    decode_spread,
    encode,
    load_space,
    reseeded,
)
from aepromp.streams import stream_seed


def test_no_model_is_the_joint_space() -> None:
    space = load_space(None, 0)
    assert isinstance(space, JointSpace) and space.name == "joint"
    x = np.random.default_rng(0).normal(size=(2, 5, 75)).astype(np.float32)
    assert space.encode(x).dtype == np.float64 and space.decode(x).dtype == np.float64
    np.testing.assert_array_equal(space.decode(space.encode(x)), x)


def test_the_latent_space_of_a_saved_autoencoder(tmp_path: Path) -> None:
    torch.manual_seed(0)
    model = build_autoencoder(AEConfig("lstm", latent=3, hidden=8)).eval()
    save_model(model, tmp_path / "ae" / "model.pt")
    space = load_space(tmp_path / "ae" / "model.pt", 2)
    assert isinstance(space, LatentSpace) and space.name == "lstm" and space.seed == 2
    x = np.random.default_rng(1).normal(scale=0.1, size=(4, 10, 75))
    latent = space.encode(x)
    assert latent.shape == (4, 10, 3) and latent.dtype == np.float64
    joints = space.decode(latent)
    assert joints.shape == (4, 10, 75) and joints.dtype == np.float64
    np.testing.assert_allclose(latent, encode(model, x), rtol=1e-6)
    expected = decode(model, latent, decode_generator(2, "lstm"))
    np.testing.assert_allclose(joints, expected, rtol=1e-6)
    assert encode(model, x).dtype == np.float32


def test_a_latent_space_decodes_with_a_random_state_of_its_seed() -> None:
    torch.manual_seed(0)
    model = build_autoencoder(AEConfig("lstm", latent=3, hidden=8)).eval()
    assert model.config.init_state == "random"
    latent = np.random.default_rng(1).normal(size=(4, 10, 3))
    space = LatentSpace(model, 0)
    joints = space.decode(latent)
    # every call draws the same states: nothing depends on the decodings before it
    np.testing.assert_array_equal(space.decode(latent), joints)
    np.testing.assert_array_equal(LatentSpace(model, 0).decode(latent), joints)
    assert not np.allclose(LatentSpace(model, 1).decode(latent), joints)
    # the stream of the seed, "decode" and the model (stream_seed), not torch's global RNG
    seeded = torch.Generator().manual_seed(stream_seed(0, "decode", "lstm"))
    np.testing.assert_allclose(joints, decode(model, latent, seeded), rtol=1e-6)
    assert not np.allclose(decode(model, latent, None), joints)


def test_decode_spread_is_the_rms_joint_distance_of_two_draws() -> None:
    torch.manual_seed(0)
    x = np.random.default_rng(1).normal(scale=0.1, size=(4, 10, 75))
    model = build_autoencoder(AEConfig("rnn", latent=3, hidden=8)).eval()
    generator = decode_generator(5, "rnn")
    first, second = (decode(model, encode(model, x), generator) for _ in range(2))
    squared = ((first.astype(np.float64) - second) ** 2).reshape(4, 10, 25, 3).sum(axis=-1)
    spread = decode_spread(model, x, 5)
    assert spread > 0 and spread == pytest.approx(np.sqrt(squared.mean()), rel=1e-12)
    assert spread != decode_spread(model, x, 6)
    for state in ("zeros", "learned"):
        stateless = build_autoencoder(AEConfig("rnn", latent=3, hidden=8, init_state=state))
        assert decode_spread(stateless, x, 5) == 0.0
    assert decode_spread(build_autoencoder(AEConfig("linear", latent=3, hidden=8)), x, 5) == 0.0


def test_a_reseeded_latent_space_decodes_with_other_random_states_the_joint_space_is_itself():
    torch.manual_seed(0)
    config = AEConfig(model="lstm", latent=3, hidden=6, init_state="random")
    space = LatentSpace(build_autoencoder(config).eval(), seed=1)
    latent = np.random.default_rng(0).normal(0, 1, (2, 5, 3))
    same = reseeded(space, 7)
    np.testing.assert_array_equal(same.decode(latent), reseeded(space, 7).decode(latent))
    assert not np.allclose(same.decode(latent), reseeded(space, 8).decode(latent))
    assert not np.allclose(same.decode(latent), space.decode(latent))
    assert reseeded(JointSpace(), 7) == JointSpace()
