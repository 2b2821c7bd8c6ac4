"""What every section of the command line shares: the registry of commands and the types of
their arguments."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .. import arguments
from ..arguments import SpaceFiles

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


def add_data(parser: argparse.ArgumentParser) -> None:
    """``--trajectories`` and ``--split``: the data every experiment reads."""
    parser.add_argument("--trajectories", required=True, help="trajectories.parquet")
    parser.add_argument("--split", required=True, help="split.parquet")


def add_threads(parser: argparse.ArgumentParser, what: str = "torch threads") -> None:
    parser.add_argument("--threads", type=int, default=1, help=what)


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
