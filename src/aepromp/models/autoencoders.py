"""Frame-wise autoencoders of skeleton trajectories (Baierl 2020, chapter 3, fig. 3.1).

Every model maps a batch of trajectories ``(B, T, n_input)`` to one latent vector per frame
``(B, T, latent)`` and back to ``(B, T, n_input)``. The six architectures of fig. 3.1, and three
of the thesis' future work:

==================  ==========================================  =================
name                encoder                                     decoder
==================  ==========================================  =================
``linear``          linear model (3.1a)                         linear model
``rnn``             Elman RNN (eq. 2.3) + linear head (3.1b)    Elman RNN + head
``lstm``            LSTM (eq. 2.4) + linear head (3.1b)         LSTM + head
``lstm_vae``        LSTM + mean / log-variance heads (3.1c)     LSTM + head
``lstm_ae_linear``  LSTM + linear head (3.1d)                   linear model
``lstm_vae_linear`` LSTM + mean / log-variance heads (3.1e)     linear model
``nlpca``           nonlinear PCA (thesis 6.3, ours)            nonlinear PCA
``graph``           linear model                                skeleton graph (6.2)
``graph_fk``        linear model                                graph + FK head
``lstm_vae_action`` one LSTM VAE per action (chapter 5)         its action's VAE
``linear_adv``      linear model                                linear, adversarial
==================  ==========================================  =================

The last five are not the thesis' models but its future work (chapters 5 and 6), built here:
:func:`nlpca_model`, :mod:`aepromp.models.skeletal`, :mod:`aepromp.models.routed` (one
model per action, each trained on its action's motion only) and :mod:`aepromp.adversarial`
(the linear AE's training, then its decoder fine-tuned against a discriminator).

A *linear model* is ``Linear(in, hidden) -> LeakyReLU -> Linear(hidden, out)`` applied frame
by frame (chapter 3). The variational encoders parameterise ``q(z_t | x_{1:t}) =
N(mu_t, diag(exp(logvar_t)))`` per frame and are trained with the reparameterised sample
and the KL term of eq. 2.2 against the prior ``N(0, I)`` (section 2.2).

The initial state of a recurrent decoder (``init_state``):

- ``"random"``, the thesis setting: ``h_0`` (and for the LSTM ``c_0``) drawn anew from
  ``N(0, I)`` on every forward pass and every decode, so that the first decoded frames are
  poor and decoding the same latent trajectory twice gives two different sequences (thesis
  sections 4.3.2, 4.4.4, 4.4.7, 4.4.8: "because of the random initialization"; only the
  linear decoders "could be decoded multiple times and each time the result would be the
  same"). The distribution is not in the thesis: ``N(0, I)`` is what ``torch.randn`` draws,
  the usual way to start a recurrent network from a random state, of the order of the
  states the network reaches (its ``h`` is tanh-bounded).
- ``"zeros"``: ``h_0 = c_0 = 0`` (a variant, the PyTorch default; not in the thesis).
- ``"learned"``: computed from the first latent frame, ``h_0 = tanh(W_h z_1 + b_h)`` and, for
  the LSTM, ``c_0 = W_c z_1 + b_c`` (a variant; not in the thesis).

Training draws the random states from torch's global RNG (seeded by the run's seed);
``decode`` and ``reconstruct`` take a ``torch.Generator`` for the draw, so that evaluation
and the tables downstream are deterministic. The linear decoders have no state: their
``init_state`` is ``"zeros"`` and any other is *rejected* with a ``ValueError``.
"""

from __future__ import annotations

import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch import Tensor, nn

from .registry import ARCHITECTURES, AUTOENCODERS, INIT_STATES, PER_ACTION, STATELESS
from .skeletal import GraphDecoder, mean_bone_lengths
from .store import load_module, save_module

_RECURRENT: dict[str, type[nn.RNNBase]] = {"rnn": nn.RNN, "lstm": nn.LSTM}
#: The skeleton-graph decoders (aepromp.models.skeletal): plain, and with the FK head.
_SKELETAL = ("graph", "graph_fk")

#: Seed of the posterior samples that ``encode`` averages when no generator is given.
DEFAULT_ENCODE_SEED = 0


@dataclass(frozen=True)
class AEConfig:
    """Architecture of one autoencoder; validated on construction (``ValueError``).

    ``vae_samples`` is the number of posterior samples averaged per frame by
    ``Autoencoder.encode`` of the variational models (10 in the thesis, chapter 3). Integer
    fields accept numpy integers (e.g. from a pandas row) and are stored as ``int``.
    ``init_state`` None is the thesis setting: ``"random"`` for a recurrent decoder,
    ``"zeros"`` (no state) for a linear one. ``actions``: the actions of a model that is one
    autoencoder per action (:data:`aepromp.models.registry.PER_ACTION`), none for the others.
    """

    model: str
    latent: int = 16
    hidden: int = 60
    n_input: int = 75
    init_state: str | None = None
    vae_samples: int = 10
    actions: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.model not in AUTOENCODERS:
            raise ValueError(f"model must be one of {AUTOENCODERS}, got {self.model!r}")
        actions = action_names(self.actions) if self.actions else ()
        object.__setattr__(self, "actions", actions)
        if (self.model in PER_ACTION) != bool(actions):
            need = (
                "needs the actions it has a model for"
                if self.model in PER_ACTION
                else ("is one model for all actions: give no actions")
            )
            raise ValueError(f"model {self.model!r} {need}, got actions={self.actions!r}")
        for name in ("latent", "hidden", "n_input", "vae_samples"):
            object.__setattr__(self, name, positive_int(name, getattr(self, name)))
        if self.init_state is None:
            thesis = "random" if self.recurrent_decoder else STATELESS
            object.__setattr__(self, "init_state", thesis)
        if self.init_state not in INIT_STATES:
            raise ValueError(f"init_state must be one of {INIT_STATES}, got {self.init_state!r}")
        if self.init_state != STATELESS and not self.recurrent_decoder:
            raise ValueError(
                f"init_state={self.init_state!r} needs a recurrent decoder; "
                f"model {self.model!r} has a linear decoder (use {STATELESS!r})"
            )

    @property
    def variational(self) -> bool:
        """Whether the encoder is variational (fig. 3.1c, 3.1e)."""
        return ARCHITECTURES[self.model][0] == "vae"

    @property
    def recurrent_decoder(self) -> bool:
        """Whether the decoder is an RNN or LSTM (fig. 3.1b, 3.1c)."""
        return ARCHITECTURES[self.model][1] in _RECURRENT


def positive_int(name: str, value: object) -> int:
    """``value`` as an ``int`` if it is a positive integer (numpy ones too), else ValueError."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or value < 1:
        raise ValueError(f"{name} must be a positive integer, got {value!r}")
    return int(value)


def action_names(actions: object, what: str = "action ids") -> tuple[str, ...]:
    """``actions`` as a tuple if it is a sequence of unique non-empty strings (a list, as
    read from JSON, too), else ValueError saying it must be a sequence of ``what``."""
    if isinstance(actions, str) or not isinstance(actions, Sequence):
        raise ValueError(f"actions must be a sequence of {what}, got {actions!r}")
    actions = tuple(actions)
    if not all(isinstance(action, str) and action for action in actions):
        raise ValueError(f"actions must be non-empty strings, got {actions!r}")
    if len(set(actions)) != len(actions):
        raise ValueError(f"actions must be unique, got {actions!r}")
    return actions


@dataclass
class AEOutput:
    """Result of ``Autoencoder.forward``: ``z`` is the reparameterised sample for VAEs."""

    recon: Tensor
    z: Tensor
    mu: Tensor | None = None
    logvar: Tensor | None = None


#: Builds a frame-by-frame network ``(n_in, hidden, n_out) -> module``.
NetBuilder = Callable[[int, int, int], nn.Module]


def linear_model(n_in: int, hidden: int, n_out: int) -> nn.Sequential:
    """The thesis' "linear model": two linear layers with a leaky ReLU between (chapter 3)."""
    return nn.Sequential(nn.Linear(n_in, hidden), nn.LeakyReLU(), nn.Linear(hidden, n_out))


def nlpca_model(n_in: int, hidden: int, n_out: int) -> nn.Sequential:
    """One side of nonlinear PCA (thesis section 6.3: "adds a nonlinear layer to the encoder
    and decoder networks of a linear AE"; Scholz and Vigario 2002 use tanh): the linear
    model with a second tanh layer, ``Linear -> tanh -> Linear -> tanh -> Linear``; the
    bottleneck stays linear."""
    return nn.Sequential(nn.Linear(n_in, hidden), nn.Tanh(), nn.Linear(hidden, hidden),
                         nn.Tanh(), nn.Linear(hidden, n_out))  # fmt: skip


#: The frame-by-frame kinds of encoder and decoder and the builder of their networks.
_PER_FRAME: dict[str, NetBuilder] = {"linear": linear_model, "nlpca": nlpca_model}


class LinearEncoder(nn.Module):
    """Frame-by-frame encoder of the linear AE (fig. 3.1a; ``net`` built by
    :func:`linear_model`, or :func:`nlpca_model`); returns ``(z, None)``."""

    def __init__(self, n_input: int, hidden: int, latent: int, net: NetBuilder = linear_model):
        super().__init__()
        self.net = net(n_input, hidden, latent)

    def forward(self, x: Tensor) -> tuple[Tensor, None]:
        return self.net(x), None


class RecurrentEncoder(nn.Module):
    """RNN (eq. 2.3) or LSTM (eq. 2.4) encoder with a linear head per step (fig. 3.1b, d).

    With ``variational=True`` a second head gives the log-variance (fig. 3.1c, e) and the
    forward pass returns ``(mu, logvar)``; otherwise ``(z, None)``.
    """

    def __init__(self, cell: str, n_input: int, hidden: int, latent: int, variational: bool):
        super().__init__()
        self.rnn = _RECURRENT[cell](n_input, hidden, batch_first=True)
        self.head = nn.Linear(hidden, latent)
        self.logvar_head = nn.Linear(hidden, latent) if variational else None

    def forward(self, x: Tensor) -> tuple[Tensor, Tensor | None]:
        h, _ = self.rnn(x)
        logvar = None if self.logvar_head is None else self.logvar_head(h)
        return self.head(h), logvar


class LinearDecoder(nn.Module):
    """Frame-by-frame decoder of the linear AE (fig. 3.1a, d, e; ``net`` as for
    :class:`LinearEncoder`); it has no state and draws nothing (``generator`` is accepted
    for the interface of :class:`RecurrentDecoder`)."""

    def __init__(self, latent: int, hidden: int, n_output: int, net: NetBuilder = linear_model):
        super().__init__()
        self.net = net(latent, hidden, n_output)

    def forward(self, z: Tensor, generator: torch.Generator | None = None) -> Tensor:
        return self.net(z)


class RecurrentDecoder(nn.Module):
    """RNN (eq. 2.3) or LSTM (eq. 2.4) decoder of latent frames with a linear output head.

    ``init_state`` (module docstring): ``"random"`` draws ``h_0`` and (LSTM) ``c_0`` from
    ``N(0, I)`` with ``generator`` (None: torch's global RNG) on every call (thesis);
    ``"zeros"`` starts from ``h_0 = c_0 = 0``; ``"learned"`` computes
    ``h_0 = tanh(W_h z_1 + b_h)`` and (LSTM) ``c_0 = W_c z_1 + b_c`` from the first frame.
    """

    def __init__(self, cell: str, latent: int, hidden: int, n_output: int, init_state: str):
        super().__init__()
        self.cell = cell
        self.hidden = hidden
        self.init_state = init_state
        self.rnn = _RECURRENT[cell](latent, hidden, batch_first=True)
        self.head = nn.Linear(hidden, n_output)
        learned = init_state == "learned"
        self.init_h = nn.Linear(latent, hidden) if learned else None
        self.init_c = nn.Linear(latent, hidden) if learned and cell == "lstm" else None

    def initial_state(
        self, z: Tensor, generator: torch.Generator | None = None
    ) -> tuple[Tensor, ...]:
        """``(h_0,)`` for the RNN, ``(h_0, c_0)`` for the LSTM, each ``(1, B, hidden)``;
        the random state draws ``h_0`` first, then ``c_0``."""
        n_states = 1 if self.cell == "rnn" else 2
        shape = (1, z.shape[0], self.hidden)
        if self.init_state == "random":
            return tuple(
                torch.randn(shape, generator=generator, device=z.device, dtype=z.dtype)
                for _ in range(n_states)
            )
        if self.init_h is None:
            return tuple(z.new_zeros(shape) for _ in range(n_states))
        first = z[:, 0]
        h0 = torch.tanh(self.init_h(first)).unsqueeze(0)
        if self.init_c is None:
            return (h0,)
        return h0, self.init_c(first).unsqueeze(0)

    def forward(self, z: Tensor, generator: torch.Generator | None = None) -> Tensor:
        state = self.initial_state(z, generator)
        h, _ = self.rnn(z, state[0] if self.cell == "rnn" else state)
        return self.head(h)


def kl_to_standard_normal(mu: Tensor, logvar: Tensor) -> Tensor:
    """Closed-form ``KL(N(mu, diag exp(logvar)) || N(0, I))`` (eq. 2.2).

    Summed over the latent dimensions, averaged over batch and frames.
    """
    per_frame = -0.5 * (1.0 + logvar - mu.pow(2) - logvar.exp()).sum(dim=-1)
    return per_frame.mean()


class Autoencoder(nn.Module):
    """One of the six autoencoders of fig. 3.1; build it with ``build_autoencoder``.

    ``forward`` and ``loss`` are the differentiable training path (random decoder states
    and VAE samples from torch's global RNG). ``encode`` and ``decode`` run without
    gradients and accept float32 tensors or numpy arrays ``(B, T, .)``. ``encode`` is
    deterministic: the VAEs average ``config.vae_samples`` posterior samples per frame
    (chapter 3) drawn from ``generator`` (default: seed ``DEFAULT_ENCODE_SEED``). ``decode``
    of a random-state decoder draws the initial state from its ``generator`` (default:
    torch's global RNG, a new draw on every call as in the thesis); pass a seeded generator
    for a deterministic decoding.
    """

    def __init__(self, config: AEConfig) -> None:
        super().__init__()
        self.config = config
        self.variational = config.variational
        self.encoder = _build_encoder(config)
        self.decoder = _build_decoder(config)

    @property
    def places_bones(self) -> bool:
        """Whether the decoder gives every bone a length (the FK head, ``graph_fk``)."""
        return isinstance(self.decoder, GraphDecoder) and self.decoder.fk

    def fit_skeleton(self, trajectories: np.ndarray) -> None:
        """Give a forward-kinematic decoder (``graph_fk``) the mean bone lengths of the
        training ``trajectories`` ``(N, T, 75)``, its bone lengths when none are passed; the
        other decoders have none."""
        if self.places_bones:
            self.decoder.set_bone_lengths(mean_bone_lengths(trajectories).mean(dim=0))

    def posterior(self, x: Tensor | np.ndarray) -> tuple[Tensor, Tensor | None]:
        """Encoder output: ``(mu, logvar)`` for VAEs, ``(z, None)`` otherwise."""
        return self.encoder(self._as_batch(x, self.config.n_input))

    def forward(self, x: Tensor | np.ndarray) -> AEOutput:
        mu, logvar = self.posterior(x)
        if logvar is None:
            return AEOutput(recon=self.decoder(mu), z=mu)
        z = mu + torch.exp(0.5 * logvar) * torch.randn_like(mu)
        return AEOutput(recon=self.decoder(z), z=z, mu=mu, logvar=logvar)

    def loss(self, x: Tensor | np.ndarray, kl_factor: float = 0.0) -> tuple[Tensor, Tensor, Tensor]:
        """``(total, recon MSE, KL)`` with ``total = MSE + kl_factor * KL`` (eq. 2.2).

        The KL term is zero for the non-variational models.
        """
        x = self._as_batch(x, self.config.n_input)
        out = self.forward(x)
        mse = torch.mean((out.recon - x) ** 2)
        if out.mu is None or out.logvar is None:
            kl = mse.new_zeros(())
        else:
            kl = kl_to_standard_normal(out.mu, out.logvar)
        return mse + kl_factor * kl, mse, kl

    @torch.no_grad()
    def encode(self, x: Tensor | np.ndarray, generator: torch.Generator | None = None) -> Tensor:
        """Latent trajectories ``(B, T, latent)``.

        For VAEs the mean of ``vae_samples`` samples ``mu + exp(logvar / 2) * eps`` with
        ``eps = torch.randn((vae_samples, B, T, latent), generator=generator)``.
        """
        mu, logvar = self.posterior(x)
        if logvar is None:
            return mu
        if generator is None:
            generator = torch.Generator(device=mu.device).manual_seed(DEFAULT_ENCODE_SEED)
        shape = (self.config.vae_samples, *mu.shape)
        eps = torch.randn(shape, generator=generator, device=mu.device, dtype=mu.dtype)
        return (mu + torch.exp(0.5 * logvar) * eps).mean(dim=0)

    @torch.no_grad()
    def decode(
        self, z: Tensor | np.ndarray, generator: torch.Generator | None = None,
        bone_lengths: Tensor | np.ndarray | None = None,
    ) -> Tensor:  # fmt: skip
        """Joint-space trajectories ``(B, T, n_input)`` of latent trajectories; a random
        initial state is drawn with ``generator`` (None: torch's global RNG). ``bone_lengths``
        ``(B, 24)`` or ``(24,)``: those of an FK decoder (:attr:`places_bones`; None: the
        training motion's); the other decoders take none."""
        z = self._as_batch(z, self.config.latent)
        if bone_lengths is None:
            return self.decoder(z, generator)
        if not self.places_bones:
            raise ValueError(f"the {self.config.model} decoder places no bones: give no lengths")
        return self.decoder(z, generator, torch.as_tensor(bone_lengths, dtype=torch.float32))

    def reconstruct(
        self, x: Tensor | np.ndarray, generator: torch.Generator | None = None
    ) -> Tensor:
        """``decode(encode(x), generator)``: the reconstruction used for evaluation, with the
        VAEs' posterior samples of ``encode``'s fixed default (as :mod:`aepromp.spaces`
        encodes) and a random initial state drawn with ``generator``; deterministic for a
        seeded ``generator``."""
        return self.decode(self.encode(x), generator=generator)

    def _as_batch(self, x: Tensor | np.ndarray, features: int) -> Tensor:
        """``x`` as a float32 tensor on the model's device, checked to be ``(B, T, features)``."""
        device = next(self.parameters()).device
        t = torch.as_tensor(x, dtype=torch.float32, device=device)
        if t.ndim != 3 or t.shape[-1] != features:
            raise ValueError(f"expected a (B, T, {features}) batch, got shape {tuple(t.shape)}")
        return t


def _build_encoder(cfg: AEConfig) -> nn.Module:
    kind = ARCHITECTURES[cfg.model][0]
    if kind in _PER_FRAME:
        return LinearEncoder(cfg.n_input, cfg.hidden, cfg.latent, _PER_FRAME[kind])
    cell = "lstm" if kind == "vae" else kind
    return RecurrentEncoder(cell, cfg.n_input, cfg.hidden, cfg.latent, variational=kind == "vae")


def _build_decoder(cfg: AEConfig) -> nn.Module:
    kind = ARCHITECTURES[cfg.model][1]
    if kind in _PER_FRAME:
        return LinearDecoder(cfg.latent, cfg.hidden, cfg.n_input, _PER_FRAME[kind])
    if kind in _SKELETAL:
        return GraphDecoder(cfg.latent, cfg.hidden, cfg.n_input, fk=kind == "graph_fk")
    return RecurrentDecoder(kind, cfg.latent, cfg.hidden, cfg.n_input, cfg.init_state)


def build_autoencoder(cfg: AEConfig) -> Autoencoder:
    """A freshly initialised autoencoder (weights from torch's global RNG); for a model of
    :data:`aepromp.models.registry.PER_ACTION` one per action
    (:class:`aepromp.models.routed.PerAction`)."""
    if not isinstance(cfg, AEConfig):
        raise ValueError(f"cfg must be an AEConfig, got {type(cfg).__name__}")
    if cfg.model in PER_ACTION:
        from .routed import PerAction

        return PerAction({action: Autoencoder(cfg) for action in cfg.actions})
    return Autoencoder(cfg)


def save_model(model: Autoencoder, path: str | Path) -> None:
    """Write the state dict to ``path`` (``model.pt``) and the config beside it (``model.json``)."""
    save_module(model, path)


def load_model(path: str | Path) -> Autoencoder:
    """The autoencoder saved by ``save_model`` at ``path`` (its ``model.pt``), in eval mode."""
    return load_module(path, AEConfig, build_autoencoder)
