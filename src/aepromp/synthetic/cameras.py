"""Cameras: NTU's three Kinects per setup, and what one of them records before sensor noise.

As in NTU, three Kinects at about -45, 0 and +45 degrees (camera ids 1, 2, 3) record the
same performance at once; a setup fixes their distance and height. Coordinates are Kinect
camera space: metres, x to the sensor's left (seen from behind it), y up, z away from it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..ntu import SampleName
from .kinematics import forward_kinematics, rot_y
from .performances import Performance, script_performance
from .performers import Performer, make_performer
from .streams import CAMERA_STREAM, SETUP_STREAM

#: Horizontal view angle (degrees) of NTU's cameras 1, 2, 3 relative to the performer.
CAMERA_VIEW_DEG = {1: -45.0, 2: 0.0, 3: 45.0}
VIEW_JITTER_DEG = 3.0
#: Camera distance (m) and height (m) ranges of a setup, and the per-camera deviation.
CAMERA_DISTANCE = (2.5, 4.0)
CAMERA_HEIGHT = (0.8, 1.2)
CAMERA_DEVIATION = (0.05, 0.02)
#: Largest camera tilt (degrees; positive looks up) and aiming error (degrees).
CAMERA_TILT_DEG = 5.0
AIM_JITTER_DEG = 2.0
#: Pinhole models (focal length, cx, cy in pixels) of the Kinect v2 depth (512x424) and
#: color (1920x1080) cameras; the color camera sits COLOR_BASELINE m beside the depth one.
DEPTH_CAMERA = (365.5, 256.0, 208.0)
COLOR_CAMERA = (1060.0, 960.0, 528.0)
COLOR_BASELINE = 0.052


@dataclass(frozen=True)
class Camera:
    """A Kinect in the rig frame: ``rotation`` rows are its x, y, z axes, ``position`` (m)."""

    rotation: np.ndarray
    position: np.ndarray


def make_camera(setup: int, camera: int, *, seed: int) -> Camera:
    """Camera ``camera`` of setup ``setup``.

    As in NTU, a setup fixes the cameras' distance (2.5-4 m) and height (0.8-1.2 m) for
    all three views; each camera deviates a little and has a small tilt.
    """
    if camera not in CAMERA_VIEW_DEG:
        raise ValueError(f"camera must be one of {sorted(CAMERA_VIEW_DEG)}, got {camera}")
    rig = np.random.default_rng([seed, SETUP_STREAM, setup])
    distance, height = rig.uniform(*CAMERA_DISTANCE), rig.uniform(*CAMERA_HEIGHT)
    rng = np.random.default_rng([seed, CAMERA_STREAM, setup, camera])
    distance += rng.normal(0.0, CAMERA_DEVIATION[0])
    height += rng.normal(0.0, CAMERA_DEVIATION[1])
    view = np.radians(CAMERA_VIEW_DEG[camera] + rng.normal(0.0, VIEW_JITTER_DEG))
    heading = view + np.pi + np.radians(rng.normal(0.0, AIM_JITTER_DEG))
    tilt = np.radians(rng.uniform(-CAMERA_TILT_DEG, CAMERA_TILT_DEG))
    forward = np.array(
        [np.cos(tilt) * np.sin(heading), np.sin(tilt), np.cos(tilt) * np.cos(heading)]
    )
    x_axis = np.cross([0.0, 1.0, 0.0], forward)
    x_axis /= np.linalg.norm(x_axis)
    position = np.array([distance * np.sin(view), height, distance * np.cos(view)])
    return Camera(np.stack([x_axis, np.cross(forward, x_axis), forward]), position)


def project(joints: np.ndarray) -> np.ndarray:
    """depthX, depthY, colorX, colorY (..., 4) of camera-space points (pinhole models)."""
    x, y = joints[..., 0], joints[..., 1]
    z = np.maximum(joints[..., 2], 0.1)
    columns = []
    for (focal, cx, cy), shift in ((DEPTH_CAMERA, 0.0), (COLOR_CAMERA, COLOR_BASELINE)):
        columns += [cx + focal * (x + shift) / z, cy - focal * y / z]
    return np.stack(columns, axis=-1)


@dataclass(frozen=True)
class Recording:
    """A performance as one camera sees it before sensor noise: camera-space ``joints``
    (T, 25, 3) and bone ``rotations`` (T, 25, 3, 3), the joint ``positions`` (T, 25, 3) in
    the performer's frame, the ``performance`` and the ``performer``."""

    joints: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray
    performance: Performance
    performer: Performer


def record(name: SampleName, *, seed: int) -> Recording:
    """Sample ``name`` as camera ``name.camera`` records it, without noise (exact FK)."""
    performance = script_performance(name, seed=seed)
    performer = make_performer(name.performer, seed=seed)
    camera = make_camera(name.setup, name.camera, seed=seed)
    positions, rotations = forward_kinematics(performer.offsets, performance.pose, performance.root)
    to_camera = camera.rotation @ rot_y(performance.facing)
    origin = camera.rotation @ (performance.position - camera.position)
    joints = positions @ to_camera.T + origin
    return Recording(
        joints=joints,
        positions=positions,
        rotations=to_camera @ rotations,
        performance=performance,
        performer=performer,
    )


def clean_joints(name: SampleName, *, seed: int) -> np.ndarray:
    """Noise-free camera-space joints (T, 25, 3) of sample ``name``: the FK output that
    :func:`generate_sample` adds sensor noise and faults to."""
    return record(name, seed=seed).joints
