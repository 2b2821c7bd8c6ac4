"""Where a ProMP lives, and the seeds of its random streams: the vocabulary that movement
prediction (:mod:`aepromp.prediction`), generation (:mod:`aepromp.generation`) and their
timing (:mod:`aepromp.timing`) share.

A :class:`Space` maps ``(N, T, 75)`` joint-space trajectories (metres, NTU joint order) to
``(N, T, D)`` and back: the joint space itself (``D = 75``, the thesis' "ProMP without AE")
or the latent space of a trained autoencoder (``D`` = its latent size, thesis section 4.4).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch

from .arguments import SpaceFiles
from .promp import ProMP


@dataclass(frozen=True)
class PrompSettings:
    """The ProMP of a prediction (the ``promp`` config section; thesis: Gaussian bases,
    25 per dimension, width 0.001). ``noise`` is the observation noise variance of the
    conditioning, ``shrinkage`` and ``ridge`` those of :class:`aepromp.promp.ProMP`."""

    basis: str = "gaussian"
    n_basis: int = 25
    width: float = 1e-3
    noise: float = 1e-6
    shrinkage: float = 1e-3
    ridge: float = 1e-6

    def fit(self, demos: np.ndarray) -> ProMP:
        """A ProMP of these settings fitted on demonstrations ``(N, T, D)``."""
        promp = ProMP(
            self.n_basis, self.width, self.basis, ridge=self.ridge, shrinkage=self.shrinkage
        )
        return promp.fit(demos)


class Space(Protocol):
    """Where the ProMP lives: ``encode`` maps ``(N, T, 75)`` trajectories to ``(N, T, D)``,
    ``decode`` maps back."""

    name: str

    def encode(self, trajectories: np.ndarray) -> np.ndarray: ...

    def decode(self, latent: np.ndarray) -> np.ndarray: ...


@dataclass(frozen=True)
class JointSpace:
    """The joint space itself: the ProMP fits the 75 coordinates (thesis: "ProMP without AE")."""

    name: str = "joint"

    def encode(self, trajectories: np.ndarray) -> np.ndarray:
        return np.asarray(trajectories, dtype=np.float64)

    def decode(self, latent: np.ndarray) -> np.ndarray:
        return np.asarray(latent, dtype=np.float64)


def encode(model: Any, trajectories: np.ndarray) -> np.ndarray:
    """Latent trajectories ``(N, T, latent)`` float32 of ``(N, T, 75)`` trajectories by an
    :class:`aepromp.models.Autoencoder`.

    Deterministic: the VAEs average their posterior samples with the fixed default
    generator of :meth:`aepromp.models.Autoencoder.encode`.
    """
    with torch.no_grad():
        return model.encode(torch.as_tensor(trajectories, dtype=torch.float32)).numpy()


def decode(model: Any, latent: np.ndarray) -> np.ndarray:
    """Joint-space trajectories ``(N, T, 75)`` float32 of latent trajectories ``(N, T, latent)``."""
    with torch.no_grad():
        return model.decode(torch.as_tensor(latent, dtype=torch.float32)).numpy()


@dataclass(frozen=True)
class LatentSpace:
    """The latent space of a trained autoencoder (VAEs: the mean of the configured number
    of posterior samples, :meth:`aepromp.models.Autoencoder.encode`)."""

    model: Any  # aepromp.models.Autoencoder

    @property
    def name(self) -> str:
        return self.model.config.model

    def encode(self, trajectories: np.ndarray) -> np.ndarray:
        return encode(self.model, trajectories).astype(np.float64)

    def decode(self, latent: np.ndarray) -> np.ndarray:
        return decode(self.model, latent).astype(np.float64)


def load_space(model: str | Path | None) -> JointSpace | LatentSpace:
    """The joint space (``model`` None) or the latent space of the autoencoder saved at
    ``model`` (its ``model.pt``)."""
    if model is None:
        return JointSpace()
    from .models.autoencoders import load_model

    return LatentSpace(load_model(model))


def load_space_files(files: SpaceFiles) -> tuple[JointSpace | LatentSpace, dict[str, Any]]:
    """The space of ``files`` and its baselines (method -> trained model)."""
    from .models.baselines import load_baseline

    baselines = {method: load_baseline(path) for method, path in files.baselines.items()}
    return load_space(files.model), baselines


def stream_seed(seed: int, *keys: int | str) -> int:
    """One integer seed for ``seed`` and ``keys`` (numbers, or names such as a model),
    independent of every other combination: a name enters as its length and UTF-8 bytes,
    so that different names never share a stream."""
    entropy = [seed]
    for key in keys:
        entropy += [key] if isinstance(key, int) else [len(key), *key.encode()]
    return int(np.random.SeedSequence(entropy).generate_state(1)[0])
