"""The rules that a cluster run keeps on the host of the Snakemake process (``localrule:
True``): the embedded data's generator (the stand-in of a download), the gathers of the
result tables, the claims check and the figures, and nothing that trains, predicts,
generates or times."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

from workflow_runs import copy_workflow, snakemake

#: Prints the local rules of the workflow in the current directory (config/test.yaml).
LOCAL_RULES = """
import json
from pathlib import Path
from snakemake.api import SnakemakeApi
from snakemake.settings.types import ConfigSettings, OutputSettings, ResourceSettings
with SnakemakeApi(OutputSettings(quiet={"all"})) as api:
    workflow = api.workflow(
        resource_settings=ResourceSettings(cores=1), snakefile=Path("Snakefile"),
        config_settings=ConfigSettings(configfiles=[Path("config/test.yaml")]),
    )._workflow  # the parsed workflow: its local rules are not in the public API
    print(json.dumps(sorted(workflow._localrules)))
"""


def test_the_light_rules_are_local_and_nothing_heavier(tmp_path: Path) -> None:
    workdir = copy_workflow(tmp_path)
    result = subprocess.run([sys.executable, "-c", LOCAL_RULES], cwd=workdir,
                            capture_output=True, text=True, timeout=300, check=True)  # fmt: skip
    local = json.loads(result.stdout.strip().splitlines()[-1])
    figures = [name for name in local if name.startswith("figures_")]
    assert len(figures) > 1
    gathers = {"gather_ae", "gather_prediction", "gather_generation", "gather_generation_future"}
    assert set(local) - set(figures) == {"all", "synthesize", "check_claims", *gathers}


def test_the_default_profile_applies_and_a_timing_job_holds_every_local_core(
    tmp_path: Path,
) -> None:
    """``snakemake`` from the repository root reads profiles/default (the greedy scheduler,
    rerun-incomplete, set-threads): the timing jobs take every core of ``--cores`` (no job
    runs beside them); the joint-space predictions keep their one thread."""
    workdir = copy_workflow(tmp_path)
    result = snakemake(workdir, "-n", "--configfile", "config/test.yaml", "--until",
                       "time_prediction", "time_generation", "predict_joint")  # fmt: skip
    assert result.returncode == 0, result.stderr[-3000:]
    output = result.stdout + result.stderr
    assert "Using workflow specific profile profiles/default" in output
    jobs = re.findall(r"^rule (\S+):\n((?:    .*\n)+)", output, flags=re.M)
    threads = {rule: int(m.group(1)) if (m := re.search(r"^    threads: (\d+)$", body, re.M))
               else 1 for rule, body in jobs}  # fmt: skip
    assert threads["time_prediction"] == threads["time_generation"] == 2
    assert threads["predict_joint"] == 1
