"""The measured quality of generated motion (not in the thesis, which judges it by eye).

Every set of motions is measured against a **reference**: real test motion of one half of
the test performers (:func:`aepromp.split.performer_halves`, drawn per generation seed).
The other half is the ``real`` row, measured exactly like a generator against the same
reference with as many motions per action, so the floor is comparable with the rows it
bounds (like-for-like: FID and KID depend on the set sizes).

- features of the evaluation classifier (:mod:`aepromp.models.classifier`; Action2Motion,
  Guo et al. 2020; ACTOR, Petrovich et al. 2021): the FID, the KID with its standard error
  (:mod:`aepromp.generation.distribution`), precision and recall (Kynkaanniemi et al. 2019),
  density and coverage (Naeem et al. 2020), the recognition accuracy, the diversity and the
  multimodality;
- the skeleton (:mod:`aepromp.generation.metrics`): bone-length deviation, jerk, mean joint
  speed, range of motion and the share of seated frames;
- memorisation: the mean joint-space distance of each motion to its nearest ProMP
  demonstration and to its nearest reference motion, and their ratio (a copy of the
  demonstrations shows as a ratio far below real motion's own).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, fields
from typing import Any

import numpy as np
import pandas as pd

from ..models.classifier import classifier_features, feature_labels
from ..split import motions_by_action, performer_halves
from ..streams import stream_seed
from ..tables import COORD_COLUMNS
from . import metrics
from .distribution import kernel_distance, manifold_metrics
from .metrics import METRICS

#: The ``action`` of the rows over the whole generated set.
ALL = "all"
#: The fewest test motions of an action in a half of the test performers (KID's jackknife
#: leaves one out of at least two).
MIN_HALF = 3


@dataclass(frozen=True)
class Reference:
    """What the motions of one generation seed are measured against: per action the
    classifier's ``features`` ``(n, d)`` and the ``joints`` ``(n, T, 25, 3)`` of the
    reference half of the test motion and the ``demos`` joints (the ProMP
    demonstrations); the median training ``bones`` lengths ``(24,)``, the classifier's
    class ``actions`` and the ``sizes`` (motions per action) a measured set should have."""

    features: Mapping[str, np.ndarray]
    joints: Mapping[str, np.ndarray]
    demos: Mapping[str, np.ndarray]
    bones: np.ndarray
    actions: Sequence[str]
    sizes: Mapping[str, int]


def joint_positions(motion: np.ndarray) -> np.ndarray:
    """``(n, T, 75)`` as ``(n, T, 25, 3)``."""
    if motion.ndim != 3 or motion.shape[-1] != len(COORD_COLUMNS):
        raise ValueError(f"expected motion (n, T, {len(COORD_COLUMNS)}), got {motion.shape}")
    return motion.reshape(*motion.shape[:2], -1, 3)


def real_halves(
    classifier: Any, trajectories: pd.DataFrame, split: pd.DataFrame, seed: int
) -> tuple[Reference, dict[str, np.ndarray]]:
    """The :class:`Reference` of generation seed ``seed`` and the real test motion of the
    other half (action -> ``(n, T, 75)``), whose sizes are the reference's ``sizes``."""
    measured, held_out = performer_halves(split, stream_seed(seed, "halves"))
    test = split[split["split"] == "test"]
    halves = [motions_by_action(trajectories, test[test["performer"].isin(h)], "test")
              for h in (measured, held_out)]  # fmt: skip
    missing = sorted(set(halves[0]) ^ set(halves[1]))
    if missing:
        raise ValueError(f"actions {missing} have test motion in one performer half only;"
                         " the generation reference needs every action in both")  # fmt: skip
    small = {f"{action} ({len(half[action])})" for half in halves for action in half
             if len(half[action]) < MIN_HALF}  # fmt: skip
    if small:
        raise ValueError(f"the test motion of actions {', '.join(sorted(small))} in a half of the"
                         f" test performers is too small: the generation metrics need at least"
                         f" {MIN_HALF} (and generation.nearest_k + 2) per action and half;"
                         " add test performers (split.train_performers) or recordings")  # fmt: skip
    train = np.concatenate([joint_positions(x) for x in
                            motions_by_action(trajectories, split, "train").values()])  # fmt: skip
    demos = motions_by_action(trajectories, split, "demos")
    reference = Reference(
        features={a: classifier_features(classifier, x) for a, x in halves[1].items()},
        joints={a: joint_positions(x) for a, x in halves[1].items()},
        demos={a: joint_positions(x) for a, x in demos.items()},
        bones=metrics.reference_bone_lengths(train),
        actions=list(classifier.config.actions),
        sizes={a: len(x) for a, x in halves[0].items()},
    )
    return reference, halves[0]


def skeleton_metrics(joints: np.ndarray, bones: np.ndarray, cfg: Mapping[str, Any]) -> dict:
    """Bone-length deviation, jerk, mean speed, range of motion, hand travel, start speed
    ratio and seated share of ``(n, T, 25, 3)`` joints (``cfg["fps"]``: the frame rate of
    the jerk and the speed)."""
    leg = metrics.leg_length(bones)
    return {
        "bone_length_deviation": metrics.bone_length_deviation(joints, bones),
        "jerk": metrics.mean_jerk(joints, cfg["fps"]),
        "mean_speed": metrics.mean_speed(joints, cfg["fps"]),
        "range_of_motion": metrics.range_of_motion(joints),
        "hand_travel": metrics.hand_travel(joints),
        "start_speed_ratio": metrics.start_speed_ratio(joints),
        "seated_share": metrics.seated_share(joints, leg, cfg["seated_ratio"]),
    }


@dataclass(frozen=True)
class MotionSet:
    """Motions of one action or of all: classifier ``features``, recognition ``hits``,
    ``joints``, and per motion its distances to the nearest demonstration and the nearest
    reference motion (m)."""

    features: np.ndarray
    hits: np.ndarray
    joints: np.ndarray
    to_demo: np.ndarray
    to_test: np.ndarray

    @classmethod
    def concat(cls, parts: Sequence[MotionSet]) -> MotionSet:
        """The motions of every part."""
        return cls(**{f.name: np.concatenate([getattr(p, f.name) for p in parts])
                      for f in fields(cls)})  # fmt: skip


def _motion_set(
    motion: np.ndarray, action: str, classifier: Any, reference: Reference
) -> MotionSet:
    """The :class:`MotionSet` of ``motion`` ``(n, T, 75)`` of ``action``."""
    joints = joint_positions(motion)
    features = classifier_features(classifier, motion)
    return MotionSet(
        features=features,
        hits=feature_labels(classifier, features) == list(reference.actions).index(action),
        joints=joints,
        to_demo=metrics.nearest_motion_distance(joints, reference.demos[action]),
        to_test=metrics.nearest_motion_distance(joints, reference.joints[action]),
    )


#: The metrics of a set's features against the reference's, per action; over all actions
#: their mean over the actions (:func:`quality_rows`).
DISTRIBUTION_METRICS: tuple[str, ...] = ("fid", "kid", "kid_se", "precision", "recall",
                                         "density", "coverage")  # fmt: skip


def _distribution_values(
    features: np.ndarray, reference: np.ndarray, cfg: Mapping[str, Any]
) -> dict[str, float]:
    """:data:`DISTRIBUTION_METRICS` of one action's ``features`` against the reference's:
    FID, KID and its standard error, precision, recall, density and coverage."""
    kid, kid_se = kernel_distance(reference, features)
    return {
        "fid": metrics.frechet_distance(features, reference),
        "kid": kid,
        "kid_se": kid_se,
        **manifold_metrics(reference, features, cfg["nearest_k"]),
    }


def _set_values(motions: MotionSet, bones: np.ndarray, cfg: Mapping[str, Any]) -> dict:
    """Accuracy, the skeleton metrics and the memorisation distances of one set."""
    return {
        "accuracy": float(motions.hits.mean()),
        **skeleton_metrics(motions.joints, bones, cfg),
        "nearest_demo": float(motions.to_demo.mean()),
        "nearest_test": float(motions.to_test.mean()),
        "demo_ratio": float(motions.to_demo.mean() / motions.to_test.mean()),
    }


def _over_actions(per_action: Sequence[Mapping[str, float]]) -> dict[str, float]:
    """The mean over the actions of their :data:`DISTRIBUTION_METRICS` (KID's standard
    error: that of the mean of independent estimates)."""
    values = {m: float(np.mean([v[m] for v in per_action])) for m in DISTRIBUTION_METRICS}
    values["kid_se"] = float(np.sqrt(np.sum([v["kid_se"] ** 2 for v in per_action])))
    values["kid_se"] /= len(per_action)
    return values


def quality_rows(
    motion: Mapping[str, np.ndarray],
    classifier: Any,
    reference: Reference,
    cfg: Mapping[str, Any],
    seed: int,
) -> pd.DataFrame:
    """The metrics of ``motion`` (action -> ``(n, T, 75)``) against ``reference`` per action
    and over all actions (``action`` "all"): :data:`DISTRIBUTION_METRICS` of the action's
    features against the reference's (over all actions: their mean, a class-conditional
    measure; the pooled set's would mostly measure the class structure, which every
    generator reproduces), :func:`_set_values`, the multimodality
    (``cfg["multimodality_pairs"]`` same-action pairs per action; over all actions their
    mean) and the diversity (``cfg["diversity_pairs"]`` random pairs of the whole set:
    ``all`` only). Rows: ``action``, ``metric``, ``value``, ``n`` (motions, or feature
    pairs for diversity and multimodality)."""
    rng = np.random.default_rng(stream_seed(seed, "quality"))
    parts = {a: _motion_set(x, a, classifier, reference) for a, x in motion.items()}
    rows, distributions = [], []
    for action, part in parts.items():
        distribution = _distribution_values(part.features, reference.features[action], cfg)
        distributions.append(distribution)
        n = len(part.features)
        values = {
            k: (v, n)
            for k, v in {**distribution, **_set_values(part, reference.bones, cfg)}.items()
        }
        values["multimodality"] = metrics.label_multimodality(
            part.features, cfg["multimodality_pairs"], rng
        )
        rows += [(action, metric, *values[metric]) for metric in METRICS if metric in values]
    every = MotionSet.concat(list(parts.values()))
    n = len(every.features)
    values = {
        k: (v, n)
        for k, v in {
            **_over_actions(distributions),
            **_set_values(every, reference.bones, cfg),
        }.items()
    }
    labels = np.concatenate([np.full(len(part.features), a) for a, part in parts.items()])
    values["diversity"] = metrics.diversity(every.features, cfg["diversity_pairs"], rng)
    values["multimodality"] = metrics.multimodality(every.features, labels,
                                                    cfg["multimodality_pairs"], rng)  # fmt: skip
    rows += [(ALL, metric, *values[metric]) for metric in METRICS]
    return pd.DataFrame(rows, columns=["action", "metric", "value", "n"])
