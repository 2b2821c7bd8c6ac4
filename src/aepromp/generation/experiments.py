"""The tables of the generation steps (``aepromp evaluate-generation``): the quality of every
generator of one space over the generation seeds, its example motions, and the ``real`` row
that makes the numbers readable (one half of the real test motion measured against the
other, like every generator: the floor of the FID, the ceiling of the accuracy)."""

from __future__ import annotations

import logging
from collections.abc import Mapping
from typing import Any

import pandas as pd

from ..intervals import seed_interval
from ..spaces import Space
from ..split import motions_by_action
from ..streams import replicate_seed, stream_seed
from ..tables import GENERATION, GENERATION_EXAMPLES, GENERATION_PART
from .examples import example_rows
from .generators import Generator, generators
from .quality import Reference, quality_rows, real_halves

log = logging.getLogger(__name__)


def generation_references(
    classifier: Any,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    generation: Mapping,
    replicate: int,
) -> dict[int, Reference]:
    """Per generation seed of ``generation.seeds`` the reference half of the test motion
    in ``replicate`` (:func:`~aepromp.generation.quality.real_halves`, its halves drawn
    with :func:`aepromp.streams.replicate_seed`; ``split`` holds the replicate's
    demonstrations): the same for every generator of the replicate, so a job that
    measures several of its spaces computes it once."""
    return {seed: real_halves(classifier, trajectories, split, replicate_seed(seed, replicate))[0]
            for seed in generation["seeds"]}  # fmt: skip


def generation_tables(
    named: Mapping[str, Mapping[str, Generator]],
    space: str,
    replicate: int,
    classifier: Any,
    references: Mapping[int, Reference],
    generation: Mapping[str, Any],
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The quality rows of every generator of ``named`` (:func:`generators`) per generation
    seed of ``generation.seeds``, each against that seed's reference half of the test
    motion (``references`` of ``replicate``, :func:`generation_references`) with as many
    motions per action as the measured half, and its examples: the first
    ``generation.n_examples`` of the motions measured at the first seed. The rows' ``seed``
    is the replicate (the autoencoder's seed); the motions of a generation seed draw from
    the replicate's stream of it."""
    first = generation["seeds"][0]
    quality, examples = [], []
    for model, by_action in named.items():
        for seed in generation["seeds"]:
            reference, stream = references[seed], replicate_seed(seed, replicate)
            motion = {action: generate(reference.sizes[action], stream_seed(stream, model, action))
                      for action, generate in by_action.items()}  # fmt: skip
            rows = quality_rows(motion, classifier, reference, generation, stream)
            quality.append(rows.assign(model=model, space=space, seed=replicate,
                                       generation_seed=seed))  # fmt: skip
            if seed == first:
                examples += [example_rows(x[: generation["n_examples"]], model=model, space=space,
                                          seed=replicate, action=action)
                             for action, x in motion.items()]  # fmt: skip
    return (
        GENERATION_PART.conform(pd.concat(quality, ignore_index=True)),
        GENERATION_EXAMPLES.conform(pd.concat(examples, ignore_index=True)),
    )


def space_tables(
    space: Space,
    learned: Mapping[str, Any],
    replicate: int,
    classifier: Any,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
    references: Mapping[int, Reference],
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """:func:`generation_tables` of the generators of ``space`` (:func:`generators`): its
    ProMP and the LSTM-3LRs that ``learned`` (method -> trained baseline) has; against
    ``references`` (:func:`generation_references` of ``replicate``, whose demonstrations
    ``split`` holds)."""
    if not learned:
        log.info("%s: no LSTM-3LR generation (no trained baseline given; baselines.models"
                 " lists the spaces that have one)", space.name)  # fmt: skip
    named = generators(space, trajectories, split, promp, generation, learned)
    return generation_tables(named, space.name, replicate, classifier, references, generation)


def real_tables(
    classifier: Any,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    generation: Mapping,
    replicate: int,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The ``real`` rows of ``replicate`` (their ``seed``): per generation seed, the real
    test motion of one half of the test performers measured against the other half,
    exactly as the generators of the replicate are (:func:`generation_references`); and
    the first test motions as examples."""
    quality = []
    for seed in generation["seeds"]:
        stream = replicate_seed(seed, replicate)
        reference, measured = real_halves(classifier, trajectories, split, stream)
        rows = quality_rows(measured, classifier, reference, generation, stream)
        quality.append(rows.assign(model="real", space="real", seed=replicate,
                                   generation_seed=seed))  # fmt: skip
    test = motions_by_action(trajectories, split, "test")
    examples = [example_rows(x[: generation["n_examples"]], model="real", space="real",
                             seed=replicate, action=action)
                for action, x in test.items()]  # fmt: skip
    return (
        GENERATION_PART.conform(pd.concat(quality, ignore_index=True)),
        GENERATION_EXAMPLES.conform(pd.concat(examples, ignore_index=True)),
    )


def with_intervals(parts: pd.DataFrame) -> pd.DataFrame:
    """The ``generation`` table of the gathered job rows ``parts``: every row with the
    ``mean``, the 95 % interval (``ci_low``, ``ci_high``: :func:`aepromp.intervals.seed_interval`)
    and the number of values (``n_values``) of its generator, action and metric over the AE
    seeds x generation seeds."""
    keys = ["model", "space", "action", "metric"]
    summary = [
        (*key, values.mean(), *seed_interval(values.to_numpy()), len(values))
        for key, values in parts.groupby(keys, sort=False)["value"]
    ]
    columns = [*keys, "mean", "ci_low", "ci_high", "n_values"]
    return GENERATION.conform(parts.merge(pd.DataFrame(summary, columns=columns), on=keys,
                                          how="left", validate="many_to_one"))  # fmt: skip
