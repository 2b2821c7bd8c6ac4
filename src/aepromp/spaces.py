"""Where a ProMP lives, and the seeds of its random streams: the vocabulary that movement
prediction (:mod:`aepromp.prediction`), generation (:mod:`aepromp.generation`) and their
timing (:mod:`aepromp.timing`) share.

A :class:`Space` maps ``(N, T, 75)`` joint-space trajectories (metres, NTU joint order) to
``(N, T, D)`` and back: the joint space itself (``D = 75``, the thesis' "ProMP without AE")
or the latent space of a trained autoencoder (``D`` = its latent size, thesis section 4.4).

A latent space owns the random initial states of its recurrent decoder (``init_state``
"random", thesis sections 4.4.7, 4.4.8): every decode draws them with a generator seeded by
:func:`aepromp.streams.stream_seed` of the space's seed, ``"decode"`` and the model
(:func:`decode_generator`), so every table that decodes is the same for the same config.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import torch

from .arguments import SpaceFiles
from .promp import ProMP
from .streams import stream_seed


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

    @property
    def basis_columns(self) -> tuple[str | None, int | None, float | None]:
        """The ``promp_basis``, ``n_basis`` and ``width`` of its prediction rows."""
        return self.basis, self.n_basis, self.width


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


def decode(
    model: Any, latent: np.ndarray, generator: torch.Generator | None,
    bone_lengths: np.ndarray | None = None,
) -> np.ndarray:  # fmt: skip
    """Joint-space trajectories ``(N, T, 75)`` float32 of latent trajectories ``(N, T, latent)``
    by an :class:`aepromp.models.Autoencoder`, a random decoder state drawn with
    ``generator`` (None: torch's global RNG); an FK decoder's ``bone_lengths`` (None: the
    training motion's)."""
    with torch.no_grad():
        z = torch.as_tensor(latent, dtype=torch.float32)
        return model.decode(z, generator, bone_lengths).numpy()


def decode_generator(seed: int, model: str) -> torch.Generator:
    """A new generator of the random initial states of the decoder of autoencoder ``model``
    (:mod:`aepromp.models.autoencoders`), seeded by ``stream_seed(seed, "decode", model)``."""
    return torch.Generator().manual_seed(stream_seed(seed, "decode", model))


def decode_spread(model: Any, trajectories: np.ndarray, seed: int) -> float:
    """How far apart two decodings of the same latent trajectories are (m): ``trajectories``
    ``(N, T, 75)`` encoded once and decoded twice by an
    :class:`aepromp.models.Autoencoder`, with the two successive draws of one
    :func:`decode_generator` of ``seed``; the RMS over trajectories, frames and joints of
    the Euclidean distance between a joint's two positions. Thesis section 4.4.7: only the
    linear decoders give the same sequence every time; exactly 0 for them and for the
    ``zeros`` and ``learned`` initial states."""
    latent, generator = encode(model, trajectories), decode_generator(seed, model.config.model)
    first, second = (decode(model, latent, generator).astype(np.float64) for _ in range(2))
    distance = np.linalg.norm((first - second).reshape(*first.shape[:2], -1, 3), axis=-1)
    return float(np.sqrt(np.mean(distance**2)))


@dataclass(frozen=True)
class LatentSpace:
    """The latent space of a trained autoencoder (VAEs: the mean of the configured number
    of posterior samples, :meth:`aepromp.models.Autoencoder.encode`).

    ``decode`` draws a random initial decoder state (the thesis' recurrent decoders) with a
    new :func:`decode_generator` of ``seed`` on every call: a decoding depends neither on
    the order nor on the number of the calls before it, and the ``i``-th trajectory of every
    batch of the same size starts from the same state (so the methods and observed fractions
    of a space are compared on the same draws). How much another draw would change a
    decoding is :func:`decode_spread`.
    """

    model: Any  # aepromp.models.Autoencoder
    seed: int
    #: the bone lengths an FK decoder gives, ``(24,)`` or one row per decoded trajectory
    #: ``(N, 24)`` (:func:`with_bones`; None: the training motion's)
    bone_lengths: np.ndarray | None = None

    @property
    def name(self) -> str:
        return self.model.config.model

    def encode(self, trajectories: np.ndarray) -> np.ndarray:
        return encode(self.model, trajectories).astype(np.float64)

    def decode(self, latent: np.ndarray) -> np.ndarray:
        generator = decode_generator(self.seed, self.name)
        return decode(self.model, latent, generator, self.bone_lengths).astype(np.float64)


def with_bones(
    space: JointSpace | LatentSpace, joints: np.ndarray, per_trajectory: bool
) -> JointSpace | LatentSpace:
    """``space`` whose FK decoder (``graph_fk``) gives the bones the lengths measured on the
    joint-space ``joints`` ``(N, T, 75)``: each trajectory its own (``per_trajectory``: a
    prediction keeps those of its observed frames) or their mean (an action's
    demonstrations, for the motions generated from them). Other spaces are returned as
    they are."""
    if not isinstance(space, LatentSpace) or not space.model.places_bones:
        return space
    from .models.skeletal import mean_bone_lengths

    lengths = mean_bone_lengths(joints).numpy()
    return replace(space, bone_lengths=lengths if per_trajectory else lengths.mean(axis=0))


def for_action(space: JointSpace | LatentSpace, action: str) -> JointSpace | LatentSpace:
    """The space of ``action``'s motion: for a model of one autoencoder per action
    (:class:`aepromp.models.routed.PerAction`) the latent space of the action's own
    autoencoder (same name and seed); every other space is that of all actions."""
    if not isinstance(space, LatentSpace) or not hasattr(space.model, "member"):
        return space
    return replace(space, model=space.model.member(action))


def reseeded(space: JointSpace | LatentSpace, seed: int) -> JointSpace | LatentSpace:
    """``space`` whose decoder draws its random states from a stream of its seed and
    ``seed`` (a latent space; the joint space has none to draw): the motions generated with
    different seeds get independent decoder states, as they get independent samples."""
    if isinstance(space, LatentSpace):
        return replace(space, seed=stream_seed(space.seed, "sample", seed))
    return space


def load_space(model: str | Path | None, seed: int) -> JointSpace | LatentSpace:
    """The joint space (``model`` None) or the latent space of the autoencoder saved at
    ``model`` (its ``model.pt``) whose decoder draws its random states from ``seed`` (the
    seed of the autoencoder's run)."""
    if model is None:
        return JointSpace()
    from .models.autoencoders import load_model

    return LatentSpace(load_model(model), seed)


def load_space_files(
    files: SpaceFiles, seed: int
) -> tuple[JointSpace | LatentSpace, dict[str, Any]]:
    """The space of ``files`` (decoding with ``seed``, :func:`load_space`) and its baselines
    (method -> trained model)."""
    from .models.baselines import load_baseline

    baselines = {method: load_baseline(path) for method, path in files.baselines.items()}
    return load_space(files.model, seed), baselines
