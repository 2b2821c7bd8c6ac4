"""The ``aepromp`` command line: every pipeline step, callable by hand or by a Snakemake rule.

Each command reads its inputs, makes one call into the library and writes its outputs; the
logic lives in the library. Run ``aepromp COMMAND --help`` for the options. The commands are
grouped in one module per part of the pipeline (:data:`SECTIONS`); a run imports only the
module of its command, so that a data step does not pay for torch or matplotlib.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import sys
from collections.abc import Iterable, Sequence

log = logging.getLogger("aepromp")

#: The commands of each module ``aepromp.cli.<section>``, in the order of ``--help``.
SECTIONS: dict[str, tuple[str, ...]] = {
    "data": ("synthesize", "ingest", "filter", "gather-filter", "align-trim", "gather-parts",
             "split", "data-realism"),
    "autoencoders": ("train-ae", "gather-ae", "encode-latent2d"),
    "prediction": ("predict", "train-baseline", "predict-baselines", "gather-prediction",
                   "predict-pictures", "time-prediction"),
    "generation": ("train-classifier", "evaluate-generation", "gather-generation",
                   "metric-sensitivity",
                   "time-generation", "generate"),
    "results": ("plot", "generation-gifs", "claims", "compare-runs"),
    "batch": ("each",),
}  # fmt: skip


def build_parser(sections: Iterable[str] = SECTIONS) -> argparse.ArgumentParser:
    """The argument parser of the commands of ``sections`` (default: every command)."""
    parser = argparse.ArgumentParser(prog="aepromp", description=__doc__)
    parser.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    sub = parser.add_subparsers(dest="command", required=True)
    for section in sections:
        commands = importlib.import_module(f"{__name__}.{section}").COMMANDS
        for name in SECTIONS[section]:
            commands[name].add_to(sub)
    return parser


def _sections_of(argv: Sequence[str]) -> list[str]:
    """The section of the command in ``argv`` (all sections if there is none)."""
    command = next((arg for arg in argv if not arg.startswith("-")), None)
    found = [section for section, names in SECTIONS.items() if command in names]
    return found or list(SECTIONS)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``aepromp`` console script."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser(_sections_of(argv)).parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.INFO,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    try:
        args.handler(args)
    except (ValueError, OSError) as err:
        if args.verbose:
            raise
        log.error("%s failed: %s", args.command, err)
        return 2
    return 0
