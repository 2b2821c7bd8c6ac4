"""Runs of one shape trained as one stacked model (issue 30): the seeds, KL factors and initial
states of an autoencoder shape (:func:`aepromp.grid.stack_key`), and the learned baselines of
one method in every space, each an independent model whose parameters are a slice of stacked
tensors (:mod:`aepromp.models.stacked`).

Every member is the run it would be alone up to floating-point reassociation: it is built
after seeding torch with its own seed (its initial weights, :func:`aepromp.train.seeded_start`),
its batches and crops come from its own generator of that seed, and the draws that a run alone
takes from torch's global generator (the VAE's posterior samples, a random decoder state) come
from a generator that continues the global one of its seed. Adam's update is element-wise, so
one optimiser over the stacked tensors is each member's own. A member's test error, early
stopping and final metrics are computed by its own module with the loops of a run alone
(:func:`aepromp.train.evaluate`, :mod:`aepromp.early_stopping`).

Per epoch a member is charged an equal share of the stack's training time.
"""

from __future__ import annotations

import logging
import math
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import torch
from torch import Tensor, nn
from tqdm.auto import tqdm

from .early_stopping import BestEpoch, EarlyStopping, log_epoch
from .models import stacked
from .models.autoencoders import (
    AEConfig,
    Autoencoder,
    LinearDecoder,
    LinearEncoder,
    positive_int,
)
from .models.baselines import BaselineConfig, NextFramePredictor, build_baseline
from .train import (
    FineTune,
    TrainConfig,
    TrainResult,
    check_data,
    finished_run,
    index_batches,
    metric_rows,
    reconstruction_mse,
    shuffled_crops,
    tested_epoch,
    tidy,
)

logger = logging.getLogger("aepromp.train")


@dataclass(frozen=True)
class Member:
    """One run of a stack: its own ``module`` (initial weights; evaluation and saving), the
    ``shuffle`` generator of its batches and crops, and the ``noise`` generator of the draws a
    run alone takes from torch's global one."""

    module: nn.Module
    shuffle: torch.Generator
    noise: torch.Generator


def seeded_member(build: Callable[[], nn.Module], seed: int) -> Member:
    """A member seeded as :func:`aepromp.train.seeded_start` seeds a run alone: torch's global
    generator seeded with ``seed`` builds the module, and ``noise`` goes on from there."""
    torch.manual_seed(seed)
    shuffle = torch.Generator().manual_seed(seed)
    module = build()
    noise = torch.Generator()
    noise.set_state(torch.get_rng_state())
    return Member(module, shuffle, noise)


def _same(values: Sequence[object], what: str) -> object:
    if len(set(values)) != 1:
        raise ValueError(f"the runs of a stack must share {what}, got {list(values)}")
    return values[0]


def _zero_state(rnn: nn.RNNBase, n_members: int, batch: int, like: Tensor) -> tuple[Tensor, ...]:
    """The zero initial state ``(K, layers, B, H)`` (and the LSTM's cell state) of ``rnn``."""
    zeros = like.new_zeros(n_members, rnn.num_layers, batch, rnn.hidden_size)
    return (zeros, zeros) if rnn.mode == "LSTM" else (zeros,)


def _decoder_state(members: Sequence[Member], parameters: stacked.Parameters,
                   z: Tensor) -> tuple[Tensor, ...]:  # fmt: skip
    """The initial states ``(K, 1, B, H)`` of the members' recurrent decoders, as
    :meth:`aepromp.models.autoencoders.RecurrentDecoder.initial_state` gives them: drawn from
    each member's noise (``random``: ``h_0``, then ``c_0``), zeros, or computed from the first
    latent frame (``learned``, every member of the stack)."""
    decoder = members[0].module.decoder
    if decoder.init_state == "learned":
        first = z[:, :, 0]
        states = [torch.tanh(stacked.linear(first, parameters, "decoder.init_h"))]
        if decoder.cell == "lstm":
            states.append(stacked.linear(first, parameters, "decoder.init_c"))
        return tuple(state.unsqueeze(1) for state in states)
    n_states = 1 if decoder.cell == "rnn" else 2
    shape = (1, z.shape[1], decoder.hidden)
    per_member = [
        tuple(torch.randn(shape, generator=member.noise, dtype=z.dtype) for _ in range(n_states))
        if member.module.decoder.init_state == "random"
        else tuple(z.new_zeros(shape) for _ in range(n_states))
        for member in members
    ]
    return tuple(torch.stack(states) for states in zip(*per_member, strict=True))


def autoencoder_losses(
    members: Sequence[Member], parameters: stacked.Parameters, x: Tensor, kl_factor: Tensor
) -> tuple[Tensor, Tensor, Tensor]:
    """Per member ``(K,)``: the loss of eq. 2.2 (``mse + kl_factor * kl``), the MSE and the KL
    term of its batch ``x`` ``(K, B, T, 75)``, as
    :meth:`aepromp.models.autoencoders.Autoencoder.loss` computes them."""
    template = members[0].module
    encoder, decoder = template.encoder, template.decoder
    if isinstance(encoder, LinearEncoder):
        mu, logvar = stacked.sequential(encoder.net, parameters, "encoder.net", x), None
    else:
        state = _zero_state(encoder.rnn, len(members), x.shape[1], x)
        hidden = stacked.recurrent(encoder.rnn, parameters, "encoder.rnn", x, state)
        mu = stacked.linear(hidden, parameters, "encoder.head")
        logvar = (None if encoder.logvar_head is None
                  else stacked.linear(hidden, parameters, "encoder.logvar_head"))  # fmt: skip
    z = mu
    if logvar is not None:
        eps = torch.stack([torch.randn(mu.shape[1:], generator=m.noise) for m in members])
        z = mu + torch.exp(0.5 * logvar) * eps
    if isinstance(decoder, LinearDecoder):
        recon = stacked.sequential(decoder.net, parameters, "decoder.net", z)
    else:
        state = _decoder_state(members, parameters, z)
        hidden = stacked.recurrent(decoder.rnn, parameters, "decoder.rnn", z, state)
        recon = stacked.linear(hidden, parameters, "decoder.head")
    mse = torch.mean((recon - x) ** 2, dim=(1, 2, 3))
    if logvar is None:
        kl = torch.zeros_like(mse)
    else:
        kl = (-0.5 * (1.0 + logvar - mu.pow(2) - logvar.exp()).sum(dim=-1)).mean(dim=(1, 2))
    return mse + kl_factor * kl, mse, kl


def _load_members(members: Sequence[Member], parameters: stacked.Parameters) -> None:
    for k, member in enumerate(members):
        stacked.load_member(member.module, parameters, k)


def _progress(desc: str, epochs: int, progress: bool | None) -> tqdm:
    show = sys.stderr.isatty() if progress is None else progress
    return tqdm(range(1, epochs + 1), desc=desc, disable=not show)


def fit_autoencoders(
    model_cfgs: Sequence[AEConfig], train_cfgs: Sequence[TrainConfig], train: np.ndarray,
    test: np.ndarray, test_every: int, progress: bool | None = None,
    fine_tunes: Sequence[FineTune | None] | None = None,
) -> list[TrainResult]:  # fmt: skip
    """The runs ``model_cfgs`` x ``train_cfgs`` (one stack: their architecture, shapes,
    epochs and learning rate shared) trained together on ``train``; per run what
    :func:`aepromp.train.fit_autoencoder` returns for it alone, up to floating-point
    reassociation (module docstring). ``fine_tunes`` (one per run, or None) change a run's
    model after the epochs, as alone."""
    epochs = _same([cfg.epochs for cfg in train_cfgs], "the epochs")
    lr = _same([cfg.lr for cfg in train_cfgs], "the learning rate")
    batch_size = _same([cfg.batch_size for cfg in train_cfgs], "the batch size")
    seq_len = _same([cfg.seq_len for cfg in train_cfgs], "the crop length")
    for model_cfg in model_cfgs:
        check_data("train", train, model_cfg.n_input)
        check_data("test", test, model_cfg.n_input)
    if seq_len > train.shape[1]:
        raise ValueError(f"seq_len={seq_len} exceeds the {train.shape[1]} data frames")
    test_every = positive_int("test_every", test_every)
    fine_tunes = fine_tunes or [None] * len(model_cfgs)
    members = [seeded_member(lambda c=model_cfg: Autoencoder(c), cfg.seed)
               for model_cfg, cfg in zip(model_cfgs, train_cfgs, strict=True)]  # fmt: skip
    for member in members:
        member.module.fit_skeleton(train)
        member.module.train()
    parameters = stacked.stack_parameters([m.module for m in members])
    optimizer = torch.optim.Adam(parameters.values(), lr=lr, foreach=True)
    kl_factor = torch.tensor([cfg.kl_factor for cfg in train_cfgs])
    data = torch.as_tensor(train, dtype=torch.float32)
    histories: list[list[dict[str, float]]] = [[] for _ in members]
    desc = f"{model_cfgs[0].model} x{len(members)}"
    for epoch in _progress(desc, epochs, progress):
        tic = time.perf_counter()
        sums = np.zeros((3, len(members)))
        # the members' generators give each the same number of batches of the same sizes
        batches = zip(*(shuffled_crops(data, batch_size, seq_len, m.shuffle) for m in members),
                      strict=True)  # fmt: skip
        for batch in batches:
            x = torch.stack(batch)
            total, mse, kl = autoencoder_losses(members, parameters, x, kl_factor)
            optimizer.zero_grad()
            total.sum().backward()
            optimizer.step()
            sums += len(batch[0]) * torch.stack([total, mse, kl]).detach().numpy()
        seconds = (time.perf_counter() - tic) / len(members)
        tested = [tested_epoch(epoch, epochs, test_every, tune) for tune in fine_tunes]
        if any(tested) or epoch == epochs:  # the members' modules: to test, or the results
            _load_members(members, parameters)
        for k, (member, cfg) in enumerate(zip(members, train_cfgs, strict=True)):
            means = sums[:, k] / len(data)
            test_mse = reconstruction_mse(member.module, test, cfg.seed) if tested[k] else math.nan
            row = dict(zip(("train_loss", "train_mse", "train_kl"), means, strict=True))
            histories[k].append({"epoch": epoch, **row, "seconds": seconds, "test_mse": test_mse})
        logger.info("epoch %d/%d of %s: train_loss %s (%.2fs a run)", epoch, epochs, desc,
                    " ".join(f"{h[-1]['train_loss']:.6g}" for h in histories), seconds)  # fmt: skip
    return [finished_run(m.module, history, cfg, train, test, tune)
            for m, history, cfg, tune in zip(members, histories, train_cfgs, fine_tunes,
                                             strict=True)]  # fmt: skip


def next_frame_losses(
    members: Sequence[Member], parameters: stacked.Parameters, frames: Tensor,
    labels: Tensor | None,
) -> Tensor:  # fmt: skip
    """Per member ``(K,)`` the teacher-forced loss of its batch ``frames`` ``(K, B, T, L)`` (and
    the class indices ``labels`` ``(K, B)`` of an action-conditioned baseline), as
    :meth:`aepromp.models.baselines.NextFramePredictor.next_frame_loss` computes it."""
    template: NextFramePredictor = members[0].module
    inputs = frames[:, :, :-1]
    features = inputs
    if labels is not None:
        one_hot = nn.functional.one_hot(labels, template.config.n_actions).to(frames.dtype)
        features = torch.cat([inputs, one_hot[:, :, None].expand(-1, -1, inputs.shape[2], -1)],
                             dim=-1)  # fmt: skip
    state = _zero_state(template.rnn, len(members), frames.shape[1], frames)
    hidden = stacked.recurrent(template.rnn, parameters, "rnn", features, state)
    out = stacked.linear(hidden, parameters, "head")
    predicted = inputs + out if template.residual else out
    return torch.mean((predicted - frames[:, :, 1:]) ** 2, dim=(1, 2, 3))


@dataclass(frozen=True)
class BaselineRun:
    """What one learned baseline trains on (:func:`aepromp.baseline_training.baseline_run`):
    its ``config`` and ``train_cfg``, the latent training and ``validation`` trajectories
    ``(N, T, L)``, the class indices of an action-conditioned one (``labels``,
    ``validation_labels``; None otherwise) and the early stopping's ``patience``."""

    config: BaselineConfig
    train_cfg: TrainConfig
    latent: np.ndarray
    validation: np.ndarray
    labels: Tensor | None
    validation_labels: Tensor | None
    patience: int


def fit_baselines(runs: Sequence[BaselineRun], progress: bool | None = None) -> list[TrainResult]:
    """The baselines ``runs`` (one stack: method, sizes, data shapes, batch size, learning rate
    and epochs shared) trained together with teacher forcing, each stopped early on its own
    validation error; per run what :func:`aepromp.baseline_training.train_baseline` returns
    for it alone, up to floating-point reassociation (module docstring). A member that has
    stopped leaves the stack (:meth:`_Stack.without`): the others train on without it."""
    configs = [run.config for run in runs]
    _same([(c.method, c.latent, c.hidden, c.layers, c.actions) for c in configs], "a method")
    cfgs = [run.train_cfg for run in runs]
    lr = _same([cfg.lr for cfg in cfgs], "the learning rate")
    batch_size = _same([cfg.batch_size for cfg in cfgs], "the batch size")
    stopping = EarlyStopping(_same([cfg.epochs for cfg in cfgs], "the epochs"),
                             _same([run.patience for run in runs], "the patience"))  # fmt: skip
    members = [seeded_member(lambda c=run.config: build_baseline(c), run.train_cfg.seed)
               for run in runs]  # fmt: skip
    labels = None if runs[0].labels is None else torch.stack([run.labels for run in runs])
    stack = _Stack.of(members, lr, torch.as_tensor(np.stack([run.latent for run in runs]),
                                                   dtype=torch.float32), labels)  # fmt: skip
    held_out = [torch.as_tensor(run.validation, dtype=torch.float32) for run in runs]
    best = [BestEpoch(m.module, stopping, "val_mse") for m in members]
    seconds = np.zeros(len(members))
    desc = f"{configs[0].method} x{len(members)}"
    for epoch in _progress(desc, stopping.max_epochs, progress):
        tic = time.perf_counter()
        totals = stack.epoch(batch_size)
        share = (time.perf_counter() - tic) / len(stack.positions)
        stopped = []
        for k, total in zip(stack.positions, totals, strict=True):
            tic = time.perf_counter()
            val_mse = members[k].module.next_frame_mse(held_out[k], runs[k].validation_labels)
            row = {"epoch": epoch, "train_mse": total, "val_mse": val_mse,
                   "seconds": share + time.perf_counter() - tic}  # fmt: skip
            seconds[k] += row["seconds"]
            if best[k].record(row):
                stopped.append(k)
            log_epoch(best[k], row, "train_mse", f"{desc} member {k}: ")
        if len(stopped) == len(stack.positions):
            break
        if stopped:
            stack = stack.without(stopped, lr)
    results = []
    for k, member in enumerate(members):
        history = best[k].finish(f"{desc} member {k}")
        metrics = tidy([metric_rows("val_mse", history["val_mse"].min()),
                        metric_rows("seconds", seconds[k])])  # fmt: skip
        results.append(TrainResult(member.module.eval(), history, metrics, float(seconds[k])))
    return results


@dataclass(frozen=True)
class _Stack:
    """The members of a stack of baselines still training: their ``positions`` among the
    stack's runs, the ``members``, their stacked ``parameters`` and ``optimizer``, their
    latent ``data`` ``(K, N, T, L)`` and class indices ``labels`` ``(K, N)`` (or None)."""

    positions: list[int]
    members: list[Member]
    parameters: dict[str, Tensor]
    optimizer: torch.optim.Optimizer
    data: Tensor
    labels: Tensor | None

    @classmethod
    def of(cls, members: list[Member], lr: float, data: Tensor, labels: Tensor | None) -> _Stack:
        parameters = stacked.stack_parameters([m.module for m in members])
        optimizer = torch.optim.Adam(parameters.values(), lr=lr, foreach=True)
        return cls(list(range(len(members))), members, parameters, optimizer, data, labels)

    def epoch(self, batch_size: int) -> np.ndarray:
        """One teacher-forced pass of every member over its data, as
        :func:`aepromp.baseline_training.train_baseline`'s; per member the sample-weighted
        mean loss. The members' modules get their new weights."""
        n = self.data.shape[1]
        totals = np.zeros(len(self.members))
        axis = torch.arange(len(self.members))[:, None]
        batches = zip(*(index_batches(n, batch_size, m.shuffle) for m in self.members),
                      strict=True)  # fmt: skip
        for index in batches:
            index = torch.stack(index)
            labels = None if self.labels is None else self.labels[axis, index]
            losses = next_frame_losses(self.members, self.parameters, self.data[axis, index],
                                       labels)  # fmt: skip
            self.optimizer.zero_grad()
            losses.sum().backward()
            self.optimizer.step()
            totals += index.shape[1] * losses.detach().numpy()
        _load_members(self.members, self.parameters)
        return totals / n

    def without(self, stopped: Sequence[int], lr: float) -> _Stack:
        """The stack without the members at the ``stopped`` positions: the others' slices of
        the parameters and of Adam's state (element-wise: their next steps are those they
        would take in the whole stack)."""
        keep = [j for j, k in enumerate(self.positions) if k not in stopped]
        index = torch.tensor(keep)
        parameters = {name: value.detach()[index].clone().requires_grad_()
                      for name, value in self.parameters.items()}  # fmt: skip
        optimizer = torch.optim.Adam(parameters.values(), lr=lr, foreach=True)
        for old, new in zip(self.parameters.values(), parameters.values(), strict=True):
            optimizer.state[new] = {
                key: value[index].clone() if value.shape == old.shape else value.clone()
                for key, value in self.optimizer.state[old].items()
            }
        return _Stack([self.positions[j] for j in keep], [self.members[j] for j in keep],
                      parameters, optimizer, self.data[index],
                      None if self.labels is None else self.labels[index])  # fmt: skip
