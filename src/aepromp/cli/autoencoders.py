"""The autoencoder grid (thesis section 4.3): train-ae, gather-ae, encode-latent2d."""

from __future__ import annotations

import argparse
import logging

from ..ae_runs import TrainingSets, train_runs
from ..arguments import TrainingRun
from ..grid import experiment_runs, typed_run
from ..latent import latent2d_table
from ..models.autoencoders import load_model, save_model
from ..tables import (
    AE_GRID,
    AE_HISTORY,
    AE_LATENT2D,
    AE_METRICS,
    AE_RUNS,
    SPLIT,
    TRAJECTORIES,
    read_concat,
    read_table,
    write_table,
)
from .options import Command, add_data, add_threads, command, json_object, records

log = logging.getLogger("aepromp")
COMMANDS: dict[str, Command] = {}


def _train_ae_arguments(p: argparse.ArgumentParser) -> None:
    add_data(p)
    p.add_argument("--runs", type=records(TrainingRun), required=True,
                   help="JSON: the runs of this job (parameters and output files)")  # fmt: skip
    p.add_argument("--settings", type=json_object, required=True, help="JSON: epochs, lr")
    add_threads(p)


@command(COMMANDS, "train-ae", "train and evaluate autoencoder runs (those of one shape together)",
         _train_ae_arguments)  # fmt: skip
def train_ae(args: argparse.Namespace) -> None:
    sets = TrainingSets.of(read_table(args.trajectories, TRAJECTORIES),
                           read_table(args.split, SPLIT))  # fmt: skip
    runs = [typed_run(record.run) for record in args.runs]
    for i, result in train_runs(runs, args.settings, sets, args.threads):
        record, run = args.runs[i], runs[i]
        save_model(result.model, record.model)
        meta = {"step": "train_ae", "run": run, "settings": args.settings}
        write_table(result.metrics, record.metrics, AE_METRICS, **meta)
        write_table(result.history, record.history, AE_HISTORY, **meta)
        log.info("%s done in %.1f s", record.model, result.seconds)


def _gather_ae_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("metrics", nargs="+", help="metrics.parquet of every run")
    p.add_argument("--settings", type=json_object, required=True,
                   help="JSON: autoencoders config")  # fmt: skip
    p.add_argument("--grid", required=True, help="output: ae_grid.parquet")
    p.add_argument("--runs", required=True, help="output: ae_runs.parquet (experiment, run)")


@command(COMMANDS, "gather-ae", "gather the metrics of all autoencoder runs",
         _gather_ae_arguments)  # fmt: skip
def gather_ae(args: argparse.Namespace) -> None:
    grid = read_concat(args.metrics, AE_METRICS)
    meta = {"step": "gather_ae", "settings": args.settings}
    write_table(grid, args.grid, AE_GRID, **meta)
    write_table(experiment_runs(args.settings), args.runs, AE_RUNS, **meta)
    log.info("gathered %d runs, %d metric rows", len(args.metrics), len(grid))


def _latent2d_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("models", nargs="+", help="model.pt of the latent-2 runs")
    add_data(p)
    p.add_argument("--actions", nargs="*", default=[], help="action ids to encode")
    p.add_argument("--n-trajectories", type=int, default=30, help="test trajectories per action")
    p.add_argument("--out", required=True)


@command(COMMANDS, "encode-latent2d", "2D latent trajectories for figures 4.6, A.2, A.3",
         _latent2d_arguments)  # fmt: skip
def encode_latent2d(args: argparse.Namespace) -> None:
    models = [load_model(path) for path in args.models]
    latent = latent2d_table(models, read_table(args.trajectories, TRAJECTORIES),
                            read_table(args.split, SPLIT), args.actions,
                            args.n_trajectories)  # fmt: skip
    write_table(latent, args.out, AE_LATENT2D, step="encode_latent2d", actions=args.actions)
