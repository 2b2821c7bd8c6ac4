"""Reader of NTU RGB-D ``.skeleton`` files (layout: :mod:`aepromp.ntu.records`).

Reading is vectorised: the few count and body lines (about three per frame) are
walked in Python, while all joint lines of a file are converted by a single
:func:`numpy.loadtxt` call. Only when that fast path fails does a per-line pass run
to name the offending line in the :class:`SkeletonFormatError`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..skeleton import N_JOINTS
from .records import (
    BODY_FIELDS,
    INT64_MAX,
    JOINT_FIELDS,
    JOINT_STATES,
    MAX_BODIES,
    MAX_FRAMES,
    Body,
    SkeletonFile,
    SkeletonFormatError,
)

_N_BODY_TOKENS = 1 + len(BODY_FIELDS)
_N_JOINT_TOKENS = len(JOINT_FIELDS)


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
    if not 0 <= body_id <= INT64_MAX:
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
