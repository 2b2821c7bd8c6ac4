"""The autoencoder experiments expand to the configured runs, and Snakemake schedules them."""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd
import pytest

from aepromp.config import load_schema, validate_config
from aepromp.grid import RUN_PARAMS, experiment_runs, unique_runs
from shipped import shipped_config

ROOT = Path(__file__).resolve().parents[1]


def autoencoders(name: str) -> dict:
    schema = load_schema(ROOT / "workflow/schemas/config.schema.yaml")
    return validate_config(shipped_config(name), schema)["autoencoders"]


@pytest.fixture(autouse=True)
def _in_repo(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)


@pytest.mark.parametrize("name", ["config.yaml", "test.yaml", "paper.yaml"])
def test_experiments_have_the_configured_sizes(name: str) -> None:
    cfg = autoencoders(name)
    runs = experiment_runs(cfg)
    sizes = runs.groupby("experiment").size().to_dict()
    lh, bs, kl = cfg["latent_hidden"], cfg["batch_seq"], cfg["kl"]
    assert sizes == {
        "main": len(cfg["models"]) * len(cfg["seeds"]),
        "latent_hidden": len(lh["models"]) * len(lh["latent"]) * len(lh["hidden"]),
        "batch_seq": len(bs["models"]) * len(bs["batch_size"]) * len(bs["seq_len"]),
        "kl": len(kl["models"]) * len(kl["kl_factor"]),
        "latent2d": len(cfg["latent2d"]["models"]),
        "init_state": len(cfg["init_state"]["models"]) * 2 * len(cfg["seeds"]),
    }
    main = cfg["main"]
    kl_runs = runs[runs["experiment"] == "kl"]
    assert (kl_runs["latent"] == main["latent"]).all() and (
        kl_runs["hidden"] == main["hidden"]
    ).all()
    assert set(kl_runs["kl_factor"]) == {float(f) for f in kl["kl_factor"]}
    assert (runs.loc[runs["experiment"] == "latent2d", "latent"] == 2).all()


def test_shared_runs_are_trained_once() -> None:
    cfg = autoencoders("config.yaml")
    runs = experiment_runs(cfg)
    unique = unique_runs(cfg)
    assert len(unique) == len(runs[list(RUN_PARAMS)].drop_duplicates()) < len(runs)
    assert not unique.duplicated().any()
    # the main lstm run with the grid seed serves the main, latent/hidden and KL experiments
    main = {**cfg["main"], "model": "lstm_vae", "seed": cfg["grid_seed"]}
    users = runs.loc[(runs[list(main)] == pd.Series(main)).all(axis=1), "experiment"]
    assert {"main", "latent_hidden", "kl"} <= set(users)


def test_snakemake_schedules_one_job_per_run(tmp_path: Path) -> None:
    from test_pipeline import copy_workflow, run_ok

    workdir = copy_workflow(tmp_path)
    result = run_ok(workdir, "--configfile=config/test.yaml", "-n", "--quiet", "rules")
    counts = dict(re.findall(r"^(\w+)\s+(\d+)$", result.stdout, flags=re.MULTILINE))
    assert int(counts["train_ae"]) == len(unique_runs(autoencoders("test.yaml")))
    assert int(counts["gather_ae"]) == 1
