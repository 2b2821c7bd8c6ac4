"""The data stages: synthesize, ingest, filter, gather-filter, align-trim, gather-parts, split,
data-realism. Ingest writes the frames table one part per action; filter and align-trim run
once per action, and gather-filter and gather-parts join their parts."""

from __future__ import annotations

import argparse
import logging

from ..ingest import ingest_directory, read_exclusions, read_missing_list
from ..preprocess import AlignTrimConfig, FilterConfig, align_trim_samples
from ..preprocess.filtering import filter_action, gather_filter
from ..realism import realism_of_parts
from ..split import split_aligned_samples
from ..synthetic import generate_dataset
from ..tables import (
    DATA_REALISM,
    DROPPED_BODIES,
    FILTER_REPORT,
    FILTER_SUMMARY,
    FRAMES,
    KEPT,
    SAMPLES,
    SCHEMAS,
    SPLIT,
    TRAJECTORIES,
    TRIMS,
    gather_sorted,
    read_concat,
    read_table,
    write_table,
)
from .options import Command, command, json_object

log = logging.getLogger("aepromp")
COMMANDS: dict[str, Command] = {}


def _synthesize_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("out", help="output directory for the .skeleton files")
    p.add_argument("--settings", type=json_object, default={}, help="JSON: synthetic config")
    p.add_argument("--actions", nargs="+", required=True, help="action ids, e.g. A001 A007")
    p.add_argument("--missing-list", help="write samples_with_missing_skeletons.txt here")
    p.add_argument("--manifest", help="write manifest.parquet (the ground truth) here")
    p.add_argument("--workers", type=int, default=1)


@command(COMMANDS, "synthesize", "write the embedded synthetic NTU-format data set",
         _synthesize_arguments)  # fmt: skip
def synthesize(args: argparse.Namespace) -> None:
    manifest = generate_dataset(
        args.out, actions=args.actions, workers=args.workers, missing_list=args.missing_list,
        manifest_path=args.manifest, **args.settings,
    )  # fmt: skip
    log.info("wrote %d synthetic .skeleton files to %s", len(manifest), args.out)


def _ingest_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("skeletons", help="directory of .skeleton files")
    p.add_argument("--actions", nargs="+", required=True, help="action ids, e.g. A001 A007")
    p.add_argument("--source", default="ntu", help="label of the data source")
    p.add_argument("--samples", required=True, help="output: samples.parquet")
    p.add_argument("--frames", type=action_pattern, required=True,
                   help="output: each action's frames, a path with {action}"
                   " (e.g. 'frames/{action}.parquet')")  # fmt: skip
    p.add_argument("--workers", type=int, default=1)


def action_pattern(text: str) -> str:
    """A path of per-action files: it must hold ``{action}``."""
    if "{action}" not in text:
        raise argparse.ArgumentTypeError(f"expected a path with {{action}} in it, got {text!r}")
    return text


@command(COMMANDS, "ingest", "parse .skeleton files into the samples table and each"
         " action's frames", _ingest_arguments)  # fmt: skip
def ingest(args: argparse.Namespace) -> None:
    meta = {"step": "ingest", "source": args.source}

    def write_frames(action: str, frames) -> None:
        write_table(frames, args.frames.format(action=action), FRAMES, action=action, **meta)

    samples, _ = ingest_directory(args.skeletons, args.actions, args.source, args.workers,
                                  write_frames=write_frames)  # fmt: skip
    write_table(samples, args.samples, SAMPLES, **meta)


def _filter_common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--samples", required=True, help="samples.parquet")
    p.add_argument("--missing-list", default="", help="samples_with_missing_skeletons.txt")
    p.add_argument("--settings", type=json_object, default={}, help="JSON: filter config")


def _filter_arguments(p: argparse.ArgumentParser) -> None:
    _filter_common(p)
    p.add_argument("--action", required=True, help="the action id whose samples to filter")
    p.add_argument("--frames", required=True, help="the action's frames (aepromp ingest)")
    p.add_argument("--exclusions", default="", help="exclusions TSV (sample_id, reason)")
    for name in ("report", "kept", "dropped-bodies"):
        p.add_argument(f"--{name}", required=True, help="output: the action's part (.parquet)")


@command(COMMANDS, "filter", "filter one action's samples and select each one's main body",
         _filter_arguments)  # fmt: skip
def filter_(args: argparse.Namespace) -> None:
    report, kept, dropped = filter_action(
        read_table(args.samples, SAMPLES), read_table(args.frames, FRAMES), args.action,
        missing=read_missing_list(args.missing_list), exclusions=read_exclusions(args.exclusions),
        cfg=FilterConfig(**args.settings),
    )  # fmt: skip
    meta = {"step": "filter", "action": args.action, "settings": args.settings}
    write_table(report, args.report, FILTER_REPORT, **meta)
    write_table(kept, args.kept, KEPT, **meta)
    write_table(dropped, args.dropped_bodies, DROPPED_BODIES, **meta)


def _gather_filter_arguments(p: argparse.ArgumentParser) -> None:
    _filter_common(p)
    p.add_argument("--reports", nargs="+", required=True, help="the filter jobs' reports")
    p.add_argument("--dropped-bodies", nargs="+", required=True,
                   help="the filter jobs' dropped bodies")  # fmt: skip
    outputs = {"report": "filter_report", "dropped-bodies-out": "dropped_bodies",
               "summary": "filter_summary"}  # fmt: skip
    for option, table in outputs.items():
        p.add_argument(f"--{option}", required=True, help=f"output: {table}.parquet")


@command(COMMANDS, "gather-filter", "the filter report and summary of all actions",
         _gather_filter_arguments)  # fmt: skip
def gather_filter_(args: argparse.Namespace) -> None:
    report, dropped, summary = gather_filter(
        read_table(args.samples, SAMPLES), read_concat(args.reports, FILTER_REPORT),
        read_concat(args.dropped_bodies, DROPPED_BODIES),
        missing=read_missing_list(args.missing_list), cfg=FilterConfig(**args.settings),
    )  # fmt: skip
    meta = {"step": "gather_filter", "settings": args.settings}
    write_table(report, args.report, FILTER_REPORT, **meta)
    write_table(dropped, args.dropped_bodies_out, DROPPED_BODIES, **meta)
    write_table(summary, args.summary, FILTER_SUMMARY, **meta)


def _align_trim_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--kept", required=True)
    p.add_argument("--settings", type=json_object, default={}, help="JSON: align_trim config")
    p.add_argument("--trajectories", required=True)
    p.add_argument("--trims", required=True)


@command(COMMANDS, "align-trim", "align, idle-trim and cut samples to seq_len",
         _align_trim_arguments)  # fmt: skip
def align_trim(args: argparse.Namespace) -> None:
    trajectories, trims = align_trim_samples(
        read_table(args.kept, KEPT), AlignTrimConfig(**args.settings)
    )
    meta = {"step": "align_trim", "settings": args.settings}
    write_table(trajectories, args.trajectories, TRAJECTORIES, **meta)
    write_table(trims, args.trims, TRIMS, **meta)


def _gather_parts_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("parts", nargs="+", help="the parts (.parquet) of one table")
    p.add_argument("--table", required=True, choices=sorted(SCHEMAS), help="their table")
    p.add_argument("--by", nargs="+", default=["sample_id"], help="the columns to sort by")
    p.add_argument("--out", required=True, help="output: the table (.parquet)")


@command(COMMANDS, "gather-parts", "one table of its per-action parts, sorted",
         _gather_parts_arguments)  # fmt: skip
def gather_parts(args: argparse.Namespace) -> None:
    rows = gather_sorted(args.parts, args.out, SCHEMAS[args.table], args.by,
                         step="gather_parts")  # fmt: skip
    log.info("%s: %d rows of %d parts", args.table, rows, len(args.parts))


def _split_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--report", required=True, help="filter report (kept samples are split)")
    p.add_argument("--trims", required=True, help="trims.parquet (only aligned samples)")
    p.add_argument("--settings", type=json_object, default={}, help="JSON: split config")
    p.add_argument("--out", required=True)


@command(COMMANDS, "split", "cross-subject split and ProMP demonstrations", _split_arguments)
def split(args: argparse.Namespace) -> None:
    table = split_aligned_samples(
        read_table(args.report, FILTER_REPORT), read_table(args.trims, TRIMS), **args.settings
    )
    write_table(table, args.out, SPLIT, step="split", settings=args.settings)


def _realism_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--kept", nargs="+", required=True,
                   help="the kept parts (main bodies) of every action")  # fmt: skip
    p.add_argument("--report", required=True, help="filter_report.parquet (action, source)")
    p.add_argument("--reference", type=json_object, required=True,
                   help="JSON: realism.reference (metric -> [low, high])")  # fmt: skip
    p.add_argument("--fps", type=float, default=30.0)
    p.add_argument("--out", required=True, help="output: data_realism.parquet")


@command(COMMANDS, "data-realism", "Kinect realism statistics per sample", _realism_arguments)
def data_realism(args: argparse.Namespace) -> None:
    parts = (
        read_table(path, KEPT)
        .sort_values(["sample_id", "frame"], kind="stable")
        .reset_index(drop=True)
        for path in args.kept
    )  # one action's frames at a time
    table = realism_of_parts(parts, read_table(args.report, FILTER_REPORT), args.reference,
                             args.fps)  # fmt: skip
    write_table(table, args.out, DATA_REALISM, step="data_realism", reference=args.reference)
