"""Prediction and generation timing (thesis figures 4.8 and 4.18), timed with
:mod:`aepromp.stopwatch`: medians of one-thread calls, one at a time and batched (per item).

Prediction is timed like for like: every method encodes the observed frames, predicts and
decodes. The ProMP's "full" path conditions on the observed frames and then samples (what
the thesis timed, section 4.4), the baselines roll out; the ProMP's "cached" path is our
precomputed affine map of the posterior mean. Every predictor of every space (and every
generator) is timed side by side with the others (:func:`aepromp.stopwatch.interleaved_medians`),
so that their ratios, which the claims read, do not drift with the machine's load.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd
import torch

from . import reference
from .frames import trajectory_tensor
from .generation.generators import Generator, generators
from .prediction.cases import action_batches, observed_frames
from .prediction.predictors import (
    VELOCITY_BASELINES,
    Predictor,
    check_prediction_baselines,
    learned_predictor,
    primitive_predictor,
    primitive_sampler,
    rollout_predictor,
)
from .prediction.protocol import predict
from .primitives import PRIMITIVES, run_settings
from .promp import ProMP
from .spaces import Space
from .stopwatch import K, time_calls
from .streams import stream_seed
from .tables import GENERATION_TIMING, PREDICTION_TIMING

# ---------------------------------------------------------------- prediction (figure 4.8)


def time_predictions(
    predictors: Mapping[K, tuple[Space, Predictor, int]],
    trajectories: np.ndarray,
    *,
    warmup: int,
    repeats: int,
    batched: bool = True,
) -> dict[K, list[dict[str, object]]]:
    """Seconds per trajectory to predict ``trajectories`` ``(B, T, 75)`` with every
    ``(space, predictor, k)`` of ``predictors`` from ``k`` frames: encode the observed
    frames, predict, decode (:func:`aepromp.prediction.predict`), one at a time (the first
    trajectory) and all ``B`` at once, all side by side (:func:`time_calls`). Per key, rows:
    ``mode``, ``observed``, ``seconds``, ``repeats``, ``n_trajectories``.
    """
    calls = {key: (lambda n, s=space, p=predictor, k=k: predict(s, p, trajectories[:n], k))
             for key, (space, predictor, k) in predictors.items()}  # fmt: skip
    timed = time_calls(calls, len(trajectories), warmup=warmup, repeats=repeats, batched=batched)
    return {key: [{"mode": row.pop("mode"), "observed": predictors[key][2], **row}
                  for row in rows] for key, rows in timed.items()}  # fmt: skip


def reference_predictor(promp: ProMP, n_frames: int, noise: float) -> Predictor | None:
    """movement_primitives' frame-by-frame conditioning of the same weight distribution
    (the way the thesis conditioned), one trajectory at a time; None when the library is
    not installed or has no such basis (:mod:`aepromp.reference`: Gaussian bases only)."""
    if not reference.available() or promp.basis != "gaussian":
        return None
    mp = reference.MovementPrimitivesProMP.from_promp(promp, noise=noise)
    return lambda observed: mp.predict(observed[0], n_frames)[None]


def timed_predictors(
    primitives: Mapping[str, tuple[Any, float, torch.Generator]],
    learned: Mapping[str, Any],
    k: int,
    n_frames: int,
) -> dict[tuple[str, str], Predictor]:
    """The predictors of figure 4.8 given ``k`` frames, by (method, path): of every fitted
    primitive of ``primitives`` (id -> (model, its conditioning noise, the generator of its
    samples)) the "full" path (condition on the observed frames, then draw one posterior
    sample: the thesis' prediction and its timing, section 4.4; a deterministic primitive's
    rollout built on the call) and the "cached" affine
    map of the posterior mean (:func:`primitive_predictor`, ours), and the "full" rollouts
    of the velocity baselines and of the ``learned`` ones (method -> trained model, of
    :data:`aepromp.models.registry.PREDICTION_BASELINES`)."""
    check_prediction_baselines(learned)
    predictors = {}
    for primitive, (model, noise, generator) in primitives.items():
        predictors[primitive, "full"] = (
            primitive_sampler(model, n_frames, noise, generator)
            if PRIMITIVES[primitive].probabilistic else rollout_predictor(model, n_frames)
        )  # fmt: skip
        predictors[primitive, "cached"] = primitive_predictor(model, k, n_frames, noise)
    predictors.update({(m, "full"): build(n_frames) for m, build in VELOCITY_BASELINES.items()})
    predictors.update({(m, "full"): learned_predictor(model, n_frames)
                       for m, model in learned.items()})  # fmt: skip
    return predictors


def prediction_timing_table(
    spaces: Sequence[tuple[Space, Mapping[str, Any]]],
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    prediction: Mapping[str, Any],
    threads: int,
    primitives: Mapping[str, Any] | None = None,
) -> pd.DataFrame:
    """Thesis figure 4.8: per space and number of observed frames, the seconds to predict
    one 50-frame trajectory (:func:`time_prediction`: encode the observed frames, predict,
    decode), for the test trajectories of the first action, with every primitive of
    ``primitives["run"]`` (the ``primitives`` config section; None: the ProMP alone) fitted
    on its demonstrations: every predictor of :func:`timed_predictors` (``spaces``: (space,
    method -> trained baseline)), and the movement_primitives reference of the ProMP (path
    "full", single predictions, ``timing.reference_repeats`` of them, no warm-up). The
    ProMP's samples come from a generator seeded by ``(prediction.seed, "timing", k)``, the
    other primitives' by that and their id.

    Columns: ``method``, ``space``, ``action``, ``path``, ``mode``, ``observed``,
    ``seconds``, ``repeats``, ``n_trajectories``, ``threads``.
    """
    config = prediction["timing"]
    ids, tensor = trajectory_tensor(trajectories)
    demos, batch = next(iter(action_batches(ids, tensor, split)))
    settings = run_settings(promp, primitives)
    n_frames = tensor.shape[1]
    timed: dict[tuple[str, str, str, int], tuple[Space, Predictor, int]] = {}
    references: dict[tuple[str, str, str, int], tuple[Space, Predictor, int]] = {}
    for space, learned in spaces:
        fitted = {p: s.fit(space.encode(demos)) for p, s in settings.items()}
        reference = None
        if config["reference_repeats"]:
            reference = reference_predictor(fitted["promp"], n_frames, settings["promp"].noise)
        for k in observed_frames(prediction["observed"], n_frames):
            models = {p: (model, settings[p].noise, _timing_generator(prediction["seed"], k, p))
                      for p, model in fitted.items()}  # fmt: skip
            predictors = timed_predictors(models, learned, k, n_frames)
            timed.update({(method, space.name, path, k): (space, predictor, k)
                          for (method, path), predictor in predictors.items()})  # fmt: skip
            if reference is not None:
                references[("movement_primitives", space.name, "full", k)] = (space, reference, k)
    measured = time_predictions(timed, batch.trajectories, warmup=config["warmup"],
                                repeats=config["repeats"])  # fmt: skip
    if references:
        measured.update(time_predictions(references, batch.trajectories, warmup=0,
                                         repeats=config["reference_repeats"],
                                         batched=False))  # fmt: skip
    rows = [{"method": method, "space": space, "path": path, **row}
            for (method, space, path, _), rows in measured.items() for row in rows]  # fmt: skip
    return PREDICTION_TIMING.conform(
        pd.DataFrame(rows).assign(action=batch.action, threads=threads)
    )


def _timing_generator(seed: int, k: int, primitive: str) -> torch.Generator:
    """The generator of a primitive's timed posterior samples given ``k`` frames."""
    keys = (seed, "timing", k) if primitive == "promp" else (seed, "timing", k, primitive)
    return torch.Generator().manual_seed(stream_seed(*keys))


# ---------------------------------------------------------------- generation (figure 4.18)


def first_action_call(by_action: Mapping[str, Generator]) -> Callable[[int], object]:
    """``n ->`` ``n`` motions of the first action's generator (generation seed 0)."""
    generate = next(iter(by_action.values()))
    return lambda n: generate(n, 0)


def generation_timing_table(
    spaces: Sequence[tuple[Space, Mapping[str, Any]]],
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
    threads: int,
) -> pd.DataFrame:
    """Thesis figure 4.18: seconds to generate one motion of the first action (fitting
    excluded, decoding included), one at a time and ``generation.n_samples`` at once, by
    every generator of every ``(space, method -> trained baseline)`` of ``spaces``
    (:func:`generators`: the ProMP, and LSTM-3LR and the action-conditioned LSTM-3LR where
    it has them), all side by side (:func:`aepromp.stopwatch.time_calls`). Columns:
    ``model``, ``space``, ``mode``, ``seconds``, ``repeats``, ``n_trajectories``,
    ``threads``."""
    calls: dict[tuple[str, str], Callable[[int], object]] = {}
    for space, learned in spaces:
        named = generators(space, trajectories, split, promp, generation, learned)
        calls.update({(model, space.name): first_action_call(by_action)
                      for model, by_action in named.items()})  # fmt: skip
    timing = generation["timing"]
    timed = time_calls(calls, generation["n_samples"], warmup=timing["warmup"],
                       repeats=timing["repeats"])  # fmt: skip
    rows = [{"model": model, "space": space, **row} for (model, space), rows in timed.items()
            for row in rows]  # fmt: skip
    return GENERATION_TIMING.conform(pd.DataFrame(rows).assign(threads=threads))
