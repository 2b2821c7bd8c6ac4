"""The workflow through a real (local, one-node) SLURM cluster: workflow/scripts/slurm-local.

It installs Debian's slurm-wlm and munge, needs root and takes about a quarter of an hour, so it
is not part of the default test run: ``pytest -m cluster`` (README, "Running on a cluster").
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.cluster
def test_the_slurm_run_of_the_test_config_equals_the_local_run(tmp_path: Path) -> None:
    if os.geteuid() != 0:
        pytest.fail("the cluster test needs root (it installs and starts the SLURM daemons)")
    env = dict(os.environ, AEPROMP_SLURM_DIR=str(tmp_path))
    result = subprocess.run(
        ["bash", "workflow/scripts/slurm-local", "--configfile", "config/test.yaml"],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=3600,
    )  # fmt: skip
    lines = result.stdout.strip().splitlines()
    assert result.returncode == 0 and lines and lines[-1].endswith("are equal"), (
        result.stdout[-2000:] + result.stderr[-4000:]
    )
    jobs = (tmp_path / "slurm/results/logs/slurm/jobs.log").read_text().splitlines()
    assert jobs and all("JobState=COMPLETED" in line for line in jobs)
