"""Reader and writer of NTU RGB-D ``.skeleton`` files.

INTERFACE DRAFT: the dataclasses and signatures below are the contract; the
bodies are being implemented.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

SAMPLE_NAME = re.compile(r"S(\d{3})C(\d{3})P(\d{3})R(\d{3})A(\d{3})")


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
        """Parse a sample name or a file name starting with one; ValueError if it is not one."""
        raise NotImplementedError

    def __str__(self) -> str:
        raise NotImplementedError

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


def parse_skeleton(text: str | bytes, source: str = "<string>") -> SkeletonFile:
    """Parse the text of a ``.skeleton`` file; errors name ``source`` and the line."""
    raise NotImplementedError


def read_skeleton(path: str | Path) -> SkeletonFile:
    """Read one ``.skeleton`` file (CRLF or LF line endings)."""
    raise NotImplementedError


def write_skeleton(path: str | Path, skeleton: SkeletonFile) -> None:
    """Write ``skeleton`` in the release's token layout with CRLF line endings."""
    raise NotImplementedError
