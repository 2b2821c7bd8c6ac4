"""Tests of the NTU RGB-D ``.skeleton`` writer (:mod:`aepromp.ntu.writer`): what it writes reads
back identically, in the release's layout."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from aepromp.ntu import Body, SkeletonFile, read_skeleton, write_skeleton
from ntu_helpers import BODY_ID, assert_same_bodies


def random_body(rng: np.random.Generator, body_id: int, frames: list[int]) -> Body:
    """A body with full-precision float64 values over many magnitudes."""
    n = len(frames)
    scale = 10.0 ** rng.integers(-30, 30, (n, 25, 11))
    values = rng.standard_normal((n, 25, 11)) * scale
    info = np.column_stack(
        [rng.integers(0, 4, (n, 6)), rng.standard_normal((n, 2)), 2 * np.ones(n)]
    )
    return Body(
        body_id=body_id,
        frames=np.array(frames, dtype=np.int64),
        joints=values[:, :, :3],
        tracking=rng.integers(0, 3, (n, 25)).astype(np.int8),
        info=info,
        joint_extra=values[:, :, 3:],
    )


# --------------------------------------------------------------------------- writing


def test_round_trip_gives_identical_values(tmp_path: Path) -> None:
    rng = np.random.default_rng(1)
    bodies = [random_body(rng, BODY_ID, [0, 1, 2, 4, 5]), random_body(rng, BODY_ID + 1, [2, 3, 5])]
    bodies[0].joints[0, 0] = [5e-324, 1.7976931348623157e308, 0.1 + 0.2]
    skeleton = SkeletonFile(7, bodies)
    path = tmp_path / "S001C001P001R001A001.skeleton"
    write_skeleton(path, skeleton)
    back = read_skeleton(path)
    assert back.n_frames == 7
    assert_same_bodies(bodies, back.bodies)


def test_written_file_has_crlf_endings_and_the_release_token_layout(tmp_path: Path) -> None:
    rng = np.random.default_rng(2)
    bodies = [random_body(rng, BODY_ID, [0, 1, 3]), random_body(rng, BODY_ID + 1, [1, 2, 3])]
    path = tmp_path / "out.skeleton"
    write_skeleton(path, SkeletonFile(5, bodies))
    data = path.read_bytes()
    assert data.endswith(b"\r\n") and data.count(b"\n") == data.count(b"\r\n")
    lines = data.decode("ascii").split("\r\n")[:-1]
    bodies_per_frame = [1, 2, 1, 2, 0]
    assert len(lines) == 1 + sum(1 + 27 * n for n in bodies_per_frame)

    integer = re.compile(r"^\d+$")
    number = re.compile(r"^-?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$")
    assert lines[0] == "5"
    index = 1
    ids_per_frame = []
    for n_bodies in bodies_per_frame:
        assert lines[index] == str(n_bodies)
        index += 1
        ids_per_frame.append([])
        for _ in range(n_bodies):
            body = lines[index].split(" ")
            ids_per_frame[-1].append(int(body[0]))
            assert len(body) == 10
            assert all(integer.match(body[k]) for k in (0, 1, 2, 3, 4, 5, 6, 9)), body
            assert all(number.match(body[k]) for k in (7, 8)), body
            assert lines[index + 1] == "25"
            for joint in lines[index + 2 : index + 27]:
                tokens = joint.split(" ")
                assert len(tokens) == 12
                assert all(number.match(token) for token in tokens[:11]), tokens
                assert tokens[11] in {"0", "1", "2"}
            index += 27
    a, b = BODY_ID, BODY_ID + 1
    assert ids_per_frame == [[a], [a, b], [b], [a, b], []]  # bodies in the order of the list


def test_writer_fills_defaults_for_missing_info_and_extra(tmp_path: Path) -> None:
    joints = np.full((2, 25, 3), 1.5)
    tracking = np.full((2, 25), 2, dtype=np.int8)
    body = Body(BODY_ID, np.array([0, 2]), joints, tracking)
    path = tmp_path / "defaults.skeleton"
    write_skeleton(path, SkeletonFile(3, [body]))
    lines = path.read_text().splitlines()
    assert lines[2] == f"{BODY_ID} 0 0 0 0 0 0 0.0 0.0 2"
    assert lines[4] == "1.5 1.5 1.5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 2"
    (back,) = read_skeleton(path).bodies
    np.testing.assert_array_equal(back.frames, [0, 2])
    np.testing.assert_array_equal(back.joints, joints)
    np.testing.assert_array_equal(back.info, [[0, 0, 0, 0, 0, 0, 0, 0, 2]] * 2)
    np.testing.assert_array_equal(back.joint_extra, np.zeros((2, 25, 8)))


def _geometry_body(body_id: int, frames: list[int]) -> Body:
    n = len(frames)
    return Body(body_id, np.array(frames), np.ones((n, 25, 3)), np.full((n, 25), 2, np.int8))


def _with(body: Body, **changes: object) -> Body:
    return Body(**{**body.__dict__, **changes})


UNWRITABLE = {
    "joints not finite": (
        [_with(_geometry_body(1, [0]), joints=np.full((1, 25, 3), np.nan))],
        "not finite",
    ),
    "joints wrong shape": ([_with(_geometry_body(1, [0]), joints=np.ones((1, 24, 3)))], "shape"),
    "tracking state 3": (
        [_with(_geometry_body(1, [0]), tracking=np.full((1, 25), 3))],
        "tracking states",
    ),
    "fractional integer info": (
        [_with(_geometry_body(1, [0]), info=np.full((1, 9), 0.5))],
        "must be integers",
    ),
    "frame out of range": ([_geometry_body(1, [0, 3])], "frames must be distinct and in 0..2"),
    "repeated frame": ([_geometry_body(1, [1, 1])], "frames must be distinct"),
    "repeated bodyID": ([_geometry_body(1, [0]), _geometry_body(1, [1])], "distinct"),
    "seven bodies in a frame": ([_geometry_body(i, [1]) for i in range(7)], "at most 6"),
}


@pytest.mark.parametrize(("bodies", "expected"), UNWRITABLE.values(), ids=UNWRITABLE)
def test_writer_refuses_what_the_reader_would_reject(
    tmp_path: Path, bodies: list[Body], expected: str
) -> None:
    with pytest.raises(ValueError, match=expected):
        write_skeleton(tmp_path / "bad.skeleton", SkeletonFile(3, bodies))
