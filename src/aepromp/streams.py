"""Seeds of the random streams: one integer seed per purpose, and the replicates.

A replicate is one autoencoder seed of ``autoencoders.seeds`` (the unit of the claims,
:mod:`aepromp.claims.rule`). Besides the autoencoder's initialisation it varies what a
rerun with other seeds would change: the ProMP demonstrations
(:func:`aepromp.split.replicate_split`), the posterior sample streams of prediction and the
generation streams and test-performer halves (:func:`replicate_seed`), in every space, the
joint space's too.
"""

from __future__ import annotations

import numpy as np


def stream_seed(seed: int, *keys: int | str) -> int:
    """One integer seed for ``seed`` and ``keys`` (numbers, or names such as a model),
    independent of every other combination: a name enters as its length and UTF-8 bytes,
    so that different names never share a stream."""
    entropy = [seed]
    for key in keys:
        entropy += [key] if isinstance(key, int) else [len(key), *key.encode()]
    return int(np.random.SeedSequence(entropy).generate_state(1)[0])


def replicate_seed(seed: int, replicate: int | None) -> int:
    """The config seed ``seed`` (of the posterior samples, a generation seed) in replicate
    ``replicate``: ``seed`` itself without one (a step outside the replicates, such as the
    metric validation), else a stream of its own per replicate."""
    return seed if replicate is None else stream_seed(seed, "replicate", replicate)
