"""Topology of the 25-joint Kinect v2 skeleton used by NTU RGB-D.

Joint order and bones follow the NTU RGB-D release (Shahroudy et al., CVPR 2016):
joint ``i`` here is joint ``i + 1`` of the release's 1-based numbering. "Left" and
"right" are the performer's own sides.
"""

from __future__ import annotations

import numpy as np

JOINT_NAMES: tuple[str, ...] = (
    "spine_base",  # 1
    "spine_mid",  # 2
    "neck",  # 3
    "head",  # 4
    "shoulder_left",  # 5
    "elbow_left",  # 6
    "wrist_left",  # 7
    "hand_left",  # 8
    "shoulder_right",  # 9
    "elbow_right",  # 10
    "wrist_right",  # 11
    "hand_right",  # 12
    "hip_left",  # 13
    "knee_left",  # 14
    "ankle_left",  # 15
    "foot_left",  # 16
    "hip_right",  # 17
    "knee_right",  # 18
    "ankle_right",  # 19
    "foot_right",  # 20
    "spine_shoulder",  # 21
    "hand_tip_left",  # 22
    "thumb_left",  # 23
    "hand_tip_right",  # 24
    "thumb_right",  # 25
)
N_JOINTS = len(JOINT_NAMES)
JOINT = {name: i for i, name in enumerate(JOINT_NAMES)}

#: The 24 bones as (parent, child) joint indices, as the Kinect v2 SDK draws them
#: (thumbs hang from the wrists); spine_base is the root.
BONES: tuple[tuple[int, int], ...] = tuple(
    (JOINT[p], JOINT[c])
    for p, c in (
        ("spine_base", "spine_mid"),
        ("spine_mid", "spine_shoulder"),
        ("spine_shoulder", "neck"),
        ("neck", "head"),
        ("spine_shoulder", "shoulder_left"),
        ("shoulder_left", "elbow_left"),
        ("elbow_left", "wrist_left"),
        ("wrist_left", "hand_left"),
        ("hand_left", "hand_tip_left"),
        ("wrist_left", "thumb_left"),
        ("spine_shoulder", "shoulder_right"),
        ("shoulder_right", "elbow_right"),
        ("elbow_right", "wrist_right"),
        ("wrist_right", "hand_right"),
        ("hand_right", "hand_tip_right"),
        ("wrist_right", "thumb_right"),
        ("spine_base", "hip_left"),
        ("hip_left", "knee_left"),
        ("knee_left", "ankle_left"),
        ("ankle_left", "foot_left"),
        ("spine_base", "hip_right"),
        ("hip_right", "knee_right"),
        ("knee_right", "ankle_right"),
        ("ankle_right", "foot_right"),
    )
)


def bone_lengths(points: np.ndarray) -> np.ndarray:
    """Lengths (m) of the 24 bones of :data:`BONES` of every pose: joints ``(..., 25, 3)``
    -> ``(..., 24)`` of their dtype, in :data:`BONES` order (the one computation of the
    package: the generation metrics, the realism statistics and the FK decoder's lengths)."""
    points = np.asarray(points)
    parents, children = np.array(BONES).T
    return np.linalg.norm(points[..., children, :] - points[..., parents, :], axis=-1)


#: Kinect joint tracking states as written in ``.skeleton`` files.
NOT_TRACKED, INFERRED, TRACKED = 0, 1, 2
