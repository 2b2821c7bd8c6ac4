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
