"""One autoencoder run of the grid (:mod:`aepromp.grid`): its data, read once per training
job (:class:`TrainingSets`), and its training by :func:`aepromp.train.train_autoencoder` with
the run's settings, or, for the thesis' future work, one model per action trained on each
action's motion (thesis chapter 5, :func:`train_per_action`) and the adversarial fine-tuning
of a decoder after its epochs (thesis 6.1, :mod:`aepromp.adversarial`)."""

from __future__ import annotations

import logging
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from .grid import stack_key, stacks
from .models.autoencoders import AEConfig, positive_int
from .models.registry import ADVERSARIAL, PER_ACTION
from .split import motions_by_action, split_tensors
from .stacked_training import fit_autoencoders
from .tables import AE_HISTORY, AE_METRICS
from .train import (
    HISTORY_COLUMNS,
    FineTune,
    TrainConfig,
    TrainResult,
    check_data,
    fit_autoencoder,
    tidy,
    torch_threads,
    train_autoencoder,
)

logger = logging.getLogger("aepromp.train")


@dataclass(frozen=True)
class TrainingSets:
    """The motion of the autoencoder runs (``aepromp train-ae`` reads it once per job): the
    training and test split pooled (sample-id order) and by action."""

    train: np.ndarray
    test: np.ndarray
    train_by_action: dict[str, np.ndarray]
    test_by_action: dict[str, np.ndarray]

    @classmethod
    def of(cls, trajectories: pd.DataFrame, split: pd.DataFrame) -> TrainingSets:
        """The sets of the ``trajectories`` and ``split`` tables."""
        train, test = split_tensors(trajectories, split)
        by_action = [motions_by_action(trajectories, split, part) for part in ("train", "test")]
        return cls(train, test, *by_action)


def train_run(
    run: Mapping[str, Any], settings: Mapping[str, Any], sets: TrainingSets, threads: int = 1
) -> TrainResult:
    """The autoencoder run ``run`` on ``sets`` (``aepromp train-ae``): :func:`train_ae_run`
    on the training and test split, or per action for a model of one autoencoder per action
    (:data:`aepromp.models.registry.PER_ACTION`)."""
    if run["model"] in PER_ACTION:
        return train_ae_run(run, settings, sets.train_by_action, sets.test_by_action, threads)
    by_action = sets.train_by_action if run["model"] in ADVERSARIAL else None
    return train_ae_run(run, settings, sets.train, sets.test, threads, by_action=by_action)


def train_ae_run(
    run: Mapping[str, Any], settings: Mapping[str, Any],
    train: np.ndarray | Mapping[str, np.ndarray], test: np.ndarray | Mapping[str, np.ndarray],
    threads: int = 1, *, by_action: Mapping[str, np.ndarray] | None = None,
) -> TrainResult:  # fmt: skip
    """The autoencoder run ``run`` (the parameters of :data:`aepromp.grid.RUN_PARAMS`)
    trained with ``settings`` (``epochs``, ``lr``, ``test_every`` of the ``autoencoders``
    config, and ``adversarial`` for an adversarial model); its metrics and history carry
    the run's parameters (the metrics its epochs).

    ``train`` and ``test`` are ``(N, T, 75)`` arrays, or for a model of one autoencoder per
    action (:data:`aepromp.models.registry.PER_ACTION`) action -> array
    (:func:`train_per_action`). An adversarial model
    (:data:`aepromp.models.registry.ADVERSARIAL`) needs ``by_action``, the training motion
    by action, whose ProMPs generate the motion its discriminator sees."""
    per_action = run["model"] in PER_ACTION
    if per_action != isinstance(train, Mapping) or per_action != isinstance(test, Mapping):
        need = "action -> array" if per_action else "arrays"
        raise ValueError(f"model {run['model']} trains on {need} of train and test motion")
    actions = tuple(train) if isinstance(train, Mapping) else ()
    model_cfg, train_cfg = run_configs(run, settings, threads, actions)
    logger.info("training %s on %d trajectories, testing on %d", model_cfg, _count(train),
                _count(test))  # fmt: skip
    if per_action:
        result = train_per_action(model_cfg, train_cfg, train, test,
                                  test_every=settings["test_every"])  # fmt: skip
    else:
        result = train_autoencoder(model_cfg, train_cfg, train, test,
                                   test_every=settings["test_every"],
                                   fine_tune=_fine_tune(run, settings, by_action))  # fmt: skip
    return with_run(result, run, train_cfg.epochs)


def run_configs(
    run: Mapping[str, Any], settings: Mapping[str, Any], threads: int = 1,
    actions: tuple[str, ...] = (),
) -> tuple[AEConfig, TrainConfig]:  # fmt: skip
    """The architecture and training settings of the run ``run`` with ``settings`` (of
    :func:`train_ae_run`)."""
    missing = sorted({"epochs", "lr", "test_every"} - set(settings))
    if missing:
        raise ValueError(f"the training settings lack {missing} (keys of the autoencoders config)")
    model_cfg = AEConfig(**{key: run[key] for key in ("model", "latent", "hidden", "init_state")},
                         actions=actions)  # fmt: skip
    train_cfg = TrainConfig(
        epochs=settings["epochs"], lr=settings["lr"], batch_size=run["batch_size"],
        seq_len=run["seq_len"], kl_factor=run["kl_factor"], seed=run["seed"], threads=threads,
    )  # fmt: skip
    return model_cfg, train_cfg


def with_run(result: TrainResult, run: Mapping[str, Any], epochs: int) -> TrainResult:
    """``result`` whose metrics and history carry the run's parameters (the metrics its
    ``epochs`` too)."""
    metrics = AE_METRICS.conform(result.metrics.assign(**run, epochs=epochs))
    history = AE_HISTORY.conform(result.history.assign(**run))
    return TrainResult(result.model, history, metrics, result.seconds)


def train_runs(
    runs: Sequence[Mapping[str, Any]], settings: Mapping[str, Any], sets: TrainingSets,
    threads: int = 1,
) -> Iterator[tuple[int, TrainResult]]:  # fmt: skip
    """The runs of a training job (``aepromp train-ae``), as ``(position, result)`` when each
    is done: the runs that share a :func:`aepromp.grid.stack_key` as one stacked model
    (:func:`aepromp.stacked_training.fit_autoencoders`), the others alone
    (:func:`train_run`)."""
    for stack in stacks([stack_key(run) for run in runs], len(runs)):
        if len(stack) == 1:
            yield stack[0], train_run(runs[stack[0]], settings, sets, threads)
            continue
        members = [runs[i] for i in stack]
        configs = [run_configs(run, settings, threads) for run in members]
        logger.info("training %d runs of %s as one stack on %d trajectories, testing on %d",
                    len(members), configs[0][0], len(sets.train), len(sets.test))  # fmt: skip
        tunes = [_fine_tune(run, settings, sets.train_by_action) for run in members]
        with torch_threads(threads):
            results = fit_autoencoders([c[0] for c in configs], [c[1] for c in configs],
                                       sets.train, sets.test, settings["test_every"],
                                       fine_tunes=tunes)  # fmt: skip
        for i, run, result in zip(stack, members, results, strict=True):
            yield i, with_run(result, run, settings["epochs"])


def _count(data: np.ndarray | Mapping[str, np.ndarray]) -> int:
    return sum(map(len, data.values())) if isinstance(data, Mapping) else len(data)


def _fine_tune(
    run: Mapping[str, Any], settings: Mapping[str, Any],
    by_action: Mapping[str, np.ndarray] | None,
) -> FineTune | None:  # fmt: skip
    """The adversarial fine-tuning of an adversarial ``run`` (None for the others)."""
    if run["model"] not in ADVERSARIAL:
        return None
    if by_action is None or "adversarial" not in settings:
        raise ValueError(f"model {run['model']} is fine-tuned adversarially: give the training"
                         " motion by action and the autoencoders.adversarial settings")  # fmt: skip
    from .adversarial import AdversarialConfig, fine_tune

    config = AdversarialConfig.of(settings["adversarial"])
    return lambda model: fine_tune(model, by_action, config, seed=int(run["seed"]))


def train_per_action(
    model_cfg: AEConfig, train_cfg: TrainConfig, train: Mapping[str, np.ndarray],
    test: Mapping[str, np.ndarray], *, test_every: int = 1, progress: bool | None = None,
) -> TrainResult:  # fmt: skip
    """One autoencoder per action of ``model_cfg.actions`` (:class:`aepromp.models.routed.
    PerAction`), each trained like :func:`train_autoencoder` with ``train_cfg`` (its seed
    too) on its action's ``train`` trajectories and evaluated on its ``test`` ones. The
    history and metrics are those of all actions pooled (:func:`pooled_result`)."""
    from .models.routed import PerAction

    if set(train) != set(model_cfg.actions) or set(test) != set(model_cfg.actions):
        raise ValueError(f"train and test must hold the motion of the actions"
                         f" {model_cfg.actions}, got {sorted(train)} and"
                         f" {sorted(test)}")  # fmt: skip
    results = {}
    with torch_threads(train_cfg.threads):
        for action in model_cfg.actions:
            check_data(f"train[{action}]", train[action], model_cfg.n_input)
            check_data(f"test[{action}]", test[action], model_cfg.n_input)
            results[action] = fit_autoencoder(model_cfg, train_cfg, train[action], test[action],
                                   positive_int("test_every", test_every), progress)  # fmt: skip
    model = PerAction({action: result.model for action, result in results.items()})
    n_train = {action: len(train[action]) for action in results}
    n_test = {action: len(test[action]) for action in results}
    history, metrics = pooled_result(results, n_train, n_test)
    seconds = float(sum(result.seconds for result in results.values()))
    return TrainResult(model.eval(), history, metrics, seconds)


def pooled_result(
    results: Mapping[str, TrainResult], n_train: Mapping[str, int], n_test: Mapping[str, int]
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The history and metrics of all actions of per-action ``results`` pooled, exactly as
    if one model had been evaluated on all trajectories (``n_train`` and ``n_test``: the
    actions' counts of training and test trajectories, all of the same length): means
    weighted by the counts, root mean squares pooled as squares, seconds summed."""
    actions = list(results)
    test_w = np.array([n_test[a] for a in actions], dtype=np.float64)
    train_w = np.array([n_train[a] for a in actions], dtype=np.float64)
    test_w, train_w = test_w / test_w.sum(), train_w / train_w.sum()
    histories = [results[a].history for a in actions]
    history = histories[0][["epoch"]].copy()

    def stacked(column: str) -> np.ndarray:
        return np.stack([h[column].to_numpy(dtype=np.float64) for h in histories], axis=1)

    for column in ("train_loss", "train_mse", "train_kl"):
        history[column] = stacked(column) @ train_w
    history["seconds"] = stacked("seconds").sum(axis=1)
    history["test_mse"] = stacked("test_mse") @ test_w
    # every action's metrics have the same rows in the same order (one evaluate each)
    table = results[actions[0]].metrics.drop(columns="value").reset_index(drop=True)
    values = np.stack([results[a].metrics["value"].to_numpy() for a in actions], axis=1)
    metric = table["metric"].to_numpy(dtype=str)
    weights = np.where((metric == "train_mse")[:, None], train_w, test_w)
    pooled = (values * weights).sum(axis=1)
    squares = np.isin(metric, ["rmse_mm", "decode_spread"])
    pooled[squares] = np.sqrt((values[squares] ** 2 * weights[squares]).sum(axis=1))
    pooled[metric == "seconds"] = values[metric == "seconds"].sum(axis=1)
    table["value"] = pooled
    rmse = table["metric"] == "rmse_mm"
    table.loc[rmse & table["joint"].isna(), "value"] = table.loc[rmse & table["joint"].notna(),
                                                                "value"].mean()  # fmt: skip
    return history[list(HISTORY_COLUMNS)], tidy([table])
