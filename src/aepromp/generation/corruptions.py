"""Graded corruptions of real human motion, to check that the quality metrics of generated
motion (:mod:`aepromp.generation.metrics`, :mod:`aepromp.generation.quality`) respond to
what they claim to measure.

Each corruption damages real motion of one action, ``(n, T, 75)`` (25 Kinect v2 joints x 3
coordinates, joint-major, metres, aligned frame with y up), by a ``strength``; strength 0
returns the motion unchanged. A metric meant to probe a property should get monotonically
worse as the corruption of that property grows, and stay put under the others.

- :func:`joint_noise` -- sensor jitter or a generator's frame-wise errors: i.i.d. Gaussian
  noise of standard deviation ``strength`` metres on every coordinate. Probes fidelity
  (FID, precision) and smoothness (jerk).
- :func:`time_warp` -- wrong timing with a plausible path: a random monotone time warp with
  fixed endpoints, the local playback rate between ``1 - strength`` and ``1 + strength``
  times the original. Probes temporal fidelity (FID of time-aware features; poses alone
  are unchanged).
- :func:`arm_stretch` -- a skeleton of wrong proportions: the right arm's bones lengthened
  by the fraction ``strength``. Probes the bone-length deviation and FID.
- :func:`mode_drop` -- mode collapse: a fraction of the motions replaced by copies of a few
  (:data:`MODE_SOURCES`) of the others. Probes diversity, recall, coverage, multimodality.
- :func:`demo_copies` -- memorisation: a fraction of the motions replaced by the action's
  training demonstrations. Probes the distance to the nearest training motion.
- :func:`static_pose` -- "more static" motion (thesis section 4.5): every motion blended
  toward its own temporal mean pose. Probes mean speed, range of motion and diversity.
- :func:`time_reversal` -- motion played backwards: a fraction of the motions reversed in
  time, every pose and speed kept. Probes classifier-based metrics (accuracy, FID), which
  should tell "sit down" from "stand up".

The fraction-type corruptions (mode_drop, demo_copies, time_reversal) affect exactly
:func:`n_affected` ``= round(strength * n)`` motions (Python's ``round``, halves to even),
chosen with the rng; mode_drop always keeps at least one motion. :data:`CORRUPTIONS` states
each corruption's graded strengths; :func:`corrupt` applies one to every action. Every
function returns a new float64 array, never modifies its input, and raises ``ValueError`` on
a strength outside its range, wrong shapes or non-finite values.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from ..skeleton import BONES, JOINT
from ..tables import COORD_COLUMNS
from .quality import joint_positions

#: How many kept motions :func:`mode_drop` copies into the dropped rows by default.
MODE_SOURCES = 3

#: The right-arm bones (parent, child) that :func:`arm_stretch` lengthens.
ARM_BONES: tuple[tuple[int, int], ...] = tuple(
    (JOINT[p], JOINT[c])
    for p, c in (
        ("shoulder_right", "elbow_right"),
        ("elbow_right", "wrist_right"),
        ("wrist_right", "hand_right"),
        ("hand_right", "hand_tip_right"),
        ("wrist_right", "thumb_right"),
    )
)
_DIMS = len(COORD_COLUMNS)


@dataclass(frozen=True)
class Interval:
    """The valid strengths ``[low, high]`` (``[low, high)`` when ``open_high``)."""

    low: float
    high: float
    open_high: bool = False

    def __contains__(self, value: float) -> bool:
        above = value < self.high if self.open_high else value <= self.high
        return self.low <= value and above

    def __str__(self) -> str:
        return f"[{self.low:g}, {self.high:g}{')' if self.open_high else ']'}"

    def check(self, strength: float, name: str) -> float:
        """``strength`` as a float, or ValueError naming corruption ``name`` and the range."""
        try:
            value = float(strength)
        except (TypeError, ValueError):
            value = math.nan
        if not math.isfinite(value) or value not in self:
            raise ValueError(f"{name} strength must be in {self}, got {strength!r}")
        return value


NONNEGATIVE = Interval(0.0, math.inf, open_high=True)
FRACTION = Interval(0.0, 1.0)
RATE = Interval(0.0, 1.0, open_high=True)


# --- input checks --------------------------------------------------------------------------------


def _motion(motion: np.ndarray, name: str = "motion") -> np.ndarray:
    """``motion`` as a finite float64 (n, T, 75) array with n >= 1 and T >= 2 (a copy)."""
    motion = np.array(motion, dtype=np.float64)
    if motion.ndim != 3 or motion.shape[0] < 1 or motion.shape[1] < 2 or motion.shape[2] != _DIMS:
        raise ValueError(f"{name} must have shape (n >= 1, T >= 2, {_DIMS}), got {motion.shape}")
    bad = int(np.count_nonzero(~np.isfinite(motion)))
    if bad:
        raise ValueError(f"{name} must be finite, got {bad} non-finite values")
    return motion


def _demos(demos: np.ndarray | None, frames: int) -> np.ndarray:
    """``demos`` as a finite float64 (m, frames, 75) array with m >= 1."""
    if demos is None:
        raise ValueError("demo_copies needs the action's demonstrations, got None")
    demos = _motion(demos, "demos")
    if demos.shape[1] != frames:
        raise ValueError(f"demos must have the motion's {frames} frames, got {demos.shape[1]}")
    return demos


def n_affected(strength: float, n: int) -> int:
    """How many of ``n`` motions a fraction-type corruption of ``strength`` affects:
    ``round(strength * n)`` (Python's ``round``: halves go to the even integer)."""
    return round(strength * n)


def _rows(rng: np.random.Generator, n: int, count: int) -> np.ndarray:
    """``count`` distinct row indices of ``n``, drawn with ``rng``."""
    return rng.choice(n, size=count, replace=False)


# --- the corruptions -----------------------------------------------------------------------------


def joint_noise(motion: np.ndarray, strength: float, rng: np.random.Generator) -> np.ndarray:
    """I.i.d. Gaussian noise of standard deviation ``strength`` (m) on every coordinate."""
    motion, strength = _motion(motion), NONNEGATIVE.check(strength, "joint_noise")
    if strength == 0:
        return motion
    return motion + rng.normal(0.0, strength, size=motion.shape)


def warp(frames: int, strength: float, amplitudes: np.ndarray) -> np.ndarray:
    """(n, frames) warped times in [0, 1] of the uniform grid u:
    ``tau(u) = u + strength * a * sin(pi u) / pi``, one amplitude a in [-1, 1] per motion
    (:func:`time_warp`: +1 or -1).
    ``tau(0) = 0``, ``tau(1) = 1`` and ``tau'(u) = 1 + strength * a * cos(pi u)`` lies in
    ``[1 - strength, 1 + strength]``: strictly increasing for strength < 1, the playback
    rate changed by at most the fraction ``strength``."""
    u = np.linspace(0.0, 1.0, frames)
    tau = u + strength * amplitudes[:, None] * np.sin(np.pi * u) / np.pi
    return np.clip(tau, 0.0, 1.0)


def resample(motion: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """``motion`` (n, T, d) at the times ``tau`` (n, T') in [0, 1] (0 the first frame, 1 the
    last), by linear interpolation between frames per coordinate."""
    frames = motion.shape[1]
    position = tau * (frames - 1)
    below = np.clip(np.floor(position).astype(np.intp), 0, frames - 2)
    weight = (position - below)[..., None]
    lower = np.take_along_axis(motion, below[..., None], axis=1)
    upper = np.take_along_axis(motion, below[..., None] + 1, axis=1)
    return (1.0 - weight) * lower + weight * upper


def time_warp(motion: np.ndarray, strength: float, rng: np.random.Generator) -> np.ndarray:
    """Each motion replayed along a monotone time warp (:func:`warp`) with fixed first and
    last frames, linearly interpolated (:func:`resample`): at the start faster and at the
    end slower, or the other way round (a random sign per motion); ``strength`` in [0, 1)
    is the largest change of the playback rate, the same for every motion (a random
    amplitude in [-1, 1] made the weak warps of some seeds' draws indistinguishable)."""
    motion, strength = _motion(motion), RATE.check(strength, "time_warp")
    if strength == 0:
        return motion
    amplitudes = rng.choice([-1.0, 1.0], size=motion.shape[0])
    return resample(motion, warp(motion.shape[1], strength, amplitudes))


def stretch_bones(
    joints: np.ndarray, bones: tuple[tuple[int, int], ...], scale: float
) -> np.ndarray:
    """Joints (..., 25, 3) with the bone vectors of ``bones`` scaled by ``scale``, by forward
    kinematics along :data:`aepromp.skeleton.BONES` (root first): a joint below a scaled bone
    is re-placed from its parent's new position by its (scaled or kept) bone vector; every
    other joint stays exactly where it was."""
    out = joints.copy()
    moved = set()
    for parent, child in BONES:
        stretched = (parent, child) in bones
        if stretched or parent in moved:
            vector = joints[..., child, :] - joints[..., parent, :]
            out[..., child, :] = out[..., parent, :] + (scale if stretched else 1.0) * vector
            moved.add(child)
    return out


def arm_stretch(motion: np.ndarray, strength: float, rng: np.random.Generator) -> np.ndarray:
    """The right arm's bones (:data:`ARM_BONES`) lengthened by the fraction ``strength`` in
    every frame, hand and fingers carried along (:func:`stretch_bones`); every other bone and
    every joint off the right arm unchanged. ``rng`` is not used (the corruption is
    deterministic) and kept for the common signature."""
    motion, strength = _motion(motion), NONNEGATIVE.check(strength, "arm_stretch")
    if strength == 0:
        return motion
    joints = stretch_bones(joint_positions(motion), ARM_BONES, 1.0 + strength)
    return joints.reshape(motion.shape)


def mode_drop(
    motion: np.ndarray,
    strength: float,
    rng: np.random.Generator,
    n_sources: int = MODE_SOURCES,
) -> np.ndarray:
    """``k = min(round(strength * n), n - 1)`` motions (rows drawn with ``rng``) replaced by
    copies of ``min(n_sources, n - k)`` of the kept motions (drawn with ``rng``), the sources
    in turn: ``n - k`` distinct motions remain, the copies piled on a few modes."""
    motion, strength = _motion(motion), FRACTION.check(strength, "mode_drop")
    if n_sources < 1:
        raise ValueError(f"mode_drop needs n_sources >= 1, got {n_sources}")
    n = motion.shape[0]
    count = min(n_affected(strength, n), n - 1)
    if count == 0:
        return motion
    dropped = _rows(rng, n, count)
    kept = np.setdiff1d(np.arange(n), dropped)
    sources = rng.choice(kept, size=min(n_sources, kept.size), replace=False)
    motion[dropped] = motion[sources[np.arange(count) % sources.size]]
    return motion


def demo_copies(
    motion: np.ndarray, strength: float, rng: np.random.Generator, demos: np.ndarray
) -> np.ndarray:
    """``round(strength * n)`` motions (rows drawn with ``rng``) replaced by demonstrations
    ``demos`` (m, T, 75) of the action, drawn with ``rng`` without replacement when there are
    enough of them and with replacement otherwise."""
    motion, strength = _motion(motion), FRACTION.check(strength, "demo_copies")
    demos = _demos(demos, motion.shape[1])
    count = n_affected(strength, motion.shape[0])
    if count == 0:
        return motion
    rows = _rows(rng, motion.shape[0], count)
    picks = rng.choice(demos.shape[0], size=count, replace=count > demos.shape[0])
    motion[rows] = demos[picks]
    return motion


def static_pose(motion: np.ndarray, strength: float, rng: np.random.Generator) -> np.ndarray:
    """Every motion blended toward its own temporal mean pose, ``x_t <- (1 - s) x_t + s mean_t
    x``: displacements from the mean pose (and so every speed) scale by ``1 - s``; s = 1 is a
    frozen mean pose. ``rng`` is not used (deterministic) and kept for the common signature."""
    motion, strength = _motion(motion), FRACTION.check(strength, "static_pose")
    if strength == 0:
        return motion
    return (1.0 - strength) * motion + strength * motion.mean(axis=1, keepdims=True)


def time_reversal(motion: np.ndarray, strength: float, rng: np.random.Generator) -> np.ndarray:
    """``round(strength * n)`` motions (rows drawn with ``rng``) played backwards in time."""
    motion, strength = _motion(motion), FRACTION.check(strength, "time_reversal")
    count = n_affected(strength, motion.shape[0])
    if count == 0:
        return motion
    rows = _rows(rng, motion.shape[0], count)
    motion[rows] = motion[rows, ::-1]
    return motion


# --- the registry --------------------------------------------------------------------------------


@dataclass(frozen=True)
class Corruption:
    """One corruption: its ``function`` ``(motion, strength, rng[, demos]) -> motion``, its
    graded ``strengths`` (increasing, from 0), the ``unit`` of a strength for axis labels, a
    one-line ``description``, the ``valid`` strengths and whether it ``needs_demos``."""

    name: str
    function: Callable[..., np.ndarray]
    strengths: tuple[float, ...]
    unit: str
    description: str
    valid: Interval
    needs_demos: bool = False

    def __post_init__(self) -> None:
        grid = np.asarray(self.strengths, dtype=np.float64)
        if grid.size < 6 or grid[0] != 0 or np.any(np.diff(grid) <= 0):
            raise ValueError(f"{self.name}: strengths must rise from 0 in >= 6 steps")
        if not all(s in self.valid for s in self.strengths):
            raise ValueError(f"{self.name}: strengths must lie in {self.valid}")

    @property
    def label(self) -> str:
        """Axis label of the strength, e.g. ``"joint_noise (m)"``."""
        return f"{self.name} ({self.unit})"


CORRUPTIONS: dict[str, Corruption] = {c.name: c for c in (
    Corruption("joint_noise", joint_noise, (0.0, 0.005, 0.01, 0.02, 0.04, 0.08), "m",
               "i.i.d. Gaussian noise of this standard deviation on every coordinate", NONNEGATIVE),
    Corruption("time_warp", time_warp, (0.0, 0.2, 0.4, 0.6, 0.8, 0.95), "fraction",
               "random monotone time warp changing the playback rate by up to this", RATE),
    Corruption("arm_stretch", arm_stretch, (0.0, 0.05, 0.1, 0.15, 0.2, 0.3), "fraction",
               "right-arm bones lengthened by this fraction", NONNEGATIVE),
    Corruption("mode_drop", mode_drop, (0.0, 0.2, 0.4, 0.6, 0.8, 0.95), "fraction",
               "this fraction of motions replaced by copies of a few kept ones", FRACTION),
    Corruption("demo_copies", demo_copies, (0.0, 0.2, 0.4, 0.6, 0.8, 1.0), "fraction",
               "this fraction of motions replaced by training demonstrations", FRACTION,
               needs_demos=True),
    Corruption("static_pose", static_pose, (0.0, 0.2, 0.4, 0.6, 0.8, 1.0), "fraction",
               "every motion blended this far toward its temporal mean pose", FRACTION),
    Corruption("time_reversal", time_reversal, (0.0, 0.2, 0.4, 0.6, 0.8, 1.0), "fraction",
               "this fraction of motions played backwards", FRACTION),
)}  # fmt: skip


def corruption(name: str) -> Corruption:
    """The registered corruption ``name``, or ValueError listing the known ones."""
    if name not in CORRUPTIONS:
        raise ValueError(f"unknown corruption {name!r}; known: {', '.join(CORRUPTIONS)}")
    return CORRUPTIONS[name]


def corrupt(
    name: str,
    strength: float,
    motion_by_action: Mapping[str, np.ndarray],
    demos_by_action: Mapping[str, np.ndarray],
    rng: np.random.Generator,
) -> dict[str, np.ndarray]:
    """Corruption ``name`` of ``strength`` applied to each action's motion ``(n, T, 75)``, the
    actions in input order, all drawing from ``rng`` in turn (deterministic for its seed).
    ``demos_by_action`` (action -> ``(m, T, 75)``) is used by demo_copies only, which raises
    ValueError for an action without demonstrations."""
    spec = corruption(name)
    spec.valid.check(strength, name)
    out = {}
    for action, motion in motion_by_action.items():
        if not spec.needs_demos:
            out[action] = spec.function(motion, strength, rng)
        elif action not in demos_by_action:
            raise ValueError(f"{name} needs demonstrations of action {action!r}, got none")
        else:
            out[action] = spec.function(motion, strength, rng, demos_by_action[action])
    return out
