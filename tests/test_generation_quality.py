"""The measured quality of generated motion (:mod:`aepromp.generation.quality`)."""

from __future__ import annotations

import numpy as np
import torch

from aepromp.generation.metrics import METRICS
from aepromp.generation.quality import ALL, quality_rows, real_reference
from aepromp.models.classifier import ClassifierConfig, build_classifier
from generation_tables import waving

QUALITY = {"n_samples": 6, "seeds": [0], "n_examples": 1, "diversity_pairs": 200,
           "multimodality_pairs": 20, "fps": 30.0, "seated_ratio": 0.7}  # fmt: skip


def classifier(actions: tuple[str, ...]):
    torch.manual_seed(0)
    return build_classifier(ClassifierConfig(actions=actions, hidden=8, features=4))


def test_real_motion_against_its_own_features_has_no_fid_and_every_metric_has_a_row() -> None:
    rng = np.random.default_rng(3)
    motion = {"A001": waving(6, 0.1, rng, 0.01), "A007": waving(6, 0.3, rng, 0.01)}
    model = classifier(("A001", "A007"))
    real = real_reference(model, motion, motion)
    rows = quality_rows(motion, real.features, model, real, QUALITY, seed=0)
    assert set(zip(rows["action"], rows["metric"], strict=True)) == {
        *((a, m) for a in motion for m in METRICS if m != "diversity"),
        *((ALL, m) for m in METRICS),
    }
    values = rows.set_index(["action", "metric"])["value"]
    assert values[("A001", "fid")] < 1e-8 and values[(ALL, "fid")] < 1e-8
    assert values[("A001", "bone_length_deviation")] < 1e-8  # a translated rigid pose
    assert values[(ALL, "seated_share")] == 0.0  # the pose stands
    assert values[("A007", "mean_speed")] > values[("A001", "mean_speed")] > 0  # waves faster
    shares = values[[(a, "accuracy") for a in motion]]
    assert ((shares >= 0) & (shares <= 1)).all()
    assert (rows.loc[rows["metric"] == "multimodality", "n"] > 0).all()
    further = {a: x + np.tile([0.5, 0.0, 0.0], 25) for a, x in motion.items()}
    moved = quality_rows(further, real.features, model, real, QUALITY, seed=0)
    assert moved.set_index(["action", "metric"])["value"][("A001", "fid")] > 1e-6
