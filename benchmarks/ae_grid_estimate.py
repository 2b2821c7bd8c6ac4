"""Estimate the wall time of an autoencoder grid from the runs already trained.

Fits, per model and for runs trained alone and in a stack (:func:`aepromp.grid.stack_key`:
the runs of one shape train as one model, each charged its share of the stack's time), the
seconds per optimiser step of the measured runs (training time of each run in
``results/tables/ae_grid.parquet`` over its epochs x steps per epoch, steps scaled by the
crop length ``seq_len / 50``), then sums the predicted time of every run of another config's
grid (a run of a shape of several runs at the stacked rate) and divides by the number of
parallel jobs::

    python benchmarks/ae_grid_estimate.py --config config/paper.yaml --jobs 2

Steps per epoch need the training-set size, taken from ``results/data/split.parquet``. The
fixed cost of a job (starting Python and torch, reading the data, evaluating, writing) is the
median difference between the Snakemake benchmark of each ``train_ae`` job
(``results/benchmarks/train_ae/``) and the training time of its runs.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import pandas as pd

from aepromp import layout
from aepromp.config import load_config
from aepromp.grid import RUN_PARAMS, run_batches, stack_key, unique_runs


def steps(runs: pd.DataFrame, n_train: int, epochs: int) -> pd.Series:
    """Optimiser steps of each run, weighted by the crop length (cost ~ frames per step)."""
    per_epoch = (n_train / runs["batch_size"]).apply(math.ceil)
    return per_epoch * epochs * runs["seq_len"] / 50


def stacked(runs: pd.DataFrame) -> pd.Series:
    """Whether each run trains in a stack: its :func:`aepromp.grid.stack_key` is that of
    another run of ``runs`` (a grid's unique runs)."""
    keys = pd.Series([stack_key(run) for run in runs.to_dict("records")], index=runs.index)
    counts = keys.map(keys.value_counts(dropna=True))
    return keys.notna() & (counts >= 2)


def job_overhead(benchmarks: Path, measured: pd.DataFrame, measured_cfg: dict) -> float:
    """Median seconds of a ``train_ae`` job spent outside its training loops: its Snakemake
    benchmark minus the training time of its runs (the runs of job ``i`` are
    ``run_batches(measured_cfg)[i]`` of the measured grid's unique runs)."""
    runs = unique_runs(measured_cfg).astype({"model": str, "init_state": str})
    seconds = runs.merge(measured.astype({"model": str, "init_state": str}), how="left",
                         on=list(RUN_PARAMS))["value"]  # fmt: skip
    overheads = []
    for job, batch in enumerate(run_batches(measured_cfg)):
        path = benchmarks / f"job{job:03d}.tsv"
        if path.is_file():
            job_seconds = float(pd.read_csv(path, sep="\t")["s"].iloc[0])
            overheads.append(job_seconds - seconds.iloc[batch].sum())
    if not overheads:
        raise SystemExit(f"no train_ae job benchmarks in {benchmarks}")
    return float(pd.Series(overheads).median())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grid", default=layout.result_table("ae_grid"))
    parser.add_argument("--split", default=layout.data_table("split"))
    parser.add_argument("--benchmarks", default=layout.benchmark_dir("train_ae"))
    parser.add_argument("--config", default="config/paper.yaml")
    parser.add_argument("--measured-config", default=layout.CONFIG,
                        help="the config the measured grid was trained with")  # fmt: skip
    parser.add_argument("--jobs", type=int, default=2, help="jobs running side by side")
    args = parser.parse_args()

    grid = pd.read_parquet(args.grid)
    n_train = int((pd.read_parquet(args.split)["split"] == "train").sum())

    def merged(path: str) -> dict:  # the file merged over config/config.yaml, as Snakemake does
        return load_config(layout.CONFIG, [path], layout.CONFIG_SCHEMA)

    config, measured_cfg = merged(args.config), merged(args.measured_config)
    trained = unique_runs(measured_cfg["autoencoders"])
    trained = trained.assign(stacked=stacked(trained)).astype({"model": str, "init_state": str})
    measured = grid[grid["metric"] == "seconds"][[*RUN_PARAMS, "epochs", "value"]]
    measured = measured.astype({"model": str, "init_state": str}).merge(
        trained, on=list(RUN_PARAMS), how="left")  # fmt: skip
    measured = measured.assign(steps=steps(measured, n_train, measured["epochs"]))
    rate = measured["value"] / measured["steps"]
    per_step = rate.groupby([measured["model"], measured["stacked"]]).median()
    runs = unique_runs(config["autoencoders"])
    runs = runs.assign(stacked=stacked(runs))

    def step_seconds(run: pd.Series) -> float:  # the stacked or lone rate, else the other
        for key in ((run["model"], run["stacked"]), (run["model"], not run["stacked"])):
            if key in per_step.index:
                return float(per_step[key])
        raise SystemExit(f"no measured run of model {run['model']}")

    predicted = steps(runs, n_train, config["autoencoders"]["epochs"]) * runs.apply(
        step_seconds, axis=1)  # fmt: skip

    overhead = job_overhead(Path(args.benchmarks), measured, measured_cfg["autoencoders"])
    n_jobs = len(run_batches(config["autoencoders"]))
    print(f"measured: {len(measured)} runs, {measured['value'].sum() / 3600:.2f} h of training,"
          f" {overhead:.1f} s fixed cost per job")  # fmt: skip
    print("median seconds per step (50-frame crops), alone and a member's share in a stack:")
    for (model, in_stack), value in per_step.items():
        print(f"  {model:16s} {'stacked' if in_stack else 'alone':8s} {1000 * value:6.2f} ms")
    hours = (predicted.sum() + overhead * n_jobs) / 3600
    print(f"{args.config}: {len(runs)} runs ({int(runs['stacked'].sum())} in stacks) in"
          f" {n_jobs} jobs, {hours:.1f} h of job time,")  # fmt: skip
    print(f"  about {hours / args.jobs:.1f} h wall time with {args.jobs} parallel jobs")


if __name__ == "__main__":
    main()
