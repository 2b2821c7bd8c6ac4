"""Running the Snakemake workflow in a copy of the repository (shared by the tests)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def copy_workflow(dest: Path) -> Path:
    dest.mkdir(parents=True, exist_ok=True)
    shutil.copy(ROOT / "Snakefile", dest / "Snakefile")
    for folder in ("workflow", "config", "profiles"):
        shutil.copytree(ROOT / folder, dest / folder)
    return dest


def copy_workflow_with_config(dest: Path, config: dict, name: str) -> Path:
    """:func:`copy_workflow`, with ``config`` written as ``config/<name>`` (pass
    ``--configfile=config/<name>``)."""
    workdir = copy_workflow(dest)
    (workdir / "config" / name).write_text(yaml.safe_dump(config))
    return workdir


def snakemake(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    return subprocess.run(
        [sys.executable, "-m", "snakemake", "--cores", "2", *args],
        cwd=workdir, env=env, capture_output=True, text=True, timeout=900,
    )  # fmt: skip


def run_ok(workdir: Path, *args: str) -> subprocess.CompletedProcess:
    result = snakemake(workdir, *args)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-6000:]
    return result
