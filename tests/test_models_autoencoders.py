"""The autoencoders of fig. 3.1 (:mod:`aepromp.models.autoencoders`): shapes, determinism, VAE
terms, init states, config checks (their files: tests/test_models_store.py)."""

from __future__ import annotations

import dataclasses

import pytest
import torch

from aepromp.models.autoencoders import (
    DEFAULT_ENCODE_SEED,
    AEConfig,
    build_autoencoder,
)
from aepromp.models.registry import AUTOENCODERS, RECURRENT_DECODERS
from model_helpers import (
    CONFIGS,
    HIDDEN,
    LATENT,
    B,
    T,
    ae_config,
    build,
    config_id,
    generator,
    smooth_trajectories,
)

VARIATIONAL = ("lstm_vae", "lstm_vae_linear", "lstm_vae_action")


@pytest.fixture(scope="module")
def x() -> torch.Tensor:
    """Smooth random trajectories (B, T, 75)."""
    return smooth_trajectories()


@pytest.mark.parametrize("cfg", CONFIGS, ids=config_id)
def test_shapes(cfg: AEConfig, x: torch.Tensor) -> None:
    model = build(cfg)
    out = model(x)
    assert out.recon.shape == (B, T, 75)
    assert out.z.shape == (B, T, LATENT)
    assert model.variational == (cfg.model in VARIATIONAL)
    if model.variational:
        assert out.mu.shape == out.logvar.shape == (B, T, LATENT)
    else:
        assert out.mu is None and out.logvar is None
    z = model.encode(x)
    assert z.shape == (B, T, LATENT)
    assert model.decode(z).shape == (B, T, 75)
    total, mse, kl = model.loss(x, kl_factor=0.5)
    assert total.ndim == mse.ndim == kl.ndim == 0
    torch.testing.assert_close(total, mse + 0.5 * kl)
    if not model.variational:
        assert kl.item() == 0.0


@pytest.mark.parametrize("cfg", CONFIGS, ids=config_id)
def test_deterministic(cfg: AEConfig, x: torch.Tensor) -> None:
    model, twin = build(cfg), build(cfg)
    for a, b in zip(model.state_dict().values(), twin.state_dict().values(), strict=True):
        assert torch.equal(a, b)
    z = model.encode(x)
    assert torch.equal(z, model.encode(x))
    assert torch.equal(z, twin.encode(x))
    assert torch.equal(model.decode(z, generator(3)), twin.decode(z, generator(3)))
    assert torch.equal(model.encode(x.numpy()), z)
    assert not torch.equal(build(cfg, seed=1).encode(x), z)


@pytest.mark.parametrize("model_name", RECURRENT_DECODERS)
def test_random_state_is_a_new_normal_draw_on_every_decode(model_name: str) -> None:
    model = build(ae_config(model_name, latent=LATENT, hidden=HIDDEN))
    assert model.config.init_state == "random"  # the thesis setting is the default
    x, z = smooth_trajectories(), torch.randn(B, T, LATENT, generator=generator(0))
    state = model.decoder.initial_state(z, generator(5))
    draws = generator(5)  # h_0, then (LSTM) c_0, from N(0, I)
    expected = [torch.randn((1, B, HIDDEN), generator=draws) for _ in state]
    assert len(state) == (2 if "lstm" in model_name else 1)
    assert all(torch.equal(a, b) for a, b in zip(state, expected, strict=True))
    one, same, other = (model.decode(z, generator(s)) for s in (1, 1, 2))
    assert torch.equal(one, same)
    assert not torch.allclose(one, other)
    reconstructed = model.decode(model.encode(x), generator(1))
    assert torch.equal(model.reconstruct(x, generator(1)), reconstructed)
    # without a generator: torch's global RNG, a new state on every call (as in training)
    torch.manual_seed(4)
    first, second = model.decode(z), model.decode(z)
    assert not torch.allclose(first, second)
    torch.manual_seed(4)
    assert torch.equal(model.decode(z), first)
    torch.manual_seed(4)
    trained = model.train()(x).recon
    torch.manual_seed(4)
    assert torch.equal(model(x).recon, trained)
    assert not torch.allclose(model(x).recon, trained)


@pytest.mark.parametrize(
    "cfg",
    [ae_config(m, latent=LATENT, hidden=HIDDEN, init_state=s)
     for m in RECURRENT_DECODERS for s in ("zeros", "learned")]
    + [ae_config(m, latent=LATENT, hidden=HIDDEN) for m in AUTOENCODERS
       if m not in RECURRENT_DECODERS],
    ids=config_id,
)  # fmt: skip
def test_a_decoder_without_random_state_decodes_the_same_every_time(cfg: AEConfig) -> None:
    model = build(cfg)
    z = torch.randn(B, T, LATENT, generator=generator(0))
    decoded = model.decode(z, generator(1))
    assert torch.equal(decoded, model.decode(z, generator(2)))
    assert torch.equal(decoded, model.decode(z))


def test_the_default_state_is_the_thesis_one() -> None:
    states = {m: ae_config(m).init_state for m in AUTOENCODERS}
    assert states == {m: "random" if m in RECURRENT_DECODERS else "zeros" for m in AUTOENCODERS}


@pytest.mark.parametrize("model_name", VARIATIONAL)
def test_vae_kl_matches_closed_form(model_name: str, x: torch.Tensor) -> None:
    model = build(ae_config(model_name, latent=LATENT, hidden=HIDDEN))
    mu, logvar = model.posterior(x)
    prior = torch.distributions.Normal(torch.zeros_like(mu), torch.ones_like(mu))
    posterior = torch.distributions.Normal(mu, torch.exp(0.5 * logvar))
    expected = torch.distributions.kl_divergence(posterior, prior).sum(-1).mean()
    torch.manual_seed(0)
    total, mse, kl = model.loss(x, kl_factor=0.1)
    torch.testing.assert_close(kl, expected)
    torch.manual_seed(0)
    out = model(x)
    torch.testing.assert_close(mse, torch.mean((out.recon - x) ** 2))
    torch.testing.assert_close(total, mse + 0.1 * expected)


@pytest.mark.parametrize("model_name", VARIATIONAL)
def test_vae_encode_averages_posterior_samples(model_name: str, x: torch.Tensor) -> None:
    cfg = ae_config(model_name, latent=LATENT, hidden=HIDDEN)
    model = build(cfg)
    mu, logvar = model.posterior(x)
    std = torch.exp(0.5 * logvar)
    gen = torch.Generator().manual_seed(123)
    samples = [mu + std * eps for eps in torch.randn((10, *mu.shape), generator=gen)]
    expected = torch.stack(samples).mean(0)
    z = model.encode(x, generator=torch.Generator().manual_seed(123))
    torch.testing.assert_close(z, expected)
    default = model.encode(x, generator=torch.Generator().manual_seed(DEFAULT_ENCODE_SEED))
    assert torch.equal(model.encode(x), default)
    assert not torch.equal(z, default)
    # the average is closer to the posterior mean than a single sample
    assert (z - mu).abs().mean() < (samples[0] - mu).abs().mean()
    few = build(dataclasses.replace(cfg, vae_samples=1))
    one = mu + std * torch.randn(mu.shape, generator=torch.Generator().manual_seed(5))
    torch.testing.assert_close(few.encode(x, generator=torch.Generator().manual_seed(5)), one)


@pytest.mark.parametrize("model_name", RECURRENT_DECODERS)
def test_learned_init_state_depends_on_first_latent_frame(model_name: str) -> None:
    z = torch.randn(B, T, LATENT, generator=torch.Generator().manual_seed(0))
    later = z.clone()
    later[:, 1:] += 1.0
    first = z.clone()
    first[:, 0] += 1.0
    learned = build(ae_config(model_name, latent=LATENT, hidden=HIDDEN, init_state="learned"))
    zeros = build(ae_config(model_name, latent=LATENT, hidden=HIDDEN, init_state="zeros"))
    n_states = 2 if "lstm" in model_name else 1
    state = learned.decoder.initial_state(z)
    assert len(state) == n_states
    assert all(s.shape == (1, B, HIDDEN) for s in state)
    for a, b in zip(state, learned.decoder.initial_state(later), strict=True):
        assert torch.equal(a, b)
    for a, b in zip(state, learned.decoder.initial_state(first), strict=True):
        assert not torch.allclose(a, b)
    for zz in (z, first):
        assert all(torch.count_nonzero(s) == 0 for s in zeros.decoder.initial_state(zz))
    assert not torch.allclose(learned.decode(z)[:, -1], learned.decode(first)[:, -1])


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"model": "gru"}, "model"),
        ({"model": "lstm", "latent": 0}, "latent"),
        ({"model": "lstm", "hidden": -3}, "hidden"),
        ({"model": "lstm", "hidden": 2.5}, "hidden"),
        ({"model": "lstm", "n_input": 0}, "n_input"),
        ({"model": "lstm_vae", "vae_samples": 0}, "vae_samples"),
        ({"model": "lstm", "init_state": "ones"}, "init_state"),
        ({"model": "linear", "init_state": "learned"}, "init_state"),
        ({"model": "linear", "init_state": "random"}, "init_state"),
        ({"model": "lstm_ae_linear", "init_state": "random"}, "init_state"),
        ({"model": "lstm_vae_linear", "init_state": "learned"}, "init_state"),
    ],
)
def test_bad_config_raises_naming_field(kwargs: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        build_autoencoder(AEConfig(**kwargs))


def test_bad_input_shape_raises(x: torch.Tensor) -> None:
    model = build(AEConfig("linear", latent=LATENT, hidden=HIDDEN))
    with pytest.raises(ValueError, match="75"):
        model.encode(x[..., :74])
    with pytest.raises(ValueError, match="shape"):
        model.decode(torch.zeros(T, LATENT))


def test_unknown_model_raises() -> None:
    with pytest.raises(ValueError, match="model"):
        AEConfig("transformer")
