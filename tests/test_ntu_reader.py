"""Tests of the NTU RGB-D ``.skeleton`` reader (:mod:`aepromp.ntu.reader`)."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from aepromp.ntu import (
    SkeletonFormatError,
    parse_skeleton,
    read_skeleton,
)
from ntu_helpers import BODY_ID, assert_same_bodies

FIRST_JOINT = "0.2134554 0.1726582 3.785112 256.7226 199.7457 1142.547 519.8765 -0.2324982 0.0186426 0.9725536 -0.00127 2"  # noqa: E501


def joint_line(j: int, frame: int) -> str:
    """Joint ``j`` of ``frame`` in the release's token layout, with values encoding j and frame."""
    if j == 0 and frame == 0:
        return FIRST_JOINT
    return (
        f"0.{j:02d}{frame} -0.{j:02d}{frame} 3.{j:02d}{frame} 1 2 3 4 0.5 0.25 -0.5 0.125 {j % 3}"
    )


def body_lines(frame: int, body_id: int = BODY_ID) -> list[str]:
    """Body line, joint count and 25 joint lines of one body in one frame."""
    body = f"{body_id} 0 1 1 1 0 0 0.02405984 0.2302306 2"
    return [body, "25"] + [joint_line(j, frame) for j in range(25)]


def valid_lines() -> list[str]:
    """A 2-frame, 1-body file; lines 5-29 and 33-57 (1-based) are the joint lines."""
    return ["2", "1", *body_lines(0), "1", *body_lines(1)]


def crlf(lines: list[str]) -> str:
    return "\r\n".join(lines) + "\r\n"


# --------------------------------------------------------------------------- reading


def test_parses_file_in_the_release_format() -> None:
    skeleton = parse_skeleton(crlf(valid_lines()).encode())
    assert skeleton.n_frames == 2
    (body,) = skeleton.bodies
    assert body.body_id == BODY_ID
    np.testing.assert_array_equal(body.frames, [0, 1])
    assert body.frames.dtype == np.int64
    assert body.joints.shape == (2, 25, 3) and body.joints.dtype == np.float64
    assert body.tracking.shape == (2, 25) and body.tracking.dtype == np.int8
    assert body.info.shape == (2, 9) and body.joint_extra.shape == (2, 25, 8)
    np.testing.assert_array_equal(body.joints[0, 0], [0.2134554, 0.1726582, 3.785112])
    np.testing.assert_array_equal(
        body.joint_extra[0, 0],
        [256.7226, 199.7457, 1142.547, 519.8765, -0.2324982, 0.0186426, 0.9725536, -0.00127],
    )
    np.testing.assert_array_equal(body.joints[1, 7], [0.071, -0.071, 3.071])
    np.testing.assert_array_equal(body.joint_extra[1, 7], [1, 2, 3, 4, 0.5, 0.25, -0.5, 0.125])
    np.testing.assert_array_equal(body.tracking[1], [j % 3 for j in range(25)])
    np.testing.assert_array_equal(body.info[0], [0, 1, 1, 1, 0, 0, 0.02405984, 0.2302306, 2])


def test_crlf_lf_str_and_bytes_parse_the_same() -> None:
    lines = valid_lines()
    variants = [crlf(lines), "\n".join(lines) + "\n", "\n".join(lines), crlf(lines).encode()]
    parsed = [parse_skeleton(text) for text in variants]
    for other in parsed[1:]:
        assert other.n_frames == parsed[0].n_frames
        assert_same_bodies(parsed[0].bodies, other.bodies)


def test_trailing_blank_lines_and_whitespace_are_accepted() -> None:
    plain = parse_skeleton(crlf(valid_lines()))
    padded = parse_skeleton(crlf(valid_lines()) + "\r\n  \t\r\n\r\n   ")
    assert_same_bodies(plain.bodies, padded.bodies)


def test_body_ids_are_parsed_as_exact_64_bit_integers() -> None:
    other = BODY_ID + 1
    assert float(other) == float(BODY_ID)  # a float parse would merge the two bodies
    lines = ["1", "2", *body_lines(0, BODY_ID), *body_lines(0, other)]
    skeleton = parse_skeleton(crlf(lines))
    assert [body.body_id for body in skeleton.bodies] == [BODY_ID, other]


def test_bodies_in_order_of_first_appearance_and_frames_without_bodies() -> None:
    a, b = BODY_ID, BODY_ID + 1
    frames = [[], [b], [a, b], [], [a]]
    lines = [str(len(frames))]
    for index, ids in enumerate(frames):
        lines.append(str(len(ids)))
        for body_id in ids:
            lines.extend(body_lines(index, body_id))
    skeleton = parse_skeleton(crlf(lines))
    assert skeleton.n_frames == 5
    assert [body.body_id for body in skeleton.bodies] == [b, a]
    first, second = skeleton.bodies
    np.testing.assert_array_equal(first.frames, [1, 2])
    np.testing.assert_array_equal(second.frames, [2, 4])
    np.testing.assert_array_equal(second.joints[:, 3, 0], [0.032, 0.034])
    np.testing.assert_array_equal(first.joints[:, 3, 0], [0.031, 0.032])


def test_file_of_frames_without_bodies() -> None:
    skeleton = parse_skeleton("3\r\n0\r\n0\r\n0\r\n")
    assert skeleton.n_frames == 3 and skeleton.bodies == []


def test_read_skeleton_reads_a_file(tmp_path: Path) -> None:
    path = tmp_path / "S001C002P003R002A013.skeleton"
    path.write_bytes(crlf(valid_lines()).encode())
    assert_same_bodies(parse_skeleton(crlf(valid_lines())).bodies, read_skeleton(path).bodies)


# --------------------------------------------------------------------------- malformed input


def replace(index: int, text: str) -> Callable[[list[str]], list[str]]:
    """A mutation putting ``text`` at the 0-based line ``index``."""
    return lambda lines: lines[:index] + [text] + lines[index + 1 :]


def truncate(n_lines: int) -> Callable[[list[str]], list[str]]:
    """A mutation keeping the first ``n_lines`` lines."""
    return lambda lines: lines[:n_lines]


def edit_joint(index: int, field: int, token: str) -> Callable[[list[str]], list[str]]:
    """A mutation setting field ``field`` of the joint line at 0-based line ``index``."""

    def mutate(lines: list[str]) -> list[str]:
        tokens = lines[index].split()
        tokens[field] = token
        return replace(index, " ".join(tokens))(lines)

    return mutate


MALFORMED = {
    "empty": (lambda lines: [], 1, "empty file, expected the frame count"),
    "only blank lines": (lambda lines: ["", "  ", ""], 1, "empty file"),
    "frame count not a number": (replace(0, "two"), 1, "expected the frame count (an integer)"),
    "negative frame count": (replace(0, "-1"), 1, "frame count between 0 and 100000, got -1"),
    "absurd frame count": (replace(0, "100001"), 1, "between 0 and 100000, got 100001"),
    "negative body count": (replace(29, "-2"), 30, "body count of frame 2 of 2 between 0 and 6"),
    "seven bodies": (replace(1, "7"), 2, "body count of frame 1 of 2 between 0 and 6, got 7"),
    "body count not a number": (replace(1, "1.5"), 2, "body count of frame 1 of 2 (an integer)"),
    "truncated before frame": (truncate(29), 30, "end of file, expected the body count of frame 2"),
    "truncated before body": (truncate(30), 31, "end of file, expected the body line of body 1"),
    "truncated before joint count": (truncate(31), 32, "end of file, expected the joint count"),
    "truncated in joints": (truncate(40), 41, "end of file, expected joint line 9 of 25"),
    "joint count 24": (replace(3, "24"), 4, "expected the joint count 25 of body 1 in frame 1"),
    "joint count 26": (replace(31, "26"), 32, "joint count 25 of body 1 in frame 2 of 2, got 26"),
    "joint count not a number": (replace(3, "x"), 4, "joint count 25 of body 1 in frame 1 of 2"),
    "body line 9 fields": (
        replace(2, f"{BODY_ID} 0 1 1 1 0 0 0.02 2"),
        3,
        "expected 10 fields on the body line of body 1 of 1 in frame 1 of 2",
    ),
    "body line 11 fields": (
        replace(30, f"{BODY_ID} 0 1 1 1 0 0 0.02 0.2 2 5"),
        31,
        "expected 10 fields on the body line",
    ),
    "bodyID not an integer": (
        replace(2, "7.2e16 0 1 1 1 0 0 0.02 0.2 2"),
        3,
        "expected an integer bodyID, got '7.2e16'",
    ),
    "negative bodyID": (
        replace(2, "-5 0 1 1 1 0 0 0.02 0.2 2"),
        3,
        "expected a bodyID between 0 and 2**63-1, got -5",
    ),
    "info not a number": (
        replace(2, f"{BODY_ID} 0 1 1 1 0 0 abc 0.2 2"),
        3,
        "expected a number for leanX, got 'abc'",
    ),
    "info not finite": (
        replace(30, f"{BODY_ID} 0 1 1 1 0 0 0.1 inf 2"),
        31,
        "expected a finite number for leanY, got 'inf'",
    ),
    "joint line 11 fields": (
        replace(9, FIRST_JOINT.rsplit(" ", 1)[0]),
        10,
        "expected 12 fields on a joint line",
    ),
    "joint line 13 fields": (replace(40, FIRST_JOINT + " 1"), 41, "12 fields on a joint line"),
    "blank joint line": (replace(45, ""), 46, "expected 12 fields on a joint line"),
    "joint token not a number": (
        edit_joint(6, 4, "1.2.3"),
        7,
        "expected a number on a joint line, got '1.2.3'",
    ),
    "joint x NaN": (edit_joint(4, 0, "nan"), 5, "finite number for joint x, got 'nan'"),
    "joint depthY inf": (edit_joint(50, 4, "-inf"), 51, "finite number for joint depthY"),
    "joint orientationZ NaN": (edit_joint(56, 10, "NaN"), 57, "joint orientationZ, got 'NaN'"),
    "joint trackingState 3": (edit_joint(20, 11, "3"), 21, "joint trackingState 0, 1 or 2"),
    "repeated bodyID in a frame": (
        lambda lines: ["1", "2", *body_lines(0), *body_lines(0)],
        30,
        f"expected distinct bodyIDs in frame 1 of 1, {BODY_ID} repeats",
    ),
    "content after the last frame": (
        lambda lines: [*lines, "", "1"],
        59,
        "expected the end of the file after the 2 announced frames, got '1'",
    ),
    "frame count too small": (
        replace(0, "1"),
        30,
        "expected the end of the file after the 1 announced frames",
    ),
    "first error wins": (
        lambda lines: edit_joint(7, 2, "z")(lines)[:40],
        8,
        "expected a number on a joint line, got 'z'",
    ),
}


@pytest.mark.parametrize(("mutate", "line", "expected"), MALFORMED.values(), ids=MALFORMED)
@pytest.mark.parametrize("eol", ["\r\n", "\n"], ids=["crlf", "lf"])
def test_malformed_input_names_source_line_and_expectation(
    mutate: Callable[[list[str]], list[str]], line: int, expected: str, eol: str
) -> None:
    text = eol.join(mutate(valid_lines())) + eol
    with pytest.raises(SkeletonFormatError) as caught:
        parse_skeleton(text, source="S001C002P003R002A013.skeleton")
    message = str(caught.value)
    assert message.startswith(f"S001C002P003R002A013.skeleton, line {line}: "), message
    assert expected in message


def test_read_skeleton_errors_name_the_file(tmp_path: Path) -> None:
    path = tmp_path / "S017C003P020R002A060.skeleton"
    path.write_bytes(crlf(replace(3, "24")(valid_lines())).encode())
    with pytest.raises(SkeletonFormatError, match=re.escape(f"{path}, line 4: expected")):
        read_skeleton(path)
