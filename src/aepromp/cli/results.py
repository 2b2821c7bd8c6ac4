"""Figures, the thesis' claims and the comparison of runs: plot, generation-gifs, claims,
compare-runs."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from .. import layout
from ..claims import CLAIM_TABLES, claims_table, markdown_table, read_claim_tables
from ..figures.draw import draw_figure, figure_reads, read_tables
from ..figures.registry import FIGURES
from ..figures.select import example_rows
from ..plots import save_figure
from ..plots.skeleton import write_generation_gifs
from ..tables import (
    CLAIM_UNITS,
    CLAIMS,
    GENERATION_EXAMPLES,
    read_table,
    table_differences,
    write_table,
)
from .options import Command, command, json_object, table_argument

log = logging.getLogger("aepromp")
COMMANDS: dict[str, Command] = {}


def _plot_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("figure", choices=list(FIGURES), help="figure id (aepromp.figures.registry)")
    p.add_argument("tables", nargs="+", type=table_argument, metavar="NAME=PATH",
                   help="the tables the figure reads")  # fmt: skip
    p.add_argument("--settings", type=json_object, default={}, help="JSON: its config values")
    p.add_argument("--out", required=True, help="output: the figure (.png)")
    p.add_argument("--caption", required=True, help="output: its caption (.rst)")
    p.add_argument("--dpi", type=int, default=150)


@command(COMMANDS, "plot", "draw one figure of the registry and write its caption",
         _plot_arguments)  # fmt: skip
def plot(args: argparse.Namespace) -> None:
    tables = read_tables(dict(args.tables), figure_reads(args.figure))
    figure, caption = draw_figure(args.figure, tables, args.settings)
    save_figure(figure, args.out, args.dpi)
    Path(args.caption).write_text(caption + "\n", encoding="utf-8")
    log.info("%s: %s", args.figure, caption)


def _gifs_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--examples", required=True, help="generation_examples.parquet")
    p.add_argument("--action", required=True, help="action id, e.g. A007")
    p.add_argument("--seed", type=int, required=True, help="AE seed of the generators shown")
    p.add_argument("--dpi", type=int, default=60)
    p.add_argument("--out-dir", required=True, help="one <generator>.gif per generator")


@command(COMMANDS, "generation-gifs", "animated GIFs of the generated examples",
         _gifs_arguments)  # fmt: skip
def generation_gifs(args: argparse.Namespace) -> None:
    rows = example_rows(read_table(args.examples, GENERATION_EXAMPLES), args.seed, args.action)
    paths = write_generation_gifs(rows, args.action, args.out_dir, dpi=args.dpi)
    log.info("%d GIFs of %s in %s", len(paths), args.action, args.out_dir)


def _claims_arguments(p: argparse.ArgumentParser) -> None:
    for name in CLAIM_TABLES:
        p.add_argument(f"--{name.replace('_', '-')}", help=f"{name}.parquet")
    p.add_argument("--data-source", help="the run's data.source (synthetic or ntu)")
    p.add_argument("--commit", help="the commit of the run's code")
    p.add_argument("--out", help="output: claims.parquet")
    p.add_argument("--units", help="output: claim_units.parquet (every unit's value)")
    p.add_argument("--markdown", nargs="?", const=layout.result_table("claims"),
                   metavar="CLAIMS",
                   help="instead: print the verdict table of a run's claims.parquet in "
                        "Markdown (default %(const)s)")  # fmt: skip


#: The options of ``aepromp claims`` that measuring the claims needs (all but --markdown).
_MEASURING = (*CLAIM_TABLES, "data_source", "commit", "out", "units")


@command(COMMANDS, "claims", "check the thesis' claims against the result tables, or print "
         "a run's verdicts (--markdown)", _claims_arguments)  # fmt: skip
def claims(args: argparse.Namespace) -> None:
    if args.markdown:
        print(markdown_table(read_table(args.markdown, CLAIMS)), end="")
        return
    missing = [f"--{name.replace('_', '-')}" for name in _MEASURING if getattr(args, name) is None]
    if missing:
        raise ValueError(f"measuring the claims needs {' '.join(missing)} (or --markdown)")
    tables = read_claim_tables({name: getattr(args, name) for name in CLAIM_TABLES})
    table, units = claims_table(tables, args.data_source, args.commit)
    write_table(table, args.out, CLAIMS, step="claims")
    write_table(units, args.units, CLAIM_UNITS, step="claims")
    for row in table.itertuples():
        log.info("%s (%s): %s", row.claim_id, row.section, row.verdict)


def _compare_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("runs", nargs=2, metavar="DIR", help="the two run directories")


@command(COMMANDS, "compare-runs", "do two runs of one config give the same tables?",
         _compare_arguments)  # fmt: skip
def compare_runs(args: argparse.Namespace) -> None:
    first, second = args.runs
    names = layout.compared_tables(first)
    if not names:
        raise ValueError(f"no tables in {first}/{layout.DATA} or {first}/{layout.TABLES}")
    problems = table_differences(first, second, names)
    for problem in problems:
        log.error("%s", problem)
    verdict = f"differ ({len(problems)} differ)" if problems else "are equal"
    print(f"the {len(names)} tables of {first} and {second} {verdict}")
    if problems:
        raise SystemExit(1)
