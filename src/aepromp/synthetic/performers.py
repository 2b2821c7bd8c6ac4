"""Performers: per-subject anthropometrics, the same in all of a performer's samples."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..skeleton import BONES, JOINT, N_JOINTS
from .streams import PERFORMER_STREAM

#: Performer statures (m), uniform: young adults, like NTU RGB-D's 40 performers. The
#: anatomical rest offsets below are for a stature of REFERENCE_HEIGHT.
HEIGHT_RANGE = (1.58, 1.84)
REFERENCE_HEIGHT = 1.75
#: Size of the Kinect v2 skeleton relative to the anatomical joint centres of REST_OFFSETS.
#: The Kinect's joints sit inside the body (the head joint in the middle of the head, the
#: foot joints on the instep, the hips and shoulders well inside the outline), so that real
#: NTU RGB-D performers measure only 1.2-1.4 m from head to feet (``realism.reference`` in
#: the config): head to feet, REST_OFFSETS give 0.93 times the stature, this scale 0.76.
KINECT_SCALE = 0.82
#: Relative standard deviation (and clip) of per-performer segment proportions.
PROPORTION_JITTER = 0.03
PROPORTION_CLIP = 0.08
#: Height of the ankle joint centre above the floor (m, at REFERENCE_HEIGHT).
ANKLE_HEIGHT = 0.07

#: Anatomical joint centres at rest as offsets (m) from the parent joint, in the Kinect v2
#: topology, for a performer of REFERENCE_HEIGHT standing upright with the arms hanging
#: (x left, y up, z forward); a performer's Kinect skeleton is these times KINECT_SCALE.
REST_OFFSETS: dict[str, tuple[float, float, float]] = {
    "spine_mid": (0.0, 0.27, -0.01),
    "spine_shoulder": (0.0, 0.23, 0.0),
    "neck": (0.0, 0.08, 0.01),
    "head": (0.0, 0.13, 0.01),
    "shoulder_left": (0.17, -0.03, 0.0),
    "elbow_left": (0.0, -0.28, 0.0),
    "wrist_left": (0.0, -0.25, 0.0),
    "hand_left": (0.0, -0.08, 0.0),
    "hand_tip_left": (0.0, -0.07, 0.0),
    "thumb_left": (-0.01, -0.045, 0.04),
    "hip_left": (0.08, -0.06, 0.0),
    "knee_left": (0.0, -0.41, 0.0),
    "ankle_left": (0.0, -0.39, 0.0),
    "foot_left": (0.0, -0.05, 0.12),
}
REST_OFFSETS.update(
    {
        name.replace("_left", "_right"): (-x, y, z)
        for name, (x, y, z) in REST_OFFSETS.items()
        if name.endswith("_left")
    }
)
#: Segments whose proportions are jittered together (both sides alike).
SEGMENTS: dict[str, tuple[str, ...]] = {
    "trunk": ("spine_mid", "spine_shoulder"),
    "head": ("neck", "head"),
    "shoulders": ("shoulder_left", "shoulder_right"),
    "upper_arm": ("elbow_left", "elbow_right"),
    "forearm": ("wrist_left", "wrist_right"),
    "hand": (
        "hand_left",
        "hand_right",
        "hand_tip_left",
        "hand_tip_right",
        "thumb_left",
        "thumb_right",
    ),
    "hips": ("hip_left", "hip_right"),
    "thigh": ("knee_left", "knee_right"),
    "shank": ("ankle_left", "ankle_right"),
    "foot": ("foot_left", "foot_right"),
}


@dataclass(frozen=True)
class Performer:
    """A performer's anthropometrics, the same in all their samples (like a real subject).

    ``height`` (m) is the stature, ``offsets`` (25, 3) the rest bone vectors of the Kinect
    skeleton (row 0 unused; :data:`KINECT_SCALE` times the anatomical ones) and
    ``ankle_height`` the Kinect ankle joint's height above the floor (m).
    """

    height: float
    offsets: np.ndarray
    ankle_height: float


def make_performer(performer: int, *, seed: int) -> Performer:
    """Performer ``performer``'s body: stature uniform in HEIGHT_RANGE, proportions jittered,
    the skeleton scaled to the stature and by KINECT_SCALE."""
    rng = np.random.default_rng([seed, PERFORMER_STREAM, performer])
    height = round(float(rng.uniform(*HEIGHT_RANGE)), 3)
    offsets = np.zeros((N_JOINTS, 3))
    for name, vector in REST_OFFSETS.items():
        offsets[JOINT[name]] = vector
    factors = 1.0 + PROPORTION_JITTER * rng.standard_normal(len(SEGMENTS))
    factors = np.clip(factors, 1.0 - PROPORTION_CLIP, 1.0 + PROPORTION_CLIP)
    for factor, names in zip(factors, SEGMENTS.values(), strict=True):
        offsets[[JOINT[name] for name in names]] *= factor
    scale = KINECT_SCALE * height / REFERENCE_HEIGHT
    return Performer(height, offsets * scale, ANKLE_HEIGHT * scale)


def performer_bone_lengths(performer: int, *, seed: int) -> np.ndarray:
    """The 24 bone lengths (m, in :data:`BONES` order) of performer ``performer``."""
    offsets = make_performer(performer, seed=seed).offsets
    return np.linalg.norm(offsets[[child for _, child in BONES]], axis=1)
