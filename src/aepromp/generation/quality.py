"""The measured quality of generated motion (not in the thesis, which judges it by eye).

Every generator is measured the way the action-conditioned generation literature does
(Action2Motion, Guo et al. 2020; ACTOR, Petrovich et al. 2021; MDM, Tevet et al. 2023): the
features and labels of an action classifier (:mod:`aepromp.models.classifier`) give the FID
against real test motion, the recognition accuracy, the diversity and the multimodality
(:mod:`aepromp.generation.metrics`); the skeleton gives the bone-length deviation, the jerk,
the mean joint speed and the share of seated frames.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from ..models.classifier import classifier_features, predicted_labels
from ..spaces import stream_seed
from ..tables import COORD_COLUMNS
from . import metrics
from .metrics import METRICS

#: The ``action`` of the rows over the whole generated set.
ALL = "all"


@dataclass(frozen=True)
class Real:
    """What generated motion is measured against, from real motion of every action: the
    classifier's ``features`` ``(n, 30)`` of the real test motion per action, the median
    training ``bones`` lengths ``(24,)`` and the classifier's class ``actions``."""

    features: Mapping[str, np.ndarray]
    bones: np.ndarray
    actions: Sequence[str]


def joint_positions(motion: np.ndarray) -> np.ndarray:
    """``(n, T, 75)`` as ``(n, T, 25, 3)``."""
    if motion.ndim != 3 or motion.shape[-1] != len(COORD_COLUMNS):
        raise ValueError(f"expected motion (n, T, {len(COORD_COLUMNS)}), got {motion.shape}")
    return motion.reshape(*motion.shape[:2], -1, 3)


def skeleton_metrics(joints: np.ndarray, bones: np.ndarray, cfg: Mapping[str, Any]) -> dict:
    """Bone-length deviation, jerk, mean speed and seated share of ``(n, T, 25, 3)``
    joints (``cfg["fps"]``: the frame rate of the jerk and the speed)."""
    leg = metrics.leg_length(bones)
    return {
        "bone_length_deviation": metrics.bone_length_deviation(joints, bones),
        "jerk": metrics.mean_jerk(joints, cfg["fps"]),
        "mean_speed": metrics.mean_speed(joints, cfg["fps"]),
        "seated_share": metrics.seated_share(joints, leg, cfg["seated_ratio"]),
    }


def _set_values(
    features: np.ndarray,
    hits: np.ndarray,
    joints: np.ndarray,
    against: np.ndarray,
    bones: np.ndarray,
    cfg: Mapping[str, Any],
) -> dict[str, tuple[float, int]]:
    """Metric -> (value, motions) of one set of motions: the FID of its ``features``
    against ``against``, the share of ``hits`` and :func:`skeleton_metrics`."""
    n = len(features)
    values = {
        "fid": (metrics.frechet_distance(features, against), n),
        "accuracy": (float(hits.mean()), n),
    }
    values.update({k: (v, n) for k, v in skeleton_metrics(joints, bones, cfg).items()})
    return values


def quality_rows(
    motion: Mapping[str, np.ndarray],
    against: Mapping[str, np.ndarray],
    classifier: Any,
    real: Real,
    cfg: Mapping[str, Any],
    seed: int,
) -> pd.DataFrame:
    """The metrics of generated ``motion`` (action -> ``(n, T, 75)``) per action and over
    all actions (``action`` "all"): the FID of its classifier features against ``against``
    (action -> features), the share the classifier recognises as the action, the
    multimodality (``cfg["multimodality_pairs"]`` same-action pairs per action; over all
    actions their mean), the diversity (``cfg["diversity_pairs"]`` random pairs of the
    whole set: ``all`` only) and :func:`skeleton_metrics`. Rows: ``action``, ``metric``,
    ``value``, ``n`` (motions, or feature pairs for diversity and multimodality)."""
    rng = np.random.default_rng(stream_seed(seed, "quality"))
    classes = list(real.actions)
    parts = {
        action: (
            classifier_features(classifier, x),
            predicted_labels(classifier, x) == classes.index(action),
            joint_positions(x),
        )
        for action, x in motion.items()
    }
    rows = []
    for action, (features, hits, joints) in parts.items():
        values = _set_values(features, hits, joints, against[action], real.bones, cfg)
        values["multimodality"] = metrics.label_multimodality(
            features, cfg["multimodality_pairs"], rng
        )
        rows += [(action, metric, *values[metric]) for metric in METRICS if metric in values]
    features, hits, joints = (np.concatenate(part) for part in zip(*parts.values(), strict=True))
    reference = np.concatenate([against[action] for action in parts])
    values = _set_values(features, hits, joints, reference, real.bones, cfg)
    labels = np.concatenate([np.full(len(part[0]), a) for a, part in parts.items()])
    values["diversity"] = metrics.diversity(features, cfg["diversity_pairs"], rng)
    values["multimodality"] = metrics.multimodality(features, labels, cfg["multimodality_pairs"],
                                                    rng)  # fmt: skip
    rows += [(ALL, metric, *values[metric]) for metric in METRICS]
    return pd.DataFrame(rows, columns=["action", "metric", "value", "n"])


def real_reference(
    classifier: Any, train: Mapping[str, np.ndarray], test: Mapping[str, np.ndarray]
) -> Real:
    """The :class:`Real` of the real ``train`` and ``test`` motion (action -> ``(n, T, 75)``)."""
    joints = np.concatenate([joint_positions(x) for x in train.values()])
    bones = metrics.reference_bone_lengths(joints)
    features = {action: classifier_features(classifier, x) for action, x in test.items()}
    return Real(features, bones, list(classifier.config.actions))
