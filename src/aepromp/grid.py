"""The autoencoder experiments of thesis section 4.3 as a table of training runs.

Every experiment (figures 4.2-4.6, A.2, A.3, the init-state comparison, the main
models used downstream, and the models of the thesis' future work at the main setting,
experiment "future") is a set of runs that vary some hyper-parameters around the
main setting (hidden 60, latent 16, batch 10, sequence length 50, KL factor 1e-6;
thesis section 4.3.5). A run that several experiments share is trained once: the
Snakemake grid is the set of unique runs (:func:`unique_runs`), and
:func:`experiment_runs` says which experiment uses which run.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence
from typing import Any

import pandas as pd

from .models.registry import (
    ARCHITECTURES,
    GENERATION_BASELINES,
    INIT_STATES,
    PER_ACTION,
    RECURRENT_DECODERS,
    STACKED_KINDS,
    STATELESS,
)
from .names import model_label, number_text
from .tables import AE_RUNS, RUN_COLUMNS

#: The parameters that identify a training run, in the order of the run directories.
RUN_PARAMS: tuple[str, ...] = tuple(RUN_COLUMNS)
#: Their dtypes in the table of runs (``ae_runs.parquet``).
RUN_DTYPES: dict[str, str] = {name: AE_RUNS.columns[name] for name in RUN_PARAMS}
#: The settings of a run besides its model and seed (what an experiment varies).
RUN_SETTINGS: tuple[str, ...] = tuple(p for p in RUN_PARAMS if p not in ("model", "seed"))


def experiment_runs(cfg: Mapping[str, Any]) -> pd.DataFrame:
    """Every (experiment, run) pair of the ``autoencoders`` config section."""
    main = dict(cfg["main"])
    seed = cfg["grid_seed"]
    rows: list[dict[str, Any]] = []

    def add(experiment: str, **changes: Any) -> None:
        rows.append(with_decoder_state({"experiment": experiment, **main, "seed": seed,
                                        **changes}))  # fmt: skip

    for model, run_seed in itertools.product(cfg["models"], cfg["seeds"]):
        add("main", model=model, seed=run_seed)
    future = cfg["future"]
    for model, run_seed in itertools.product(future["models"], future.get("seeds", cfg["seeds"])):
        add("future", model=model, seed=run_seed)
    grid = cfg["latent_hidden"]
    for model, latent, hidden in itertools.product(grid["models"], grid["latent"], grid["hidden"]):
        add("latent_hidden", model=model, latent=latent, hidden=hidden)
    grid = cfg["batch_seq"]
    for model, batch, seq in itertools.product(grid["models"], grid["batch_size"], grid["seq_len"]):
        add("batch_seq", model=model, batch_size=batch, seq_len=seq)
    grid = cfg["kl"]
    for model, factor, run_seed in itertools.product(
        grid["models"], grid["kl_factor"], cfg["seeds"]
    ):
        add("kl", model=model, kl_factor=float(factor), seed=run_seed)
    for model in cfg["latent2d"]["models"]:
        add("latent2d", model=model, latent=2)
    grid = cfg["init_state"]
    for model, init, run_seed in itertools.product(grid["models"], INIT_STATES, cfg["seeds"]):
        add("init_state", model=model, init_state=init, seed=run_seed)
    return AE_RUNS.conform(pd.DataFrame(rows, columns=list(AE_RUNS.columns)))


def with_decoder_state(run: Mapping[str, Any]) -> dict[str, Any]:
    """``run`` with an initial decoder state its model can have: a linear decoder has none
    (:data:`aepromp.models.registry.STATELESS`), a recurrent one keeps ``run``'s."""
    stateless = {} if run["model"] in RECURRENT_DECODERS else {"init_state": STATELESS}
    return {**run, **stateless}


def unique_runs(cfg: Mapping[str, Any]) -> pd.DataFrame:
    """The training runs to execute: :func:`experiment_runs` without repeats, sorted."""
    return runs_of(cfg)


def job_batches(items: Sequence[Any], size: int) -> list[list[Any]]:
    """``items`` (runs, the baselines of runs, figures) in order, ``size`` to a job: one
    process works through a job's items one after the other."""
    items, size = list(items), int(size)
    return [items[start : start + size] for start in range(0, len(items), size)]


def stack_key(run: Mapping[str, Any]) -> tuple[Any, ...] | None:
    """What the runs that train as one stacked model share (:mod:`aepromp.stacked_training`),
    None for a run that trains alone: the encoder and decoder kinds of its architecture
    (:data:`aepromp.models.registry.ARCHITECTURES`; the linear AE and its adversarial
    variant share theirs), its latent and hidden sizes, batch size and crop length, and
    whether its decoder computes its initial state (extra layers). Seeds, KL factors and
    random or zero initial states differ within a stack. A model of one autoencoder per
    action, and an architecture outside :data:`~aepromp.models.registry.STACKED_KINDS`,
    trains alone."""
    kinds = ARCHITECTURES[run["model"]]
    if run["model"] in PER_ACTION or not set(kinds) <= set(STACKED_KINDS):
        return None
    shape = tuple(int(run[name]) for name in ("latent", "hidden", "batch_size", "seq_len"))
    return (*kinds, *shape, run["init_state"] == "learned")


def stacks(keys: Sequence[Any], size: int) -> list[list[int]]:
    """The positions of items with stacking ``keys`` (None: the item stands alone) in
    stacks of at most ``size``: the items of one key together, in the order of their first
    item, split into near-equal stacks of at least two (a key of one item, a stack of one)."""
    groups: dict[Any, list[int]] = {}
    for position, key in enumerate(keys):
        groups.setdefault(("alone", position) if key is None else ("key", key), []).append(position)
    parts = []
    for members in groups.values():
        n_parts = max(1, min(math.ceil(len(members) / size), len(members) // 2))
        bounds = [round(i * len(members) / n_parts) for i in range(n_parts + 1)]
        parts += [members[a:b] for a, b in itertools.pairwise(bounds)]
    return parts


def packed(parts: Sequence[Sequence[int]], size: int) -> list[list[int]]:
    """Consecutive ``parts`` (stacks of positions) packed into jobs of at most ``size``
    positions (a larger part fills a job of its own), in order."""
    jobs: list[list[int]] = []
    for part in parts:
        if jobs and len(jobs[-1]) + len(part) <= size:
            jobs[-1] += part
        else:
            jobs.append(list(part))
    return jobs


def run_batches(cfg: Mapping[str, Any]) -> list[list[int]]:
    """The positions in :func:`unique_runs` of the runs of each training job: whole stacks
    of runs that train together (:func:`stack_key`, :func:`stacks`), packed in order up to
    ``cfg["runs_per_job"]`` runs a job."""
    runs = unique_runs(cfg).to_dict("records")
    size = cfg["runs_per_job"]
    return packed(stacks([stack_key(run) for run in runs], size), size)


def runs_of(
    cfg: Mapping[str, Any], experiments: Sequence[str] | None = None, **where: Any
) -> pd.DataFrame:
    """The unique runs, sorted by :data:`RUN_PARAMS`, that ``experiments`` use (None: all)
    and whose parameters equal ``where`` (e.g. ``seed=0``)."""
    runs = experiment_runs(cfg)
    if experiments is not None:
        runs = runs[runs["experiment"].isin(experiments)]
    for name, value in where.items():
        runs = runs[runs[name] == value]
    runs = runs[list(RUN_PARAMS)].drop_duplicates()
    return runs.sort_values(list(RUN_PARAMS), kind="stable").reset_index(drop=True)


def experiment_rows(grid: pd.DataFrame, runs: pd.DataFrame, experiment: str) -> pd.DataFrame:
    """The rows of ``grid`` (e.g. ``ae_grid``) of the runs that ``experiment`` uses.

    ``runs`` is the table of :func:`experiment_runs` (``ae_runs.parquet``); ValueError if
    the experiment has no runs there.
    """
    wanted = runs.loc[runs["experiment"] == experiment, list(RUN_PARAMS)]
    if wanted.empty:
        present = sorted(runs["experiment"].dropna().unique())
        raise ValueError(f"no runs of experiment {experiment!r} in ae_runs (present: {present})")
    return grid.merge(wanted.drop_duplicates(), on=list(RUN_PARAMS))


def typed_run(run: Mapping[str, Any]) -> dict[str, Any]:
    """The run parameters ``run`` (e.g. the strings of a Snakemake wildcard) as the Python
    values of their :data:`RUN_DTYPES`."""
    return pd.DataFrame([dict(run)]).astype(RUN_DTYPES).iloc[0].to_dict()


def picture_runs(
    variants: Sequence[str], config: Mapping[str, Any]
) -> list[tuple[str, dict[str, Any] | None]]:
    """``(label, run)`` of every strip of a prediction picture (thesis figures 4.14-4.17)
    with ``variants``: ``"joint"`` (run None: the joint space), a model id (the main setting
    at ``prediction.pictures.seed``) or ``"<model>@kl"`` (that model at each of
    ``prediction.pictures.kl_factors``; the KL runs are the grid seed's); a linear decoder's
    run has no initial state (:func:`with_decoder_state`)."""
    ae, pictures = config["autoencoders"], config["prediction"]["pictures"]
    strips: list[tuple[str, dict[str, Any] | None]] = []
    for variant in variants:
        model, _, kl = variant.partition("@")
        if model == "joint":
            strips.append(("joint-space ProMP", None))
        elif kl:
            strips += [
                (f"{model_label(model)}, KL {number_text(float(f))}",
                 with_decoder_state({**ae["main"], "model": model, "kl_factor": float(f),
                                     "seed": ae["grid_seed"]}))
                for f in pictures["kl_factors"]
            ]  # fmt: skip
        else:
            strips.append((model_label(model), with_decoder_state(
                {**ae["main"], "model": model, "seed": pictures["seed"]})))  # fmt: skip
    return strips


def generator_keys(models: Sequence[str], baseline_models: Sequence[str]) -> list[tuple[str, str]]:
    """``(model, space)`` of every generator of the pipeline (the ``generation`` table's
    keys): real motion, the joint-space ProMP, the AE-ProMPs of ``models`` and LSTM-3LR,
    then the action-conditioned LSTM-3LR, in the spaces of ``baseline_models``."""
    return [("real", "real"), ("joint", "joint"), *((m, m) for m in models),
            *((b, m) for b in GENERATION_BASELINES for m in baseline_models)]  # fmt: skip
