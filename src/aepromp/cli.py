"""The ``aepromp`` command line: every pipeline step, callable by hand or by a Snakemake rule.

Each command reads its inputs, calls the library and writes its outputs; the logic
lives in the library modules. Run ``aepromp COMMAND --help`` for the options.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import pandas as pd

from . import tables

log = logging.getLogger("aepromp")
MISSING_LIST = "samples_with_missing_skeletons.txt"
MANIFEST = "manifest.parquet"
COMMANDS: dict[str, Callable[[argparse.Namespace], None]] = {}


def command(name: str) -> Callable[[Callable[[argparse.Namespace], None]], Callable]:
    """Register a function as the handler of sub-command ``name``."""

    def register(fn: Callable[[argparse.Namespace], None]) -> Callable:
        COMMANDS[name] = fn
        return fn

    return register


def settings(text: str) -> dict:
    """Parse a JSON object given on the command line (a config section)."""
    value = json.loads(text)
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"expected a JSON object, got {text!r}")
    return value


@command("synthesize")
def _synthesize(args: argparse.Namespace) -> None:
    from .synthetic import generate_dataset

    manifest = generate_dataset(
        args.out, actions=args.actions, workers=args.workers, **args.settings
    )
    # The release keeps its missing-skeleton list beside the data, not among the files.
    for written, wanted in ((MISSING_LIST, args.missing_list), (MANIFEST, args.manifest)):
        if wanted:
            Path(wanted).parent.mkdir(parents=True, exist_ok=True)
            os.replace(Path(args.out) / written, wanted)
    log.info("wrote %d synthetic .skeleton files to %s", len(manifest), args.out)


@command("ingest")
def _ingest(args: argparse.Namespace) -> None:
    from .ingest import ingest_directory

    samples, frames = ingest_directory(args.skeletons, args.actions, args.source, args.workers)
    tables.write_table(samples, args.samples, step="ingest", source=args.source)
    tables.write_table(frames, args.frames, step="ingest", source=args.source)


@command("filter")
def _filter(args: argparse.Namespace) -> None:
    from .ingest import read_exclusions, read_missing_list
    from .preprocess import FilterConfig, filter_samples, summarise_filter

    samples = tables.read_table(args.samples)
    exclusions = read_exclusions(args.exclusions)
    unmatched = sorted(set(exclusions) - set(samples["sample_id"]))
    if unmatched:
        log.warning("%d exclusions match no input sample: %s", len(unmatched), unmatched)
    report, kept, dropped = filter_samples(
        samples,
        tables.read_table(args.frames),
        missing=read_missing_list(args.missing_list),
        exclusions=exclusions,
        cfg=FilterConfig(**args.settings),
    )
    meta = {"step": "filter", "settings": args.settings}
    tables.write_table(report, args.report, **meta)
    tables.write_table(kept, args.kept, **meta)
    tables.write_table(dropped, args.dropped_bodies, **meta)
    tables.write_table(summarise_filter(report), args.summary, **meta)
    counts = report["status"].value_counts()
    log.info("filter: %s", ", ".join(f"{k} {v}" for k, v in counts.items()))


@command("align-trim")
def _align_trim(args: argparse.Namespace) -> None:
    from .preprocess import AlignTrimConfig, align_trim_samples

    trajectories, trims = align_trim_samples(
        tables.read_table(args.kept), AlignTrimConfig(**args.settings)
    )
    meta = {"step": "align_trim", "settings": args.settings}
    tables.write_table(trajectories, args.trajectories, **meta)
    tables.write_table(trims, args.trims, **meta)


@command("split")
def _split(args: argparse.Namespace) -> None:
    from .split import split_samples

    report = tables.read_table(args.report)
    trims = tables.read_table(args.trims, columns=["sample_id", "status", "detail"])
    unaligned = trims[trims["status"] != "aligned"]
    for sample_id, status, detail in unaligned.itertuples(index=False):
        log.warning("split: %s left out, align_trim found it %s: %s", sample_id, status, detail)
    usable = set(trims.loc[trims["status"] == "aligned", "sample_id"])
    kept = report[(report["status"] == "kept") & report["sample_id"].isin(usable)]
    split = split_samples(kept, **args.settings)
    tables.write_table(split, args.out, step="split", settings=args.settings)
    counts = split.groupby("split").size().to_dict()
    log.info("split: %s; %d ProMP demonstrations", counts, int(split["promp_demo"].sum()))


@command("train-ae")
def _train_ae(args: argparse.Namespace) -> None:
    from .grid import RUN_DTYPES
    from .models import AEConfig, save_model
    from .split import split_tensors
    from .train import TrainConfig, train_autoencoder

    run = pd.DataFrame([args.run]).astype(RUN_DTYPES).iloc[0].to_dict()
    train, test = split_tensors(tables.read_table(args.trajectories), tables.read_table(args.split))
    model_cfg = AEConfig(
        model=run["model"], latent=run["latent"], hidden=run["hidden"],
        init_state=run["init_state"],
    )  # fmt: skip
    train_cfg = TrainConfig(
        epochs=args.settings["epochs"], lr=args.settings["lr"], batch_size=run["batch_size"],
        seq_len=run["seq_len"], kl_factor=run["kl_factor"], seed=run["seed"],
        threads=args.threads,
    )  # fmt: skip
    log.info("training %s on %d trajectories, testing on %d", model_cfg, len(train), len(test))
    result = train_autoencoder(model_cfg, train_cfg, train, test)
    out = Path(args.out_dir)
    save_model(result.model, out)
    meta = {"step": "train_ae", "run": run, "settings": args.settings}
    metrics = result.metrics.assign(**run, epochs=train_cfg.epochs)
    tables.write_table(metrics, out / "metrics.parquet", **meta)
    tables.write_table(result.history.assign(**run), out / "history.parquet", **meta)
    log.info("done in %.1f s", result.seconds)


@command("gather-ae")
def _gather_ae(args: argparse.Namespace) -> None:
    from .grid import experiment_runs

    grid = pd.concat([tables.read_table(path) for path in args.metrics], ignore_index=True)
    meta = {"step": "gather_ae", "settings": args.settings}
    tables.write_table(grid, args.grid, **meta)
    tables.write_table(experiment_runs(args.settings), args.runs, **meta)
    log.info("gathered %d runs, %d metric rows", len(args.metrics), len(grid))


@command("encode-latent2d")
def _encode_latent2d(args: argparse.Namespace) -> None:
    from .latent import latent2d_table
    from .models import load_model

    ids, tensor = tables.trajectory_tensor(tables.read_table(args.trajectories))
    models = [load_model(Path(path).parent) for path in args.models]
    latent = latent2d_table(
        models, ids, tensor, tables.read_table(args.split), args.actions, args.n_trajectories
    )
    tables.write_table(latent, args.out, step="encode_latent2d", actions=args.actions)


@command("data-realism")
def _data_realism(args: argparse.Namespace) -> None:
    from .realism import realism_table

    table = realism_table(
        tables.read_table(args.kept), tables.read_table(args.report), args.reference, args.fps
    )
    tables.write_table(table, args.out, step="data_realism", reference=args.reference)


def _space(model: str | None):
    """The prediction space: the joint space (no model) or the latent space of the run whose
    ``model.pt`` is ``model``."""
    from .prediction import JointSpace, LatentSpace

    if model is None:
        return JointSpace()
    from .models import load_model

    return LatentSpace(load_model(Path(model).parent))


def _run(args: argparse.Namespace) -> dict | None:
    from .grid import RUN_DTYPES

    if args.run is None:
        return None
    return pd.DataFrame([args.run]).astype(RUN_DTYPES).iloc[0].to_dict()


@command("predict")
def _predict(args: argparse.Namespace) -> None:
    import torch

    from .prediction import prediction_table

    torch.set_num_threads(args.threads)
    space = _space(args.model)
    rows = prediction_table(
        space, tables.read_table(args.trajectories), tables.read_table(args.split),
        args.promp, args.prediction, sweep=args.sweep, experiment=args.experiment,
        run=_run(args), epochs=args.epochs,
    )  # fmt: skip
    meta = {"step": "predict", "run": args.run, "promp": args.promp, "prediction": args.prediction}
    tables.write_table(rows, args.out, **meta)
    per_prediction = rows[rows["metric"] == "mse"]
    log.info("%s: %d rows; predictions %s", space.name, len(rows),
             per_prediction["status"].value_counts().to_dict())  # fmt: skip


@command("time-prediction")
def _time_prediction(args: argparse.Namespace) -> None:
    import torch

    from .models.baselines import load_baseline
    from .timing import timing_table

    torch.set_num_threads(args.threads)
    spaces = {model: _space(model) for model in args.models}
    learned: dict[str, dict] = {}
    for model, method, baseline in args.baselines:
        learned.setdefault(spaces[model].name, {})[method] = load_baseline(Path(baseline).parent)
    table = timing_table(
        [_space(None), *spaces.values()], tables.read_table(args.trajectories),
        tables.read_table(args.split), args.promp, args.prediction, args.threads, learned,
    )  # fmt: skip
    tables.write_table(table, args.out, step="time_prediction", timing=args.prediction["timing"])
    for row in table.itertuples(index=False):
        log.info("%s %s %s k=%d: %.3g ms", row.method, row.space, row.mode, row.observed,
                 1e3 * row.seconds)  # fmt: skip


@command("train-baseline")
def _train_baseline(args: argparse.Namespace) -> None:
    from .models import load_model
    from .models.baselines import save_baseline
    from .split import split_tensors
    from .train import train_latent_baseline

    run = _run(args)
    train, _ = split_tensors(tables.read_table(args.trajectories), tables.read_table(args.split))
    autoencoder = load_model(Path(args.model).parent)
    result = train_latent_baseline(args.method, autoencoder, train, args.settings, run["seed"],
                                   args.threads)  # fmt: skip
    out = Path(args.out_dir)
    save_baseline(result.model, out)
    meta = {"step": "train_baseline", "method": args.method, "run": args.run}
    tables.write_table(result.history.assign(method=args.method, **run), out / "history.parquet",
                       **meta)  # fmt: skip
    log.info("%s in the space of %s: train MSE %.3g in %.1f s", args.method, run["model"],
             result.history["train_mse"].iloc[-1], result.seconds)  # fmt: skip


@command("predict-baselines")
def _predict_baselines(args: argparse.Namespace) -> None:
    import torch

    from .models.baselines import load_baseline
    from .prediction import baseline_table

    torch.set_num_threads(args.threads)
    learned = {method: load_baseline(Path(path).parent) for method, path in args.baselines}
    rows = baseline_table(
        _space(args.model), tables.read_table(args.trajectories), tables.read_table(args.split),
        args.prediction, learned, run=_run(args), epochs=args.epochs,
    )  # fmt: skip
    tables.write_table(rows, args.out, step="predict_baselines", run=args.run)
    log.info("baselines %s: %d rows", sorted(set(rows["method"])), len(rows))


@command("gather-prediction")
def _gather_prediction(args: argparse.Namespace) -> None:
    from .prediction import label_experiments

    rows = pd.concat([tables.read_table(path) for path in args.rows], ignore_index=True)
    rows = label_experiments(rows, tables.read_table(args.runs), ["main", "kl"])
    tables.write_table(rows, args.out, step="gather_prediction")
    log.info("prediction table: %d rows of %d files", len(rows), len(args.rows))


@command("predict-pictures")
def _predict_pictures(args: argparse.Namespace) -> None:
    import torch

    from .prediction import pictures_table

    torch.set_num_threads(args.threads)
    pictures = [
        (figure_id, action, [(label, _space(model)) for label, model in zip(labels, models,
                                                                             strict=True)])
        for figure_id, action, labels, models in _picture_variants(args.variant)
    ]  # fmt: skip
    table = pictures_table(
        pictures, tables.read_table(args.trajectories), tables.read_table(args.split),
        args.promp, args.pictures,
    )  # fmt: skip
    tables.write_table(table, args.out, step="predict_pictures", pictures=args.pictures)


def _picture_variants(variants: list[list[str]]) -> list[tuple[str, str, list, list]]:
    """``--variant FIGURE ACTION LABEL MODEL_DIR|joint`` options grouped by figure."""
    figures: dict[tuple[str, str], tuple[list, list]] = {}
    for figure_id, action, label, model in variants:
        labels, models = figures.setdefault((figure_id, action), ([], []))
        labels.append(label)
        models.append(None if model == "joint" else model)
    return [(f, a, labels, models) for (f, a), (labels, models) in figures.items()]


@command("train-classifier")
def _train_classifier(args: argparse.Namespace) -> None:
    from .generation import motions_by_action
    from .models.classifier import save_classifier
    from .train import train_action_classifier

    train = motions_by_action(tables.read_table(args.trajectories), tables.read_table(args.split),
                              "train")  # fmt: skip
    result = train_action_classifier(train, args.settings, args.threads)
    out = Path(args.out_dir)
    save_classifier(result.model, out)
    tables.write_table(result.history, out / "history.parquet", step="train_classifier",
                       settings=args.settings)  # fmt: skip
    accuracy = result.metrics.set_index("metric")["value"]["train_accuracy"]
    log.info("action classifier of %s: train accuracy %.3f in %.1f s", ", ".join(train),
             accuracy, result.seconds)  # fmt: skip


@command("evaluate-generation")
def _evaluate_generation(args: argparse.Namespace) -> None:
    import torch

    from .generation import generation_tables, generators, real_tables
    from .models.baselines import load_baseline
    from .models.classifier import load_classifier

    torch.set_num_threads(args.threads)
    classifier = load_classifier(Path(args.classifier).parent)
    trajectories, split = tables.read_table(args.trajectories), tables.read_table(args.split)
    if args.real:
        quality, examples = real_tables(classifier, trajectories, split, args.generation)
    else:
        space = _space(args.model)
        lstm3lr = load_baseline(Path(args.lstm3lr).parent) if args.lstm3lr else None
        if lstm3lr is None:
            log.info("%s: no LSTM-3LR generation (no trained baseline given; baselines.models"
                     " lists the spaces that have one)", space.name)  # fmt: skip
        named = generators(space, trajectories, split, args.promp, args.generation, lstm3lr)
        run = _run(args)
        quality, examples = generation_tables(named, space.name, run["seed"] if run else 0,
                                              classifier, trajectories, split,
                                              args.generation)  # fmt: skip
    meta = {"step": "evaluate_generation", "run": args.run, "generation": args.generation}
    tables.write_table(quality, args.quality, **meta)
    tables.write_table(examples, args.examples, **meta)
    overall = quality[quality["action"] == "all"].groupby(["model", "metric"])["value"].mean()
    log.info("generation quality (mean over seeds, all actions):\n%s", overall.to_string())


@command("gather-generation")
def _gather_generation(args: argparse.Namespace) -> None:
    for paths, out in ((args.quality, args.out), (args.examples, args.out_examples)):
        rows = pd.concat([tables.read_table(path) for path in paths], ignore_index=True)
        tables.write_table(rows, out, step="gather_generation")
        log.info("%s: %d rows of %d files", out, len(rows), len(paths))


@command("time-generation")
def _time_generation(args: argparse.Namespace) -> None:
    import torch

    from .generation import timing_table
    from .models.baselines import load_baseline

    torch.set_num_threads(args.threads)
    sources = [(_space(None), None)] + [
        (_space(model), None if lstm3lr == "-" else load_baseline(Path(lstm3lr).parent))
        for model, lstm3lr in args.generators
    ]  # fmt: skip
    table = timing_table(sources, tables.read_table(args.trajectories),
                         tables.read_table(args.split), args.promp, args.generation,
                         args.threads)  # fmt: skip
    tables.write_table(table, args.out, step="time_generation", timing=args.generation["timing"])
    for row in table.itertuples(index=False):
        log.info("%s %s %s: %.3g ms", row.model, row.space, row.mode, 1e3 * row.seconds)


@command("generation-gifs")
def _generation_gifs(args: argparse.Namespace) -> None:
    from .plots.generation import write_generation_gifs

    paths = write_generation_gifs(tables.read_table(args.examples), args.action, args.seed,
                                  args.out_dir, dpi=args.dpi)  # fmt: skip
    log.info("%d GIFs of %s in %s", len(paths), args.action, args.out_dir)


@command("generate")
def _generate(args: argparse.Namespace) -> None:
    import torch

    from .config import load_config
    from .generation import motion_frames, sample_action

    torch.set_num_threads(args.threads)
    config = load_config("config/config.yaml", args.configfile,
                         "workflow/schemas/config.schema.yaml")  # fmt: skip
    data = Path(args.data)
    needed = [data / "trajectories.parquet", data / "split.parquet"]
    if args.run != "joint":
        needed.insert(0, Path(args.run) / "model.pt")
    missing = [str(path) for path in needed if not path.is_file()]
    if missing:
        raise ValueError(f"{', '.join(missing)} not found: build it first with "
                         f"`snakemake --cores 2 {' '.join(missing)}`")  # fmt: skip
    space = _space(None if args.run == "joint" else str(needed[0]))
    motion = sample_action(
        space, tables.read_table(needed[-2]), tables.read_table(needed[-1]), config["promp"],
        config["generation"], args.action, args.n, args.seed,
    )  # fmt: skip
    out = Path(args.out)
    if out.suffix == ".parquet":
        frames = motion_frames(motion, f"{args.action}_generated_seed{args.seed}")
        tables.write_table(frames, out, step="generate", run=args.run, action=args.action,
                           seed=args.seed)  # fmt: skip
    else:
        from .plots.generation import write_motion_gif

        write_motion_gif(motion.reshape(len(motion), motion.shape[1], -1, 3), out,
                         fps=config["generation"]["fps"],
                         title=f"{args.action} from {space.name}, seed {args.seed}")  # fmt: skip
    log.info("%d motions of %s from %s written to %s", args.n, args.action, space.name, out)


@command("compare-runs")
def _compare_runs(args: argparse.Namespace) -> None:
    from .tables import table_differences

    first = Path(args.runs[0])
    names = sorted(str(p.relative_to(first)) for folder in ("results/data", "results/tables")
                   for p in (first / folder).glob("*.parquet"))  # fmt: skip
    if not names:
        raise ValueError(f"no tables in {first}/results/data or {first}/results/tables")
    problems = table_differences(*args.runs, names)
    for problem in problems:
        log.error("%s", problem)
    verdict = "differ" if problems else "are equal"
    print(f"the {len(names)} tables of {args.runs[0]} and {args.runs[1]} {verdict}"
          + (f" ({len(problems)} differ)" if problems else ""))  # fmt: skip
    if problems:
        raise SystemExit(1)


@command("plot")
def _plot(args: argparse.Namespace) -> None:
    from .figures import draw_figure, read_tables
    from .plots import save_figure

    figure, caption = draw_figure(args.figure, read_tables(dict(args.tables)), args.settings)
    save_figure(figure, args.out, args.dpi)
    Path(args.caption).write_text(caption + "\n", encoding="utf-8")
    log.info("%s: %s", args.figure, caption)


def table_argument(text: str) -> tuple[str, str]:
    """Parse ``NAME=PATH`` (a table given to ``aepromp plot``)."""
    name, sep, path = text.partition("=")
    if not sep or not name or not path:
        raise argparse.ArgumentTypeError(f"expected NAME=PATH, got {text!r}")
    return name, path


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every sub-command."""
    parser = argparse.ArgumentParser(prog="aepromp", description=__doc__)
    parser.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("synthesize", help="write the embedded synthetic NTU-format data set")
    p.add_argument("out", help="output directory for the .skeleton files")
    p.add_argument("--settings", type=settings, default={}, help="JSON: synthetic config")
    p.add_argument("--actions", nargs="+", required=True, help="action ids, e.g. A001 A007")
    p.add_argument("--missing-list", help=f"move {MISSING_LIST} here")
    p.add_argument("--manifest", help=f"move {MANIFEST} (the ground truth) here")
    p.add_argument("--workers", type=int, default=1)

    p = sub.add_parser("ingest", help="parse .skeleton files into samples and frames tables")
    p.add_argument("skeletons", help="directory of .skeleton files")
    p.add_argument("--actions", nargs="+", required=True, help="action ids, e.g. A001 A007")
    p.add_argument("--source", default="ntu", help="label of the data source")
    p.add_argument("--samples", required=True, help="output: samples.parquet")
    p.add_argument("--frames", required=True, help="output: frames.parquet")
    p.add_argument("--workers", type=int, default=1)

    p = sub.add_parser("filter", help="filter samples and select each sample's main body")
    p.add_argument("--samples", required=True)
    p.add_argument("--frames", required=True)
    p.add_argument("--missing-list", default="", help="samples_with_missing_skeletons.txt")
    p.add_argument("--exclusions", default="", help="exclusions TSV (sample_id, reason)")
    p.add_argument("--settings", type=settings, default={}, help="JSON: filter config")
    for name in ("report", "kept", "dropped-bodies", "summary"):
        p.add_argument(f"--{name}", required=True, help="output Parquet file")

    p = sub.add_parser("align-trim", help="align, idle-trim and cut samples to seq_len")
    p.add_argument("--kept", required=True)
    p.add_argument("--settings", type=settings, default={}, help="JSON: align_trim config")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--trims", required=True)

    p = sub.add_parser("split", help="cross-subject split and ProMP demonstrations")
    p.add_argument("--report", required=True, help="filter report (kept samples are split)")
    p.add_argument("--trims", required=True, help="trims.parquet (only aligned samples)")
    p.add_argument("--settings", type=settings, default={}, help="JSON: split config")
    p.add_argument("--out", required=True)

    p = sub.add_parser("train-ae", help="train and evaluate one autoencoder run")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--run", type=settings, required=True, help="JSON: the run's parameters")
    p.add_argument("--settings", type=settings, required=True, help="JSON: epochs, lr")
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--out-dir", required=True, help="model.pt, model.json, metrics, history")

    p = sub.add_parser("gather-ae", help="gather the metrics of all autoencoder runs")
    p.add_argument("metrics", nargs="+", help="metrics.parquet of every run")
    p.add_argument("--settings", type=settings, required=True, help="JSON: autoencoders config")
    p.add_argument("--grid", required=True, help="output: ae_grid.parquet")
    p.add_argument("--runs", required=True, help="output: ae_runs.parquet (experiment, run)")

    p = sub.add_parser("encode-latent2d", help="2D latent trajectories for figures 4.6, A.2, A.3")
    p.add_argument("models", nargs="+", help="model.pt of the latent-2 runs")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--actions", nargs="*", default=[], help="action ids to encode")
    p.add_argument("--n-trajectories", type=int, default=30, help="test trajectories per action")
    p.add_argument("--out", required=True)

    p = sub.add_parser("data-realism", help="Kinect realism statistics per sample")
    p.add_argument("--kept", required=True, help="kept.parquet (main bodies)")
    p.add_argument("--report", required=True, help="filter_report.parquet (action, source)")
    p.add_argument("--reference", type=settings, required=True,
                   help="JSON: realism.reference (metric -> [low, high])")  # fmt: skip
    p.add_argument("--fps", type=float, default=30.0)
    p.add_argument("--out", required=True, help="output: data_realism.parquet")

    p = sub.add_parser("predict", help="ProMP movement prediction in one space (section 4.4)")
    p.add_argument("--model", help="model.pt of the autoencoder run (omit: the joint space)")
    p.add_argument("--run", type=settings, help="JSON: the run's parameters (with --model)")
    p.add_argument("--epochs", type=int, help="the run's training epochs (with --model)")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--promp", type=settings, required=True, help="JSON: promp config section")
    p.add_argument("--prediction", type=settings, required=True,
                   help="JSON: prediction config section")  # fmt: skip
    p.add_argument("--sweep", action="store_true", help="the basis sweep (figure 4.7)")
    p.add_argument("--experiment", help="experiment label (default: from ae_runs when gathered)")
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--out", required=True, help="output: per-trajectory rows (.parquet)")

    p = sub.add_parser("time-prediction", help="prediction time per space (figure 4.8)")
    p.add_argument("models", nargs="*", help="model.pt of the timed autoencoder runs")
    p.add_argument("--baseline", dest="baselines", nargs=3, action="append", default=[],
                   metavar=("MODEL", "METHOD", "BASELINE"),
                   help="a trained baseline (its model.pt) in the space of MODEL")  # fmt: skip
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--promp", type=settings, required=True, help="JSON: promp config section")
    p.add_argument("--prediction", type=settings, required=True,
                   help="JSON: prediction config section")  # fmt: skip
    p.add_argument("--threads", type=int, default=1, help="torch threads (the timing's)")
    p.add_argument("--out", required=True, help="output: prediction_timing.parquet")

    p = sub.add_parser("train-baseline", help="train LSTM-3LR or GRU in an AE's latent space")
    p.add_argument("--method", required=True, choices=["lstm3lr", "gru"])
    p.add_argument("--model", required=True, help="model.pt of the autoencoder run")
    p.add_argument("--run", type=settings, required=True, help="JSON: the run's parameters")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--settings", type=settings, required=True,
                   help="JSON: baselines config section")  # fmt: skip
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--out-dir", required=True, help="model.pt, model.json, history.parquet")

    p = sub.add_parser("predict-baselines", help="the prediction baselines in one space")
    p.add_argument("--model", help="model.pt of the autoencoder run (omit: the joint space)")
    p.add_argument("--run", type=settings, help="JSON: the run's parameters (with --model)")
    p.add_argument("--epochs", type=int, help="the run's training epochs (with --model)")
    p.add_argument("--baseline", dest="baselines", nargs=2, action="append", default=[],
                   metavar=("METHOD", "MODEL"), help="a trained baseline's model.pt")  # fmt: skip
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--prediction", type=settings, required=True,
                   help="JSON: prediction config section")  # fmt: skip
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--out", required=True, help="output: per-trajectory rows (.parquet)")

    p = sub.add_parser("gather-prediction", help="the prediction table of all spaces")
    p.add_argument("rows", nargs="+", help="the .parquet files of aepromp predict")
    p.add_argument("--runs", required=True, help="ae_runs.parquet (which experiment uses a run)")
    p.add_argument("--out", required=True, help="output: prediction.parquet")

    p = sub.add_parser("predict-pictures", help="prediction pictures (figures 4.14-4.17)")
    p.add_argument("--variant", nargs=4, action="append", required=True,
                   metavar=("FIGURE", "ACTION", "LABEL", "MODEL"),
                   help="one strip: model.pt of its run, or joint")  # fmt: skip
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--promp", type=settings, required=True, help="JSON: promp config section")
    p.add_argument("--pictures", type=settings, required=True,
                   help="JSON: prediction.pictures config section")  # fmt: skip
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--out", required=True, help="output: prediction_pictures.parquet")

    p = sub.add_parser("train-classifier", help="train the evaluation action classifier")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--settings", type=settings, required=True,
                   help="JSON: generation.classifier config section")  # fmt: skip
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--out-dir", required=True, help="model.pt, model.json, history.parquet")

    p = sub.add_parser("evaluate-generation", help="generate motion in one space, measure it")
    p.add_argument("--model", help="model.pt of the autoencoder run (omit: the joint space)")
    p.add_argument("--run", type=settings, help="JSON: the run's parameters (with --model)")
    p.add_argument("--lstm3lr", help="model.pt of the run's trained LSTM-3LR (optional)")
    p.add_argument("--real", action="store_true", help="measure real test motion instead")
    p.add_argument("--classifier", required=True, help="model.pt of the action classifier")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--promp", type=settings, required=True, help="JSON: promp config section")
    p.add_argument("--generation", type=settings, required=True,
                   help="JSON: generation config section")  # fmt: skip
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.add_argument("--quality", required=True, help="output: quality rows (.parquet)")
    p.add_argument("--examples", required=True, help="output: example motions (.parquet)")

    p = sub.add_parser("gather-generation", help="the generation tables of all generators")
    p.add_argument("--quality", nargs="+", required=True, help="quality rows of every job")
    p.add_argument("--examples", nargs="+", required=True, help="examples of every job")
    p.add_argument("--out", required=True, help="output: generation.parquet")
    p.add_argument("--out-examples", required=True, help="output: generation_examples.parquet")

    p = sub.add_parser("time-generation", help="generation time per generator (figure 4.18)")
    p.add_argument("--generator", dest="generators", nargs=2, action="append", default=[],
                   metavar=("MODEL", "LSTM3LR"),
                   help="model.pt of a timed AE run and of its LSTM-3LR (- for none)")  # fmt: skip
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--promp", type=settings, required=True, help="JSON: promp config section")
    p.add_argument("--generation", type=settings, required=True,
                   help="JSON: generation config section")  # fmt: skip
    p.add_argument("--threads", type=int, default=1, help="torch threads (the timing's)")
    p.add_argument("--out", required=True, help="output: generation_timing.parquet")

    p = sub.add_parser("generation-gifs", help="animated GIFs of the generated examples")
    p.add_argument("--examples", required=True, help="generation_examples.parquet")
    p.add_argument("--action", required=True, help="action id, e.g. A007")
    p.add_argument("--seed", type=int, required=True, help="AE seed of the generators shown")
    p.add_argument("--dpi", type=int, default=60)
    p.add_argument("--out-dir", required=True, help="one <generator>.gif per generator")

    p = sub.add_parser("generate", help="sample new motion of an action from a trained run")
    p.add_argument("--run", required=True,
                   help="the autoencoder run directory (results/ae/...), or joint")  # fmt: skip
    p.add_argument("--action", required=True, help="action id, e.g. A007")
    p.add_argument("--n", type=int, default=1, help="number of motions")
    p.add_argument("--seed", type=int, default=0, help="sampling seed")
    p.add_argument("--out", required=True,
                   help="output: .gif (side by side) or .parquet (frames table)")  # fmt: skip
    p.add_argument("--configfile", nargs="*", default=[],
                   help="config files merged over config/config.yaml (as snakemake)")  # fmt: skip
    p.add_argument("--data", default="results/data",
                   help="directory of trajectories.parquet and split.parquet")  # fmt: skip
    p.add_argument("--threads", type=int, default=1, help="torch threads")

    p = sub.add_parser("compare-runs", help="do two runs of one config give the same tables?")
    p.add_argument("runs", nargs=2, metavar="DIR", help="the two run directories")

    from .figures import FIGURES

    p = sub.add_parser("plot", help="draw one figure of the registry and write its caption")
    p.add_argument("figure", choices=list(FIGURES), help="figure id (aepromp.figures)")
    p.add_argument("tables", nargs="+", type=table_argument, metavar="NAME=PATH",
                   help="the tables the figure reads")  # fmt: skip
    p.add_argument("--settings", type=settings, default={}, help="JSON: its config values")
    p.add_argument("--out", required=True, help="output: the figure (.png)")
    p.add_argument("--caption", required=True, help="output: its caption (.rst)")
    p.add_argument("--dpi", type=int, default=150)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``aepromp`` console script."""
    args = build_parser().parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.INFO,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    try:
        COMMANDS[args.command](args)
    except (ValueError, OSError) as err:
        if args.verbose:
            raise
        log.error("%s failed: %s", args.command, err)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
