"""Config validation: defaults, and errors that name the key and what is allowed."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest

from aepromp.config import ConfigError, load_config, load_schema, validate_config
from shipped import shipped_config

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = load_schema(ROOT / "workflow/schemas/config.schema.yaml")


load = shipped_config


@pytest.fixture(autouse=True)
def _in_repo(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)  # config paths are relative to the working directory


@pytest.mark.parametrize("name", ["config.yaml", "test.yaml", "paper.yaml", "scale.yaml"])
def test_shipped_configs_are_valid(name: str) -> None:
    validate_config(load(name), SCHEMA)


def test_defaults_are_filled() -> None:
    config = load("test.yaml")
    del config["figures"], config["filter"]["max_flatness"]
    validate_config(config, SCHEMA)
    assert config["figures"] == {"dpi": 150, "poses_per_strip": 8, "per_job": 10, "actions": {}}
    assert config["filter"]["max_flatness"] == 2.0


def errors_of(config: dict) -> str:
    with pytest.raises(ConfigError) as info:
        validate_config(config, SCHEMA)
    return str(info.value)


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (lambda c: c["data"].update(bogus=1), "config key 'data': unknown key(s) bogus; allowed:"),
        (lambda c: c.update(extra={}), "config key '<top level>': unknown key(s) extra"),
        (
            lambda c: c["split"].update(n_promp_demos=-1),
            "config key 'split.n_promp_demos': -1 is out of range; expected an integer >= 2",
        ),
        (
            lambda c: c["synthetic"].update(n_performers=0),
            "config key 'synthetic.n_performers': 0 is out of range",
        ),
        (
            lambda c: c["data"].update(actions=["A001", "A121"]),
            "config key 'data.actions[1]': 'A121' is not allowed; expected an NTU RGB-D 120"
            " action id, A001..A120",
        ),
        (
            lambda c: c["data"].update(actions=["A001", "A099", "A120"]),
            "config key 'data.actions': A099, A120 cannot be synthesized; with data.source:"
            " synthetic expected actions out of A001, A007, A023, A032, A038",
        ),
        (
            lambda c: c["filter"]["action_rules"].update(A000={"hand": "right"}),
            "config key 'filter.action_rules': 'A000' is not allowed; expected an NTU RGB-D 120",
        ),
        (
            lambda c: c["filter"]["action_rules"].update(A023={"hand": "both"}),
            "config key 'filter.action_rules.A023.hand': 'both' is not allowed; expected one of"
            " right, left, any",
        ),
        (
            lambda c: c["figures"]["actions"].update(fig4_6="salute"),
            "config key 'figures.actions.fig4_6': 'salute' is not allowed; expected an NTU",
        ),
        (
            lambda c: c["figures"]["actions"].update(fig4_2="A001"),
            "config key 'figures.actions': unknown figure(s) fig4_2; expected single-action"
            " figures out of fig4_14, fig4_15, fig4_16, fig4_17, fig4_19, fig4_20, fig4_21, fig4_6,"
            " figA_2, figA_3",
        ),
        (
            lambda c: c["prediction"]["pictures"].update(kl_factors=[0, 0.5]),
            "config key 'prediction.pictures.kl_factors': [0.5] are not trained; expected factors"
            " out of autoencoders.kl.kl_factor (0, 0.001)",
        ),
        (
            lambda c: c["prediction"]["sweep"].update(seed=7),
            "config key 'prediction.sweep.seed': 7 is not trained; expected one of"
            " autoencoders.seeds (0, 1)",
        ),
        (
            lambda c: c["generation"].update(examples_seed=5),
            "config key 'generation.examples_seed': 5 is not trained; expected one of"
            " autoencoders.seeds (0, 1)",
        ),
        (
            lambda c: c["generation"].update(n_examples=9),
            "config key 'generation.n_examples': 9 examples are more than the 8 motions of"
            " generation.n_samples they are taken from",
        ),
        (
            lambda c: c["generation"]["classifier"].update(max_epochs=0),
            "config key 'generation.classifier.max_epochs': 0 is out of range; expected an integer"
            " >= 1",
        ),
        (
            lambda c: c["promp"].update(basis="fourier"),
            "config key 'promp.basis': 'fourier' is not allowed; expected one of gaussian,"
            " vonmises",
        ),
        (
            lambda c: c["prediction"].update(observed=[0.08, 1.0]),
            "config key 'prediction.observed[1]': 1.0 is out of range; expected a number > 0"
            " and < 1",
        ),
        (
            lambda c: c["realism"]["reference"].update(jitter_mm=[1]),
            "config key 'realism.reference.jitter_mm'",
        ),
        (
            lambda c: c["data"].update(source="kinect"),
            "config key 'data.source': 'kinect' is not allowed; expected one of synthetic, ntu",
        ),
        (
            lambda c: c["align_trim"].update(seq_len="fifty"),
            "config key 'align_trim.seq_len': 'fifty' has the wrong type; expected integer",
        ),
        (
            lambda c: c["data"].update(source="ntu", ntu_dir="/no/such/dir"),
            "config key 'data.ntu_dir': '/no/such/dir' is not a directory",
        ),
        (
            lambda c: c["data"].update(exclusions="nowhere.tsv"),
            "config key 'data.exclusions': 'nowhere.tsv' does not exist",
        ),
    ],
)
def test_bad_values_name_the_key(edit, expected: str) -> None:
    config = copy.deepcopy(load("test.yaml"))
    edit(config)
    assert expected in errors_of(config)


def test_every_problem_is_reported() -> None:
    config = load("test.yaml")
    config["split"]["seed"] = -3
    config["filter"]["min_frames"] = 0
    message = errors_of(config)
    assert "'split.seed'" in message and "'filter.min_frames'" in message


def test_real_data_accepts_any_ntu_rgbd_120_action(tmp_path: Path) -> None:
    config = load("test.yaml")
    config["data"].update(source="ntu", ntu_dir=str(tmp_path), actions=["A003", "A058", "A120"])
    config["filter"]["action_rules"] = {"A058": {"hand": "right"}}
    validate_config(config, SCHEMA)


def test_load_config_merges_the_overrides_as_snakemake_does() -> None:
    schema = ROOT / "workflow/schemas/config.schema.yaml"
    config = load_config(ROOT / "config/config.yaml", [ROOT / "config/test.yaml"], schema)
    assert config == validate_config(load("test.yaml"), SCHEMA)
    with pytest.raises(ConfigError, match="no config file nowhere.yaml"):
        load_config(ROOT / "config/config.yaml", ["nowhere.yaml"], schema)
