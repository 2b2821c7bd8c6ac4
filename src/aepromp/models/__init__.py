"""Autoencoders of skeleton trajectories (Baierl 2020, chapter 3, fig. 3.1)."""

from aepromp.models.autoencoders import (
    DEFAULT_ENCODE_SEED,
    INIT_STATES,
    MODEL_NAMES,
    AEConfig,
    AEOutput,
    Autoencoder,
    build_autoencoder,
    kl_to_standard_normal,
    load_model,
    save_model,
)

__all__ = [
    "DEFAULT_ENCODE_SEED",
    "INIT_STATES",
    "MODEL_NAMES",
    "AEConfig",
    "AEOutput",
    "Autoencoder",
    "build_autoencoder",
    "kl_to_standard_normal",
    "load_model",
    "save_model",
]
