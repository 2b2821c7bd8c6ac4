"""The random streams of the generator.

Every draw comes from a generator seeded by the data set seed, a tag naming the stream and
the parts of the sample name that the drawn quantity depends on, so that a file is the same
whatever else is generated and however many workers run. The tags lie above any id, so that
no stream repeats another's seed words.
"""

from __future__ import annotations

import numpy as np

from ..ntu import SampleName

PERFORMER_STREAM = 1_000_001
SETUP_STREAM = 1_000_002
CAMERA_STREAM = 1_000_003
PERFORMANCE_STREAM = 1_000_004
FAULT_STREAM = 1_000_005
KEEP_STREAM = 1_000_006
TRUNCATE_STREAM = 1_000_007


def sample_rng(name: SampleName, *tags: int, seed: int) -> np.random.Generator:
    """The generator of one sample (and of one of its ``tags`` streams)."""
    parts = [name.setup, name.camera, name.performer, name.replication, name.action]
    return np.random.default_rng([seed, *tags, *parts])
