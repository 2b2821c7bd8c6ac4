"""Adversarial fine-tuning of a decoder (not in the thesis: its section 6.1, "G would be the
combination between a ProMP and a decoder, while D could be implemented in any number of
ways"; Goodfellow et al., "Generative Adversarial Nets", NeurIPS 2014).

After its usual training, an autoencoder's encoder is frozen and, per action, a ProMP is
fitted on the latent trajectories of the action's training motion (the generation ProMP of
thesis section 4.5). The generator ``G`` samples these ProMPs and decodes the samples; the
discriminator ``D`` is a small recurrent classifier of real against generated motion (a
:class:`aepromp.models.classifier.ActionClassifier` of the two classes, positions and
velocities as input). Every step trains ``D`` on a batch of real training motion and one
of generated motion, then the decoder on

``MSE(decode(encode(x)), x) + weight * BCE(D(G(z)), real)``

(the non-saturating generator loss), so that it keeps reconstructing while its decoded
samples become harder to tell from real motion. The reconstruction term is what keeps the
fine-tuning stable (the decoder cannot drift away from the data), ``weight`` how far the
discriminator may pull. Deterministic for a seed.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass, fields
from typing import Any

import numpy as np
import torch
from torch import Tensor, nn

from .models.autoencoders import Autoencoder, positive_int
from .models.classifier import ActionClassifier, ClassifierConfig
from .spaces import PrompSettings, encode
from .streams import stream_seed

logger = logging.getLogger("aepromp.adversarial")


@dataclass(frozen=True)
class AdversarialConfig:
    """The fine-tuning (the ``autoencoders.adversarial`` config section): ``epochs`` over
    the training motion in batches of ``batch_size``, Adam with ``lr`` for the decoder and
    the discriminator, the generator loss's ``weight`` beside the reconstruction MSE, the
    discriminator's GRU ``hidden`` size and the ``velocity_scale`` of its input, and the
    ProMP (``n_basis`` Gaussian bases of ``width``) that samples the latent trajectories."""

    epochs: int = 5
    batch_size: int = 16
    lr: float = 1e-4
    weight: float = 1e-3
    hidden: int = 32
    velocity_scale: float = 30.0
    n_basis: int = 7
    width: float = 0.05

    def __post_init__(self) -> None:
        for name in ("epochs", "batch_size", "hidden", "n_basis"):
            object.__setattr__(self, name, positive_int(name, getattr(self, name)))
        for name in ("lr", "weight", "velocity_scale", "width"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float) or value < 0 or (
                    name in ("lr", "width") and value == 0):  # fmt: skip
                raise ValueError(f"autoencoders.adversarial.{name} must be a"
                                 f" {'positive' if name in ('lr', 'width') else 'non-negative'}"
                                 f" number, got {value!r}")  # fmt: skip
            object.__setattr__(self, name, float(value))

    @classmethod
    def of(cls, settings: Mapping[str, Any]) -> AdversarialConfig:
        """From the config section; ValueError naming an unknown key."""
        known = {field.name for field in fields(cls)}
        unknown = sorted(set(settings) - known)
        if unknown:
            raise ValueError(f"autoencoders.adversarial has unknown keys {unknown}; known:"
                             f" {sorted(known)}")  # fmt: skip
        return cls(**settings)


def discriminator(config: AdversarialConfig, n_input: int) -> ActionClassifier:
    """The discriminator: a one-layer GRU classifier of the classes real (0) and generated (1)."""
    return ActionClassifier(ClassifierConfig(
        actions=("real", "generated"), n_input=n_input, hidden=config.hidden, layers=1,
        features=config.hidden, velocity_scale=config.velocity_scale))  # fmt: skip


def fine_tune(
    model: Autoencoder, by_action: Mapping[str, np.ndarray], config: AdversarialConfig,
    seed: int,
) -> list[dict[str, float]]:  # fmt: skip
    """Fine-tune ``model``'s decoder in place (module docstring) on the training motion
    ``by_action`` (action -> ``(n, T, 75)``); returns per epoch the mean reconstruction
    MSE, generator and discriminator losses (also logged)."""
    settings = PrompSettings(basis="gaussian", n_basis=config.n_basis, width=config.width)
    promps = {action: settings.fit(encode(model, x)) for action, x in by_action.items()}
    real = torch.as_tensor(np.concatenate(list(by_action.values())), dtype=torch.float32)
    n_frames = real.shape[1]
    torch.manual_seed(stream_seed(seed, "adversarial"))
    generator = torch.Generator().manual_seed(stream_seed(seed, "adversarial", "draws"))
    critic = discriminator(config, real.shape[-1])
    decoder_opt = torch.optim.Adam(model.decoder.parameters(), lr=config.lr)
    critic_opt = torch.optim.Adam(critic.parameters(), lr=config.lr)
    bce = nn.CrossEntropyLoss()
    per_action = math.ceil(config.batch_size / len(promps))
    history = []
    for epoch in range(1, config.epochs + 1):
        sums = np.zeros(3)
        order = torch.randperm(len(real), generator=generator)
        steps = range(0, len(real), config.batch_size)
        for start in steps:
            x = real[order[start : start + config.batch_size]]
            latent = torch.cat([promp.sample(per_action, n_frames, generator=generator).float()
                                for promp in promps.values()])  # fmt: skip
            fake = model.decoder(latent)
            critic_loss = _critic_loss(critic, bce, x, fake.detach())
            critic_opt.zero_grad()
            critic_loss.backward()
            critic_opt.step()
            with torch.no_grad():
                z = model.encode(x)
            mse = torch.mean((model.decoder(z) - x) ** 2)
            fooled = bce(critic(fake), torch.zeros(len(fake), dtype=torch.long))
            decoder_opt.zero_grad()
            (mse + config.weight * fooled).backward()
            decoder_opt.step()
            sums += [mse.item(), fooled.item(), critic_loss.item()]
        row = dict(zip(("mse", "generator", "discriminator"), sums / len(steps), strict=True))
        logger.info("adversarial epoch %d/%d: reconstruction MSE %.4g, generator %.4g,"
                    " discriminator %.4g", epoch, config.epochs, *row.values())  # fmt: skip
        history.append(row)
    model.eval()
    return history


def _critic_loss(critic: ActionClassifier, bce: nn.Module, real: Tensor, fake: Tensor) -> Tensor:
    """Cross-entropy of the discriminator on a real (class 0) and a generated (1) batch."""
    logits = critic(torch.cat([real, fake]))
    labels = torch.cat([torch.zeros(len(real)), torch.ones(len(fake))]).long()
    loss: Tensor = bce(logits, labels)
    return loss
