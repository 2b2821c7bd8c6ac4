"""The seeds of the random streams and of the replicates (:mod:`aepromp.streams`)."""

from __future__ import annotations

import numpy as np

from aepromp.streams import replicate_seed, stream_seed


def test_every_generator_and_action_has_a_stream_of_its_own() -> None:
    # names with the same letters (A023, A032) or one split differently never share a stream
    seeds = {stream_seed(0, m, a) for m in ("lstm", "lstm_vae", "ls") for a in ("A023", "A032")}
    seeds |= {stream_seed(0, "tmA023"), stream_seed(0, "lstm", "tm")}
    assert len(seeds) == 8
    assert stream_seed(3, 23, 4) == np.random.SeedSequence([3, 23, 4]).generate_state(1)[0]


def test_stream_seeds_are_fixed_integers_that_every_key_changes() -> None:
    seed = stream_seed(0, "lstm", "A007", 4)
    assert isinstance(seed, int) and 0 <= seed < 2**32
    assert seed == stream_seed(0, "lstm", "A007", 4)
    others = {stream_seed(1, "lstm", "A007", 4), stream_seed(0, "rnn", "A007", 4),
              stream_seed(0, "lstm", "A038", 4), stream_seed(0, "lstm", "A007", 30)}  # fmt: skip
    assert seed not in others and len(others) == 4


def test_a_replicate_has_streams_of_its_own_and_none_keeps_the_config_seed() -> None:
    assert replicate_seed(7, None) == 7
    assert replicate_seed(7, 0) == stream_seed(7, "replicate", 0)
    per_replicate = {replicate_seed(7, r) for r in range(5)}
    assert len(per_replicate) == 5 and 7 not in per_replicate
    assert replicate_seed(8, 0) not in per_replicate
