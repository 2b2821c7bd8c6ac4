"""The records of an NTU RGB-D ``.skeleton`` file, its sample name and the format's constants.

The layout follows the release's official MATLAB reader ``read_skeleton_file.m``:
the frame count; per frame a body count; per body a line of 10 fields (``bodyID``
and the 9 :data:`BODY_FIELDS`), the joint count (25) and 25 joint lines of the 12
:data:`JOINT_FIELDS`. Release files use CRLF line endings; LF is read as well.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

SAMPLE_NAME = re.compile(r"S(\d{3})C(\d{3})P(\d{3})R(\d{3})A(\d{3})")
_SAMPLE_PREFIX = re.compile(SAMPLE_NAME.pattern + r"(?!\d)")

#: The fields of a body line after ``bodyID`` (``Body.info`` columns).
BODY_FIELDS: tuple[str, ...] = (
    "clipedEdges",
    "handLeftConfidence",
    "handLeftState",
    "handRightConfidence",
    "handRightState",
    "isResticted",
    "leanX",
    "leanY",
    "trackingState",
)
#: The ``Body.info`` columns that the release (and its MATLAB reader) holds as integers.
INTEGER_INFO_COLUMNS: tuple[int, ...] = (0, 1, 2, 3, 4, 5, 8)
#: The fields of a joint line: ``Body.joints`` (3), ``Body.joint_extra`` (8), ``Body.tracking``.
JOINT_FIELDS: tuple[str, ...] = (
    "x",
    "y",
    "z",
    "depthX",
    "depthY",
    "colorX",
    "colorY",
    "orientationW",
    "orientationX",
    "orientationY",
    "orientationZ",
    "trackingState",
)
#: Largest frame count accepted (release files have at most a few hundred frames).
MAX_FRAMES = 100_000
#: Largest body count per frame: the Kinect v2 tracks at most 6 bodies.
MAX_BODIES = 6
#: Joint trackingState values: not tracked, inferred, tracked.
JOINT_STATES: tuple[int, ...] = (0, 1, 2)
#: Largest bodyID (the reader and writer hold it as int64).
INT64_MAX = 2**63 - 1


class SkeletonFormatError(ValueError):
    """A ``.skeleton`` file does not follow the NTU RGB-D format.

    The message names the file, the 1-based line number and what was expected.
    """


@dataclass(frozen=True)
class SampleName:
    """The parts of an NTU sample name ``SsssCcccPpppRrrrAaaa``."""

    setup: int
    camera: int
    performer: int
    replication: int
    action: int

    @classmethod
    def parse(cls, name: str) -> SampleName:
        """Parse a sample name or a file name starting with one; ValueError if it is not one.

        ``name`` may be a bare name (``S001C002P003R002A013``), a file name
        (``S001C002P003R002A013.skeleton``) or a path whose last component starts
        with the sample name.
        """
        base = re.split(r"[\\/]", name)[-1]
        match = _SAMPLE_PREFIX.match(base)
        if match is None:
            raise ValueError(
                f"{name!r} is not an NTU sample name: expected SsssCcccPpppRrrrAaaa "
                "(e.g. S001C002P003R002A013), optionally followed by an extension"
            )
        return cls(*(int(part) for part in match.groups()))

    def __str__(self) -> str:
        return (
            f"S{self.setup:03d}C{self.camera:03d}P{self.performer:03d}"
            f"R{self.replication:03d}A{self.action:03d}"
        )

    @property
    def action_id(self) -> str:
        """The action as ``"A001"``."""
        return f"A{self.action:03d}"


@dataclass
class Body:
    """One tracked body (one ``bodyID``) of a file, over the frames it appears in.

    ``frames`` (n,) int64: 0-based frame indices in which the body appears.
    ``joints`` (n, 25, 3) float64: camera-space x, y, z in metres.
    ``tracking`` (n, 25) int8: joint trackingState (0 not tracked, 1 inferred, 2 tracked).
    ``info`` (n, 9) float64 or None: the body line's fields after ``bodyID``
        (clipedEdges, handLeftConfidence, handLeftState, handRightConfidence,
        handRightState, isResticted, leanX, leanY, trackingState).
    ``joint_extra`` (n, 25, 8) float64 or None: depthX, depthY, colorX, colorY,
        orientationW, orientationX, orientationY, orientationZ.
    The reader always fills ``info`` and ``joint_extra``; code that only needs the
    geometry (preprocessing, tables) may leave them None.
    """

    body_id: int
    frames: np.ndarray
    joints: np.ndarray
    tracking: np.ndarray
    info: np.ndarray | None = None
    joint_extra: np.ndarray | None = None


@dataclass
class SkeletonFile:
    """A whole ``.skeleton`` file: its frame count and its bodies by first appearance."""

    n_frames: int
    bodies: list[Body]
