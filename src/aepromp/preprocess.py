"""Preprocessing of NTU RGB-D skeletons: filtering, alignment, idle trimming, fixed length.

Reproduces the data preparation of Baierl (2020), sections 4.1-4.2 ("The NTU RGB-D
Dataset", "Data Preprocessing"): of the five actions, demonstrations that are corrupted
(occlusions, "some random object" recognised as a human) or, for *throw*, not
right-handed overhead throws are discarded; "all skeletons were moved to the same
position and rotated in the same direction"; leading frames are cut "depending on when
the average joint velocity first reaches a certain threshold"; sequences are cut off or
extended to 50 frames. The thesis discarded demonstrations by hand; here the same
decisions are made by the documented, configurable criteria below (per action where the
action demands it, :class:`ActionRule`), plus a manual exclusion list. A sample whose
skeleton is too degenerate to be aligned (coinciding shoulders or hips, all-zero or
non-finite coordinates) is dropped with that reason instead of stopping the step.

Array functions take and return numpy arrays (``joints`` of shape ``(frames, 25, 3)``,
metres); the DataFrame functions at the bottom orchestrate them over tables in the
layouts of :mod:`aepromp.tables`. No file I/O happens here.

Aligned frame: origin at the performer's ``spine_base`` (mean of the first reference
frames), ``+y`` up the spine, ``+x`` from the performer's right side to their left,
``+z = x × y`` the direction the performer faces.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from .actions import ACTION_NAMES
from .ntu import Body
from .skeleton import JOINT, N_JOINTS, NOT_TRACKED
from .tables import COORD_COLUMNS, bodies_by_sample

#: Final sample statuses: "kept" or the reason for dropping, in the order they are checked.
STATUSES: tuple[str, ...] = (
    "missing_skeleton",
    "parse_error",
    "no_body",
    "too_short",
    "untracked_joints",
    "degenerate_skeleton",
    "action_misfit",
    "excluded",
    "kept",
)
#: Shortest spine (spine_base to spine_shoulder) and hip+shoulder axis (m) that define the
#: aligned frame; real adults have about 0.45 m and 0.5 m, so shorter means degenerate.
MIN_AXIS_LENGTH = 0.05
#: Reasons for dropping one body of a multi-body sample, in the order they are checked.
BODY_REASONS: tuple[str, ...] = ("too_short_body", "too_flat", "too_static")


#: The wrist that must lead an action's motion (:class:`ActionRule`).
HANDS: tuple[str, ...] = ("right", "left", "any")


@dataclass(frozen=True)
class ActionRule:
    """What the performed motion of one action must look like (``filter.action_rules``).

    ``hand``: the wrist that must lead the motion, "right" or "left": its peak (relative
        to the head) must exceed the other wrist's by ``wrist_min_peak_margin`` and its
        path be ``wrist_min_path_ratio`` times as long; "any" checks neither.
    ``overhead``: the leading wrist (for "any": the higher one) must rise to at least
        ``wrist_min_peak`` head heights from the head.
    The thesis keeps only right-handed overhead throws (section 4.1); the default rule
    checks nothing, which is what every action without an entry gets.
    """

    hand: str = "any"
    overhead: bool = False

    def __post_init__(self) -> None:
        if self.hand not in HANDS:
            raise ValueError(f"hand must be one of {', '.join(HANDS)}, got {self.hand!r}")

    def describe(self) -> str:
        """The rule as the report's detail names it, e.g. "right-handed overhead"."""
        parts = [] if self.hand == "any" else [f"{self.hand}-handed"]
        return " ".join(parts + (["overhead"] if self.overhead else [])) or "any"


@dataclass(frozen=True)
class FilterConfig:
    """Criteria for discarding samples and bodies (the ``filter`` config section).

    Body selection (every body of a sample):
        ``min_body_frames``: a body seen in fewer frames is dropped ("too_short_body").
        ``max_flatness``: a body whose median over frames of (x-spread / y-spread) of its
            joints in camera space exceeds this is furniture-like ("too_flat"); a standing
            or sitting human is much taller than wide (ratio about 0.3-0.9).
        ``min_body_motion``: a body whose mean joint speed (m/s, over its frames and 25
            joints, frame gaps accounted for) is below this is "too_static".
    Main body (the surviving body that moves most):
        ``min_frames``: fewer frames make the sample "too_short".
        ``max_untracked_fraction``: a larger fraction of joint observations with tracking
            state 0 makes the sample "untracked_joints".
    Degenerate skeletons: a main body that :func:`alignment_problem` cannot align from
        its first ``reference_frames`` frames (the ``align_trim`` setting, passed on by
        the pipeline) is "degenerate_skeleton".
    Per-action rules: ``action_rules`` maps an action id to its :class:`ActionRule`
    (a mapping of its fields is accepted); other actions are not checked. Measured in
    the body's aligned frame on wrist paths smoothed over ``wrist_smooth_frames`` frames,
    heights in units of the median spine_shoulder→head distance ("head heights"):
        ``wrist_min_peak``: the leading wrist's highest point minus the head's height at
            that frame must be at least this (-0.5: at most half a head height below the
            head; positive values demand it above the head).
        ``wrist_min_peak_margin``: the leading wrist's peak (relative to the head) must
            exceed the other wrist's by at least this.
        ``wrist_min_path_ratio``: the leading wrist's path length must be at least this
            times the other's.
    ``fps``: frame rate of the recordings (Kinect v2: 30).
    """

    min_frames: int = 30
    max_untracked_fraction: float = 0.2
    min_body_frames: int = 15
    max_flatness: float = 2.0
    min_body_motion: float = 0.01
    reference_frames: int = 5
    action_rules: Mapping[str, ActionRule] = field(default_factory=dict)
    wrist_min_peak: float = -0.5
    wrist_min_peak_margin: float = 0.5
    wrist_min_path_ratio: float = 1.2
    wrist_smooth_frames: int = 5
    fps: float = 30.0

    def __post_init__(self) -> None:
        _check_positive(
            fps=self.fps,
            wrist_smooth_frames=self.wrist_smooth_frames,
            reference_frames=self.reference_frames,
        )
        rules = {
            str(action): rule if isinstance(rule, ActionRule) else ActionRule(**rule)
            for action, rule in dict(self.action_rules).items()
        }
        object.__setattr__(self, "action_rules", rules)

    def rule_for(self, action: str) -> ActionRule:
        """The rule of ``action``: its entry in ``action_rules``, else the neutral rule."""
        return self.action_rules.get(action, ActionRule())


@dataclass(frozen=True)
class AlignTrimConfig:
    """Alignment, idle trimming and fixed length (the ``align_trim`` config section).

    ``seq_len``: frames per output sequence (thesis: 50).
    ``speed_threshold``: m/s; trimming starts at the first frame where the smoothed mean
        joint speed (mean over the 25 joints) exceeds it.
    ``smooth_frames``: width of the centred moving average applied to the joint positions
        before their speed is taken (:func:`smoothed_speed`).
    ``reference_frames``: the alignment reference pose is the mean of this many first
        frames of the untrimmed sample.
    ``fps``: frame rate of the recordings (Kinect v2: 30).
    """

    seq_len: int = 50
    speed_threshold: float = 0.1
    smooth_frames: int = 7
    reference_frames: int = 5
    fps: float = 30.0

    def __post_init__(self) -> None:
        _check_positive(
            seq_len=self.seq_len,
            smooth_frames=self.smooth_frames,
            reference_frames=self.reference_frames,
            fps=self.fps,
        )


@dataclass(frozen=True)
class SampleDecision:
    """The outcome of filtering one sample.

    ``status`` is one of :data:`STATUSES`, ``detail`` a human-readable explanation
    ("" when kept), ``main_body`` the selected body (None if none was selected) and
    ``dropped_bodies`` the (body_id, reason) of every body discarded by the selection.
    """

    status: str
    detail: str
    main_body: Body | None
    dropped_bodies: tuple[tuple[int, str], ...]


@dataclass(frozen=True)
class WristMetrics:
    """Which wrist leads a motion and how high: each wrist's peak (head heights from the
    head) and path length (m)."""

    right_peak: float
    left_peak: float
    right_path: float
    left_path: float

    def peak(self, hand: str) -> float:
        return self.right_peak if hand == "right" else self.left_peak

    def path_ratio(self, hand: str) -> float:
        """The path of ``hand``'s wrist over the other's (inf if only it moves, 1 if neither)."""
        lead, other = (
            (self.right_path, self.left_path)
            if hand == "right"
            else (self.left_path, self.right_path)
        )
        if other > 0:
            return lead / other
        return np.inf if lead > 0 else 1.0


def _check_positive(**values: float) -> None:
    for name, value in values.items():
        if not value > 0:
            raise ValueError(f"{name} must be positive, got {value}")


def _check_joints(joints: np.ndarray) -> np.ndarray:
    """``joints`` as float64; ValueError unless its shape is (frames >= 1, 25, 3)."""
    joints = np.asarray(joints, dtype=np.float64)
    if joints.ndim != 3 or joints.shape[1:] != (N_JOINTS, 3) or len(joints) == 0:
        raise ValueError(
            f"joints must have shape (frames, {N_JOINTS}, 3) with frames >= 1, got {joints.shape}"
        )
    return joints


def _moving_average(x: np.ndarray, window: int) -> np.ndarray:
    """Centred moving average along axis 0, edges padded by repetition; same length."""
    if window <= 1 or len(x) == 0:
        return x
    before = (window - 1) // 2
    padded = np.concatenate(
        [np.repeat(x[:1], before, axis=0), x, np.repeat(x[-1:], window - 1 - before, axis=0)]
    )
    cumsum = np.concatenate([np.zeros_like(padded[:1]), np.cumsum(padded, axis=0)])
    return (cumsum[window:] - cumsum[:-window]) / window


# ---------------------------------------------------------------- body measures


def joint_speeds(joints: np.ndarray, frames: np.ndarray, fps: float) -> np.ndarray:
    """Per-joint speeds (m/s) between consecutive observations, shape (n - 1, 25).

    ``frames`` are the observations' frame indices, so a gap of k frames counts k / fps
    seconds (a repeated index counts as one frame).
    """
    joints = _check_joints(joints)
    steps = np.linalg.norm(np.diff(joints, axis=0), axis=2)
    dt = np.diff(np.asarray(frames, dtype=np.float64)) / fps
    if len(dt) != len(steps):
        raise ValueError(f"frames must have length {len(joints)}, got {len(frames)}")
    return steps / np.maximum(dt, 1.0 / fps)[:, None]


def mean_body_speed(body: Body, fps: float) -> float:
    """Mean joint speed (m/s) of a body over its frames and joints; 0 for one frame."""
    speeds = joint_speeds(body.joints, body.frames, fps)
    return float(speeds.mean()) if speeds.size else 0.0


def total_motion(joints: np.ndarray) -> float:
    """Summed path length (m) of all joints over the frames."""
    joints = _check_joints(joints)
    return float(np.linalg.norm(np.diff(joints, axis=0), axis=2).sum())


def flatness(joints: np.ndarray) -> float:
    """Median over frames of the joints' x-spread divided by their y-spread (camera space).

    A frame without y-spread counts as infinitely flat.
    """
    joints = _check_joints(joints)
    spread = joints.max(axis=1) - joints.min(axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = spread[:, 0] / spread[:, 1]
    return float(np.median(np.nan_to_num(ratio, nan=np.inf)))


def untracked_fraction(tracking: np.ndarray) -> float:
    """Fraction of joint observations whose tracking state is 0 (not tracked)."""
    tracking = np.asarray(tracking)
    return float(np.mean(tracking == NOT_TRACKED)) if tracking.size else 1.0


# ---------------------------------------------------------------- body selection


def body_drop_reason(body: Body, cfg: FilterConfig) -> str | None:
    """Why ``body`` is not a usable performer (one of :data:`BODY_REASONS`), or None."""
    if len(body.frames) < cfg.min_body_frames:
        return "too_short_body"
    if flatness(body.joints) > cfg.max_flatness:
        return "too_flat"
    if mean_body_speed(body, cfg.fps) < cfg.min_body_motion:
        return "too_static"
    return None


def select_main_body(
    bodies: Sequence[Body], cfg: FilterConfig
) -> tuple[Body | None, list[tuple[int, str]]]:
    """The performer among a sample's bodies, and the (body_id, reason) of dropped ones.

    Bodies that are too short, too flat (furniture-like) or too static are dropped; of
    the rest the one with the largest total joint motion is kept. None if none survives.
    """
    survivors: list[Body] = []
    dropped: list[tuple[int, str]] = []
    for body in bodies:
        reason = body_drop_reason(body, cfg)
        if reason is None:
            survivors.append(body)
        else:
            dropped.append((int(body.body_id), reason))
    if not survivors:
        return None, dropped
    return max(survivors, key=lambda body: total_motion(body.joints)), dropped


# ---------------------------------------------------------------- action rules


def wrist_metrics(
    joints: np.ndarray, smooth_frames: int = 5, reference_frames: int = 5
) -> WristMetrics:
    """Wrist peaks relative to the head and the right/left wrist path ratio of a motion.

    Computed in the body's aligned frame (:func:`align` with ``reference_frames``) on
    positions smoothed by a ``smooth_frames`` moving average, so that jitter spikes
    neither raise the peaks nor lengthen the paths; heights are divided by the median
    spine_shoulder→head distance.
    """
    aligned = _moving_average(align(joints, reference_frames), smooth_frames)
    head_height = np.median(
        np.linalg.norm(aligned[:, JOINT["head"]] - aligned[:, JOINT["spine_shoulder"]], axis=1)
    )
    scale = max(float(head_height), 1e-6)
    head_y = aligned[:, JOINT["head"], 1]
    right = aligned[:, JOINT["wrist_right"]]
    left = aligned[:, JOINT["wrist_left"]]
    return WristMetrics(
        right_peak=float(np.max(right[:, 1] - head_y)) / scale,
        left_peak=float(np.max(left[:, 1] - head_y)) / scale,
        right_path=float(np.linalg.norm(np.diff(right, axis=0), axis=1).sum()),
        left_path=float(np.linalg.norm(np.diff(left, axis=0), axis=1).sum()),
    )


def rule_failures(metrics: WristMetrics, rule: ActionRule, cfg: FilterConfig) -> list[str]:
    """The criteria of ``rule`` (thresholds from ``cfg``) that a motion fails, as text."""
    if rule.hand == "any":
        lead = "right" if metrics.right_peak >= metrics.left_peak else "left"
    else:
        lead = rule.hand
    other = "left" if lead == "right" else "right"
    failures = []
    if rule.overhead and metrics.peak(lead) < cfg.wrist_min_peak:
        failures.append(
            f"{lead} wrist peak {metrics.peak(lead):.2f} < {cfg.wrist_min_peak}"
            " head heights from the head"
        )
    if rule.hand == "any":
        return failures
    margin = metrics.peak(lead) - metrics.peak(other)
    if margin < cfg.wrist_min_peak_margin:
        failures.append(
            f"{lead}-{other} wrist peak margin {margin:.2f} < {cfg.wrist_min_peak_margin}"
        )
    ratio = metrics.path_ratio(lead)
    if ratio < cfg.wrist_min_path_ratio:
        failures.append(f"{lead}/{other} wrist path ratio {ratio:.2f} < {cfg.wrist_min_path_ratio}")
    return failures


# ---------------------------------------------------------------- sample status


def sample_status(
    sample_id: str,
    action: str,
    ingest_status: str,
    bodies: Sequence[Body],
    *,
    missing: Collection[str],
    exclusions: Mapping[str, str],
    cfg: FilterConfig,
) -> SampleDecision:
    """Decide whether a sample is kept; the first failing check of :data:`STATUSES` wins.

    ``ingest_status`` is "parsed" or the reader's error text; ``missing`` holds the
    official missing-skeleton sample ids and ``exclusions`` maps manually excluded
    sample ids to the reason.
    """
    if sample_id in missing:
        return SampleDecision("missing_skeleton", "on the missing-skeleton list", None, ())
    if ingest_status != "parsed":
        return SampleDecision("parse_error", str(ingest_status), None, ())
    main, dropped_list = select_main_body(bodies, cfg)
    dropped = tuple(dropped_list)
    if main is None:
        detail = "no body in the file" if not bodies else _dropped_detail(dropped)
        return SampleDecision("no_body", detail, None, dropped)
    status, detail = _main_body_status(main, action, cfg)
    if status == "kept" and sample_id in exclusions:
        status, detail = "excluded", str(exclusions[sample_id])
    return SampleDecision(status, detail, main, dropped)


def _dropped_detail(dropped: Sequence[tuple[int, str]]) -> str:
    reasons = ", ".join(f"{body_id}: {reason}" for body_id, reason in dropped)
    return f"all {len(dropped)} bodies dropped ({reasons})"


def _main_body_status(main: Body, action: str, cfg: FilterConfig) -> tuple[str, str]:
    """Status and detail from the checks on the main body ("kept", "" if it passes)."""
    n_frames = len(main.frames)
    if n_frames < cfg.min_frames:
        return "too_short", f"main body has {n_frames} frames < {cfg.min_frames}"
    untracked = untracked_fraction(main.tracking)
    if untracked > cfg.max_untracked_fraction:
        return (
            "untracked_joints",
            f"untracked fraction {untracked:.2f} > {cfg.max_untracked_fraction}",
        )
    joints = fill_frame_gaps(main.frames, main.joints)
    problem = alignment_problem(joints, cfg.reference_frames)
    if problem:
        return "degenerate_skeleton", problem
    rule = cfg.rule_for(action)
    if rule == ActionRule():
        return "kept", ""
    metrics = wrist_metrics(joints, cfg.wrist_smooth_frames, cfg.reference_frames)
    failures = rule_failures(metrics, rule, cfg)
    if failures:
        return "action_misfit", f"not a {rule.describe()} {action}: " + "; ".join(failures)
    return "kept", ""


# ---------------------------------------------------------------- alignment


def alignment_transform(
    joints: np.ndarray, reference_frames: int = 5
) -> tuple[np.ndarray, np.ndarray]:
    """The rigid transform ``aligned = (p - origin) @ rotation.T`` of a sample.

    The reference pose is the mean of the first ``reference_frames`` frames. ``origin``
    is its spine_base. ``rotation`` (proper, det +1) has the aligned axes as rows: ``y``
    along spine_base→spine_shoulder; ``x`` along (hip_left - hip_right) +
    (shoulder_left - shoulder_right) made orthogonal to ``y`` (the performer's right to
    left); ``z = x × y`` (the direction the performer faces).

    Raises ValueError ("cannot align: ...") when the reference pose is degenerate: any
    coordinate not finite, or the spine or the lateral axis shorter than
    :data:`MIN_AXIS_LENGTH` (coinciding joints, all-zero coordinates).
    """
    joints = _check_joints(joints)
    if reference_frames < 1:
        raise ValueError(f"reference_frames must be positive, got {reference_frames}")
    ref = joints[:reference_frames].mean(axis=0)
    if not np.isfinite(ref).all():
        raise ValueError("cannot align: non-finite coordinates in the reference frames")
    up = ref[JOINT["spine_shoulder"]] - ref[JOINT["spine_base"]]
    lateral = (ref[JOINT["hip_left"]] - ref[JOINT["hip_right"]]) + (
        ref[JOINT["shoulder_left"]] - ref[JOINT["shoulder_right"]]
    )
    up_norm = np.linalg.norm(up)
    if not up_norm >= MIN_AXIS_LENGTH:
        raise ValueError(
            f"cannot align: spine_base and spine_shoulder are {up_norm:.3g} m apart"
            f" (< {MIN_AXIS_LENGTH} m)"
        )
    y_axis = up / up_norm
    lateral = lateral - (lateral @ y_axis) * y_axis
    lateral_norm = np.linalg.norm(lateral)
    if not lateral_norm >= MIN_AXIS_LENGTH:
        raise ValueError(
            f"cannot align: the hip/shoulder axis across the spine is {lateral_norm:.3g} m"
            f" (< {MIN_AXIS_LENGTH} m; coinciding or spine-parallel hips and shoulders)"
        )
    x_axis = lateral / lateral_norm
    z_axis = np.cross(x_axis, y_axis)
    return np.stack([x_axis, y_axis, z_axis]), ref[JOINT["spine_base"]].copy()


def alignment_problem(joints: np.ndarray, reference_frames: int = 5) -> str:
    """Why ``joints`` cannot be aligned (:func:`alignment_transform`), or "" if they can.

    Beyond the reference pose, every frame must be finite: the trajectory is aligned
    and scored as a whole.
    """
    joints = _check_joints(joints)
    bad_frames = int((~np.isfinite(joints).all(axis=(1, 2))).sum())
    if bad_frames:
        return f"cannot align: non-finite coordinates in {bad_frames} frames"
    try:
        alignment_transform(joints, reference_frames)
    except ValueError as err:
        return str(err)
    return ""


def align(joints: np.ndarray, reference_frames: int = 5) -> np.ndarray:
    """``joints`` moved and rotated into the aligned frame (see :func:`alignment_transform`)."""
    joints = _check_joints(joints)
    rotation, origin = alignment_transform(joints, reference_frames)
    return (joints - origin) @ rotation.T


def yaw_degrees(rotation: np.ndarray) -> float:
    """The rotation about the vertical in ``rotation``, degrees in [0, 360).

    The yaw of a y-x-z Euler decomposition; 180 for a performer squarely facing the
    camera (Kinect's x points to the sensor's left, i.e. the performer's right).
    """
    return float(np.degrees(np.arctan2(rotation[0, 2], rotation[2, 2])) % 360.0)


# ---------------------------------------------------------------- trimming and length


def smoothed_speed(joints: np.ndarray, fps: float = 30.0, smooth_frames: int = 7) -> np.ndarray:
    """Mean over the 25 joints of the speed (m/s) of the smoothed joint positions.

    Shape (n - 1,): element t is the motion from frame t to t + 1 of the positions smoothed
    by a centred ``smooth_frames`` moving average. Smoothing the positions before
    differencing averages the sensor's frame-to-frame noise out of the velocity (its speed
    falls about ``smooth_frames``-fold), whereas smoothing the speeds would keep its size:
    with Kinect v2 noise (several mm per frame at the hands) the mean joint speed of a
    performer standing still would exceed a 0.1 m/s threshold.
    """
    joints = _check_joints(joints)
    smoothed = _moving_average(joints, smooth_frames)
    return np.linalg.norm(np.diff(smoothed, axis=0), axis=2).mean(axis=1) * fps


def idle_onset(joints: np.ndarray, cfg: AlignTrimConfig) -> int | None:
    """First frame where the smoothed mean joint speed exceeds the threshold, or None."""
    speed = smoothed_speed(joints, cfg.fps, cfg.smooth_frames)
    crossed = np.flatnonzero(speed > cfg.speed_threshold)
    return int(crossed[0]) if crossed.size else None


def fix_length(joints: np.ndarray, seq_len: int) -> tuple[np.ndarray, int]:
    """Cut ``joints`` to ``seq_len`` frames or extend it by repeating the last frame.

    Returns the (seq_len, 25, 3) array and the number of frames added.
    """
    joints = _check_joints(joints)
    if seq_len < 1:
        raise ValueError(f"seq_len must be positive, got {seq_len}")
    n_padded = max(seq_len - len(joints), 0)
    padding = np.repeat(joints[-1:], n_padded, axis=0)
    return np.concatenate([joints[:seq_len], padding]), n_padded


# ---------------------------------------------------------------- DataFrame level


def filter_samples(
    samples: pd.DataFrame,
    frames: pd.DataFrame,
    *,
    missing: Collection[str],
    exclusions: Mapping[str, str],
    cfg: FilterConfig,
) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    """Filter the samples and select each kept sample's performer.

    ``samples`` has one row per input file with at least ``sample_id``, ``action`` and
    ``status`` ("parsed" or the ingest error); ``frames`` is a frames table.

    Returns ``(report, kept_frames, dropped_bodies)``: ``report`` is ``samples`` (all
    columns, same rows and order) with ``status`` replaced by the final status, plus
    ``detail``, ``main_body_id`` (Int64) and ``n_frames_main`` (Int64); ``kept_frames``
    the frames-table rows of the main body of kept samples, sorted by sample and frame;
    ``dropped_bodies`` the ``sample_id``, ``body_id``, ``reason`` of discarded bodies.
    """
    _require_columns(samples, ("sample_id", "action", "status"), "samples")
    _require_columns(frames, ("sample_id", "body_id", "frame"), "frames")
    duplicated = samples["sample_id"][samples["sample_id"].duplicated()]
    if len(duplicated):
        raise ValueError(f"samples has duplicate sample_id values: {sorted(set(duplicated))}")
    bodies = bodies_by_sample(frames)
    missing = set(missing)
    decisions = [
        sample_status(
            str(sample_id),
            str(action),
            str(status),
            bodies.get(str(sample_id), []),
            missing=missing,
            exclusions=exclusions,
            cfg=cfg,
        )
        for sample_id, action, status in zip(
            samples["sample_id"], samples["action"], samples["status"], strict=True
        )
    ]
    report = _report(samples, decisions)
    kept = report.loc[report["status"] == "kept", ["sample_id", "main_body_id"]]
    kept_frames = _frames_of(frames, kept["sample_id"], kept["main_body_id"])
    dropped_bodies = pd.DataFrame(
        [
            (str(sample_id), body_id, reason)
            for sample_id, decision in zip(samples["sample_id"], decisions, strict=True)
            for body_id, reason in decision.dropped_bodies
        ],
        columns=["sample_id", "body_id", "reason"],
    ).astype({"sample_id": str, "body_id": np.int64, "reason": str})
    return report, kept_frames, dropped_bodies


def _require_columns(df: pd.DataFrame, columns: Sequence[str], name: str) -> None:
    absent = [c for c in columns if c not in df.columns]
    if absent:
        raise ValueError(f"{name} lacks the columns {absent}")


def _report(samples: pd.DataFrame, decisions: Sequence[SampleDecision]) -> pd.DataFrame:
    report = samples.reset_index(drop=True).copy()
    report["status"] = pd.Series([d.status for d in decisions], dtype=str)
    report["detail"] = pd.Series([d.detail for d in decisions], dtype=str)
    report["main_body_id"] = pd.array(
        [None if d.main_body is None else int(d.main_body.body_id) for d in decisions],
        dtype="Int64",
    )
    report["n_frames_main"] = pd.array(
        [None if d.main_body is None else len(d.main_body.frames) for d in decisions],
        dtype="Int64",
    )
    return report


def _frames_of(frames: pd.DataFrame, sample_ids: pd.Series, body_ids: pd.Series) -> pd.DataFrame:
    """The rows of ``frames`` of the given (sample_id, body_id) pairs, by sample and frame."""
    pairs = pd.MultiIndex.from_arrays([sample_ids.astype(str), body_ids.astype(np.int64)])
    keys = pd.MultiIndex.from_arrays(
        [frames["sample_id"].astype(str), frames["body_id"].astype(np.int64)]
    )
    selected = frames[keys.isin(pairs)]
    return selected.sort_values(["sample_id", "frame"], kind="stable").reset_index(drop=True)


def summarise_filter(report: pd.DataFrame) -> pd.DataFrame:
    """Sample counts per action and status: columns action, action_name, status, count.

    Rows are sorted by action and then by the order of :data:`STATUSES`.
    """
    _require_columns(report, ("action", "status"), "report")
    counts = report.groupby(["action", "status"]).size().rename("count").reset_index()
    counts["action_name"] = counts["action"].map(lambda a: ACTION_NAMES.get(str(a), "")).astype(str)
    order = {status: i for i, status in enumerate(STATUSES)}
    counts["_order"] = counts["status"].map(lambda s: order.get(s, len(order)))
    counts = counts.sort_values(["action", "_order", "status"], kind="stable")
    counts = counts[["action", "action_name", "status", "count"]]
    return counts.astype({"count": np.int64}).reset_index(drop=True)


def align_trim_samples(
    kept_frames: pd.DataFrame, cfg: AlignTrimConfig
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Align, idle-trim and fix the length of every sample of a frames table.

    ``kept_frames`` must hold one body per sample (as returned by
    :func:`filter_samples`); its rows are taken in frame order as the sequence, frame
    frames missing inside a body's span are interpolated (:func:`fill_frame_gaps`).

    Returns ``(trajectories, trims)``: ``trajectories`` has ``sample_id``, ``frame``
    (int32, 0..seq_len-1) and the 75 float32 coordinate columns, seq_len rows per aligned
    sample; ``trims`` one row per input sample with ``status`` ("aligned", or
    "degenerate_skeleton" when :func:`alignment_problem` finds one: the sample then has
    no trajectory and the step goes on), ``detail`` (the problem, "" if aligned),
    ``n_frames_in``, ``n_interpolated_frames`` (frames absent between the body's first
    and last frame), and for aligned samples ``trim_frame`` (0 if the speed never crossed
    the threshold), ``n_frames_after_trim``, ``n_padded``, ``speed_crossed`` and
    ``yaw_deg`` (:func:`yaw_degrees` of the applied rotation); these are null otherwise.
    """
    _require_columns(kept_frames, ("sample_id", "body_id", "frame", *COORD_COLUMNS), "kept_frames")
    ordered = kept_frames.sort_values(["sample_id", "frame"], kind="stable")
    sample_ids = ordered["sample_id"].astype(str).to_numpy()
    per_sample = ordered.groupby("sample_id", sort=False)["body_id"].nunique()
    if (per_sample > 1).any():
        several = per_sample.index[per_sample > 1].tolist()
        raise ValueError(f"kept_frames holds several bodies for the samples {several}")
    coords = ordered[COORD_COLUMNS].to_numpy(np.float64).reshape(len(ordered), N_JOINTS, 3)
    frame_idx = ordered["frame"].to_numpy(np.int64)
    starts = np.flatnonzero(np.r_[True, sample_ids[1:] != sample_ids[:-1]]) if len(ordered) else []
    bounds = [*starts, len(ordered)]
    outputs, aligned_ids, trims = [], [], []
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        try:
            joints = fill_frame_gaps(frame_idx[a:b], coords[a:b])
        except ValueError as err:
            raise ValueError(f"sample {sample_ids[a]}: {err}") from err
        row = {
            "sample_id": sample_ids[a],
            "n_frames_in": len(joints),
            "n_interpolated_frames": len(joints) - (b - a),
        }
        problem = alignment_problem(joints, cfg.reference_frames)
        if problem:
            trims.append({**row, "status": "degenerate_skeleton", "detail": problem})
            continue
        output, trim = _align_trim_one(joints, cfg)
        outputs.append(output)
        aligned_ids.append(sample_ids[a])
        trims.append({**row, **trim, "status": "aligned", "detail": ""})
    return _trajectories_table(np.asarray(aligned_ids, dtype=str), outputs, cfg.seq_len), (
        _trims_table(trims)
    )


def fill_frame_gaps(frames: np.ndarray, joints: np.ndarray) -> np.ndarray:
    """Joints at every frame from the first to the last observed one.

    Frames in which Kinect lost the body (absent from the file) are linearly
    interpolated between their observed neighbours, so that speeds, the idle trim and
    the 50-frame cut see real time. ``frames`` must be strictly increasing.
    """
    joints = _check_joints(joints)
    frames = np.asarray(frames, dtype=np.int64)
    if len(frames) != len(joints) or np.any(np.diff(frames) <= 0):
        raise ValueError(
            f"frames must be {len(joints)} strictly increasing indices, got {frames.tolist()}"
        )
    full = np.arange(frames[0], frames[-1] + 1)
    if len(full) == len(frames):
        return joints
    flat = joints.reshape(len(frames), -1)
    filled = np.column_stack([np.interp(full, frames, column) for column in flat.T])
    return filled.reshape(len(full), N_JOINTS, 3)


def _align_trim_one(joints: np.ndarray, cfg: AlignTrimConfig) -> tuple[np.ndarray, dict]:
    """One sample's (seq_len, 25, 3) aligned, trimmed array and its trims-table fields."""
    rotation, origin = alignment_transform(joints, cfg.reference_frames)
    aligned = (joints - origin) @ rotation.T
    onset = idle_onset(aligned, cfg)
    trim = 0 if onset is None else onset
    output, n_padded = fix_length(aligned[trim:], cfg.seq_len)
    return output, {
        "trim_frame": trim,
        "n_frames_after_trim": len(joints) - trim,
        "n_padded": n_padded,
        "speed_crossed": onset is not None,
        "yaw_deg": yaw_degrees(rotation),
    }


def _trajectories_table(
    sample_ids: np.ndarray, outputs: Sequence[np.ndarray], seq_len: int
) -> pd.DataFrame:
    n = len(outputs)
    values = (
        np.stack(outputs).reshape(n * seq_len, len(COORD_COLUMNS))
        if n
        else np.empty((0, len(COORD_COLUMNS)))
    )
    table = pd.DataFrame(values.astype(np.float32), columns=COORD_COLUMNS)
    table.insert(0, "frame", np.tile(np.arange(seq_len, dtype=np.int32), n))
    table.insert(0, "sample_id", pd.Series(np.repeat(sample_ids, seq_len), dtype=str))
    return table


def _trims_table(trims: Sequence[dict]) -> pd.DataFrame:
    dtypes = {
        "sample_id": "string",
        "status": "string",
        "detail": "string",
        "n_frames_in": "int64",
        "n_interpolated_frames": "int64",
        "trim_frame": "Int64",
        "n_frames_after_trim": "Int64",
        "n_padded": "Int64",
        "speed_crossed": "boolean",
        "yaw_deg": "Float64",
    }
    return pd.DataFrame(list(trims), columns=list(dtypes)).astype(dtypes)
