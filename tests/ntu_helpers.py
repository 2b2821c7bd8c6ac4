"""NTU RGB-D bodies of the tests: a release body id, a random body, a check of equal bodies."""

from __future__ import annotations

import numpy as np

from aepromp import ntu
from aepromp.ntu import Body

BODY_ID = 72057594037944734


def assert_same_bodies(expected: list[Body], actual: list[Body]) -> None:
    assert [b.body_id for b in actual] == [b.body_id for b in expected]
    for want, got in zip(expected, actual, strict=True):
        np.testing.assert_array_equal(got.frames, want.frames)
        np.testing.assert_array_equal(got.joints, want.joints)
        np.testing.assert_array_equal(got.tracking, want.tracking)
        np.testing.assert_array_equal(got.info, want.info)
        np.testing.assert_array_equal(got.joint_extra, want.joint_extra)


def body(body_id: int, frames: np.ndarray, seed: int = 0) -> ntu.Body:
    rng = np.random.default_rng(seed)
    n = len(frames)
    return ntu.Body(body_id, frames, rng.normal(size=(n, 25, 3)), rng.integers(0, 3, (n, 25)))
