"""Early stopping: train epoch by epoch until the validation error has not improved for
``patience`` epochs (or ``max_epochs`` have run) and keep the weights of the best epoch.

Not in the thesis (section 4.4.4 gives the learned baselines no training budget): the
design's "equal effort" trains every learned model to convergence, judged on training
performers held out for it (``split.validation_performers``), never on the test split.
"""

from __future__ import annotations

import copy
import logging
import math
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import pandas as pd
import torch
from tqdm.auto import tqdm

from .models.autoencoders import positive_int

logger = logging.getLogger("aepromp.train")


@dataclass(frozen=True)
class EarlyStopping:
    """Stop after ``patience`` epochs without a lower validation error, at the latest after
    ``max_epochs`` (config keys ``baselines.patience`` and ``baselines.max_epochs``)."""

    max_epochs: int
    patience: int

    def __post_init__(self) -> None:
        object.__setattr__(self, "max_epochs", positive_int("max_epochs", self.max_epochs))
        object.__setattr__(self, "patience", positive_int("patience", self.patience))


class BestEpoch:
    """The history of a model trained under ``stopping`` so far: its epochs' rows, the epoch
    of the lowest (strictly improved, finite) validation error ``val_name`` and a copy of the
    model's weights then (:func:`fit_early_stopping`; the members of a stack keep one each,
    :mod:`aepromp.stacked_training`)."""

    def __init__(self, model: torch.nn.Module, stopping: EarlyStopping, val_name: str) -> None:
        self.model, self.stopping, self.val_name = model, stopping, val_name
        self.error, self.epoch = math.inf, 0
        self.state = copy.deepcopy(model.state_dict())
        self.rows: list[dict[str, float]] = []

    def record(self, row: dict[str, float]) -> bool:
        """Add an epoch's ``row`` (its ``epoch`` and errors; the model has that epoch's
        weights); True when the training should stop (``patience`` epochs without a better
        validation error, or ``max_epochs``)."""
        self.rows.append(row)
        if row[self.val_name] < self.error:
            self.error, self.epoch = row[self.val_name], row["epoch"]
            self.state = copy.deepcopy(self.model.state_dict())
        stop = row["epoch"] - self.epoch >= self.stopping.patience
        return stop or row["epoch"] >= self.stopping.max_epochs

    def finish(self, desc: str) -> pd.DataFrame:
        """Give the model the weights of the best epoch; the history with ``best_epoch`` (0
        and the initial weights, with a warning, if no epoch gave a finite validation
        error)."""
        if self.epoch == 0:
            logger.warning("%s: no epoch gave a finite validation error; initial weights kept",
                           desc)  # fmt: skip
        self.model.load_state_dict(self.state)
        return pd.DataFrame(self.rows).assign(best_epoch=self.epoch)


def log_epoch(best: BestEpoch, row: dict[str, float], train_name: str, desc: str = "") -> None:
    """Log an epoch's ``row`` (training and validation error, seconds) of ``best``'s model."""
    logger.info("%sepoch %d/%d %s %.6g %s %.6g best epoch %d (%.2fs)", desc, row["epoch"],
                best.stopping.max_epochs, train_name, row[train_name], best.val_name,
                row[best.val_name], best.epoch, row["seconds"])  # fmt: skip


def fit_early_stopping(
    model: torch.nn.Module,
    train_epoch: Callable[[], float],
    validation_error: Callable[[], float | Mapping[str, float]],
    stopping: EarlyStopping,
    *,
    desc: str,
    progress: bool | None = None,
    names: tuple[str, str] = ("train_mse", "val_mse"),
) -> pd.DataFrame:
    """Run ``train_epoch`` (one pass, returns its training error) and then
    ``validation_error`` until ``stopping`` says stop; ``model`` ends with the weights of the
    epoch of the lowest (strictly improved, finite) validation error. ``progress``: a tqdm
    bar named ``desc`` (None: only when stderr is a terminal); every epoch is logged.
    ``validation_error`` may return a mapping: its ``names[1]`` entry is the validation
    error, the others are further columns of the history.

    Returns the history: ``epoch``, the training and validation errors (columns ``names``),
    any further validation columns, ``seconds`` and ``best_epoch`` (the kept epoch on every
    row; 0 and the initial weights, with a warning, if no epoch gave a finite validation
    error).
    """
    train_name, val_name = names
    best = BestEpoch(model, stopping, val_name)
    show = sys.stderr.isatty() if progress is None else progress
    bar = tqdm(range(1, stopping.max_epochs + 1), desc=desc, disable=not show)
    for epoch in bar:
        tic = time.perf_counter()
        row = {"epoch": epoch, train_name: train_epoch()}
        held_out = validation_error()
        row.update(held_out if isinstance(held_out, Mapping) else {val_name: held_out})
        row["seconds"] = time.perf_counter() - tic
        stop = best.record(row)
        bar.set_postfix({val_name: f"{row[val_name]:.3g}", "best": best.epoch})
        log_epoch(best, row, train_name)
        if stop:
            break
    bar.close()
    return best.finish(desc)
