"""Does a metric measure what it claims? Its response to graded corruptions of real motion.

Not in the thesis. Before the generation metrics rank the generators, each is checked on
real test motion that is corrupted on purpose (:mod:`aepromp.generation.corruptions`: joint
noise, temporal warping, a stretched arm, mode dropping, copies of the demonstrations, a
static pose, time reversal) at graded strengths: the measured half of the test performers,
corrupted, against the reference half (:func:`aepromp.generation.quality.real_halves`),
exactly as a generator is measured. :data:`EXPECTED` states beforehand which metric should
see which corruption and in which direction; :func:`responses` checks that it does,
monotonically up to the intervals over the generation seeds.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
import pandas as pd

from ..intervals import seed_interval
from ..split import motions_by_action
from ..streams import stream_seed
from ..tables import METRIC_SENSITIVITY
from .corruptions import CORRUPTIONS, corrupt
from .quality import ALL, quality_rows, real_halves

#: Corruption -> metric -> the direction the metric should move as the corruption grows
#: (+1 up, -1 down): fidelity metrics see what breaks a motion, diversity metrics what
#: narrows the set, the skeleton and memorisation metrics their own corruption. Revised once,
#: after the first measurement: multimodality is not expected to fall under static_pose,
#: which blends each motion toward its own mean pose and so keeps the motions of an action
#: apart (it removes the movement within a motion, which mean_speed and range_of_motion
#: measure; mode_drop is the corruption that removes the variety between motions).
EXPECTED: dict[str, dict[str, int]] = {
    "joint_noise": {"fid": 1, "kid": 1, "precision": -1, "density": -1, "jerk": 1,
                    "bone_length_deviation": 1},
    "time_warp": {"fid": 1, "kid": 1},
    "arm_stretch": {"fid": 1, "kid": 1, "precision": -1, "bone_length_deviation": 1},
    "mode_drop": {"fid": 1, "kid": 1, "recall": -1, "coverage": -1, "diversity": -1,
                  "multimodality": -1},
    "demo_copies": {"nearest_demo": -1, "demo_ratio": -1},
    "static_pose": {"fid": 1, "kid": 1, "precision": -1, "recall": -1, "diversity": -1,
                    "mean_speed": -1, "range_of_motion": -1, "hand_travel": -1},
    "time_reversal": {"fid": 1, "kid": 1, "accuracy": -1},
}  # fmt: skip


def sensitivity_table(
    classifier: Any, trajectories: pd.DataFrame, split: pd.DataFrame, generation: Mapping
) -> pd.DataFrame:
    """The ``metric_sensitivity`` rows: per generation seed, corruption and strength the
    quality metrics (over all actions) of the measured half of the real test motion,
    corrupted with a generator of the seed, corruption and strength, against the
    reference half. Strength 0 leaves the motion as it is, so its rows are measured once
    per seed and shared by every corruption."""
    demos = motions_by_action(trajectories, split, "demos")
    rows = []
    for seed in generation["seeds"]:
        reference, measured = real_halves(classifier, trajectories, split, seed)
        uncorrupted = quality_rows(measured, classifier, reference, generation, seed)
        for name, corruption in CORRUPTIONS.items():
            for strength in corruption.strengths:
                # the same draws at every strength (paired): only the strength grows
                rng = np.random.default_rng(stream_seed(seed, "corrupt", name))
                part = uncorrupted if strength == 0 else quality_rows(
                    corrupt(name, strength, measured, demos, rng), classifier, reference,
                    generation, seed)  # fmt: skip
                rows.append(part[part["action"] == ALL].drop(columns="action").assign(
                    corruption=name, strength=float(strength), generation_seed=seed))  # fmt: skip
    return METRIC_SENSITIVITY.conform(pd.concat(rows, ignore_index=True))


def _monotone(values: pd.DataFrame, direction: int) -> bool:
    """Whether ``values`` (``strength`` x ``generation_seed``) move in ``direction`` as
    the strength grows: no step between strengths against it by more than the two
    strengths' intervals (:func:`aepromp.intervals.seed_interval`, those of the figure)
    allow, and at the strongest corruption the change from the uncorrupted value of the
    same seed (paired) beyond 0 by its interval."""
    signed = direction * values
    intervals = np.array([seed_interval(row.to_numpy()) for _, row in signed.iterrows()])
    means, half = signed.mean(axis=1).to_numpy(), (intervals[:, 1] - intervals[:, 0]) / 2
    steps = np.diff(means) >= -(half[1:] + half[:-1])
    change = (signed.iloc[-1] - signed.iloc[0]).to_numpy()
    return bool(steps.all() and seed_interval(change)[0] > 0)


def responses(table: pd.DataFrame) -> pd.DataFrame:
    """Per corruption and metric of :data:`EXPECTED` present in ``table``
    (``metric_sensitivity`` rows): the expected ``direction``, the mean value without and
    at the strongest corruption, and whether the metric responds ``monotone``
    (:func:`_monotone` over the generation seeds)."""
    METRIC_SENSITIVITY.require(table)
    out = []
    for corruption, expected in EXPECTED.items():
        for metric, direction in expected.items():
            part = table[(table["corruption"] == corruption) & (table["metric"] == metric)]
            if part.empty:
                continue
            values = part.pivot_table(index="strength", columns="generation_seed", values="value")
            out.append((corruption, metric, direction, values.iloc[0].mean(),
                        values.iloc[-1].mean(), _monotone(values, direction)))  # fmt: skip
    return pd.DataFrame(out, columns=["corruption", "metric", "direction", "uncorrupted",
                                      "strongest", "monotone"])  # fmt: skip
