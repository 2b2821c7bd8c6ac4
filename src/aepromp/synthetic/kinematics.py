"""Kinematics of the synthetic bodies: swing-twist rotations and forward kinematics (FK).

A body is the kinematic tree of :data:`aepromp.skeleton.BONES`: each frame is a root
position plus one rotation per bone, stored as a swing-twist triple ``(sx, sz, tw)`` in
radians (a swing by the rotation vector ``(sx, 0, sz)`` about a horizontal axis after a
twist ``tw`` about the vertical rest axis).
"""

from __future__ import annotations

import numpy as np

from ..skeleton import BONES, JOINT, JOINT_NAMES


def _counterpart(name: str) -> str:
    """The joint on the performer's other side (spine joints are their own)."""
    if name.endswith("_left"):
        return name.removesuffix("_left") + "_right"
    return name.removesuffix("_right") + "_left" if name.endswith("_right") else name


MIRROR_JOINTS = np.array([JOINT[_counterpart(name)] for name in JOINT_NAMES])


def _rodrigues(rotvec: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of rotation vectors (..., 3)."""
    angle = np.linalg.norm(rotvec, axis=-1)
    axis = rotvec / np.maximum(angle, 1e-12)[..., None]
    x, y, z = np.moveaxis(axis, -1, 0)
    zero = np.zeros_like(x)
    k = np.stack([zero, -z, y, z, zero, -x, -y, x, zero], axis=-1).reshape(*x.shape, 3, 3)
    sin, cos = np.sin(angle)[..., None, None], np.cos(angle)[..., None, None]
    return np.eye(3) + sin * k + (1.0 - cos) * (k @ k)


def rot_y(angle: np.ndarray | float) -> np.ndarray:
    """Rotation matrices (..., 3, 3) about the vertical axis y by ``angle`` (radians)."""
    angle = np.asarray(angle, dtype=np.float64)
    cos, sin = np.cos(angle), np.sin(angle)
    zero, one = np.zeros_like(angle), np.ones_like(angle)
    rows = [cos, zero, sin, zero, one, zero, -sin, zero, cos]
    return np.stack(rows, axis=-1).reshape(*angle.shape, 3, 3)


def local_rotations(pose: np.ndarray) -> np.ndarray:
    """Per-bone rotations (..., 25, 3, 3) of swing-twist poses (..., 25, 3).

    Row ``j`` of a pose rotates the bone ending at joint ``j`` (row 0: the whole body
    about the root) relative to its parent bone: swing ``(sx, 0, sz)`` after twist ``tw``.
    """
    swing = np.stack([pose[..., 0], np.zeros_like(pose[..., 0]), pose[..., 1]], axis=-1)
    return _rodrigues(swing) @ rot_y(pose[..., 2])


def forward_kinematics(
    offsets: np.ndarray, pose: np.ndarray, root: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Joint positions (T, 25, 3) and bone rotations (T, 25, 3, 3) of a body.

    ``offsets`` (25, 3) are the rest bone vectors, ``pose`` (T, 25, 3) the swing-twist
    rotations, ``root`` (T, 3) the spine_base positions. Every frame has the bone lengths
    of ``offsets``, as a real performer does.
    """
    local = local_rotations(pose)
    rotations = np.empty_like(local)
    positions = np.empty(pose.shape)
    rotations[:, 0] = local[:, 0]
    positions[:, 0] = root
    for parent, child in BONES:
        rotations[:, child] = rotations[:, parent] @ local[:, child]
        positions[:, child] = positions[:, parent] + rotations[:, child] @ offsets[child]
    return positions, rotations


def mirror_pose(pose: np.ndarray) -> np.ndarray:
    """The left-right mirror image of swing-twist poses (..., 25, 3), e.g. a left-handed throw.

    Reflecting x swaps the sides and flips the sign of the z swing and of the twist.
    """
    return pose[..., MIRROR_JOINTS, :] * np.array([1.0, -1.0, -1.0])


def minimum_jerk(tau: np.ndarray) -> np.ndarray:
    """The minimum-jerk profile 10 t^3 - 15 t^4 + 6 t^5 on [0, 1] (clipped outside)."""
    tau = np.clip(tau, 0.0, 1.0)
    return tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)


def quaternions(matrices: np.ndarray) -> np.ndarray:
    """Unit quaternions (w, x, y, z) with w >= 0 of rotation matrices (..., 3, 3).

    Each row of ``candidates`` is the quaternion times 4 of one of its components; the
    row of the largest component is the well-conditioned one (Shepperd's method).
    """
    m = matrices
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    sx, sy, sz = (
        m[..., 2, 1] + m[..., 1, 2],
        m[..., 0, 2] + m[..., 2, 0],
        m[..., 1, 0] + m[..., 0, 1],
    )
    dx, dy, dz = (
        m[..., 2, 1] - m[..., 1, 2],
        m[..., 0, 2] - m[..., 2, 0],
        m[..., 1, 0] - m[..., 0, 1],
    )
    candidates = np.stack(
        [
            np.stack([1.0 + m00 + m11 + m22, dx, dy, dz], axis=-1),
            np.stack([dx, 1.0 + m00 - m11 - m22, sz, sy], axis=-1),
            np.stack([dy, sz, 1.0 - m00 + m11 - m22, sx], axis=-1),
            np.stack([dz, sy, sx, 1.0 - m00 - m11 + m22], axis=-1),
        ],
        axis=-2,
    )
    best = np.argmax(np.diagonal(candidates, axis1=-2, axis2=-1), axis=-1)
    q = np.take_along_axis(candidates, best[..., None, None], axis=-2)[..., 0, :]
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    return np.where(q[..., :1] < 0.0, -q, q)
