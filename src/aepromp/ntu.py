"""Reader and writer of NTU RGB-D ``.skeleton`` files.

The layout follows the release's official MATLAB reader ``read_skeleton_file.m``:
the frame count; per frame a body count; per body a line of 10 fields (``bodyID``
and the 9 :data:`BODY_FIELDS`), the joint count (25) and 25 joint lines of the 12
:data:`JOINT_FIELDS`. Release files use CRLF line endings; LF is read as well.

Reading is vectorised: the few count and body lines (about three per frame) are
walked in Python, while all joint lines of a file are converted by a single
:func:`numpy.loadtxt` call. Only when that fast path fails does a per-line pass run
to name the offending line in the :class:`SkeletonFormatError`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .skeleton import N_JOINTS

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

_INT64_MAX = 2**63 - 1
_DEFAULT_INFO = np.array([0, 0, 0, 0, 0, 0, 0.0, 0.0, 2], dtype=np.float64)
_N_BODY_TOKENS = 1 + len(BODY_FIELDS)
_N_JOINT_TOKENS = len(JOINT_FIELDS)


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


# --------------------------------------------------------------------------- reading


@dataclass
class _Track:
    """What the walk over the count and body lines gathers for one bodyID."""

    frames: list[int] = field(default_factory=list)
    blocks: list[int] = field(default_factory=list)  # indices into the joint blocks
    info: list[list[float]] = field(default_factory=list)


@dataclass
class _Layout:
    """The structure of a file: its frame count, bodies and where their joint lines are."""

    n_frames: int = 0
    tracks: dict[int, _Track] = field(default_factory=dict)
    joint_starts: list[int] = field(default_factory=list)  # 0-based line of each block

    def add(self, body_id: int, frame: int, info: list[float], joint_start: int) -> None:
        """Record an appearance of ``body_id`` whose joint lines start at ``joint_start``."""
        track = self.tracks.setdefault(body_id, _Track())
        track.frames.append(frame)
        track.blocks.append(len(self.joint_starts))
        track.info.append(info)
        self.joint_starts.append(joint_start)


def _error(source: str, index: int, message: str) -> SkeletonFormatError:
    """A format error at the 0-based line ``index`` of ``source``."""
    return SkeletonFormatError(f"{source}, line {index + 1}: {message}")


def _end_of_file(source: str, index: int, expected: str) -> SkeletonFormatError:
    return _error(source, index, f"unexpected end of file, expected {expected}")


def _read_int(lines: list[str], index: int, end: int, source: str, what: str) -> int:
    """The integer on line ``index`` (``what`` describes it for the error message)."""
    if index >= end:
        raise _end_of_file(source, index, what)
    text = lines[index].strip()
    try:
        return int(text)
    except ValueError:
        raise _error(source, index, f"expected {what} (an integer), got {text!r}") from None


def _read_count(
    lines: list[str], index: int, end: int, source: str, what: str, maximum: int
) -> int:
    """The integer count on line ``index``, checked to lie in ``0..maximum``."""
    count = _read_int(lines, index, end, source, what)
    if not 0 <= count <= maximum:
        raise _error(source, index, f"expected {what} between 0 and {maximum}, got {count}")
    return count


def _read_body_line(
    lines: list[str], index: int, end: int, source: str, what: str
) -> tuple[int, list[float]]:
    """The bodyID and the 9 info values of the body line ``index``."""
    if index >= end:
        raise _end_of_file(source, index, what)
    tokens = lines[index].split()
    if len(tokens) != _N_BODY_TOKENS:
        raise _error(
            source,
            index,
            f"expected {_N_BODY_TOKENS} fields on {what} (bodyID {' '.join(BODY_FIELDS)}), "
            f"got {len(tokens)}",
        )
    try:
        body_id = int(tokens[0])
    except ValueError:
        raise _error(source, index, f"expected an integer bodyID, got {tokens[0]!r}") from None
    if not 0 <= body_id <= _INT64_MAX:
        raise _error(source, index, f"expected a bodyID between 0 and 2**63-1, got {body_id}")
    info = []
    for name, token in zip(BODY_FIELDS, tokens[1:], strict=True):
        try:
            value = float(token)
        except ValueError:
            raise _error(source, index, f"expected a number for {name}, got {token!r}") from None
        if not math.isfinite(value):
            raise _error(source, index, f"expected a finite number for {name}, got {token!r}")
        info.append(value)
    return body_id, info


def _walk(lines: list[str], end: int, source: str, layout: _Layout) -> None:
    """Check the structure of ``lines[:end]``, gathering it into ``layout`` as it goes.

    Joint lines are only located here; their values are converted afterwards.
    """
    layout.n_frames = _read_count(lines, 0, end, source, "the frame count", MAX_FRAMES)
    index = 1
    for frame in range(layout.n_frames):
        index = _walk_frame(lines, index, end, source, layout, frame)
    if index < end:
        extra = next(i for i in range(index, end) if lines[i].strip())
        raise _error(
            source,
            extra,
            f"expected the end of the file after the {layout.n_frames} announced frames, "
            f"got {lines[extra].strip()[:40]!r}",
        )


def _walk_frame(
    lines: list[str], index: int, end: int, source: str, layout: _Layout, frame: int
) -> int:
    """Walk the frame whose body count is on line ``index``; returns the line after it."""
    where = f"frame {frame + 1} of {layout.n_frames}"
    n_bodies = _read_count(lines, index, end, source, f"the body count of {where}", MAX_BODIES)
    index += 1
    seen: set[int] = set()
    for body in range(n_bodies):
        what = f"the body line of body {body + 1} of {n_bodies} in {where}"
        body_id, info = _read_body_line(lines, index, end, source, what)
        if body_id in seen:
            raise _error(source, index, f"expected distinct bodyIDs in {where}, {body_id} repeats")
        seen.add(body_id)
        index += 1
        what = f"the joint count {N_JOINTS} of body {body + 1} in {where}"
        n_joints = _read_int(lines, index, end, source, what)
        if n_joints != N_JOINTS:
            raise _error(source, index, f"expected {what}, got {n_joints}")
        index += 1
        if index + N_JOINTS > end:
            missing = f"joint line {end - index + 1} of {N_JOINTS} of body {body + 1} in {where}"
            raise _end_of_file(source, end, missing)
        layout.add(body_id, frame, info, index)
        index += N_JOINTS
    return index


def _parse_floats(lines: list[str]) -> np.ndarray:
    """Whitespace-separated numbers, one row per (non-blank) line; ValueError if not numbers."""
    return np.loadtxt(lines, dtype=np.float64, comments=None, ndmin=2)


def _is_number(token: str) -> bool:
    try:
        _parse_floats([token])
    except ValueError:
        return False
    return True


def _joint_lines(lines: list[str], starts: list[int]) -> list[str]:
    return [lines[start + j] for start in starts for j in range(N_JOINTS)]


def _joint_values_fast(lines: list[str], starts: list[int]) -> np.ndarray | None:
    """All joint rows (n_blocks * 25, 12) in one call, or None if any row is not valid."""
    if not starts:
        return np.empty((0, _N_JOINT_TOKENS))
    joint_lines = _joint_lines(lines, starts)
    try:
        values = _parse_floats(joint_lines)
    except ValueError:
        return None
    if values.shape != (len(joint_lines), _N_JOINT_TOKENS):  # blank lines are skipped
        return None
    if not (np.isfinite(values).all() and np.isin(values[:, -1], JOINT_STATES).all()):
        return None
    return values


def _joint_row(line: str, index: int, source: str) -> np.ndarray:
    """The 12 values of one joint line, or the error naming what is wrong with it."""
    tokens = line.split()
    if len(tokens) != _N_JOINT_TOKENS:
        raise _error(
            source,
            index,
            f"expected {_N_JOINT_TOKENS} fields on a joint line ({' '.join(JOINT_FIELDS)}), "
            f"got {len(tokens)}",
        )
    try:
        row = _parse_floats([line])[0]
    except ValueError:
        bad = next((token for token in tokens if not _is_number(token)), line.strip())
        raise _error(source, index, f"expected a number on a joint line, got {bad!r}") from None
    for name, token, value in zip(JOINT_FIELDS, tokens, row, strict=True):
        if not math.isfinite(value):
            raise _error(source, index, f"expected a finite number for joint {name}, got {token!r}")
    if row[-1] not in JOINT_STATES:
        raise _error(source, index, f"expected a joint trackingState 0, 1 or 2, got {tokens[-1]!r}")
    return row


def _joint_values_slow(lines: list[str], starts: list[int], source: str) -> np.ndarray:
    """All joint rows, line by line; raises at the first line that is not valid."""
    rows = [
        _joint_row(lines[start + j], start + j, source) for start in starts for j in range(N_JOINTS)
    ]
    return np.array(rows, dtype=np.float64).reshape(-1, _N_JOINT_TOKENS)


def _joint_values(lines: list[str], starts: list[int], source: str) -> np.ndarray:
    """The joint rows of every block as (n_blocks, 25, 12)."""
    values = _joint_values_fast(lines, starts)
    if values is None:
        values = _joint_values_slow(lines, starts, source)
    return values.reshape(-1, N_JOINTS, _N_JOINT_TOKENS)


def _bodies(layout: _Layout, values: np.ndarray) -> list[Body]:
    bodies = []
    for body_id, track in layout.tracks.items():
        block = values[track.blocks]
        bodies.append(
            Body(
                body_id=body_id,
                frames=np.array(track.frames, dtype=np.int64),
                joints=np.ascontiguousarray(block[:, :, :3]),
                tracking=block[:, :, -1].astype(np.int8),
                info=np.array(track.info, dtype=np.float64),
                joint_extra=np.ascontiguousarray(block[:, :, 3:-1]),
            )
        )
    return bodies


def parse_skeleton(text: str | bytes, source: str = "<string>") -> SkeletonFile:
    """Parse the text of a ``.skeleton`` file; errors name ``source`` and the line."""
    if isinstance(text, bytes):
        text = text.decode("latin-1")
    lines = text.split("\n")
    end = len(lines)
    while end and not lines[end - 1].strip():
        end -= 1
    if not end:
        raise _error(source, 0, "empty file, expected the frame count")
    layout = _Layout()
    try:
        _walk(lines, end, source, layout)
    except SkeletonFormatError:
        _joint_values(lines, layout.joint_starts, source)  # a bad joint line before it wins
        raise
    values = _joint_values(lines, layout.joint_starts, source)
    return SkeletonFile(layout.n_frames, _bodies(layout, values))


def read_skeleton(path: str | Path) -> SkeletonFile:
    """Read one ``.skeleton`` file (CRLF or LF line endings)."""
    return parse_skeleton(Path(path).read_bytes(), source=str(path))


# --------------------------------------------------------------------------- writing


def _checked(array: np.ndarray, shape: tuple[int, ...], name: str, body_id: int) -> np.ndarray:
    """``array`` as float64 of ``shape`` with finite values; ValueError otherwise."""
    values = np.asarray(array, dtype=np.float64)
    if values.shape != shape:
        raise ValueError(f"body {body_id}: {name} has shape {values.shape}, expected {shape}")
    if not np.isfinite(values).all():
        raise ValueError(f"body {body_id}: {name} has values that are not finite")
    return values


def _checked_frames(body: Body, n_frames: int) -> np.ndarray:
    """``body.frames`` as int64, checked to be distinct frames of ``0..n_frames-1``."""
    frames = np.asarray(body.frames, dtype=np.int64)
    n = len(frames)
    in_range = n == 0 or (frames.min() >= 0 and frames.max() < n_frames)
    if frames.ndim != 1 or len(np.unique(frames)) != n or not in_range:
        raise ValueError(f"body {body.body_id}: frames must be distinct and in 0..{n_frames - 1}")
    return frames


def _checked_info(body: Body, n: int) -> np.ndarray:
    """``body.info`` (or the defaults), checked to hold integers where the release does."""
    info = np.tile(_DEFAULT_INFO, (n, 1)) if body.info is None else body.info
    info = _checked(info, (n, len(BODY_FIELDS)), "info", body.body_id)
    integers = info[:, INTEGER_INFO_COLUMNS]
    if not (integers == np.round(integers)).all():
        raise ValueError(
            f"body {body.body_id}: info columns {INTEGER_INFO_COLUMNS} must be integers"
        )
    return info


def _format_appearance(
    body_id: int, info: list[float], floats: list[list[float]], states: list[int]
) -> str:
    """Body line, joint count and joint lines of one body in one frame (CRLF, no final one)."""
    body_line = " ".join(
        [str(body_id)]
        + [str(int(value)) for value in info[:6]]
        + [repr(info[6]), repr(info[7]), str(int(info[8]))]
    )
    joint_lines = [
        " ".join(map(repr, values)) + f" {state}"
        for values, state in zip(floats, states, strict=True)
    ]
    return "\r\n".join([body_line, str(N_JOINTS), *joint_lines])


def _body_blocks(body: Body, n_frames: int) -> dict[int, str]:
    """The text of ``body`` in each of its frames; ValueError if it cannot be written."""
    if not 0 <= body.body_id <= _INT64_MAX:
        raise ValueError(f"body {body.body_id}: bodyID must be in 0..2**63-1")
    frames = _checked_frames(body, n_frames)
    n = len(frames)
    joints = _checked(body.joints, (n, N_JOINTS, 3), "joints", body.body_id)
    tracking = _checked(body.tracking, (n, N_JOINTS), "tracking", body.body_id)
    if not np.isin(tracking, JOINT_STATES).all():
        raise ValueError(f"body {body.body_id}: tracking states must be 0, 1 or 2")
    info = _checked_info(body, n)
    extra = np.zeros((n, N_JOINTS, 8)) if body.joint_extra is None else body.joint_extra
    extra = _checked(extra, (n, N_JOINTS, 8), "joint_extra", body.body_id)
    appearances = zip(
        info.tolist(),
        np.concatenate([joints, extra], axis=2).tolist(),
        tracking.astype(np.int64).tolist(),
        strict=True,
    )
    return {
        frame: _format_appearance(body.body_id, *appearance)
        for frame, appearance in zip(frames.tolist(), appearances, strict=True)
    }


def _format_skeleton(skeleton: SkeletonFile) -> str:
    """The text of ``skeleton`` in the release's layout, CRLF line endings."""
    n_frames = skeleton.n_frames
    if not 0 <= n_frames <= MAX_FRAMES:
        raise ValueError(f"n_frames must be in 0..{MAX_FRAMES}, got {n_frames}")
    ids = [body.body_id for body in skeleton.bodies]
    if len(set(ids)) != len(ids):
        raise ValueError(f"bodyIDs must be distinct, got {ids}")
    per_frame: list[list[str]] = [[] for _ in range(n_frames)]
    for body in skeleton.bodies:
        for frame, block in _body_blocks(body, n_frames).items():
            per_frame[frame].append(block)
    out = [str(n_frames)]
    for frame, blocks in enumerate(per_frame):
        if len(blocks) > MAX_BODIES:
            raise ValueError(f"frame {frame} has {len(blocks)} bodies, at most {MAX_BODIES}")
        out.append(str(len(blocks)))
        out.extend(blocks)
    return "\r\n".join(out) + "\r\n"


def write_skeleton(path: str | Path, skeleton: SkeletonFile) -> None:
    """Write ``skeleton`` in the release's token layout with CRLF line endings.

    Floats are written in their shortest exact form (``repr``), so reading the file
    gives back the same float64 values; ``info`` and ``joint_extra`` of None are
    written as zeros (body trackingState 2). ValueError if ``skeleton`` cannot be
    written as a file the reader accepts (shapes, non-finite values, frames out of
    range, repeated bodyIDs, more than 6 bodies in a frame).
    """
    Path(path).write_bytes(_format_skeleton(skeleton).encode("ascii"))
