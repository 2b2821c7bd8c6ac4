"""The shipped configs as the pipeline sees them (shared by the tests)."""

from __future__ import annotations

from pathlib import Path

import yaml
from snakemake.utils import update_config

ROOT = Path(__file__).resolve().parents[1]


def shipped_config(name: str = "config.yaml") -> dict:
    """``config/<name>`` merged over config/config.yaml, the Snakefile's ``configfile``,
    as Snakemake merges a ``--configfile`` (not yet validated: no defaults filled)."""
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    update_config(config, yaml.safe_load((ROOT / "config" / name).read_text()))
    return config
