"""Several commands in one process: each.

A Snakemake job that predicts, generates or trains the baselines of many autoencoder runs
runs their commands with ``aepromp each``, so that Python, torch and the data are loaded
once per job instead of once per run (each command is seeded on its own: the results do not
depend on the batching).
"""

from __future__ import annotations

import argparse
import json
import logging
import shlex

from .options import Command, command

log = logging.getLogger("aepromp")
COMMANDS: dict[str, Command] = {}


def invocations(text: str) -> list[list[str]]:
    """Parse the JSON list of commands of ``aepromp each``: each a list of strings, the
    command's name first (any command but ``each`` itself)."""
    value = json.loads(text)
    if not isinstance(value, list) or not value:
        raise argparse.ArgumentTypeError("expected a non-empty JSON list of commands")
    for i, argv in enumerate(value, 1):
        if not (isinstance(argv, list) and argv and all(isinstance(a, str) for a in argv)):
            raise argparse.ArgumentTypeError(
                f"command {i}: expected a list of strings (name first), got {argv!r}"
            )
        if argv[0] == "each":
            raise argparse.ArgumentTypeError(f"command {i}: each cannot run each")
    return value


def _each_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("commands", type=invocations,
                   help='JSON: the commands, e.g. [["split", "--out", "a"], ...]')  # fmt: skip


@command(COMMANDS, "each", "run several commands one after the other in one process",
         _each_arguments)  # fmt: skip
def each(args: argparse.Namespace) -> None:
    from . import main

    for i, argv in enumerate(args.commands, 1):
        log.info("each: command %d of %d: %s", i, len(args.commands), argv[0])
        if main(argv) != 0:
            raise ValueError(
                f"command {i} of {len(args.commands)} failed: aepromp {shlex.join(argv)[:300]}"
            )
