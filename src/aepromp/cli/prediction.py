"""Movement prediction (thesis section 4.4): predict, train-baseline, predict-baselines,
gather-prediction, predict-pictures, time-prediction."""

from __future__ import annotations

import argparse
import logging

import torch

from ..arguments import BaselineTraining, Strip
from ..baseline_training import baseline_run, train_baselines
from ..grid import typed_run
from ..models.autoencoders import load_model
from ..models.baselines import save_baseline
from ..models.registry import ACTION_CONDITIONED
from ..prediction.experiments import baseline_table, prediction_table, replicate_prediction
from ..prediction.pictures import pictures_table
from ..prediction.rows import PREDICTION_EXPERIMENTS, label_experiments
from ..spaces import load_space, load_space_files
from ..split import baseline_sets
from ..tables import (
    AE_RUNS,
    BASELINE_HISTORY,
    PREDICTION,
    PREDICTION_PICTURES,
    PREDICTION_TIMING,
    PROMP_NOISE,
    SPLIT,
    TRAJECTORIES,
    read_concat,
    read_table,
    write_table,
)
from ..timing import prediction_timing_table
from .options import (
    Command,
    add_data,
    add_primitives,
    add_replicate,
    add_sections,
    add_spaces,
    add_threads,
    add_timing,
    command,
    json_object,
    read_data,
    records,
    run_seed,
    space_replicate,
)

log = logging.getLogger("aepromp")
COMMANDS: dict[str, Command] = {}


def _add_run(p: argparse.ArgumentParser) -> None:
    p.add_argument("--run", type=json_object, help="JSON: the run's parameters (with --model)")
    p.add_argument("--epochs", type=int, help="the run's training epochs (with --model)")


def _add_fps(p: argparse.ArgumentParser) -> None:
    p.add_argument("--fps", type=float, required=True,
                   help="the trajectories' frames per second (align_trim.fps), of the velocity"
                   " jump at the start of a prediction")  # fmt: skip


def _predict_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", help="model.pt of the autoencoder run (omit: the joint space)")
    _add_run(p)
    add_data(p, replicates=True)
    add_replicate(p)
    add_sections(p, "promp", "prediction")
    _add_fps(p)
    add_primitives(p)
    p.add_argument("--sweep", action="store_true", help="the basis sweep (figure 4.7)")
    p.add_argument("--experiment", help="experiment label (default: from ae_runs when gathered)")
    add_threads(p)
    p.add_argument("--out", required=True, help="output: per-trajectory rows (.parquet)")
    p.add_argument("--calibrate", action="store_true",
                   help="choose the noise model on the calibration performers and score the"
                   " model and conformal variants of the predictive distribution")  # fmt: skip
    p.add_argument("--noise-out", help="output: the noise model's candidates and choice"
                   " (.parquet; empty without --calibrate)")  # fmt: skip


@command(COMMANDS, "predict", "movement prediction by the primitives in one space (section 4.4)",
         _predict_arguments)  # fmt: skip
def predict(args: argparse.Namespace) -> None:
    torch.set_num_threads(args.threads)
    run = typed_run(args.run) if args.run else None
    replicate = space_replicate(args, run)
    rows, choices = prediction_table(
        load_space(args.model, run_seed(run)), *read_data(args, replicate), args.promp,
        args.prediction, fps=args.fps, primitives=args.primitives, sweep=args.sweep,
        calibrate=args.calibrate,
        experiment=args.experiment, run=run, epochs=args.epochs, replicate=replicate,
    )  # fmt: skip
    meta = {"step": "predict", "run": args.run, "promp": args.promp,
            "primitives": args.primitives, "prediction": args.prediction}  # fmt: skip
    write_table(rows, args.out, PREDICTION, **meta)
    if args.noise_out:
        write_table(PROMP_NOISE.empty() if choices is None else choices, args.noise_out,
                    PROMP_NOISE, **meta)  # fmt: skip
    chosen = choices[choices["chosen"]] if choices is not None else choices
    for row in [] if chosen is None else chosen.itertuples():
        log.info("%s, %s: noise model shrinkage %g, noise scale %g (calibration NLL %.3g)",
                 row.space, row.method, row.shrinkage, row.noise_scale, row.nll)  # fmt: skip
    statuses = rows.loc[rows["metric"] == "mse", "status"].value_counts().to_dict()
    log.info("%s: %d rows; predictions %s", rows["space"].iloc[0], len(rows), statuses)


def _train_baseline_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--baselines", type=records(BaselineTraining), required=True,
                   help="JSON: the baselines of this job (method, AE, run, files)")  # fmt: skip
    add_data(p)
    p.add_argument("--settings", type=json_object, required=True,
                   help="JSON: baselines config section")  # fmt: skip
    add_threads(p)


@command(COMMANDS, "train-baseline",
         "train LSTM-3LR, GRU or the action-conditioned LSTM-3LR in AEs' latent spaces"
         " (those of one method together)", _train_baseline_arguments)  # fmt: skip
def train_baseline(args: argparse.Namespace) -> None:
    fit, validation, fit_actions, validation_actions = baseline_sets(
        read_table(args.trajectories, TRAJECTORIES), read_table(args.split, SPLIT))  # fmt: skip
    log.info("%d training and %d validation trajectories", len(fit), len(validation))
    runs, keys = [], []
    for record in args.baselines:
        run = typed_run(record.run)
        labels = {}
        if record.method in ACTION_CONDITIONED:
            labels = {"train_actions": fit_actions, "validation_actions": validation_actions}
        runs.append(baseline_run(record.method, load_model(record.autoencoder), fit, validation,
                                 args.settings, run, args.threads, **labels))  # fmt: skip
        keys.append({"method": record.method, **run})
    for record, key, result in zip(args.baselines, keys, train_baselines(runs, keys),
                                   strict=True):  # fmt: skip
        save_baseline(result.model, record.model)
        meta = {"step": "train_baseline", "method": record.method, "run": record.run}
        write_table(result.history, record.history, BASELINE_HISTORY, **meta)
        history = result.history
        log.info("%s in the space of %s: validation MSE %.3g at epoch %d (of %d run) in %.1f s",
                 record.method, key["model"], history["val_mse"].min(),
                 history["best_epoch"].iloc[0], len(history), result.seconds)  # fmt: skip


def _predict_baselines_arguments(p: argparse.ArgumentParser) -> None:
    add_spaces(p, one=True)
    _add_run(p)
    add_data(p)
    add_sections(p, "prediction")
    _add_fps(p)
    add_threads(p)
    p.add_argument("--out", required=True, help="output: per-trajectory rows (.parquet)")


@command(COMMANDS, "predict-baselines", "the prediction baselines in one space",
         _predict_baselines_arguments)  # fmt: skip
def predict_baselines(args: argparse.Namespace) -> None:
    torch.set_num_threads(args.threads)
    run = typed_run(args.run) if args.run else None
    space, learned = load_space_files(args.space, run_seed(run))
    rows = baseline_table(
        space, read_table(args.trajectories, TRAJECTORIES), read_table(args.split, SPLIT),
        args.prediction, learned, fps=args.fps, run=run, epochs=args.epochs,
    )  # fmt: skip
    write_table(rows, args.out, PREDICTION, step="predict_baselines", run=args.run)
    log.info("baselines %s: %d rows", sorted(set(rows["method"])), len(rows))


def _gather_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("rows", nargs="+", help="the .parquet files of aepromp predict")
    p.add_argument("--runs", required=True, help="ae_runs.parquet (which experiment uses a run)")
    p.add_argument("--out", required=True, help="output: prediction.parquet")
    p.add_argument("--noise", nargs="+", default=[],
                   help="the noise-model files of aepromp predict (--noise-out)")  # fmt: skip
    p.add_argument("--noise-out", help="output: promp_noise.parquet (with --noise)")


@command(COMMANDS, "gather-prediction", "the prediction table of all spaces", _gather_arguments)
def gather_prediction(args: argparse.Namespace) -> None:
    rows = label_experiments(read_concat(args.rows, PREDICTION), read_table(args.runs, AE_RUNS),
                             PREDICTION_EXPERIMENTS)  # fmt: skip
    write_table(rows, args.out, PREDICTION, step="gather_prediction")
    log.info("prediction table: %d rows of %d files", len(rows), len(args.rows))
    if bool(args.noise) != bool(args.noise_out):
        raise ValueError("--noise and --noise-out go together")
    if args.noise:
        noise = read_concat(args.noise, PROMP_NOISE)
        write_table(noise, args.noise_out, PROMP_NOISE, step="gather_prediction")


def _pictures_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--strips", type=records(Strip), required=True,
                   help="JSON: the strips (figure, action, label, model.pt or null)")  # fmt: skip
    add_data(p, replicates=True)
    add_sections(p, "promp", "prediction")
    add_threads(p)
    p.add_argument("--out", required=True, help="output: prediction_pictures.parquet")


@command(COMMANDS, "predict-pictures", "prediction pictures (figures 4.14-4.17)",
         _pictures_arguments)  # fmt: skip
def predict_pictures(args: argparse.Namespace) -> None:
    torch.set_num_threads(args.threads)
    noise = {s.noise: read_table(s.noise, PROMP_NOISE) for s in args.strips if s.noise}
    replicate = args.prediction["pictures"]["seed"]
    table = pictures_table(args.strips, *read_data(args, replicate), args.promp,
                           replicate_prediction(args.prediction, replicate),
                           noise=noise)  # fmt: skip
    write_table(table, args.out, PREDICTION_PICTURES, step="predict_pictures",
                prediction=args.prediction)  # fmt: skip


def _time_prediction_arguments(p: argparse.ArgumentParser) -> None:
    add_timing(p, "prediction", "prediction_timing.parquet")
    add_primitives(p)


@command(COMMANDS, "time-prediction", "prediction time per space (figure 4.8)",
         _time_prediction_arguments)  # fmt: skip
def time_prediction(args: argparse.Namespace) -> None:
    torch.set_num_threads(args.threads)
    seed = args.prediction["timing"]["seed"]
    table = prediction_timing_table(
        [load_space_files(files, seed) for files in args.spaces], *read_data(args, seed),
        args.promp, args.prediction, args.threads, args.primitives,
    )  # fmt: skip
    write_table(table, args.out, PREDICTION_TIMING, step="time_prediction",
                timing=args.prediction["timing"])  # fmt: skip
    for row in table.itertuples(index=False):
        log.info("%s %s %s k=%d: %.3g ms", row.method, row.space, row.mode, row.observed,
                 1e3 * row.seconds)  # fmt: skip
