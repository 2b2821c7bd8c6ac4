"""Motion generation (thesis section 4.5): train-classifier, evaluate-generation,
gather-generation, metric-sensitivity, time-generation, generate."""

from __future__ import annotations

import argparse
import logging
from functools import partial
from pathlib import Path

import pandas as pd
import torch

from .. import layout
from ..arguments import GenerationRun, SpaceFiles
from ..classifier_training import accuracy_rows, train_action_classifier
from ..config import load_config
from ..generation.examples import motion_frames
from ..generation.experiments import (
    generation_references,
    real_tables,
    space_tables,
    with_intervals,
)
from ..generation.generators import sample_action
from ..generation.quality import joint_positions
from ..generation.sensitivity import responses, sensitivity_table
from ..grid import typed_run
from ..models.classifier import load_classifier, save_classifier
from ..spaces import load_space, load_space_files
from ..split import motions_by_action
from ..tables import (
    CLASSIFIER_ACCURACY,
    CLASSIFIER_HISTORY,
    FRAMES,
    GENERATION,
    GENERATION_EXAMPLES,
    GENERATION_FUTURE,
    GENERATION_FUTURE_EXAMPLES,
    GENERATION_PART,
    GENERATION_TIMING,
    METRIC_SENSITIVITY,
    SPLIT,
    TRAJECTORIES,
    read_concat,
    read_table,
    write_table,
)
from ..timing import generation_timing_table
from .options import (
    Command,
    add_data,
    add_replicate,
    add_sections,
    add_threads,
    add_timing,
    command,
    json_object,
    read_data,
    records,
    replicated,
    require_files,
    run_seed,
    space_replicate,
)

log = logging.getLogger("aepromp")
COMMANDS: dict[str, Command] = {}


def _classifier_arguments(p: argparse.ArgumentParser) -> None:
    add_data(p)
    p.add_argument("--settings", type=json_object, required=True,
                   help="JSON: generation.classifier config section")  # fmt: skip
    add_threads(p)
    p.add_argument("--out", required=True, help="output: model.pt (model.json beside it)")
    p.add_argument("--history", required=True, help="output: history.parquet")
    p.add_argument("--accuracy", required=True, help="output: accuracy.parquet")


@command(COMMANDS, "train-classifier", "train the evaluation action classifier",
         _classifier_arguments)  # fmt: skip
def train_classifier(args: argparse.Namespace) -> None:
    trajectories, split = read_table(args.trajectories, TRAJECTORIES), read_table(args.split, SPLIT)
    parts = {p: motions_by_action(trajectories, split, p) for p in ("fit", "validation", "test")}
    result = train_action_classifier(parts, args.settings, args.threads)
    save_classifier(result.model, args.out)
    meta = {"step": "train_classifier", "settings": args.settings}
    write_table(result.history, args.history, CLASSIFIER_HISTORY, **meta)
    accuracy = accuracy_rows(result.model, parts)
    write_table(accuracy, args.accuracy, CLASSIFIER_ACCURACY, **meta)
    log.info("action classifier of %s, best epoch %d, %.1f s:\n%s", ", ".join(parts["fit"]),
             result.history["best_epoch"].iloc[0], result.seconds,
             accuracy.to_string(index=False))  # fmt: skip


def _evaluate_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--spaces", type=records(GenerationRun),
                   help="JSON: the spaces of this job (AE and baselines, run, files)")  # fmt: skip
    p.add_argument("--real", action="store_true", help="measure real test motion instead")
    p.add_argument("--classifier", required=True, help="model.pt of the action classifier")
    add_data(p, replicates=True)
    add_replicate(p)
    add_sections(p, "promp", "generation")
    add_threads(p)
    p.add_argument("--quality", help="output of --real: quality rows (.parquet)")
    p.add_argument("--examples", help="output of --real: example motions (.parquet)")


@command(COMMANDS, "evaluate-generation",
         "generate motion in spaces and measure it (or measure real motion)",
         _evaluate_arguments)  # fmt: skip
def evaluate_generation(args: argparse.Namespace) -> None:
    if args.real == bool(args.spaces) or args.real != bool(args.quality and args.examples):
        raise ValueError("evaluate-generation needs --spaces, or --real with --quality and"
                         " --examples")  # fmt: skip
    if args.replicate is None and (args.real or any(r.run is None for r in args.spaces)):
        raise ValueError("evaluate-generation: real motion and the joint space need --replicate")
    torch.set_num_threads(args.threads)
    classifier = load_classifier(args.classifier)
    trajectories, split = read_data(args, None)
    meta = {"step": "evaluate_generation", "generation": args.generation}
    if args.real:
        quality, examples = real_tables(classifier, trajectories,
                                        replicated(args, split, args.replicate),
                                        args.generation, args.replicate)  # fmt: skip
        _write_generation(quality, examples, args.quality, args.examples, meta)
        return
    replicates: dict[int, tuple[pd.DataFrame, dict]] = {}
    for record in args.spaces:
        run = typed_run(record.run) if record.run else None
        replicate = space_replicate(args, run)
        if replicate not in replicates:  # what the spaces of one replicate share
            ours = replicated(args, split, replicate)
            replicates[replicate] = (
                ours,
                generation_references(classifier, trajectories, ours, args.generation, replicate),
            )
        ours, references = replicates[replicate]
        space, learned = load_space_files(SpaceFiles(record.model, record.baselines),
                                          run_seed(run))  # fmt: skip
        quality, examples = space_tables(space, learned, replicate, classifier, trajectories,
                                         ours, args.promp, args.generation, references)  # fmt: skip
        _write_generation(quality, examples, record.quality, record.examples,
                          {**meta, "run": record.run})  # fmt: skip


def _write_generation(
    quality: pd.DataFrame, examples: pd.DataFrame, quality_path: str, examples_path: str,
    meta: dict,
) -> None:  # fmt: skip
    write_table(quality, quality_path, GENERATION_PART, **meta)
    write_table(examples, examples_path, GENERATION_EXAMPLES, **meta)
    overall = quality[quality["action"] == "all"].groupby(["model", "metric"])["value"].mean()
    log.info("generation quality (mean over seeds, all actions):\n%s", overall.to_string())


def _gather_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--quality", nargs="*", required=True,
                   help="quality rows of every job (none: empty tables)")  # fmt: skip
    p.add_argument("--examples", nargs="*", required=True, help="examples of every job")
    p.add_argument("--out", required=True, help="output: generation.parquet")
    p.add_argument("--out-examples", required=True, help="output: generation_examples.parquet")
    p.add_argument(
        "--future",
        action="store_true",
        help="the tables of the thesis' future work (generation_future*.parquet)",
    )


@command(COMMANDS, "gather-generation", "the generation tables of all generators",
         _gather_arguments)  # fmt: skip
def gather_generation(args: argparse.Namespace) -> None:
    if bool(args.quality) != bool(args.examples):
        raise SystemExit("gather-generation: give the quality and the examples of the same jobs")
    quality = (with_intervals(read_concat(args.quality, GENERATION_PART)) if args.quality
               else GENERATION.empty())  # fmt: skip
    examples = (read_concat(args.examples, GENERATION_EXAMPLES) if args.examples
                else GENERATION_EXAMPLES.empty())  # fmt: skip
    schemas = ((GENERATION_FUTURE, GENERATION_FUTURE_EXAMPLES) if args.future
               else (GENERATION, GENERATION_EXAMPLES))  # fmt: skip
    for rows, out, schema in ((quality, args.out, schemas[0]),
                              (examples, args.out_examples, schemas[1])):  # fmt: skip
        write_table(rows, out, schema, step="gather_generation")
        log.info("%s: %d rows of %d files", out, len(rows), len(args.quality))


def _sensitivity_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--classifier", required=True, help="model.pt of the action classifier")
    add_data(p)
    add_sections(p, "generation")
    add_threads(p)
    p.add_argument("--out", required=True, help="output: metric_sensitivity.parquet")


@command(COMMANDS, "metric-sensitivity", "the quality metrics of corrupted real motion",
         _sensitivity_arguments)  # fmt: skip
def metric_sensitivity(args: argparse.Namespace) -> None:
    torch.set_num_threads(args.threads)
    table = sensitivity_table(load_classifier(args.classifier),
                              read_table(args.trajectories, TRAJECTORIES),
                              read_table(args.split, SPLIT), args.generation)  # fmt: skip
    write_table(table, args.out, METRIC_SENSITIVITY, step="metric_sensitivity",
                generation=args.generation)  # fmt: skip
    checked = responses(table)
    log.info("metric responses to the corruptions they should see:\n%s",
             checked.to_string(index=False))  # fmt: skip


@command(COMMANDS, "time-generation", "generation time per generator (figure 4.18)",
         partial(add_timing, section="generation", table="generation_timing.parquet"))  # fmt: skip
def time_generation(args: argparse.Namespace) -> None:
    torch.set_num_threads(args.threads)
    seed = args.generation["timing"]["seed"]
    table = generation_timing_table(
        [load_space_files(files, seed) for files in args.spaces], *read_data(args, seed),
        args.promp, args.generation, args.threads,
    )  # fmt: skip
    write_table(table, args.out, GENERATION_TIMING, step="time_generation",
                timing=args.generation["timing"])  # fmt: skip
    for row in table.itertuples(index=False):
        log.info("%s %s %s: %.3g ms", row.model, row.space, row.mode, 1e3 * row.seconds)


def _generate_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--run", required=True,
                   help="the autoencoder run directory (results/ae/...), or joint")  # fmt: skip
    p.add_argument("--action", required=True, help="action id, e.g. A007")
    p.add_argument("--n", type=int, default=1, help="number of motions")
    p.add_argument("--seed", type=int, default=0,
                   help="seed of the samples and of the decoder's random states")  # fmt: skip
    p.add_argument("--out", required=True,
                   help="output: .gif (side by side) or .parquet (frames table)")  # fmt: skip
    p.add_argument("--configfile", nargs="*", default=[],
                   help=f"config files merged over {layout.CONFIG} (as snakemake)")  # fmt: skip
    p.add_argument("--data", default=layout.DATA,
                   help="directory of trajectories.parquet and split.parquet")  # fmt: skip
    add_threads(p)


@command(COMMANDS, "generate", "sample new motion of an action from a trained run",
         _generate_arguments)  # fmt: skip
def generate(args: argparse.Namespace) -> None:
    torch.set_num_threads(args.threads)
    config = load_config(layout.CONFIG, args.configfile, layout.CONFIG_SCHEMA)
    model = None if args.run == "joint" else str(Path(args.run) / layout.MODEL_FILE)
    data = [layout.data_table(name, args.data) for name in ("trajectories", "split")]
    require_files([*([model] if model else []), *data])
    space = load_space(model, args.seed)
    motion = sample_action(
        space, read_table(data[0], TRAJECTORIES), read_table(data[1], SPLIT), config["promp"],
        config["generation"], args.action, args.n, args.seed,
    )  # fmt: skip
    if Path(args.out).suffix == ".parquet":
        write_table(motion_frames(motion, f"{args.action}_generated_seed{args.seed}"), args.out,
                    FRAMES, step="generate", run=args.run, action=args.action,
                    seed=args.seed)  # fmt: skip
    else:  # the motions side by side
        from ..plots.skeleton import write_motion_gif

        write_motion_gif(joint_positions(motion), args.out, fps=config["generation"]["fps"],
                         title=f"{args.action} from {space.name}, seed {args.seed}")  # fmt: skip
    log.info("%d motions of %s from %s written to %s", args.n, args.action, space.name, args.out)
