import json
import os
from pathlib import Path

import pandas as pd

from aepromp.config import load_schema, validate_config
from aepromp.figures import wanted_figures

validate_config(
    config, load_schema(workflow.source_path("../schemas/config.schema.yaml"))
)

DATA = "results/data"
TABLES = "results/tables"
FIGURES_DIR = "results/figures"
LOGS = "results/logs"
BENCHMARKS = "results/benchmarks"


wildcard_constraints:
    action="A\\d{3}",


def settings(section):
    """A config section as a JSON string for the `aepromp --settings` option."""
    return json.dumps(config[section], sort_keys=True)


def get_skeleton_dir(wildcards):
    """The directory of .skeleton files: the synthetic set, or the user's NTU RGB-D files."""
    if config["data"]["source"] == "ntu":
        return config["data"]["ntu_dir"]
    return rules.synthesize.output.skeletons


def get_missing_list(wildcards):
    """The release's missing-skeleton list: the user's (ntu) or the one synthesize writes."""
    if config["data"]["source"] == "ntu":
        return config["data"]["missing_list"] or []
    return rules.synthesize.output.missing


def get_exclusions(wildcards):
    return config["data"]["exclusions"] or []


def get_final_outputs():
    return [
        f"{DATA}/trajectories.parquet",
        f"{DATA}/split.parquet",
        f"{TABLES}/filter_summary.parquet",
        f"{TABLES}/data_realism.parquet",
        f"{TABLES}/ae_grid.parquet",
        f"{TABLES}/prediction.parquet",
        f"{TABLES}/generation.parquet",
        *generation_gifs(),
        *[f"{FIGURES_DIR}/{name}.png" for name in wanted_figures(config)],
    ]
