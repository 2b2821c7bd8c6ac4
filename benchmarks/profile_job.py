"""Profile one job of the workflow with cProfile: the job's shell command (as Snakemake would
run it, from a dry run of the job's rule) runs again in this process under the profiler, and
the functions that take the most time are printed.

Run it in a directory where the workflow has run (the job's inputs exist; its outputs are
written again)::

    python benchmarks/profile_job.py train_ae_008 --top 30
    python benchmarks/profile_job.py predict_ae_002 --configfile config/config.yaml

cProfile counts the Python calls (torch's kernels appear as the Python functions that call
them); its overhead makes the total some 10-30 % longer than a run without it.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import re
import shlex
import subprocess
import sys
import time


def job_command(rule: str, snakemake_args: list[str]) -> list[str]:
    """The argv of ``rule``'s shell command (its log redirection dropped), from a dry run."""
    dry = subprocess.run(
        ["snakemake", "-n", "-p", "--nolock", "--forcerun", rule, "--until", rule, *snakemake_args],
        capture_output=True, text=True, check=True,
    )  # fmt: skip
    current = None
    for line in dry.stdout.splitlines():
        match = re.match(r"^(?:local)?rule (\S+):", line)
        if match:
            current = match.group(1)
        if current == rule and line.startswith("Shell command: "):
            command = re.sub(r"\s*2>\s*\S+\s*$", "", line.removeprefix("Shell command: "))
            return shlex.split(command)
    raise SystemExit(f"no shell command of rule {rule} in the dry run")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("rule", help="the job's rule, e.g. train_ae_008")
    parser.add_argument("--top", type=int, default=25, help="functions to print")
    parser.add_argument("--out", help="also write the profile here (pstats format)")
    args, snakemake_args = parser.parse_known_args()
    argv = job_command(args.rule, snakemake_args)
    if argv[0] != "aepromp":
        raise SystemExit(f"{args.rule} does not run an aepromp command: {argv[0]}")
    from aepromp.cli import main as aepromp

    profile = cProfile.Profile()
    tic = time.perf_counter()
    profile.enable()
    status = aepromp(argv[1:])
    profile.disable()
    print(f"{args.rule}: {time.perf_counter() - tic:.1f} s under cProfile (exit {status})")
    stats = pstats.Stats(profile, stream=sys.stdout).strip_dirs()
    if args.out:
        stats.dump_stats(args.out)
    stats.sort_stats("cumulative").print_stats(args.top)
    stats.sort_stats("tottime").print_stats(args.top)


if __name__ == "__main__":
    main()
