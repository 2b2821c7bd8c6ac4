"""The models by id (:mod:`aepromp.models.registry`) agree with their display names and with
the config schema."""

from __future__ import annotations

from pathlib import Path

from aepromp.config import load_schema
from aepromp.models.registry import (
    ACTION_CONDITIONED,
    AUTOENCODERS,
    BASELINES,
    GENERATION_BASELINES,
    INIT_STATES,
    PREDICTION_BASELINES,
)
from aepromp.names import METHOD_NAMES, MODEL_NAMES

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = load_schema(ROOT / "workflow/schemas/config.schema.yaml")


def test_the_autoencoder_ids_are_the_named_models_in_order() -> None:
    assert AUTOENCODERS == tuple(MODEL_NAMES)


def test_the_config_schema_allows_exactly_the_registered_autoencoders() -> None:
    assert SCHEMA["$defs"]["model_name"]["enum"] == list(AUTOENCODERS)
    main = SCHEMA["properties"]["autoencoders"]["properties"]["main"]["properties"]
    assert main["init_state"]["enum"] == list(INIT_STATES)


def test_every_baseline_has_a_name_and_a_config_section() -> None:
    assert set(BASELINES) <= set(METHOD_NAMES)
    baselines = SCHEMA["properties"]["baselines"]
    assert set(BASELINES) <= set(baselines["required"])
    assert all(baselines["properties"][method] == {"$ref": "#/$defs/recurrent"}
               for method in BASELINES)  # fmt: skip


def test_prediction_uses_the_unconditioned_baselines_and_generation_both_lstm3lr() -> None:
    assert PREDICTION_BASELINES == ("lstm3lr", "gru")
    assert not set(PREDICTION_BASELINES) & set(ACTION_CONDITIONED)
    assert set(PREDICTION_BASELINES) | set(ACTION_CONDITIONED) == set(BASELINES)
    assert GENERATION_BASELINES == ("lstm3lr", "lstm3lr_action")
    assert set(GENERATION_BASELINES) <= set(BASELINES)
