"""Autoencoder configs, models and trajectories, and classifier settings of the model tests."""

from __future__ import annotations

import numpy as np
import torch

from aepromp.models.autoencoders import AEConfig, Autoencoder, build_autoencoder
from aepromp.models.registry import AUTOENCODERS, RECURRENT_DECODERS

# ---------------------------------------------------------------- the autoencoders

B, T, LATENT, HIDDEN = 3, 20, 4, 8

#: Every model at its thesis setting (recurrent decoders: the random state) and the
#: recurrent decoders from the zeros and the learned state.
CONFIGS = [AEConfig(m, latent=LATENT, hidden=HIDDEN) for m in AUTOENCODERS] + [
    AEConfig(m, latent=LATENT, hidden=HIDDEN, init_state=state)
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
    torch.manual_seed(seed)
    return build_autoencoder(cfg).eval()


# ---------------------------------------------------------------- the action classifier

ACTIONS = ("A001", "A007", "A023")
#: Small enough to train in about a second on one thread.
SMALL = {"hidden": 16, "layers": 2, "features": 8}
