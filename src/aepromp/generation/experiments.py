"""The tables of the generation steps (``aepromp evaluate-generation``): the quality of every
generator of one space over the generation seeds, its example motions, and the ``real`` row
that makes the numbers readable (real test motion measured against real training motion:
the floor of the FID, the ceiling of the accuracy)."""

from __future__ import annotations

import logging
from collections.abc import Mapping
from typing import Any

import pandas as pd

from ..models.classifier import classifier_features
from ..spaces import Space, stream_seed
from ..split import motions_by_action
from ..tables import GENERATION, GENERATION_EXAMPLES
from .examples import example_rows
from .generators import Generator, generators
from .quality import quality_rows, real_reference

log = logging.getLogger(__name__)


def generation_tables(
    named: Mapping[str, Mapping[str, Generator]],
    space: str,
    ae_seed: int,
    classifier: Any,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    generation: Mapping[str, Any],
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The quality rows of every generator of ``named`` (:func:`generators`) over the
    ``generation.seeds`` (``generation.n_samples`` motions per action and seed), and its
    examples: the first ``generation.n_examples`` of the motions measured at the first
    seed."""
    real = real_reference(classifier, motions_by_action(trajectories, split, "train"),
                          motions_by_action(trajectories, split, "test"))  # fmt: skip
    first = generation["seeds"][0]
    quality, examples = [], []
    for model, by_action in named.items():
        for seed in generation["seeds"]:
            motion = {action: generate(generation["n_samples"], stream_seed(seed, model, action))
                      for action, generate in by_action.items()}  # fmt: skip
            rows = quality_rows(motion, real.features, classifier, real, generation, seed)
            quality.append(rows.assign(model=model, space=space, seed=ae_seed,
                                       generation_seed=seed))  # fmt: skip
            if seed == first:
                examples += [example_rows(x[: generation["n_examples"]], model=model, space=space,
                                          seed=ae_seed, action=action)
                             for action, x in motion.items()]  # fmt: skip
    return (
        GENERATION.conform(pd.concat(quality, ignore_index=True)),
        GENERATION_EXAMPLES.conform(pd.concat(examples, ignore_index=True)),
    )


def space_tables(
    space: Space,
    learned: Mapping[str, Any],
    ae_seed: int,
    classifier: Any,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """:func:`generation_tables` of the generators of ``space`` (:func:`generators`): its
    ProMP and, if ``learned`` (method -> trained baseline) has one, its LSTM-3LR."""
    lstm3lr = learned.get("lstm3lr")
    if lstm3lr is None:
        log.info("%s: no LSTM-3LR generation (no trained baseline given; baselines.models"
                 " lists the spaces that have one)", space.name)  # fmt: skip
    named = generators(space, trajectories, split, promp, generation, lstm3lr)
    return generation_tables(named, space.name, ae_seed, classifier, trajectories, split,
                             generation)  # fmt: skip


def real_tables(
    classifier: Any, trajectories: pd.DataFrame, split: pd.DataFrame, generation: Mapping
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The ``real`` row: real test motion measured against real training motion (its
    features stand where the real test features stand for a generator), per generation
    seed (the pairs of diversity and multimodality); and the first test motions as
    examples."""
    train = motions_by_action(trajectories, split, "train")
    test = motions_by_action(trajectories, split, "test")
    real = real_reference(classifier, train, test)
    against = {action: classifier_features(classifier, x) for action, x in train.items()}
    quality = [
        quality_rows(test, against, classifier, real, generation, seed).assign(
            model="real", space="real", seed=0, generation_seed=seed)
        for seed in generation["seeds"]
    ]  # fmt: skip
    examples = [example_rows(x[: generation["n_examples"]], model="real", space="real", seed=0,
                             action=action) for action, x in test.items()]  # fmt: skip
    return (
        GENERATION.conform(pd.concat(quality, ignore_index=True)),
        GENERATION_EXAMPLES.conform(pd.concat(examples, ignore_index=True)),
    )
