"""What every section of the command line shares: the registry of commands and the types of
their arguments."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pandas as pd

from .. import arguments
from ..arguments import SpaceFiles
from ..split import replicate_split
from ..tables import SPLIT, TRAJECTORIES, read_table

Handler = Callable[[argparse.Namespace], None]


@dataclass(frozen=True)
class Command:
    """One sub-command: its ``name`` and ``help``, the function that adds its ``arguments``
    to its parser, and its ``handler``."""

    name: str
    help: str
    arguments: Callable[[argparse.ArgumentParser], None]
    handler: Handler

    def add_to(self, sub: argparse._SubParsersAction) -> None:
        """Add this command's parser to the sub-command parsers ``sub``."""
        parser = sub.add_parser(self.name, help=self.help)
        self.arguments(parser)
        parser.set_defaults(handler=self.handler)


def command(
    registry: dict[str, Command],
    name: str,
    help: str,
    arguments: Callable[[argparse.ArgumentParser], None],
) -> Callable[[Handler], Handler]:
    """Register the decorated function in ``registry`` as the handler of sub-command ``name``
    whose options ``arguments`` adds."""

    def register(handler: Handler) -> Handler:
        registry[name] = Command(name, help, arguments, handler)
        return handler

    return register


def json_object(text: str) -> dict:
    """Parse a JSON object given on the command line (a config section, a run)."""
    value = json.loads(text)
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"expected a JSON object, got {text!r}")
    return value


def records(kind: type, *, one: bool = False) -> Callable[[str], object]:
    """The argument type of a JSON document of ``kind`` records (:mod:`aepromp.arguments`):
    a list of them, or with ``one`` a single record; a document that does not fit is an
    error that names the fields expected."""

    def parse(text: str) -> object:
        try:
            return arguments.load_record(text, kind) if one else arguments.load(text, kind)
        except ValueError as error:
            raise argparse.ArgumentTypeError(str(error)) from None

    parse.__name__ = kind.__name__
    return parse


def table_argument(text: str) -> tuple[str, str]:
    """Parse ``NAME=PATH`` (a table given to ``aepromp plot``)."""
    name, sep, path = text.partition("=")
    if not sep or not name or not path:
        raise argparse.ArgumentTypeError(f"expected NAME=PATH, got {text!r}")
    return name, path


def add_data(parser: argparse.ArgumentParser, *, replicates: bool = False) -> None:
    """``--trajectories`` and ``--split``: the data every experiment reads; with
    ``replicates`` also ``--split-seed``, for a step that draws the ProMP demonstrations of
    its replicate (:func:`read_data`)."""
    parser.add_argument("--trajectories", required=True, help="trajectories.parquet")
    parser.add_argument("--split", required=True, help="split.parquet")
    if replicates:
        parser.add_argument(
            "--split-seed",
            type=int,
            required=True,
            help="split.seed: draws each replicate's ProMP demonstrations",
        )


def add_replicate(parser: argparse.ArgumentParser) -> None:
    """``--replicate``: the replicate of a space without an autoencoder run
    (:func:`space_replicate`)."""
    parser.add_argument("--replicate", type=int,
                        help="the replicate (an autoencoder seed) of a space without an"
                        " autoencoder run (the joint space, real motion); a run's is its"
                        " seed")  # fmt: skip


def read_data(args: argparse.Namespace, replicate: int | None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The trajectories and the split of ``args`` (:func:`add_data`), the split with the
    ProMP demonstrations of ``replicate`` (:func:`aepromp.split.replicate_split`; None:
    the split's own)."""
    return read_table(args.trajectories, TRAJECTORIES), replicated(
        args, read_table(args.split, SPLIT), replicate
    )


def replicated(
    args: argparse.Namespace, split: pd.DataFrame, replicate: int | None
) -> pd.DataFrame:
    """``split`` with the ProMP demonstrations of ``replicate`` (drawn with ``--split-seed``;
    None: ``split`` itself)."""
    return split if replicate is None else replicate_split(split, args.split_seed, replicate)


def space_replicate(args: argparse.Namespace, run: Mapping[str, Any] | None) -> int | None:
    """The replicate of a space: the seed of its autoencoder ``run``, else ``--replicate``."""
    if run is not None:
        if args.replicate is not None and args.replicate != int(run["seed"]):
            raise ValueError(f"--replicate {args.replicate} is not the run's seed {run['seed']}:"
                             " an autoencoder run's replicate is its seed")  # fmt: skip
        return int(run["seed"])
    return args.replicate


def add_threads(parser: argparse.ArgumentParser, what: str = "torch threads") -> None:
    parser.add_argument("--threads", type=int, default=1, help=what)


def add_timing(parser: argparse.ArgumentParser, section: str, table: str) -> None:
    """The options of a timing command: the spaces, the data (of the timing seed's
    replicate), the ``promp`` and ``section`` config sections, the threads and ``--out``
    (``table``)."""
    add_spaces(parser)
    add_data(parser, replicates=True)
    add_sections(parser, "promp", section)
    add_threads(parser, "torch threads (the timing's)")
    parser.add_argument("--out", required=True, help=f"output: {table}")


def add_primitives(parser: argparse.ArgumentParser) -> None:
    """``--primitives``: the ``primitives`` config section (which primitives run and the
    settings of those beside the ProMP); omitted, the ProMP alone."""
    parser.add_argument("--primitives", type=json_object,
                        help="JSON: the primitives config section (which primitives run, their"
                        " settings; omit: the ProMP alone)")  # fmt: skip


def add_sections(parser: argparse.ArgumentParser, *names: str) -> None:
    """``--<name>``: a config section as a JSON object, for each of ``names``."""
    for name in names:
        parser.add_argument(f"--{name}", type=json_object, required=True,
                            help=f"JSON: the {name} config section")  # fmt: skip


def add_spaces(
    parser: argparse.ArgumentParser, *, one: bool = False, required: bool = True
) -> None:
    """``--spaces`` (or with ``one`` ``--space``): the spaces (their autoencoder's
    ``model.pt``, or null for the joint space) and the baselines trained in them, as
    :class:`aepromp.arguments.SpaceFiles` records."""
    parser.add_argument("--space" if one else "--spaces", type=records(SpaceFiles, one=one),
                        help="JSON: the space (model.pt or null) and its trained baselines"
                        if one else "JSON: the spaces (model.pt or null), their baselines",
                        required=required)  # fmt: skip


def run_seed(run: Mapping[str, Any] | None) -> int:
    """The seed of the autoencoder run ``run`` (its parameters), which also seeds the random
    initial states of its decoder (:func:`aepromp.spaces.load_space`); 0 without a run (the
    joint space, which draws nothing)."""
    return 0 if run is None else int(run["seed"])


def require_files(paths: Sequence[str | Path]) -> None:
    """ValueError naming the ``paths`` that are not files, with the command that builds them."""
    missing = [str(path) for path in paths if not Path(path).is_file()]
    if missing:
        raise ValueError(f"{', '.join(missing)} not found: build it first with "
                         f"`snakemake --cores 2 {' '.join(missing)}`")  # fmt: skip
