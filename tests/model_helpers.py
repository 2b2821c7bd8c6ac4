"""Autoencoder configs, models and trajectories, and classifier settings of the model tests."""

from __future__ import annotations

import numpy as np
import torch

from aepromp.models.autoencoders import AEConfig, Autoencoder, build_autoencoder
from aepromp.models.registry import AUTOENCODERS, PER_ACTION, RECURRENT_DECODERS

# ---------------------------------------------------------------- the autoencoders

B, T, LATENT, HIDDEN = 3, 20, 4, 8
#: The actions of a model of one autoencoder per action (its tests: test_models_routed.py).
MEMBER_ACTIONS = ("A001", "A007")


def ae_config(model: str, **settings: object) -> AEConfig:
    """``AEConfig(model, **settings)``, with :data:`MEMBER_ACTIONS` for a per-action model."""
    return AEConfig(model, actions=MEMBER_ACTIONS if model in PER_ACTION else (), **settings)


#: Every model at its thesis setting (recurrent decoders: the random state) and the
#: recurrent decoders from the zeros and the learned state.
CONFIGS = [ae_config(m, latent=LATENT, hidden=HIDDEN) for m in AUTOENCODERS] + [
    ae_config(m, latent=LATENT, hidden=HIDDEN, init_state=state)
    for state in ("zeros", "learned")
    for m in RECURRENT_DECODERS
]


def config_id(cfg: AEConfig) -> str:
    return f"{cfg.model}-{cfg.init_state}"


def smooth_trajectories() -> torch.Tensor:
    """Smooth random trajectories (B, T, 75)."""
    rng = np.random.default_rng(0)
    t = np.linspace(0.0, 1.0, T)[None, :, None]
    phase = rng.uniform(0.0, 2.0 * np.pi, size=(B, 1, 75))
    return torch.as_tensor(0.3 * np.sin(2.0 * np.pi * t + phase), dtype=torch.float32)


def generator(seed: int) -> torch.Generator:
    return torch.Generator().manual_seed(seed)


def build(cfg: AEConfig, seed: int = 0) -> Autoencoder:
    """A fresh model of ``cfg``; of a per-action model its first action's autoencoder (an
    ordinary one of the same configuration)."""
    torch.manual_seed(seed)
    model = build_autoencoder(cfg).eval()
    return model.member(cfg.actions[0]) if cfg.actions else model


# ---------------------------------------------------------------- the action classifier

ACTIONS = ("A001", "A007", "A023")
#: Small enough to train in about a second on one thread.
SMALL = {"hidden": 16, "layers": 2, "features": 8}
