"""Action scripts: joint-angle keyframes of the five thesis actions.

Each action is a script of keyframes (:class:`Key`) joined by minimum-jerk transitions
(Flash & Hogan 1985) and holds; :mod:`.performances` turns a script into a performance.
Angles are degrees, see :func:`joint_angles`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from ..actions import THESIS_ACTIONS
from ..skeleton import JOINT, JOINT_NAMES, N_JOINTS
from .performers import REST_OFFSETS

#: +1 for bones pointing up at rest, -1 for the others, so that a positive elevation
#: always swings the bone's far end forward (+z).
ELEVATION_SIGN = np.array(
    [1.0] + [1.0 if REST_OFFSETS[name][1] >= 0 else -1.0 for name in JOINT_NAMES[1:]]
)


def joint_angles(joint: str, azimuth: float, elevation: float, twist: float = 0.0) -> np.ndarray:
    """The swing-twist row of ``joint``'s bone from angles in degrees.

    ``elevation`` swings the bone away from its rest direction towards ``azimuth``
    (0 forward, +90 the performer's left, -90 their right); ``twist`` turns it about its
    rest axis first (for the right upper arm, positive is internal rotation).
    """
    az, el, tw = np.radians([azimuth, elevation, twist])
    el *= ELEVATION_SIGN[JOINT[joint]]
    return np.array([el * np.cos(az), -el * np.sin(az), tw])


Angles = Mapping[str, tuple[float, float, float]]


@dataclass(frozen=True)
class Key:
    """A keyframe: joint angles (degrees, see :func:`joint_angles`) reached in ``move``
    seconds by a minimum-jerk transition and kept for ``hold`` seconds; joints it does
    not name go back to the rest pose. The move starts when the fraction ``blend`` of the
    previous key's move is still to go, so that a fast motion flows through the key."""

    angles: Angles
    move: float
    hold: float = 0.0
    blend: float = 0.0


#: Rest poses: standing with the arms hanging, and sitting on a chair (hips and knees
#: flexed about 90 degrees, forearms resting forward).
STANDING: Angles = {
    "spine_shoulder": (0, 2, 0),
    "neck": (0, 4, 0),
    "head": (0, -4, 0),
    "elbow_left": (90, 7, 0),
    "elbow_right": (-90, 7, 0),
    "wrist_left": (0, 12, 0),
    "wrist_right": (0, 12, 0),
    "hand_left": (0, 5, 0),
    "hand_right": (0, 5, 0),
    "knee_left": (90, 2, 0),
    "knee_right": (-90, 2, 0),
}
SITTING: Angles = {
    **STANDING,
    "spine_mid": (0, -4, 0),
    "elbow_left": (85, 12, 0),
    "elbow_right": (-85, 12, 0),
    "wrist_left": (0, 55, 0),
    "wrist_right": (0, 55, 0),
    "knee_left": (8, 90, 0),
    "knee_right": (-8, 90, 0),
    "ankle_left": (0, -90, 0),
    "ankle_right": (0, -90, 0),
}


def _drink(rng: np.random.Generator) -> list[Key]:
    """Drink water: the right hand brings a cup to the mouth, tips it, and goes back."""
    cup = {"elbow_right": (-12, 52, 29), "wrist_right": (0, 135, 0), "hand_right": (0, 5, 0)}
    sip = {**cup, "elbow_right": (-12, 64, 29), "neck": (0, -8, 0), "head": (0, -14, 0)}
    return [
        Key(cup, rng.uniform(0.7, 1.0), rng.uniform(0.05, 0.2)),
        Key(sip, rng.uniform(0.3, 0.5), rng.uniform(0.3, 0.9)),
        Key(cup, rng.uniform(0.3, 0.5), 0.1),
    ]


def _throw(rng: np.random.Generator) -> list[Key]:
    """Throw, right-handed overhead: wind-up behind the head, a fast release forward above
    the head, follow-through forward and down; the trunk turns and the left arm balances."""
    windup = {
        "elbow_right": (-102, 112, -140),
        "wrist_right": (0, 102, 0),
        "spine_mid": (0, -2, -8),
        "spine_shoulder": (0, -2, -8),
        "elbow_left": (20, 35, 0),
        "wrist_left": (0, 45, 0),
    }
    release = {
        "elbow_right": (-11, 159, 18),
        "wrist_right": (0, 9, 0),
        "spine_mid": (0, 4, 5),
        "spine_shoulder": (0, 4, 5),
        "elbow_left": (40, 30, 0),
        "wrist_left": (0, 40, 0),
    }
    follow = {
        "elbow_right": (14, 49, 0),
        "wrist_right": (0, 5, 0),
        "hand_right": (0, -8, 0),
        "spine_mid": (0, 8, 10),
        "spine_shoulder": (0, 7, 8),
        "elbow_left": (60, 20, 0),
        "wrist_left": (0, 30, 0),
    }
    return [
        Key(windup, rng.uniform(0.5, 0.8), rng.uniform(0.05, 0.2)),
        Key(release, rng.uniform(0.28, 0.4)),
        Key(follow, rng.uniform(0.25, 0.35), rng.uniform(0.1, 0.3), blend=0.3),
    ]


def _wave(rng: np.random.Generator) -> list[Key]:
    """Hand waving: the upper arm raised sideways, the forearm up and swinging from side to
    side 2-4 times at 1.6-2.6 Hz."""
    swing = rng.uniform(20, 35)
    half_period = 1.0 / (2.0 * rng.uniform(1.6, 2.6))

    def arm(flexion: float) -> dict[str, tuple[float, float, float]]:
        return {
            "elbow_right": (-77, 98, -76),
            "wrist_right": (0, flexion, 0),
            "hand_right": (0, 0, 0),
            "spine_shoulder": (90, 3, 0),
        }

    keys = [Key(arm(78 + swing), rng.uniform(0.5, 0.8))]
    for _ in range(rng.integers(2, 5)):
        keys += [Key(arm(78 - swing), half_period), Key(arm(78 + swing), half_period)]
    return keys


def _selfie(rng: np.random.Generator) -> list[Key]:
    """Taking a selfie: the right arm raised in front of the face, held (with a small
    adjustment) for a random time, then lowered."""
    pose = {
        "elbow_right": (-7, 98, 30),
        "wrist_right": (0, 48, -5),
        "hand_right": (0, -32, 0),
        "neck": (0, 3, 0),
        "head": (0, -6, 8),
    }
    adjusted = {
        name: tuple(value + rng.normal(0.0, 4.0) for value in angles)
        for name, angles in pose.items()
    }
    hold = rng.uniform(0.5, 2.0)
    split = rng.uniform(0.3, 0.7)
    return [
        Key(pose, rng.uniform(0.7, 1.0), hold * split),
        Key(adjusted, rng.uniform(0.3, 0.5), hold * (1.0 - split)),
    ]


def _salute(rng: np.random.Generator) -> list[Key]:
    """Salute: the right hand's fingertips to the forehead, held, then lowered."""
    pose = {
        "elbow_right": (-61, 105, -39),
        "wrist_right": (0, 125, 0),
        "hand_right": (0, 2, 0),
        "neck": (0, -3, 0),
        "head": (0, -2, 0),
    }
    return [Key(pose, rng.uniform(0.6, 0.9), rng.uniform(0.4, 1.2))]


ACTION_SCRIPTS: dict[str, Callable[[np.random.Generator], list[Key]]] = {
    "A001": _drink,
    "A007": _throw,
    "A023": _wave,
    "A032": _selfie,
    "A038": _salute,
}
assert tuple(ACTION_SCRIPTS) == THESIS_ACTIONS


def pose_array(angles: Angles) -> np.ndarray:
    """A (25, 3) swing-twist pose from named joint angles (other bones at rest)."""
    pose = np.zeros((N_JOINTS, 3))
    for name, values in angles.items():
        pose[JOINT[name]] = joint_angles(name, *values)
    return pose
