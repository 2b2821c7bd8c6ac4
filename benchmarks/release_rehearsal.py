"""A rehearsal of all of NTU RGB-D 120 for the data stages: about 114,000 files over 120
action ids, on one machine.

The embedded generator writes the release-size set of ``config/scale.yaml`` (4,704 files of
the five actions) once. The rehearsal directory holds each of its files again, as a symbolic
link, under every action id ``A001`` ... ``A120`` whose number falls on its action in turn
(ids 1, 6, 11, ... take the files of the first of the five actions, 2, 7, 12, ... those of
the second, and so on): 120 x about 940 = about 113,000 files of the release's format and
size, 1.6 GB on disk. The missing-skeleton list is renamed the same way. Snakemake then runs
the data stages (ingest, one job per action of filter then align_trim, the job that gathers
the parts and splits) on them with ``data.source: ntu``; the script prints the wall time and
peak memory (Snakemake benchmarks, ``max_rss``) of every stage and the largest per-action
job::

    python benchmarks/release_rehearsal.py --workdir /tmp/rehearsal --cores 2
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import yaml

from aepromp import layout
from aepromp.ingest import skeleton_files
from aepromp.ntu import SampleName

ROOT = Path(__file__).resolve().parents[1]
SOURCE_ACTIONS = ("A001", "A007", "A023", "A032", "A038")
N_ACTIONS = 120
#: The rules of the data stages, in the order they run.
STAGES = ("ingest", "filter_align", "gather_data")


def snakemake(workdir: Path, cores: int, configfile: Path, *targets: str) -> float:
    """Build ``targets`` with the repository's workflow in ``workdir`` and ``configfile``;
    the wall time (s)."""
    start = time.perf_counter()
    command = [sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d",
               str(workdir), "--cores", str(cores), "--configfile", str(configfile),
               "--quiet", "all", "--", *targets]  # fmt: skip
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    subprocess.run(command, check=True, env=env)
    return time.perf_counter() - start


def renamed(name: SampleName, action: int) -> str:
    return str(SampleName(name.setup, name.camera, name.performer, name.replication, action))


def rehearsal_set(synthetic: Path, missing: Path, out: Path) -> tuple[int, Path]:
    """Link every synthetic file under its action ids in ``out`` (and write the renamed
    missing list beside it); the number of files and the missing list."""
    out.mkdir(parents=True, exist_ok=True)
    targets = {source: [a for a in range(1, N_ACTIONS + 1)
                        if SOURCE_ACTIONS[(a - 1) % len(SOURCE_ACTIONS)] == source]
               for source in SOURCE_ACTIONS}  # fmt: skip
    n = 0
    for path in skeleton_files(synthetic, SOURCE_ACTIONS):
        name = SampleName.parse(path.stem)
        for action in targets[name.action_id]:
            link = out / f"{renamed(name, action)}.skeleton"
            if not link.exists():
                link.symlink_to(path.resolve())
            n += 1
    lines = missing.read_text().splitlines()
    names = [SampleName.parse(line) for line in lines[3:] if line.strip()]
    rehearsal_missing = out.parent / "missing_skeletons.txt"
    rehearsal_missing.write_text("\n".join(
        [*lines[:3], *(renamed(name, a) for name in names for a in targets[name.action_id])]
    ) + "\n")  # fmt: skip
    return n, rehearsal_missing


def stage_table(benchmarks: Path) -> pd.DataFrame:
    """One row per job of the data stages: stage, action (None for a job of all actions),
    wall seconds and max_rss (MB)."""
    rows = []
    for stage in STAGES:
        files = sorted((benchmarks / stage).glob("*.tsv")) or [benchmarks / f"{stage}.tsv"]
        for path in files:
            bench = pd.read_csv(path, sep="\t")
            action = path.stem if path.parent.name == stage else None
            rows.append((stage, action, bench["s"].median(), bench["max_rss"].max()))
    return pd.DataFrame(rows, columns=["stage", "action", "s", "max_rss_mb"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--workdir", type=Path, required=True, help="where to build it all")
    parser.add_argument("--cores", type=int, default=2)
    args = parser.parse_args()
    workdir = args.workdir.resolve()
    workdir.mkdir(parents=True, exist_ok=True)
    if not (workdir / "config").exists():
        (workdir / "config").symlink_to(ROOT / "config")
    seconds = snakemake(workdir, args.cores, ROOT / "config/scale.yaml",
                        layout.synthetic_skeletons(), layout.synthetic_missing_list())  # fmt: skip
    print(f"synthetic release-size set of the five actions: {seconds:.0f} s")
    n, missing = rehearsal_set(workdir / layout.synthetic_skeletons(),
                               workdir / layout.synthetic_missing_list(),
                               workdir / "release")  # fmt: skip
    print(f"rehearsal set: {n} files over {N_ACTIONS} actions in {workdir / 'release'}")
    config = {"data": {"source": "ntu", "ntu_dir": str(workdir / "release"),
                       "missing_list": str(missing), "exclusions": None,
                       "actions": [f"A{a:03d}" for a in range(1, N_ACTIONS + 1)]}}  # fmt: skip
    (workdir / "rehearsal.yaml").write_text(yaml.safe_dump(config))
    seconds = snakemake(workdir, args.cores, workdir / "rehearsal.yaml",
                        layout.data_table("split"), layout.data_table("trajectories"))  # fmt: skip
    jobs = stage_table(workdir / layout.BENCHMARKS)
    stages = jobs.groupby("stage", sort=False).agg(
        jobs=("s", "size"), seconds=("s", "sum"), longest_job_s=("s", "max"),
        max_rss_mb=("max_rss_mb", "max"))  # fmt: skip
    print(f"data stages of {n} files: {seconds:.0f} s of wall time with --cores {args.cores}")
    print(stages.to_string(float_format=lambda v: f"{v:,.1f}"))
    per_action = jobs.dropna(subset=["action"])
    largest = per_action.loc[per_action["max_rss_mb"].idxmax()]
    print(f"largest per-action job: {largest['stage']} of {largest['action']},"
          f" {largest['max_rss_mb']:,.0f} MB in {largest['s']:.1f} s")  # fmt: skip
    print(f"peak memory of any job: {jobs['max_rss_mb'].max():,.0f} MB")


if __name__ == "__main__":
    main()
