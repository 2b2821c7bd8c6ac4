"""The settings of the preprocessing steps and the statuses they give samples and bodies.

The thesis discarded demonstrations by hand; here the same decisions are made by the
documented, configurable criteria of :class:`FilterConfig` (per action where the action
demands it, :class:`ActionRule`), plus a manual exclusion list. :class:`AlignTrimConfig`
holds the settings of alignment, idle trimming and fixed length.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

#: Final sample statuses: "kept" or the reason for dropping, in the order they are checked.
STATUSES: tuple[str, ...] = (
    "missing_skeleton",
    "parse_error",
    "duplicate",
    "no_body",
    "too_short",
    "untracked_joints",
    "degenerate_skeleton",
    "action_misfit",
    "excluded",
    "kept",
)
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


def _check_positive(**values: float) -> None:
    for name, value in values.items():
        if not value > 0:
            raise ValueError(f"{name} must be positive, got {value}")
