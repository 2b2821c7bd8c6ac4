"""The data stages: synthesize, ingest, filter, align-trim, split, data-realism."""

from __future__ import annotations

import argparse
import logging

from ..ingest import ingest_directory, read_exclusions, read_missing_list
from ..preprocess import AlignTrimConfig, FilterConfig, align_trim_samples
from ..preprocess.filtering import filter_stage
from ..realism import realism_table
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
    SPLIT,
    TRAJECTORIES,
    TRIMS,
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
    p.add_argument("--frames", required=True, help="output: frames.parquet")
    p.add_argument("--workers", type=int, default=1)


@command(COMMANDS, "ingest", "parse .skeleton files into samples and frames tables",
         _ingest_arguments)  # fmt: skip
def ingest(args: argparse.Namespace) -> None:
    samples, frames = ingest_directory(args.skeletons, args.actions, args.source, args.workers)
    write_table(samples, args.samples, SAMPLES, step="ingest", source=args.source)
    write_table(frames, args.frames, FRAMES, step="ingest", source=args.source)


def _filter_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--samples", required=True)
    p.add_argument("--frames", required=True)
    p.add_argument("--missing-list", default="", help="samples_with_missing_skeletons.txt")
    p.add_argument("--exclusions", default="", help="exclusions TSV (sample_id, reason)")
    p.add_argument("--settings", type=json_object, default={}, help="JSON: filter config")
    for name in ("report", "kept", "dropped-bodies", "summary"):
        p.add_argument(f"--{name}", required=True, help="output Parquet file")


@command(COMMANDS, "filter", "filter samples and select each sample's main body",
         _filter_arguments)  # fmt: skip
def filter_(args: argparse.Namespace) -> None:
    result = filter_stage(
        read_table(args.samples, SAMPLES), read_table(args.frames, FRAMES),
        missing=read_missing_list(args.missing_list), exclusions=read_exclusions(args.exclusions),
        cfg=FilterConfig(**args.settings),
    )  # fmt: skip
    meta = {"step": "filter", "settings": args.settings}
    write_table(result.report, args.report, FILTER_REPORT, **meta)
    write_table(result.kept, args.kept, KEPT, **meta)
    write_table(result.dropped_bodies, args.dropped_bodies, DROPPED_BODIES, **meta)
    write_table(result.summary, args.summary, FILTER_SUMMARY, **meta)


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
    p.add_argument("--kept", required=True, help="kept.parquet (main bodies)")
    p.add_argument("--report", required=True, help="filter_report.parquet (action, source)")
    p.add_argument("--reference", type=json_object, required=True,
                   help="JSON: realism.reference (metric -> [low, high])")  # fmt: skip
    p.add_argument("--fps", type=float, default=30.0)
    p.add_argument("--out", required=True, help="output: data_realism.parquet")


@command(COMMANDS, "data-realism", "Kinect realism statistics per sample", _realism_arguments)
def data_realism(args: argparse.Namespace) -> None:
    table = realism_table(
        read_table(args.kept, KEPT), read_table(args.report, FILTER_REPORT), args.reference,
        args.fps,
    )  # fmt: skip
    write_table(table, args.out, DATA_REALISM, step="data_realism", reference=args.reference)
