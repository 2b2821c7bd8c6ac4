"""The code base is ruff clean (lint and format) and the workflow is snakefmt-formatted."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True, text=True)


def test_ruff_check() -> None:
    result = run("ruff", "check", "src", "tests", "benchmarks")
    assert result.returncode == 0, result.stdout + result.stderr


def test_ruff_format() -> None:
    result = run("ruff", "format", "--check", "src", "tests", "benchmarks")
    assert result.returncode == 0, result.stdout + result.stderr


def test_snakefmt() -> None:
    result = run("snakefmt", "--check", "Snakefile", "workflow/rules")
    assert result.returncode == 0, result.stdout + result.stderr


def test_snakemake_lint_finds_nothing_but_the_missing_conda_environments(tmp_path: Path) -> None:
    """The lock replaces per-rule conda environments (README, "Dependencies")."""
    for name in ("Snakefile", "workflow", "config"):
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, tmp_path / name)
        else:
            shutil.copy(source, tmp_path / name)
    result = subprocess.run(
        [sys.executable, "-m", "snakemake", "--lint", "--configfile=config/test.yaml"],
        cwd=tmp_path, capture_output=True, text=True,
    )  # fmt: skip
    output = result.stdout + result.stderr
    findings = {line.strip() for line in output.splitlines() if line.strip().startswith("* ")}
    assert findings == {"* Specify a conda environment or container for each rule.:"}, output
