"""Tests of the records of a ``.skeleton`` file (:mod:`aepromp.ntu.records`): the sample name
and the format error."""

from __future__ import annotations

import re

import pytest

from aepromp.ntu import SampleName, SkeletonFormatError


def test_format_error_is_a_value_error() -> None:
    assert issubclass(SkeletonFormatError, ValueError)


# --------------------------------------------------------------------------- sample names


@pytest.mark.parametrize(
    "text",
    [
        "S001C002P003R002A013",
        "S001C002P003R002A013.skeleton",
        "/data/nturgb+d_skeletons/S001C002P003R002A013.skeleton",
        r"D:\ntu\S001C002P003R002A013_rgb.avi",
    ],
)
def test_sample_name_parse(text: str) -> None:
    name = SampleName.parse(text)
    assert name == SampleName(setup=1, camera=2, performer=3, replication=2, action=13)
    assert str(name) == "S001C002P003R002A013"
    assert name.action_id == "A013"


def test_sample_name_str_round_trip() -> None:
    name = SampleName(17, 3, 40, 1, 120)
    assert str(name) == "S017C003P040R001A120" and len(str(name)) == 20
    assert SampleName.parse(str(name)) == name


@pytest.mark.parametrize(
    "text", ["S01C002P003R002A013", "S001C002P003R002A0134", "xS001C002P003R002A013", "a.skeleton"]
)
def test_sample_name_rejects_other_strings(text: str) -> None:
    with pytest.raises(ValueError, match=re.escape(repr(text))) as caught:
        SampleName.parse(text)
    assert "SsssCcccPpppRrrrAaaa" in str(caught.value)
