"""The experiment design (:mod:`aepromp.grid`): the autoencoder experiments expand to the
configured runs (and Snakemake schedules them), the runs of the prediction pictures, the
generators."""

from __future__ import annotations

import re
from pathlib import Path

import pandas as pd
import pytest

from aepromp.config import load_schema, validate_config
from aepromp.figures.registry import FIGURES
from aepromp.grid import (
    RUN_PARAMS,
    experiment_runs,
    generator_keys,
    packed,
    picture_runs,
    run_batches,
    runs_of,
    stack_key,
    stacks,
    typed_run,
    unique_runs,
)
from aepromp.models.registry import INIT_STATES, RECURRENT_DECODERS, STATELESS
from shipped import shipped_config
from workflow_runs import copy_workflow_with_config, run_ok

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
        "future": len(cfg["future"]["models"]) * len(cfg["future"].get("seeds", cfg["seeds"])),
        "latent_hidden": len(lh["models"]) * len(lh["latent"]) * len(lh["hidden"]),
        "batch_seq": len(bs["models"]) * len(bs["batch_size"]) * len(bs["seq_len"]),
        "kl": len(kl["models"]) * len(kl["kl_factor"]) * len(cfg["seeds"]),
        "latent2d": len(cfg["latent2d"]["models"]),
        "init_state": len(cfg["init_state"]["models"]) * len(INIT_STATES) * len(cfg["seeds"]),
    }
    main = cfg["main"]
    kl_runs = runs[runs["experiment"] == "kl"]
    assert (kl_runs["latent"] == main["latent"]).all() and (
        kl_runs["hidden"] == main["hidden"]
    ).all()
    assert set(kl_runs["kl_factor"]) == {float(f) for f in kl["kl_factor"]}
    assert (kl_runs.groupby(["model", "kl_factor"])["seed"].agg(set) == set(cfg["seeds"])).all()
    assert (runs.loc[runs["experiment"] == "latent2d", "latent"] == 2).all()
    # the recurrent decoders start from the main setting's state, the linear ones have none
    assert main["init_state"] == "random"
    recurrent = runs["model"].isin(RECURRENT_DECODERS)
    assert (runs.loc[~recurrent, "init_state"] == STATELESS).all()
    others = runs[recurrent & (runs["experiment"] != "init_state")]
    assert (others["init_state"] == "random").all()
    init = runs[runs["experiment"] == "init_state"]
    states = init.groupby(["model", "seed"])["init_state"].agg(list)
    assert set(states.index) == {(m, s) for m in cfg["init_state"]["models"] for s in cfg["seeds"]}
    assert all(sorted(v) == sorted(INIT_STATES) for v in states)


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


@pytest.mark.parametrize("runs_per_job", [8, 20])
def test_snakemake_runs_runs_per_job_a_job_and_one_data_job_per_action(
    tmp_path: Path, runs_per_job: int
) -> None:
    config = shipped_config("test.yaml")
    config["autoencoders"]["runs_per_job"] = runs_per_job
    workdir = copy_workflow_with_config(tmp_path, config, "batches.yaml")
    result = run_ok(workdir, "--configfile=config/batches.yaml", "-n", "--quiet", "rules")
    counts = dict(re.findall(r"^(\w+)\s+(\d+)$", result.stdout, flags=re.MULTILINE))
    cfg = {**autoencoders("test.yaml"), "runs_per_job": runs_per_job}
    steps = {
        "train_ae": len(run_batches(cfg)),
        "predict_ae": -(-len(runs_of(cfg, ["main", "kl", "future"])) // runs_per_job),
        "generate_ae": -(-len(runs_of(cfg, ["main", "future"])) // runs_per_job),
    }
    for step, n_jobs in steps.items():
        jobs = {name for name in counts if re.fullmatch(rf"{step}_\d{{3}}", name)}
        assert len(jobs) == n_jobs >= 1, step
        assert all(counts[name] == "1" for name in jobs)
    assert int(counts["gather_ae"]) == 1
    assert int(counts["filter_align"]) == len(shipped_config("test.yaml")["data"]["actions"])


@pytest.mark.parametrize("config", ["test.yaml", "config.yaml"])
def test_the_training_jobs_hold_every_run_once_and_whole_stacks(config: str) -> None:
    cfg = {**autoencoders(config), "runs_per_job": 4}
    batches = run_batches(cfg)
    runs = unique_runs(cfg).to_dict("records")
    assert sorted(i for batch in batches for i in batch) == list(range(len(runs)))
    assert all(1 <= len(batch) <= 4 for batch in batches)
    # the runs of one shape train in stacks of two or more (but a shape of one run), and
    # a job holds the whole of each stack of its runs
    keys = [stack_key(run) for run in runs]
    for key in {key for key in keys if key is not None}:
        jobs = [[i for i in batch if keys[i] == key] for batch in batches]
        sizes = [len(part) for part in jobs if part]
        assert sum(sizes) == keys.count(key)
        assert min(sizes) >= 2 or sizes == [1]


def test_the_runs_of_a_shape_share_a_stack_key() -> None:
    main = {"model": "lstm_vae", "latent": 16, "hidden": 60, "batch_size": 10, "seq_len": 50,
            "kl_factor": 1e-6, "init_state": "random", "seed": 0}  # fmt: skip
    key = stack_key(main)
    # seeds, KL factors and the random or zero initial state: one stack
    for change in ({"seed": 2}, {"kl_factor": 1.0}, {"init_state": "zeros"}):
        assert stack_key({**main, **change}) == key
    # another shape, a learned initial state (extra layers), another architecture: not
    for change in ({"latent": 8}, {"hidden": 30}, {"batch_size": 5}, {"seq_len": 30},
                   {"init_state": "learned"}, {"model": "lstm"}):  # fmt: skip
        assert stack_key({**main, **change}) not in (key, None)
    # the linear AE and its adversarial variant share an architecture
    linear = {**main, "model": "linear", "init_state": "zeros"}
    assert stack_key(linear) == stack_key({**linear, "model": "linear_adv"})
    # one model per action, and the skeleton-graph decoders, train alone
    for model in ("lstm_vae_action", "graph", "graph_fk"):
        assert stack_key({**linear, "model": model}) is None


def test_stacks_split_a_key_evenly_in_order_and_never_leave_one_run_over() -> None:
    assert stacks(["a"] * 5, 10) == [[0, 1, 2, 3, 4]]
    assert stacks(["a"] * 21, 10) == [list(range(0, 7)), list(range(7, 14)), list(range(14, 21))]
    assert stacks(["a"] * 11, 10) == [list(range(0, 6)), list(range(6, 11))]
    assert stacks(["a"] * 3, 2) == [[0, 1, 2]]  # not 2 + 1
    assert stacks(["a", None, "b", "a", None], 10) == [[0, 3], [1], [2], [4]]
    assert packed([[0, 3], [1], [2], [4]], 2) == [[0, 3], [1, 2], [4]]


def test_typed_run_gives_the_wildcard_strings_their_types() -> None:
    wildcards = {"model": "lstm_vae", "latent": "16", "hidden": "60", "batch_size": "10",
                 "seq_len": "50", "kl_factor": "1e-06", "init_state": "zeros",
                 "seed": "3"}  # fmt: skip
    run = typed_run(wildcards)
    assert run == {"model": "lstm_vae", "latent": 16, "hidden": 60, "batch_size": 10,
                   "seq_len": 50, "kl_factor": 1e-6, "init_state": "zeros", "seed": 3}  # fmt: skip
    assert list(run) == list(RUN_PARAMS)
    assert {name: type(value) for name, value in run.items()} == {
        "model": str, "latent": int, "hidden": int, "batch_size": int, "seq_len": int,
        "kl_factor": float, "init_state": str, "seed": int,
    }  # fmt: skip
    with pytest.raises(ValueError):
        typed_run({**wildcards, "latent": "sixteen"})


def test_picture_runs_of_the_joint_space_a_model_and_its_kl_factors() -> None:
    main = {"latent": 16, "hidden": 60, "batch_size": 10, "seq_len": 50, "kl_factor": 1e-6,
            "init_state": "random"}  # fmt: skip
    config = {"autoencoders": {"main": main, "grid_seed": 7},
              "prediction": {"pictures": {"seed": 2, "kl_factors": [0, 1e-4, 1]}}}  # fmt: skip
    strips = picture_runs(["joint", "lstm", "lstm_vae@kl", "lstm_ae_linear"], config)
    assert [label for label, _ in strips] == [
        "joint-space ProMP", "LSTM AE", "LSTM VAE, KL 0", "LSTM VAE, KL 0.0001", "LSTM VAE, KL 1",
        "LSTM AE Linear",
    ]  # fmt: skip
    runs = [run for _, run in strips]
    assert runs[0] is None
    assert runs[1] == {**main, "model": "lstm", "seed": 2}  # the main setting, the pictures' seed
    # the KL runs: the grid seed's
    assert runs[2:5] == [{**main, "model": "lstm_vae", "kl_factor": f, "seed": 7}
                         for f in (0.0, 1e-4, 1.0)]  # fmt: skip
    assert all(isinstance(run["kl_factor"], float) for run in runs[2:5])
    # a linear decoder has no initial state
    assert runs[5] == {**main, "model": "lstm_ae_linear", "seed": 2, "init_state": "zeros"}
    assert picture_runs([], config) == []


@pytest.mark.parametrize("name", ["config.yaml", "test.yaml"])
def test_every_picture_strip_is_a_trained_run(name: str) -> None:
    config = shipped_config(name)
    schema = load_schema(ROOT / "workflow/schemas/config.schema.yaml")
    config = validate_config(config, schema)
    trained = {tuple(row) for row in unique_runs(config["autoencoders"]).itertuples(index=False)}
    pictures = [spec for spec in FIGURES.values() if spec.draw == "prediction.pictures"]
    assert len(pictures) == 4
    for spec in pictures:
        for label, run in picture_runs(spec.params["variants"], config):
            if run is not None:
                assert tuple(run[p] for p in RUN_PARAMS) in trained, (spec.id, label)


def test_generator_keys_are_real_motion_the_joint_space_the_ae_promps_then_lstm3lr() -> None:
    assert generator_keys(["lstm_vae", "linear"], ["linear", "lstm_vae"]) == [
        ("real", "real"), ("joint", "joint"), ("lstm_vae", "lstm_vae"), ("linear", "linear"),
        ("lstm3lr", "linear"), ("lstm3lr", "lstm_vae"), ("lstm3lr_action", "linear"),
        ("lstm3lr_action", "lstm_vae"),
    ]  # fmt: skip
    assert generator_keys([], []) == [("real", "real"), ("joint", "joint")]
