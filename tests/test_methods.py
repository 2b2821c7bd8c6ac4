"""The registry of prediction methods (:mod:`aepromp.methods`) and what reads it."""

from __future__ import annotations

import pandas as pd
import pytest

from aepromp.methods import KINDS, METHODS, SAMPLED, method_spec
from aepromp.models.registry import ACTION_CONDITIONED, BASELINES, PREDICTION_BASELINES
from aepromp.names import METHOD_NAMES
from aepromp.plots.estimates import ESTIMATES, with_estimates
from aepromp.plots.style import method_colours, method_palette
from aepromp.prediction.predictors import VELOCITY_BASELINES
from aepromp.primitives import PRIMITIVES, primitive_settings


def _of_kind(kind: str) -> list[str]:
    return [method for method, spec in METHODS.items() if spec.kind == kind]


def test_the_registry_holds_every_method_the_code_runs() -> None:
    assert {spec.kind for spec in METHODS.values()} <= set(KINDS)
    assert _of_kind("velocity") == list(VELOCITY_BASELINES)
    assert _of_kind("learned") == list(BASELINES)
    assert [m for m in BASELINES if not METHODS[m].predicts] == list(ACTION_CONDITIONED)
    assert [m for m in BASELINES if METHODS[m].predicts] == list(PREDICTION_BASELINES)
    assert _of_kind("primitive") == list(PRIMITIVES) and SAMPLED == ("promp", "prodmp")
    assert all(METHODS[m].probabilistic for m in SAMPLED)
    assert {e for spec in METHODS.values() for e in spec.estimates} <= set(ESTIMATES)
    assert list(METHOD_NAMES) == list(METHODS)


def test_every_registered_method_has_a_colour_of_its_own_and_others_are_refused() -> None:
    colours = method_colours()
    assert len(colours) == len(METHODS) == len(set(colours))
    palette = method_palette(list(reversed(METHODS)))
    assert palette["ProMP"] == colours[0] and palette["LSTM-3LR (action)"] == colours[-1]
    with pytest.raises(ValueError, match="unknown prediction method 'spline'.*'promp'"):
        method_palette(["promp", "spline"])
    with pytest.raises(ValueError, match="unknown prediction method"):
        method_spec("spline")


def test_a_sampled_method_keeps_its_estimates_and_the_others_join_each() -> None:
    rows = pd.DataFrame(
        {"method": ["promp", "promp", "gru"], "estimate": ["sample", "mean", "mean"]}
    )
    labelled = with_estimates(rows, "rows")
    assert sorted(labelled.loc[labelled["method"] == "gru", "Estimate"]) == sorted(
        ESTIMATES.values()
    )
    assert list(labelled.loc[labelled["method"] == "promp", "Estimate"]) == [
        ESTIMATES["sample"], ESTIMATES["mean"]]  # fmt: skip
    with pytest.raises(ValueError, match="deterministic method"):
        with_estimates(rows.assign(method="gru"), "rows")


def test_a_primitive_reads_its_settings_from_its_config_section() -> None:
    promp = {"basis": "gaussian", "n_basis": 5, "width": 0.01, "noise": 1e-6,
             "shrinkage": 0.1, "ridge": 0.0}  # fmt: skip
    primitives = {"run": ["promp", "prodmp"], "prodmp": {"n_basis": 4, "alpha": 20.0}}
    assert primitive_settings("promp", promp, primitives).basis_columns == ("gaussian", 5, 0.01)
    prodmp = primitive_settings("prodmp", promp, primitives)
    assert (prodmp.alpha, prodmp.basis_columns) == (20.0, (None, 4, None))
    with pytest.raises(ValueError, match="unknown primitive 'spline'; expected one of"):
        primitive_settings("spline", promp, primitives)
