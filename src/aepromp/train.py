"""Training and evaluation of the autoencoders (Baierl 2020, section 4.3).

One loop serves every model of fig. 3.1: Adam on shuffled mini-batches, each sample a random
crop of ``seq_len`` frames when ``seq_len < T`` (section 4.3.2 compares sequence lengths and
batch sizes; the thesis settles on 50 frames and batches of 10), the loss of eq. 2.2 with a
``kl_factor`` for the VAEs (section 4.4.5). Everything random (initial weights, VAE
sampling, shuffling, crops) derives from ``TrainConfig.seed``, so a config and seed give
identical weights and metrics on the same machine and thread count.

Evaluation reconstructs full sequences deterministically, ``decode(encode(x))`` (for the
VAEs ``encode`` averages posterior samples, chapter 3; a random decoder state comes from
:func:`aepromp.spaces.decode_generator` of the run's seed), and reports errors in joint space.

A run of the grid (its data, one model per action, adversarial fine-tuning) is
:mod:`aepromp.ae_runs`; the learned baselines train in :mod:`aepromp.baseline_training`, the
action classifier in :mod:`aepromp.classifier_training`.
"""

from __future__ import annotations

import contextlib
import logging
import math
import numbers
import sys
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd
import torch
from tqdm.auto import tqdm

from aepromp.models.autoencoders import AEConfig, Autoencoder, positive_int
from aepromp.models.registry import PER_ACTION
from aepromp.skeleton import JOINT_NAMES
from aepromp.spaces import decode_generator, decode_spread
from aepromp.tables import AE_HISTORY, RUN_COLUMNS

if TYPE_CHECKING:
    from aepromp.models.baselines import NextFramePredictor
    from aepromp.models.classifier import ActionClassifier

logger = logging.getLogger("aepromp.train")

#: Columns of the tidy metric tables of ``evaluate`` and ``TrainResult.metrics``.
METRIC_COLUMNS: tuple[str, ...] = ("metric", "frame", "joint", "value")
#: Columns of an autoencoder's per-epoch history (before its run parameters are added).
HISTORY_COLUMNS: tuple[str, ...] = tuple(c for c in AE_HISTORY.columns if c not in RUN_COLUMNS)


@dataclass(frozen=True)
class TrainConfig:
    """Optimisation settings; defaults are the thesis' (section 4.3: batch 10, 50 frames).

    Validated on construction (``ValueError`` naming the field); numpy scalars are stored as
    Python numbers. ``seq_len`` is checked against the data by ``train_autoencoder``.
    """

    epochs: int = 30
    lr: float = 1e-3
    batch_size: int = 10
    seq_len: int = 50
    kl_factor: float = 1e-6
    seed: int = 0
    threads: int = 1

    def __post_init__(self) -> None:
        for name in ("epochs", "batch_size", "seq_len", "threads"):
            object.__setattr__(self, name, positive_int(name, getattr(self, name)))
        if isinstance(self.seed, bool) or not isinstance(self.seed, numbers.Integral):
            raise ValueError(f"seed must be an integer, got {self.seed!r}")
        object.__setattr__(self, "seed", int(self.seed))
        if not isinstance(self.lr, numbers.Real) or not self.lr > 0:
            raise ValueError(f"lr must be a positive number, got {self.lr!r}")
        if not isinstance(self.kl_factor, numbers.Real) or not self.kl_factor >= 0:
            raise ValueError(f"kl_factor must be a non-negative number, got {self.kl_factor!r}")
        object.__setattr__(self, "lr", float(self.lr))
        object.__setattr__(self, "kl_factor", float(self.kl_factor))


@dataclass
class TrainResult:
    """A trained model (an autoencoder, a baseline or a classifier), its per-epoch history,
    final metrics and training wall time (s)."""

    model: Autoencoder | NextFramePredictor | ActionClassifier
    history: pd.DataFrame
    metrics: pd.DataFrame
    seconds: float


def check_data(name: str, data: np.ndarray, n_input: int) -> None:
    """ValueError unless ``data`` is an ``(N, T, n_input)`` array of at least one frame."""
    if not isinstance(data, np.ndarray) or data.ndim != 3 or data.shape[-1] != n_input:
        shape = getattr(data, "shape", None)
        raise ValueError(f"{name} must be an (N, T, {n_input}) array, got shape {shape}")
    if data.shape[0] < 1 or data.shape[1] < 1:
        raise ValueError(f"{name} must hold at least one frame of one trajectory")


def index_batches(n: int, batch_size: int, generator: torch.Generator) -> Iterator[torch.Tensor]:
    """The indices ``0..n-1`` shuffled, in mini-batches of ``batch_size`` (the last shorter)."""
    order = torch.randperm(n, generator=generator)
    for start in range(0, n, batch_size):
        yield order[start : start + batch_size]


def optimised_epoch(
    n: int, batch_size: int, generator: torch.Generator, optimizer: torch.optim.Optimizer,
    loss_of: Callable[[torch.Tensor], torch.Tensor],
) -> float:  # fmt: skip
    """One pass over ``n`` samples in the shuffled mini-batches of :func:`index_batches`: per
    batch, one ``optimizer`` step on ``loss_of(indices)``; returns the sample-weighted mean
    of the batches' losses."""
    total = 0.0
    for index in index_batches(n, batch_size, generator):
        loss = loss_of(index)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        total += len(index) * loss.item()
    return total / n


def shuffled_crops(
    data: torch.Tensor, batch_size: int, seq_len: int, generator: torch.Generator
) -> Iterator[torch.Tensor]:
    """Shuffled mini-batches; every sample a random crop of ``seq_len`` frames if shorter."""
    n_frames = data.shape[1]
    for index in index_batches(len(data), batch_size, generator):
        batch = data[index]
        if seq_len < n_frames:
            offsets = torch.randint(0, n_frames - seq_len + 1, (len(batch), 1), generator=generator)
            frames = offsets + torch.arange(seq_len)
            batch = batch[torch.arange(len(batch)).unsqueeze(1), frames]
        yield batch


def _train_epoch(
    model: Autoencoder,
    optimizer: torch.optim.Optimizer,
    data: torch.Tensor,
    cfg: TrainConfig,
    generator: torch.Generator,
) -> dict[str, float]:
    """One pass over ``data``; returns sample-weighted means of loss, MSE and KL."""
    model.train()
    sums = np.zeros(3)
    for batch in shuffled_crops(data, cfg.batch_size, cfg.seq_len, generator):
        total, mse, kl = model.loss(batch, kl_factor=cfg.kl_factor)
        optimizer.zero_grad()
        total.backward()
        optimizer.step()
        sums += len(batch) * np.array([total.item(), mse.item(), kl.item()])
    means = sums / len(data)
    return {"train_loss": means[0], "train_mse": means[1], "train_kl": means[2]}


def reconstruction_mse(model: Autoencoder, data: np.ndarray, seed: int) -> float:
    """Joint-space MSE (m^2) of the deterministic reconstruction of full sequences (a random
    decoder state from :func:`aepromp.spaces.decode_generator` of ``seed``)."""
    return float(np.mean(_squared_errors(model, data, seed)))


def _squared_errors(model: Autoencoder, data: np.ndarray, seed: int) -> np.ndarray:
    recon = model.eval().reconstruct(data, decode_generator(seed, model.config.model))
    return (recon.cpu().numpy().astype(np.float64) - np.asarray(data, dtype=np.float64)) ** 2


def metric_rows(
    metric: str,
    values: np.ndarray | float,
    *,
    frame: list[int] | None = None,
    joint: list[str] | None = None,
) -> pd.DataFrame:
    """Rows of the tidy metric table; ``frame`` / ``joint`` null unless given."""
    values = np.atleast_1d(np.asarray(values, dtype=np.float64))
    frames = pd.array([None] * len(values) if frame is None else frame, dtype="Int64")
    joints = pd.array([None] * len(values) if joint is None else joint, dtype="string")
    return pd.DataFrame({"metric": metric, "frame": frames, "joint": joints, "value": values})


def tidy(parts: list[pd.DataFrame]) -> pd.DataFrame:
    table = pd.concat(parts, ignore_index=True)
    table["metric"] = table["metric"].astype("string")
    return table[list(METRIC_COLUMNS)]


def evaluate(model: Autoencoder, data: np.ndarray, n_first: int = 5, seed: int = 0) -> pd.DataFrame:
    """Reconstruction errors of full sequences ``data`` ``(N, T, 75)`` in metres; a random
    decoder state from :func:`aepromp.spaces.decode_generator` of ``seed`` (the run's).

    A tidy table (``metric``, ``frame`` Int64, ``joint`` string, ``value``) with

    - ``mse``: mean squared error (m^2) over trajectories, frames, joints and coordinates;
    - ``mse_first`` / ``mse_rest``: the same over frames ``< n_first`` / ``>= n_first``
      (the recurrent decoders' poor first frames, section 4.4);
    - ``rmse_mm``: per joint, ``1000 * sqrt(mean squared coordinate error)`` over
      trajectories, frames and x/y/z (so the mean of its squares is ``1e6 * mse``), plus a
      row with null joint holding the mean of the 25 per-joint values;
    - ``mse_frame``: one row per frame index, the MSE at that frame;
    - ``decode_spread``: :func:`aepromp.spaces.decode_spread` (m), how far apart two
      decodings of the same latent trajectories are (thesis section 4.4.7).
    """
    check_data("data", data, model.config.n_input)
    n_frames = data.shape[1]
    if isinstance(n_first, bool) or not isinstance(n_first, int) or not 0 < n_first < n_frames:
        raise ValueError(f"n_first must be an integer in [1, {n_frames - 1}], got {n_first!r}")
    err = _squared_errors(model, data, seed)
    per_joint = err.reshape(*err.shape[:2], -1, 3)
    if per_joint.shape[2] != len(JOINT_NAMES):
        raise ValueError(f"data must hold {len(JOINT_NAMES)} joints x 3 coordinates")
    rmse_mm = 1000.0 * np.sqrt(per_joint.mean(axis=(0, 1, 3)))
    return tidy(
        [
            metric_rows("mse", err.mean()),
            metric_rows("mse_first", err[:, :n_first].mean()),
            metric_rows("mse_rest", err[:, n_first:].mean()),
            metric_rows("rmse_mm", rmse_mm, joint=list(JOINT_NAMES)),
            metric_rows("rmse_mm", rmse_mm.mean()),
            metric_rows("mse_frame", err.mean(axis=(0, 2)), frame=list(range(n_frames))),
            metric_rows("decode_spread", decode_spread(model, data, seed)),
        ]
    )


def _log_epoch(epoch: int, cfg: TrainConfig, row: dict[str, float]) -> None:
    logger.info(
        "epoch %d/%d train_loss %.6g train_mse %.6g train_kl %.6g test_mse %.6g (%.2fs)",
        epoch,
        cfg.epochs,
        row["train_loss"],
        row["train_mse"],
        row["train_kl"],
        row["test_mse"],
        row["seconds"],
    )


def train_autoencoder(
    model_cfg: AEConfig,
    train_cfg: TrainConfig,
    train: np.ndarray,
    test: np.ndarray,
    *,
    test_every: int = 1,
    progress: bool | None = None,
    fine_tune: FineTune | None = None,
) -> TrainResult:
    """Train a fresh ``model_cfg`` autoencoder on ``train``, evaluating on ``test``: the
    history's ``test_mse`` after every ``test_every``-th and the last epoch (null between; a
    learning curve, nothing is chosen by it); ``seconds`` count the training alone. After
    the epochs, ``fine_tune`` (if given) changes the model in place, and the metrics are
    those of the fine-tuned model (its time counted in ``seconds``, not in the history).

    ``progress=None`` shows a tqdm bar only when stderr is a terminal; every epoch is also
    logged to ``aepromp.train`` at INFO level. Sets torch's thread count to
    ``train_cfg.threads`` for the run and restores it afterwards.
    """
    check_data("train", train, model_cfg.n_input)
    check_data("test", test, model_cfg.n_input)
    if train_cfg.seq_len > train.shape[1]:
        raise ValueError(f"seq_len={train_cfg.seq_len} exceeds the {train.shape[1]} data frames")
    test_every = positive_int("test_every", test_every)
    if model_cfg.model in PER_ACTION:
        raise ValueError(f"{model_cfg.model} is one model per action: train it with"
                         " aepromp.ae_runs.train_per_action")  # fmt: skip
    with torch_threads(train_cfg.threads):
        return fit_autoencoder(model_cfg, train_cfg, train, test, test_every, progress, fine_tune)


#: Changes a trained autoencoder in place after its epochs (:mod:`aepromp.adversarial`).
FineTune = Callable[[Autoencoder], None]


@contextlib.contextmanager
def torch_threads(threads: int) -> Iterator[None]:
    """Run with torch's thread count set to ``threads``, restored afterwards."""
    before = torch.get_num_threads()
    torch.set_num_threads(threads)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def seeded_start(
    build: Callable[[], torch.nn.Module], cfg: TrainConfig
) -> tuple[torch.nn.Module, torch.optim.Optimizer, torch.Generator]:
    """A model built after seeding torch with ``cfg.seed`` (its initial weights), its Adam
    optimiser and the generator of the shuffling and crops: everything random of a run."""
    torch.manual_seed(cfg.seed)
    generator = torch.Generator().manual_seed(cfg.seed)
    model = build()
    # foreach: one fused update of all parameters per step, about 7 % less training time on
    # one CPU thread than torch's default per-tensor loop there (same update rule)
    optimizer = torch.optim.Adam(model.parameters(), lr=cfg.lr, foreach=True)
    return model, optimizer, generator


def fit_autoencoder(
    model_cfg: AEConfig,
    train_cfg: TrainConfig,
    train: np.ndarray,
    test: np.ndarray,
    test_every: int,
    progress: bool | None,
    fine_tune: FineTune | None = None,
) -> TrainResult:
    model, optimizer, generator = seeded_start(lambda: Autoencoder(model_cfg), train_cfg)
    model.fit_skeleton(train)
    data = torch.as_tensor(train, dtype=torch.float32)
    show = sys.stderr.isatty() if progress is None else progress
    history = []
    epochs = tqdm(range(1, train_cfg.epochs + 1), desc=model_cfg.model, disable=not show)
    for epoch in epochs:
        tic = time.perf_counter()
        row = {"epoch": epoch, **_train_epoch(model, optimizer, data, train_cfg, generator)}
        row["seconds"] = time.perf_counter() - tic
        # the evaluation draws from generators of its own: skipping it changes no weights
        row["test_mse"] = (reconstruction_mse(model, test, train_cfg.seed)
                           if tested_epoch(epoch, train_cfg.epochs, test_every, fine_tune)
                           else math.nan)  # fmt: skip
        history.append(row)
        epochs.set_postfix(loss=f"{row['train_loss']:.3g}", test_mse=f"{row['test_mse']:.3g}")
        _log_epoch(epoch, train_cfg, row)
    return finished_run(model, history, train_cfg, train, test, fine_tune)


def tested_epoch(epoch: int, epochs: int, test_every: int, fine_tune: FineTune | None) -> bool:
    """Whether the training loop measures the test MSE after ``epoch`` (of ``epochs``):
    every ``test_every``-th, and the last if ``fine_tune`` changes the model after it (else
    :func:`finished_run` takes the last epoch's from the final metrics: the same value)."""
    if epoch == epochs:
        return fine_tune is not None
    return epoch % test_every == 0


def finished_run(
    model: Autoencoder, history: list[dict[str, float]], cfg: TrainConfig, train: np.ndarray,
    test: np.ndarray, fine_tune: FineTune | None,
) -> TrainResult:  # fmt: skip
    """The result of a run whose epochs are done (``history``, one row per epoch): its model
    changed by ``fine_tune`` (if given; its time counted in the seconds, not the history),
    its metrics (:func:`evaluate` on ``test``, the training MSE, the seconds) and, without
    fine-tuning, the last epoch's test MSE: the metrics' ``mse`` (:func:`tested_epoch`)."""
    seconds = float(sum(row["seconds"] for row in history))
    if fine_tune is not None:
        tic = time.perf_counter()
        fine_tune(model)
        seconds += time.perf_counter() - tic
    if not all(math.isfinite(row["train_loss"]) for row in history):
        logger.warning("non-finite training loss for %s", model.config.model)
    tested = evaluate(model, test, seed=cfg.seed)
    if fine_tune is None:
        history[-1]["test_mse"] = float(tested.loc[tested["metric"] == "mse", "value"].iloc[0])
    metrics = tidy([tested, metric_rows("train_mse", reconstruction_mse(model, train, cfg.seed)),
                    metric_rows("seconds", seconds)])  # fmt: skip
    table = pd.DataFrame(history, columns=list(HISTORY_COLUMNS))
    return TrainResult(model=model.eval(), history=table, metrics=metrics, seconds=seconds)
