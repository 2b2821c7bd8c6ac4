"""Training of the learned next-frame baselines of prediction (thesis section 4.4.4:
LSTM-3LR, GRU) and generation (4.5: LSTM-3LR; ours, LSTM-3LR told the action) in the latent
space of a frozen autoencoder: teacher forcing, Adam, early stopping on held-out training
performers (:mod:`aepromp.early_stopping`). The autoencoders' training loop and the shared
pieces (:class:`~aepromp.train.TrainConfig`, seeding, threads) are :mod:`aepromp.train`.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import torch

from .early_stopping import EarlyStopping, fit_early_stopping
from .grid import stacks
from .models.autoencoders import Autoencoder
from .models.baselines import BaselineConfig, NextFramePredictor, build_baseline
from .models.registry import ACTION_CONDITIONED
from .spaces import encode
from .stacked_training import BaselineRun, fit_baselines
from .tables import BASELINE_HISTORY
from .train import (
    TrainConfig,
    TrainResult,
    check_data,
    metric_rows,
    optimised_epoch,
    seeded_start,
    tidy,
    torch_threads,
)


def train_baseline(
    config: BaselineConfig, train_cfg: TrainConfig, latent: np.ndarray, validation: np.ndarray,
    patience: int, *, actions: np.ndarray | None = None,
    validation_actions: np.ndarray | None = None, progress: bool | None = None,
) -> TrainResult:  # fmt: skip
    """Train a fresh next-frame predictor on latent trajectories ``(N, T, latent)`` with
    teacher forcing: from the true frames ``0..t`` it predicts frame ``t + 1`` (MSE in the
    latent space, Adam, shuffled mini-batches of whole sequences; ``seq_len`` and
    ``kl_factor`` of ``train_cfg`` are not used), stopped early on the same loss of the
    ``validation`` trajectories (:mod:`aepromp.early_stopping`; at most ``train_cfg.epochs``
    epochs). Deterministic for ``train_cfg.seed``. ``metrics``: the kept ``val_mse``, ``seconds``.

    An action-conditioned ``config`` (``config.n_actions``) needs the class indices into
    ``config.actions`` of every trajectory, ``actions`` ``(N,)`` and ``validation_actions``
    ``(M,)``; the others take none. The batches are the same either way.
    """
    check_data("latent", latent, config.latent)
    check_data("validation", validation, config.latent)
    if latent.shape[1] < 2:
        raise ValueError("latent trajectories need at least 2 frames to learn the next one")
    labels = config.checked_indices(actions, len(latent))
    held_out_labels = config.checked_indices(validation_actions, len(validation),
                                            "validation_actions")  # fmt: skip
    with torch_threads(train_cfg.threads):
        model, optimizer, generator = seeded_start(lambda: build_baseline(config), train_cfg)
        data, held_out = (torch.as_tensor(x, dtype=torch.float32) for x in (latent, validation))
        start = time.perf_counter()
        history = fit_early_stopping(
            model, lambda: _teacher_forced_epoch(model, optimizer, data, labels,
                                                 train_cfg.batch_size, generator),
            lambda: model.next_frame_mse(held_out, held_out_labels),
            EarlyStopping(train_cfg.epochs, patience), desc=config.method, progress=progress,
        )  # fmt: skip
        seconds = time.perf_counter() - start
    metrics = tidy(
        [metric_rows("val_mse", history["val_mse"].min()), metric_rows("seconds", seconds)]
    )
    return TrainResult(model=model.eval(), history=history, metrics=metrics, seconds=seconds)


def _teacher_forced_epoch(
    model: NextFramePredictor, optimizer: torch.optim.Optimizer, data: torch.Tensor,
    labels: torch.Tensor | None, batch_size: int, generator: torch.Generator,
) -> float:  # fmt: skip
    """One pass over ``data`` (with the class indices ``labels`` of an action-conditioned
    model); returns the sample-weighted mean next-frame MSE."""
    model.train()
    # whole sequences: the batches of shuffled_crops without crops, the same draws of generator
    return optimised_epoch(len(data), batch_size, generator, optimizer,
                           lambda i: model.next_frame_loss(data[i], None if labels is None
                                                           else labels[i]))  # fmt: skip


def baseline_run(
    method: str, autoencoder: Autoencoder, train: np.ndarray, validation: np.ndarray,
    settings: Mapping[str, Any], run: Mapping[str, Any], threads: int = 1, *,
    train_actions: np.ndarray | None = None, validation_actions: np.ndarray | None = None,
) -> BaselineRun:  # fmt: skip
    """What a learned baseline (``settings``: the ``baselines`` config section) trains on in
    the latent space of the frozen ``autoencoder`` of the run ``run``: its encodings of the
    ``(N, T, 75)`` training trajectories (all actions pooled) and of the ``validation``
    trajectories it stops early on, seeded with the run's seed.

    An action-conditioned ``method`` (:data:`aepromp.models.registry.ACTION_CONDITIONED`)
    needs the action ids of the trajectories, ``train_actions`` ``(N,)`` and
    ``validation_actions`` ``(M,)`` (:func:`aepromp.split.baseline_sets`); its class order,
    stored in its config, is the sorted actions of both (the training split's). The others
    take none."""
    latent = encode(autoencoder, train)
    conditioned = method in ACTION_CONDITIONED
    if conditioned and (train_actions is None or validation_actions is None):
        raise ValueError(f"{method} is action-conditioned: give train_actions and"
                         " validation_actions, the action id of every trajectory")  # fmt: skip
    if not conditioned and (train_actions is not None or validation_actions is not None):
        raise ValueError(f"{method} has no action input: give no train_actions or"
                         " validation_actions")  # fmt: skip
    order: tuple[str, ...] = ()
    labels: list[np.ndarray | None] = [None, None]
    if conditioned:
        given = [np.asarray(train_actions).astype(str), np.asarray(validation_actions).astype(str)]
        order = tuple(sorted(set(given[0]) | set(given[1])))
        labels = [np.searchsorted(np.array(order), a).astype(np.int64) for a in given]
    config = BaselineConfig(method=method, latent=latent.shape[-1], actions=order,
                            **settings[method])  # fmt: skip
    train_cfg = TrainConfig(
        epochs=settings["max_epochs"], lr=settings["lr"], batch_size=settings["batch_size"],
        seq_len=latent.shape[1], seed=run["seed"], threads=threads,
    )  # fmt: skip
    held_out = encode(autoencoder, validation)
    check_data("latent", latent, config.latent)
    check_data("validation", held_out, config.latent)
    return BaselineRun(config, train_cfg, latent, held_out,
                       config.checked_indices(labels[0], len(latent)),
                       config.checked_indices(labels[1], len(held_out), "validation_actions"),
                       settings["patience"])  # fmt: skip


def train_baselines(
    runs: Sequence[BaselineRun], histories: Sequence[Mapping[str, Any]]
) -> list[TrainResult]:
    """The baselines ``runs``, those of one method together as one stacked model
    (:func:`aepromp.stacked_training.fit_baselines`; a method's only run alone, by
    :func:`train_baseline`); each history carries ``histories``' columns (the method and
    the run's parameters)."""
    results: list[TrainResult | None] = [None] * len(runs)
    for stack in stacks([baseline_key(run) for run in runs], len(runs)):
        members = [runs[i] for i in stack]
        if len(members) == 1:
            trained = [_train_alone(members[0])]
        else:
            with torch_threads(_same_threads(members)):
                trained = fit_baselines(members)
        for i, result in zip(stack, trained, strict=True):
            history = BASELINE_HISTORY.conform(result.history.assign(**histories[i]))
            results[i] = TrainResult(result.model, history, result.metrics, result.seconds)
    return results


def baseline_key(run: BaselineRun) -> tuple[Any, ...]:
    """What the baselines of one stack share: the method and sizes, the data's shape, the
    batch size, learning rate, epochs and patience."""
    cfg = run.train_cfg
    return (run.config, run.latent.shape, run.validation.shape, cfg.batch_size, cfg.lr,
            cfg.epochs, run.patience)  # fmt: skip


def _same_threads(runs: Sequence[BaselineRun]) -> int:
    threads = {run.train_cfg.threads for run in runs}
    if len(threads) != 1:
        raise ValueError(
            f"the baselines of a stack must train with one thread count, got {threads}"
        )
    return threads.pop()


def _train_alone(run: BaselineRun) -> TrainResult:
    return train_baseline(run.config, run.train_cfg, run.latent, run.validation, run.patience,
                          actions=run.labels, validation_actions=run.validation_labels)  # fmt: skip


def train_latent_baseline(
    method: str, autoencoder: Autoencoder, train: np.ndarray, validation: np.ndarray,
    settings: Mapping[str, Any], run: Mapping[str, Any], threads: int = 1, *,
    train_actions: np.ndarray | None = None, validation_actions: np.ndarray | None = None,
) -> TrainResult:  # fmt: skip
    """One learned baseline of :func:`baseline_run`, trained alone; its history carries the
    method and the run's parameters."""
    labels = {"train_actions": train_actions, "validation_actions": validation_actions}
    one = baseline_run(method, autoencoder, train, validation, settings, run, threads, **labels)
    return train_baselines([one], [{"method": method, **run}])[0]
