"""Test skeletons built from bone offsets (shared by the tests)."""

from __future__ import annotations

import numpy as np

from aepromp.skeleton import BONES, JOINT_NAMES, N_JOINTS

#: Child -> offset from its parent (m) of a standing performer, arms hanging (x to the
#: performer's left, y up, z forward).
STANDING = {
    "spine_mid": (0.0, 0.25, 0.0),
    "spine_shoulder": (0.0, 0.2, 0.0),
    "neck": (0.0, 0.07, 0.0),
    "head": (0.0, 0.1, 0.0),
    "shoulder_left": (0.15, 0.0, 0.0),
    "elbow_left": (0.0, -0.25, 0.0),
    "wrist_left": (0.0, -0.22, 0.0),
    "hand_left": (0.0, -0.07, 0.0),
    "hand_tip_left": (0.0, -0.06, 0.0),
    "thumb_left": (0.0, -0.04, 0.03),
    "hip_left": (0.08, -0.05, 0.0),
    "knee_left": (0.0, -0.4, 0.0),
    "ankle_left": (0.0, -0.38, 0.0),
    "foot_left": (0.0, -0.04, 0.1),
}
STANDING |= {
    k.replace("_left", "_right"): (-x, y, z) for k, (x, y, z) in STANDING.items() if "left" in k
}
#: Seated: thighs horizontal, pointing forward.
SEATED = STANDING | {"knee_left": (0.0, 0.0, 0.4), "knee_right": (0.0, 0.0, 0.4)}


def pose(
    offsets: dict[str, tuple[float, float, float]] = STANDING,
    root: tuple[float, float, float] = (0.0, 0.0, 0.0),
) -> np.ndarray:
    """(25, 3) joints from child ``offsets``, spine_base at ``root`` (BONES is root-first)."""
    joints = np.zeros((N_JOINTS, 3))
    joints[0] = root
    for parent, child in BONES:
        joints[child] = joints[parent] + np.array(offsets[JOINT_NAMES[child]])
    return joints
