"""The ProMP's noise model, its choice on the calibration performers and the variants of the
predictive distribution (:mod:`aepromp.prediction.uncertainty`)."""

from __future__ import annotations

from dataclasses import asdict

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp.prediction.calibration import LEVELS, coverage_metric
from aepromp.prediction.cases import encode_cases
from aepromp.prediction.experiments import (
    UNCALIBRATED,
    Uncertainty,
    evaluate_predictor,
    evaluate_primitive,
    prediction_table,
)
from aepromp.prediction.predictors import per_length, zero_velocity
from aepromp.prediction.uncertainty import (
    Gaussian,
    ModelSampling,
    NoiseGrid,
    choose_noise,
    decoder_variance,
    pooled_bands,
)
from aepromp.promp import ProMP
from aepromp.spaces import JointSpace, PrompSettings
from aepromp.tables import COORD_COLUMNS

T = 50
SETTINGS = PrompSettings(n_basis=6, width=0.02, noise=1e-6, shrinkage=1e-3)
PARTS = {"demo": 300, "calibration": 200, "test": 300}


def split_of(parts: dict[str, int], action: str = "A001") -> tuple[list[str], pd.DataFrame]:
    """Sample ids and a split table: ``parts`` counts of demos, calibration and test samples."""
    ids, rows = [], []
    for part, count in parts.items():
        for _ in range(count):
            sample_id = f"S001C001P{len(ids) + 1:03d}R001{action}"
            ids.append(sample_id)
            rows.append(
                {
                    "sample_id": sample_id,
                    "action": action,
                    "split": "test" if part == "test" else "train",
                    "validation": part == "calibration",
                    "promp_demo": part == "demo",
                }
            )
    return ids, pd.DataFrame(rows)  # fmt: skip


def known_promp_data(n: int, n_dims: int, noise: np.ndarray, seed: int) -> np.ndarray:
    """``n`` trajectories of a known ProMP (``SETTINGS``' basis) plus ``N(0, diag(noise))``
    per frame (eq. 2.13)."""
    rng = np.random.default_rng(seed)
    size = n_dims * SETTINGS.n_basis
    factor = rng.normal(size=(size, size)) / np.sqrt(size)
    promp = ProMP.from_distribution(rng.normal(size=size), 0.05 * factor @ factor.T,
                                    SETTINGS.n_basis, SETTINGS.width, n_frames=T)  # fmt: skip
    draws = promp.sample(n, generator=torch.Generator().manual_seed(seed), noise=noise)
    return draws.numpy()


def test_the_model_variant_covers_a_known_promp_at_its_nominal_rates() -> None:
    """Demonstrations, calibration and test trajectories of one known ProMP with a diagonal
    Sigma_y: the model variant (noise chosen on the calibration part) covers every level
    within 0.02, the raw one (no Sigma_y) far less, and conformal at least nominally."""
    ids, split = split_of(PARTS)
    noise = np.array([0.8, 1.0, 1.2]) * 0.01
    data = known_promp_data(len(ids), 3, noise, seed=1)
    space = JointSpace()
    cases = encode_cases(space, ids, data, split, [0.08, 0.6])
    calibration = encode_cases(space, ids, data, split, [0.08, 0.6], part="calibration")
    grid = NoiseGrid(shrinkage=(1e-3,), noise_scale=(0.25, 0.5, 1.0, 2.0, 4.0))
    model, choices = choose_noise(calibration, SETTINGS, grid)
    assert model.noise_scale == 1.0 and choices["chosen"].sum() == 1
    sampling = ModelSampling(0, 0, 1e9, decoder_variance(calibration))
    uncertainty = Uncertainty(calibration, model, sampling)
    rows = evaluate_primitive(space, cases, SETTINGS, n_samples=0, seed=0, divergence_m=1e9,
                              fps=30.0, uncertainty=uncertainty)  # fmt: skip
    means = rows[rows["estimate"] == "predictive"].groupby(["variant", "metric"])["value"].mean()
    for level in LEVELS:
        metric = coverage_metric(level)
        assert means["model", metric] == pytest.approx(level, abs=0.02), metric
        assert means["conformal", metric] >= level - 0.02, metric
    assert means["raw", "coverage_50"] < 0.4
    assert means["conformal", "band_95"] >= 0.9  # 300 test trajectories: SE 0.013


def test_the_choice_never_reads_the_test_split() -> None:
    """Test trajectories poisoned with huge values change the test rows, never the choice."""
    ids, split = split_of({"demo": 30, "calibration": 20, "test": 10})
    clean = np.repeat(known_promp_data(len(ids), 3, np.full(3, 1e-4), seed=2), 25, axis=2)
    poisoned = clean.copy()
    poisoned[split["split"].to_numpy() == "test"] = 1e6
    prediction = {
        "observed": [0.08, 0.6],
        "n_samples": 0,
        "seed": 0,
        "divergence_m": 1e9,
        "calibration": {"shrinkage": [1e-3, 0.1], "noise_scale": [1, 100, 1e4]},
    }
    tables = [prediction_table(JointSpace(), frames_table(ids, x), split, asdict(SETTINGS),
                               prediction, fps=30.0, calibrate=True)
              for x in (clean, poisoned)]  # fmt: skip
    assert tables[0][1]["chosen"].sum() == 1
    pd.testing.assert_frame_equal(tables[0][1], tables[1][1])
    mse = [rows.loc[rows["metric"] == "mse", "value"].mean() for rows, _ in tables]
    assert mse[1] > 1e6 * mse[0]


def frames_table(ids: list[str], trajectories: np.ndarray) -> pd.DataFrame:
    """A trajectories table (``trajectories.parquet``) of ``(N, T, 75)`` trajectories."""
    n, n_frames, _ = trajectories.shape
    table = pd.DataFrame(trajectories.reshape(n * n_frames, -1), columns=COORD_COLUMNS)
    return table.assign(sample_id=np.repeat(ids, n_frames), frame=np.tile(range(n_frames), n))


def test_conformal_bands_of_a_deterministic_method_cover_its_absolute_errors() -> None:
    """Zero velocity gets intervals from its calibration errors alone (unit scale)."""
    ids, split = split_of({"demo": 3, "calibration": 150, "test": 150})
    data = known_promp_data(len(ids), 3, np.full(3, 1e-3), seed=3)
    space = JointSpace()
    cases = encode_cases(space, ids, data, split, [0.08])
    calibration = encode_cases(space, ids, data, split, [0.08], part="calibration")
    rows = evaluate_predictor(space, cases, per_length(zero_velocity), divergence_m=1e9, fps=30.0,
                              uncertainty=Uncertainty(calibration, None, None))  # fmt: skip
    conformal = rows[rows["variant"] == "conformal"]
    assert set(rows.loc[rows["variant"] == "raw", "status"]) == {"deterministic"}
    assert not (rows["variant"] == "model").any()
    coverage = conformal.groupby("metric")["value"].mean()
    assert coverage["coverage_90"] == pytest.approx(0.9, abs=0.03)
    assert coverage[["nll", "crps"]].isna().all()


def test_pooled_bands_leave_out_what_is_not_ok() -> None:
    truth = np.zeros((3, 2, 1))
    good = Gaussian(np.zeros((3, 2, 1)), np.ones(1), np.array(["ok", "ok", "diverged"]))
    bands = pooled_bands([good], [truth])
    assert bands.n_calibration == 2


def test_decoder_variance_is_zero_in_joint_space() -> None:
    ids, split = split_of(PARTS)
    x = np.random.default_rng(0).normal(size=(len(ids), 5, 75))
    cases = encode_cases(JointSpace(), ids, x, split, [0.4], part="calibration")
    np.testing.assert_array_equal(decoder_variance(cases), np.zeros(75))


def test_a_method_without_an_ok_calibration_prediction_is_uncalibrated_not_a_stop() -> None:
    ids, split = split_of({"demo": 3, "calibration": 4, "test": 5})
    data = known_promp_data(len(ids), 3, np.full(3, 1e-3), seed=4)
    space = JointSpace()
    cases = encode_cases(space, ids, data, split, [0.08])
    calibration = encode_cases(space, ids, data, split, [0.08], part="calibration")
    # every prediction diverges
    rows = evaluate_predictor(space, cases, per_length(zero_velocity), divergence_m=1e-9, fps=30.0,
                              uncertainty=Uncertainty(calibration, None, None))  # fmt: skip
    conformal = rows[rows["variant"] == "conformal"]
    assert len(conformal) and set(conformal["status"]) == {UNCALIBRATED}
    assert conformal["value"].isna().all()
    assert pooled_bands([Gaussian(data[:2], np.ones(1), np.array(["nan", "diverged"]))],
                        [data[:2]]) is None  # fmt: skip
