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

import numpy as np
import pandas as pd

from . import tables

log = logging.getLogger("aepromp")
#: Actions of the 2D latent pictures: salute (fig. 4.6), throw (A.2), hand waving (A.3).
LATENT2D_ACTIONS = ("A038", "A007", "A023")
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
    kept = report[report["status"] == "kept"]
    split = split_samples(kept, **args.settings)
    tables.write_table(split, args.out, step="split", settings=args.settings)
    counts = split.groupby("split").size().to_dict()
    log.info("split: %s; %d ProMP demonstrations", counts, int(split["promp_demo"].sum()))


@command("plot-filter-summary")
def _plot_filter_summary(args: argparse.Namespace) -> None:
    from .plots import save_figure
    from .plots.data import filter_summary_figure

    save_figure(filter_summary_figure(tables.read_table(args.summary)), args.out, args.dpi)


@command("plot-fig-a1")
def _plot_fig_a1(args: argparse.Namespace) -> None:
    from .plots import save_figure
    from .plots.data import skeleton_strips_figure

    split = tables.read_table(args.split)
    ids, tensor = tables.trajectory_tensor(tables.read_table(args.trajectories))
    index = {sample_id: i for i, sample_id in enumerate(ids)}
    strips = {}
    for action, group in split[split["promp_demo"]].groupby("action", sort=True):
        sample_id = sorted(group["sample_id"])[0]
        strips[str(action)] = tensor[index[sample_id]].reshape(tensor.shape[1], -1, 3)
    save_figure(skeleton_strips_figure(strips, args.poses), args.out, args.dpi)


@command("train-ae")
def _train_ae(args: argparse.Namespace) -> None:
    from .grid import RUN_DTYPES
    from .models import AEConfig, save_model
    from .train import TrainConfig, train_autoencoder

    run = pd.DataFrame([args.run]).astype(RUN_DTYPES).iloc[0].to_dict()
    train, test = _split_tensors(args.trajectories, args.split)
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


def _split_tensors(trajectories: str, split: str) -> tuple[np.ndarray, np.ndarray]:
    """The (train, test) trajectory tensors of the cross-subject split."""
    ids, tensor = tables.trajectory_tensor(tables.read_table(trajectories))
    split_of = tables.read_table(split).set_index("sample_id")["split"]
    labels = split_of.reindex(ids).to_numpy()
    return tensor[labels == "train"], tensor[labels == "test"]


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
    import torch

    from .actions import ACTION_NAMES
    from .models import load_model

    ids, tensor = tables.trajectory_tensor(tables.read_table(args.trajectories))
    split = tables.read_table(args.split).set_index("sample_id").reindex(ids)
    models = [load_model(Path(path).parent) for path in args.models]
    names = [model.config.model for model in models]
    if len(set(names)) != len(names):
        raise ValueError(f"expected one latent-2 model per architecture, got {sorted(names)}")
    parts = []
    for action in LATENT2D_ACTIONS:
        chosen = split.index[(split["split"] == "test") & (split["action"] == action)]
        chosen = sorted(chosen)[: args.n_trajectories]
        index = [ids.index(sample_id) for sample_id in chosen]
        for model in models:
            with torch.no_grad():
                z = model.encode(torch.as_tensor(tensor[index])).numpy()
            n, n_frames, _ = z.shape
            parts.append(pd.DataFrame({
                "model": model.config.model, "action": action, "action_name": ACTION_NAMES[action],
                "sample_id": np.repeat(chosen, n_frames), "frame": np.tile(np.arange(n_frames), n),
                "z0": z[..., 0].ravel(), "z1": z[..., 1].ravel(),
            }))  # fmt: skip
    tables.write_table(pd.concat(parts, ignore_index=True), args.out, step="encode_latent2d")


@command("plot-ae")
def _plot_ae(args: argparse.Namespace) -> None:
    from .grid import RUN_PARAMS
    from .plots import autoencoders as figs
    from .plots import save_figure

    experiment, draw = {
        "fig4_2": ("latent_hidden", figs.fig4_2_latent_hidden),
        "fig4_3": ("batch_seq", figs.fig4_3_batch_seq),
        "fig4_4": ("kl", figs.fig4_4_kl),
        "fig4_5": ("kl", figs.fig4_5_kl),
        "fig_init_state": ("init_state", figs.fig_init_state),
        "fig_ae_seeds": ("main", figs.fig_main_seeds),
    }[args.figure]
    runs = tables.read_table(args.runs)
    wanted = runs.loc[runs["experiment"] == experiment, list(RUN_PARAMS)]
    rows = tables.read_table(args.grid).merge(wanted, on=list(RUN_PARAMS))
    save_figure(draw(rows), args.out, args.dpi)


@command("plot-latent2d")
def _plot_latent2d(args: argparse.Namespace) -> None:
    from .plots import save_figure
    from .plots.autoencoders import fig_latent2d

    save_figure(fig_latent2d(tables.read_table(args.latent), args.action), args.out, args.dpi)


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
    p.add_argument("--settings", type=settings, default={}, help="JSON: split config")
    p.add_argument("--out", required=True)

    p = sub.add_parser("plot-filter-summary", help="figure: samples per action and status")
    p.add_argument("--summary", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--dpi", type=int, default=150)

    p = sub.add_parser("plot-fig-a1", help="thesis figure A.1: skeleton strips per action")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--split", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--poses", type=int, default=8)
    p.add_argument("--dpi", type=int, default=150)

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
    p.add_argument("--n-trajectories", type=int, default=30, help="test trajectories per action")
    p.add_argument("--out", required=True)

    p = sub.add_parser("plot-ae", help="figures of the autoencoder grid")
    p.add_argument("--figure", required=True,
                   choices=["fig4_2", "fig4_3", "fig4_4", "fig4_5", "fig_init_state",
                            "fig_ae_seeds"])  # fmt: skip
    p.add_argument("--grid", required=True)
    p.add_argument("--runs", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--dpi", type=int, default=150)

    p = sub.add_parser("plot-latent2d", help="2D latent trajectories of one action")
    p.add_argument("--latent", required=True)
    p.add_argument("--action", required=True, choices=list(LATENT2D_ACTIONS))
    p.add_argument("--out", required=True)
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
