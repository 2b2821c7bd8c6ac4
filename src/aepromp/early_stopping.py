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
from collections.abc import Callable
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


def fit_early_stopping(
    model: torch.nn.Module,
    train_epoch: Callable[[], float],
    validation_error: Callable[[], float],
    stopping: EarlyStopping,
    *,
    desc: str,
    progress: bool | None = None,
) -> pd.DataFrame:
    """Run ``train_epoch`` (one pass, returns its training MSE) and then
    ``validation_error`` until ``stopping`` says stop; ``model`` ends with the weights of the
    epoch of the lowest (strictly improved, finite) validation error. ``progress``: a tqdm
    bar named ``desc`` (None: only when stderr is a terminal); every epoch is logged.

    Returns the history: ``epoch``, ``train_mse``, ``val_mse``, ``seconds`` and
    ``best_epoch`` (the kept epoch on every row; 0 and the initial weights, with a warning,
    if no epoch gave a finite validation error).
    """
    best_error, best_epoch = math.inf, 0
    best_state = copy.deepcopy(model.state_dict())
    rows = []
    show = sys.stderr.isatty() if progress is None else progress
    bar = tqdm(range(1, stopping.max_epochs + 1), desc=desc, disable=not show)
    for epoch in bar:
        tic = time.perf_counter()
        row = {"epoch": epoch, "train_mse": train_epoch(), "val_mse": validation_error()}
        rows.append({**row, "seconds": time.perf_counter() - tic})
        if row["val_mse"] < best_error:
            best_error, best_epoch = row["val_mse"], epoch
            best_state = copy.deepcopy(model.state_dict())
        bar.set_postfix(val_mse=f"{row['val_mse']:.3g}", best=best_epoch)
        logger.info("epoch %d/%d train_mse %.6g val_mse %.6g best epoch %d (%.2fs)", epoch,
                    stopping.max_epochs, row["train_mse"], row["val_mse"], best_epoch,
                    rows[-1]["seconds"])  # fmt: skip
        if epoch - best_epoch >= stopping.patience:
            break
    bar.close()
    if best_epoch == 0:
        logger.warning("%s: no epoch gave a finite validation error; initial weights kept", desc)
    model.load_state_dict(best_state)
    return pd.DataFrame(rows).assign(best_epoch=best_epoch)
