"""Generated motions as tables and files (:mod:`aepromp.generation.examples`)."""

from __future__ import annotations

import numpy as np

from aepromp.frames import bodies_by_sample
from aepromp.generation.examples import motion_frames
from generation_tables import T, waving


def test_generated_motion_as_a_frames_table_reads_back() -> None:
    motion = waving(3, 0.2, np.random.default_rng(4))
    bodies = bodies_by_sample(motion_frames(motion, "A007_generated"))
    assert sorted(bodies) == [f"A007_generated_{i:03d}" for i in range(3)]
    for i, (body,) in enumerate(bodies[f"A007_generated_{i:03d}"] for i in range(3)):
        np.testing.assert_allclose(body.joints.reshape(T, -1), motion[i], atol=1e-6)
        assert (body.tracking == 2).all() and list(body.frames) == list(range(T))
