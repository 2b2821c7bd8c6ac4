"""The rules that a cluster run keeps on the host of the Snakemake process (``localrule:
True``): the embedded data's generator (the stand-in of a download), the gathers of the
result tables, the claims check and the figures, and nothing that trains, predicts,
generates or times."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from workflow_runs import copy_workflow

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
