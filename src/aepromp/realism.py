"""How much a skeleton recording looks like a Kinect v2: per-sample noise statistics.

Each statistic has exactly one definition here; the config's ``realism.reference`` ranges
(measured on real NTU RGB-D ``.skeleton`` files) and the synthetic generator's sensor model
(:mod:`aepromp.synthetic.sensor`) refer to them.

Array functions take one body of one sample: ``frames`` (n,) strictly increasing frame
indices (gaps are frames in which the Kinect lost the body), ``joints`` (n, 25, 3)
camera-space metres and ``tracking`` (n, 25) Kinect tracking states (0 not tracked,
1 inferred, 2 tracked; see :mod:`aepromp.skeleton`). A joint observation with state 0 is
excluded from every statistic: a window, bone or frame that needs it does not count.

- ``bone_length_std_mm``: for each of the 24 bones of :data:`aepromp.skeleton.BONES`, the
  standard deviation (population, over the frames in which both its joints are observed)
  of its length; the mean over the bones, in mm. A real performer's bones are rigid, so
  this measures how independently the sensor places the joints.
- ``bone_length_cv``: the same per-bone standard deviation divided by the bone's mean
  length (coefficient of variation); the mean over the bones.
- ``jitter_mm``: for each joint and each frame t whose window t-2..t+2 holds five
  consecutive frame indices with the joint observed in all of them, the Euclidean
  distance of the joint to its mean over the window (a centred 5-frame moving average);
  the median over all such (frame, joint) pairs, in mm. White noise of per-axis standard
  deviation sigma gives sqrt(0.8) sigma times the median of the chi distribution with
  three degrees of freedom (1.538).
- ``hand_jitter_mm``: ``jitter_mm`` over the four joints of :data:`HAND_JOINTS` only.
- ``acceleration_m_s2``: for each joint and each three consecutive frame indices with the
  joint observed in all of them, ``|p(t + 1) - 2 p(t) + p(t - 1)| * fps**2``; the median
  over all such (frame, joint) pairs, in m/s^2. White noise of per-axis standard
  deviation sigma gives sqrt(6) sigma fps^2 times that median (1.538).
- ``height_m``: for a standing performer (:func:`is_standing`), the median over the frames
  with the head and both feet observed of ``|head - (foot_left + foot_right) / 2|``, in m;
  NaN for anyone else (sitting performers are shorter for a reason the sensor has nothing
  to do with).

Jitter and acceleration are medians, not means: they measure the sensor noise that every
joint carries in every frame, not the few fast frames of the action's motion (whose
curvature a 5-frame average does not follow either); means would mix the two, so that a
throw's motion alone would reach the top of the real jitter range. A statistic without
any frame, window or bone to average over is NaN.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

import numpy as np
import pandas as pd

from .actions import action_name
from .frames import bodies_by_sample
from .skeleton import BONES, JOINT, N_JOINTS, NOT_TRACKED, bone_lengths
from .tables import COORD_COLUMNS, STATE_COLUMNS

#: The statistics, in table order (see the module docstring for their definitions).
METRICS: tuple[str, ...] = (
    "bone_length_std_mm",
    "bone_length_cv",
    "jitter_mm",
    "hand_jitter_mm",
    "acceleration_m_s2",
    "height_m",
)
#: The joints of ``hand_jitter_mm``: the hands and hand tips (the Kinect's noisiest joints).
HAND_JOINTS: tuple[str, ...] = ("hand_left", "hand_right", "hand_tip_left", "hand_tip_right")
#: Frames of the centred moving average of ``jitter_mm``.
JITTER_WINDOW = 5
#: A performer is standing when their median leg straightness is at least this: knees bent
#: by less than about 50 degrees (straightness cos(angle / 2) for equal thigh and shank).
MIN_STANDING_STRAIGHTNESS = 0.9

_LEGS = tuple(
    (JOINT[f"hip_{side}"], JOINT[f"knee_{side}"], JOINT[f"ankle_{side}"])
    for side in ("left", "right")
)
_TABLE_COLUMNS = (
    "source", "action", "action_name", "sample_id", "metric", "value", "reference_low",
    "reference_high",
)  # fmt: skip


def _check(
    frames: np.ndarray, joints: np.ndarray, tracking: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The arrays as int64, float64 and an (n, 25) observed mask; ValueError on bad shapes."""
    frames = np.asarray(frames, dtype=np.int64)
    joints = np.asarray(joints, dtype=np.float64)
    tracking = np.asarray(tracking)
    n = len(frames)
    if frames.ndim != 1 or joints.shape != (n, N_JOINTS, 3) or tracking.shape != (n, N_JOINTS):
        raise ValueError(
            f"expected frames (n,), joints (n, {N_JOINTS}, 3) and tracking (n, {N_JOINTS}),"
            f" got {frames.shape}, {joints.shape} and {tracking.shape}"
        )
    if np.any(np.diff(frames) <= 0):
        raise ValueError("frames must be strictly increasing")
    return frames, joints, tracking != NOT_TRACKED


def _valid_windows(frames: np.ndarray, observed: np.ndarray, width: int) -> np.ndarray:
    """(n - width + 1, 25) mask: the window of ``width`` observations starting at each index
    spans consecutive frame indices and observes the joint throughout."""
    if len(frames) < width:
        return np.zeros((0, N_JOINTS), dtype=bool)
    consecutive = frames[width - 1 :] - frames[: len(frames) - width + 1] == width - 1
    seen = np.lib.stride_tricks.sliding_window_view(observed, width, axis=0).all(axis=-1)
    return seen & consecutive[:, None]


def _mean(values: np.ndarray) -> float:
    """The mean of ``values``, NaN (without a warning) when there are none."""
    return float(values.mean()) if values.size else float("nan")


def _median(values: np.ndarray) -> float:
    """The median of ``values``, NaN (without a warning) when there are none."""
    return float(np.median(values)) if values.size else float("nan")


def tracked_bone_lengths(joints: np.ndarray, tracking: np.ndarray) -> np.ndarray:
    """(n, 24) lengths (m) of the bones of :data:`BONES` (:func:`aepromp.skeleton.
    bone_lengths`); NaN where a joint has state 0."""
    observed = np.asarray(tracking) != NOT_TRACKED
    parents, children = np.array(BONES).T
    lengths = bone_lengths(joints)
    return np.where(observed[:, parents] & observed[:, children], lengths, np.nan)


def _bone_spread(joints: np.ndarray, tracking: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per-bone standard deviation and mean length (m) of the bones seen in 2+ frames."""
    lengths = tracked_bone_lengths(joints, tracking)
    seen = np.isfinite(lengths).sum(axis=0) >= 2
    lengths = lengths[:, seen]
    return np.nanstd(lengths, axis=0), np.nanmean(lengths, axis=0)


def bone_length_std_mm(frames: np.ndarray, joints: np.ndarray, tracking: np.ndarray) -> float:
    """Mean over the bones of the std over frames of the bone's length, in mm."""
    _, joints, _ = _check(frames, joints, tracking)
    std, _ = _bone_spread(joints, tracking)
    return _mean(std) * 1000.0


def bone_length_cv(frames: np.ndarray, joints: np.ndarray, tracking: np.ndarray) -> float:
    """Mean over the bones of the std over frames of the bone's length over its mean."""
    _, joints, _ = _check(frames, joints, tracking)
    std, mean = _bone_spread(joints, tracking)
    return _mean(std / mean)


def jitter_mm(
    frames: np.ndarray,
    joints: np.ndarray,
    tracking: np.ndarray,
    subset: Sequence[str] | None = None,
) -> float:
    """Median distance (mm) of a joint to its centred 5-frame moving average (module
    docstring), over all joints or the joints named in ``subset``."""
    frames, joints, observed = _check(frames, joints, tracking)
    valid = _valid_windows(frames, observed, JITTER_WINDOW)
    windows = np.lib.stride_tricks.sliding_window_view(joints, JITTER_WINDOW, axis=0)
    half = JITTER_WINDOW // 2
    centre = joints[half : len(joints) - half]
    distance = np.linalg.norm(centre - windows.mean(axis=-1), axis=-1)
    if subset is not None:
        columns = [JOINT[name] for name in subset]
        distance, valid = distance[:, columns], valid[:, columns]
    return _median(distance[valid]) * 1000.0


def hand_jitter_mm(frames: np.ndarray, joints: np.ndarray, tracking: np.ndarray) -> float:
    """:func:`jitter_mm` of the four :data:`HAND_JOINTS`."""
    return jitter_mm(frames, joints, tracking, HAND_JOINTS)


def acceleration_m_s2(
    frames: np.ndarray, joints: np.ndarray, tracking: np.ndarray, fps: float = 30.0
) -> float:
    """Median norm of the joints' second difference times ``fps**2`` (m/s^2) over
    consecutive frame triples."""
    frames, joints, observed = _check(frames, joints, tracking)
    valid = _valid_windows(frames, observed, 3)
    second = joints[2:] - 2.0 * joints[1:-1] + joints[:-2]
    return _median(np.linalg.norm(second, axis=-1)[valid]) * fps**2


def leg_straightness(joints: np.ndarray, tracking: np.ndarray) -> float:
    """Median over frames and both legs of |hip - ankle| / (|hip - knee| + |knee - ankle|).

    1 for a straight leg, about 0.7 for a knee bent at a right angle (sitting on a chair);
    legs with a hip, knee or ankle not tracked do not count. NaN without any leg.
    """
    joints = np.asarray(joints, dtype=np.float64)
    observed = np.asarray(tracking) != NOT_TRACKED
    ratios = []
    for hip, knee, ankle in _LEGS:
        seen = observed[:, [hip, knee, ankle]].all(axis=1)
        h, k, a = joints[seen, hip], joints[seen, knee], joints[seen, ankle]
        path = np.linalg.norm(k - h, axis=-1) + np.linalg.norm(a - k, axis=-1)
        ratios.append(np.linalg.norm(a - h, axis=-1) / np.maximum(path, 1e-9))
    return _median(np.concatenate(ratios))


def is_standing(joints: np.ndarray, tracking: np.ndarray) -> bool:
    """Whether the performer stands: median :func:`leg_straightness` of at least
    :data:`MIN_STANDING_STRAIGHTNESS` (a sitting performer's knees are bent about 90 degrees)."""
    return bool(leg_straightness(joints, tracking) >= MIN_STANDING_STRAIGHTNESS)


def height_m(frames: np.ndarray, joints: np.ndarray, tracking: np.ndarray) -> float:
    """Median head-to-feet distance (m) of a standing performer, NaN if not standing."""
    _, joints, observed = _check(frames, joints, tracking)
    if not is_standing(joints, tracking):
        return float("nan")
    feet = [JOINT["foot_left"], JOINT["foot_right"]]
    seen = observed[:, [JOINT["head"], *feet]].all(axis=1)
    height = np.linalg.norm(
        joints[seen, JOINT["head"]] - joints[seen][:, feet].mean(axis=1), axis=1
    )
    return _median(height)


def sample_statistics(
    frames: np.ndarray, joints: np.ndarray, tracking: np.ndarray, fps: float = 30.0
) -> dict[str, float]:
    """Every statistic of :data:`METRICS` of one body (see the module docstring)."""
    return {
        "bone_length_std_mm": bone_length_std_mm(frames, joints, tracking),
        "bone_length_cv": bone_length_cv(frames, joints, tracking),
        "jitter_mm": jitter_mm(frames, joints, tracking),
        "hand_jitter_mm": hand_jitter_mm(frames, joints, tracking),
        "acceleration_m_s2": acceleration_m_s2(frames, joints, tracking, fps),
        "height_m": height_m(frames, joints, tracking),
    }


def _reference_ranges(reference: Mapping[str, Sequence[float]]) -> dict[str, tuple[float, float]]:
    """``(low, high)`` per metric; ValueError naming a metric without a proper range."""
    ranges = {}
    for metric in METRICS:
        bounds = reference.get(metric)
        if bounds is None or len(bounds) != 2 or not float(bounds[0]) <= float(bounds[1]):
            raise ValueError(f"reference must map {metric!r} to [low, high], got {bounds!r}")
        ranges[metric] = (float(bounds[0]), float(bounds[1]))
    return ranges


def realism_table(
    kept_frames: pd.DataFrame,
    samples: pd.DataFrame,
    reference: Mapping[str, Sequence[float]],
    fps: float = 30.0,
) -> pd.DataFrame:
    """The statistics of every sample of a frames table, with the reference range of each.

    ``kept_frames`` is a frames table (:mod:`aepromp.tables`) with one body per sample (the
    main body, as :func:`aepromp.preprocess.filter_samples` keeps it); ``samples`` gives the
    ``action`` and ``source`` of every ``sample_id`` in it; ``reference`` maps each of
    :data:`METRICS` to its ``[low, high]`` (the config's ``realism.reference``).

    Tidy: one row per sample and metric with ``source``, ``action``, ``action_name``,
    ``sample_id``, ``metric``, ``value``, ``reference_low`` and ``reference_high``, sorted by
    source, action, sample_id and the order of :data:`METRICS`. Undefined values are left
    out: a performer who is not standing has no ``height_m`` row, and neither has any
    statistic without data to average (e.g. no five consecutive frames).
    """
    return realism_of_parts([kept_frames], samples, reference, fps)


def realism_of_parts(
    parts: Iterable[pd.DataFrame],
    samples: pd.DataFrame,
    reference: Mapping[str, Sequence[float]],
    fps: float = 30.0,
) -> pd.DataFrame:
    """:func:`realism_table` of the frames tables ``parts`` together. ``parts`` is gone
    through once, so a caller can read one part at a time (the kept frames of one action:
    all of NTU RGB-D 120 at once took 13 GB); a sample must lie in one part."""
    ranges = _reference_ranges(reference)
    info = samples.drop_duplicates("sample_id").set_index("sample_id")[["action", "source"]]
    rows: list[tuple] = []
    seen: set[str] = set()
    for part in parts:
        rows += _sample_rows(part, info, ranges, fps, seen)
    table = pd.DataFrame(rows, columns=list(_TABLE_COLUMNS))
    table["_order"] = table["metric"].map({metric: i for i, metric in enumerate(METRICS)})
    table = table.sort_values(["source", "action", "sample_id", "_order"], kind="stable")
    text = dict.fromkeys(_TABLE_COLUMNS[:5], str)
    numbers = dict.fromkeys(_TABLE_COLUMNS[5:], np.float64)
    return table.drop(columns="_order").astype({**text, **numbers}).reset_index(drop=True)


def _sample_rows(
    kept_frames: pd.DataFrame,
    info: pd.DataFrame,
    ranges: Mapping[str, tuple[float, float]],
    fps: float,
    seen: set[str],
) -> list[tuple]:
    """The table rows of the samples of one frames table; their ids are added to ``seen``
    (a sample already there, from an earlier part, is an error)."""
    required = ("sample_id", "body_id", "frame", *COORD_COLUMNS, *STATE_COLUMNS)
    absent = [column for column in required if column not in kept_frames.columns]
    if absent:
        raise ValueError(f"kept_frames lacks the columns {absent}")
    bodies = bodies_by_sample(kept_frames)
    unknown = sorted(set(bodies) - set(info.index.astype(str)))
    if unknown:
        raise ValueError(f"samples has no row for the samples {unknown[:5]} of kept_frames")
    again = sorted(seen & set(bodies))
    if again:
        raise ValueError(f"the samples {again[:5]} are in more than one part of kept_frames")
    seen.update(bodies)
    rows = []
    for sample_id, sample_bodies in bodies.items():
        if len(sample_bodies) != 1:
            raise ValueError(f"kept_frames holds several bodies for the sample {sample_id}")
        (body,) = sample_bodies
        action, source = (str(value) for value in info.loc[sample_id])
        statistics = sample_statistics(body.frames, body.joints, body.tracking, fps)
        rows += [
            (source, action, action_name(action), sample_id, metric, value, *ranges[metric])
            for metric, value in statistics.items()
            if np.isfinite(value)
        ]
    return rows
