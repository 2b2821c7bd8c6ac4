"""One timing harness for prediction and generation: medians of repeated wall times.

Wall times on a shared machine are noisy, so every number is the median of ``repeats``
timed calls after ``warmup`` untimed ones (which also fill caches and let torch pick its
kernels), with the thread count the caller set (the pipeline pins one thread). A batched
call is reported per trajectory, so that "one at a time" and "all at once" compare
directly (thesis figure 4.8 times one 50-frame prediction).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from .prediction import (
    VELOCITY_BASELINES,
    Predictor,
    PrompSettings,
    Space,
    action_batches,
    learned_predictor,
    observed_frames,
    predict,
    promp_predictor,
)
from .promp import ProMP


def median_seconds(fn: Callable[[], object], *, warmup: int, repeats: int) -> float:
    """The median wall time (s) of ``repeats`` calls of ``fn`` after ``warmup`` calls."""
    if repeats < 1 or warmup < 0:
        raise ValueError(f"need repeats >= 1 and warmup >= 0, got {repeats} and {warmup}")
    for _ in range(warmup):
        fn()
    times = np.empty(repeats)
    for i in range(repeats):
        start = time.perf_counter()
        fn()
        times[i] = time.perf_counter() - start
    return float(np.median(times))


def time_calls(
    call: Callable[[int], object], n_batch: int, *, warmup: int, repeats: int, batched: bool = True
) -> list[dict[str, object]]:
    """Seconds per item of ``call(n)``, which handles ``n`` items (trajectories, motions).

    "single": ``call(1)``, median of ``repeats`` after ``warmup``; "batched" (if
    ``batched``): ``call(n_batch)``, the median divided by ``n_batch``, with a tenth of the
    warm-up and repeats (at least 1 and 3): each call already averages over the batch.
    Rows: ``mode``, ``seconds``, ``repeats``, ``n_trajectories``.
    """
    modes = {"single": (1, warmup, repeats)}
    if batched:
        modes["batched"] = (n_batch, max(1, warmup // 10), max(3, repeats // 10))
    rows = []
    for mode, (n, warm, count) in modes.items():
        seconds = median_seconds(lambda n=n: call(n), warmup=warm, repeats=count)
        rows.append({"mode": mode, "seconds": seconds / n, "repeats": count, "n_trajectories": n})
    return rows


def time_prediction(
    space: Space,
    predictor: Predictor,
    trajectories: np.ndarray,
    k: int,
    *,
    warmup: int,
    repeats: int,
    batched: bool = True,
) -> list[dict[str, object]]:
    """Seconds per trajectory to predict ``trajectories`` ``(B, T, 75)`` from ``k`` frames:
    encode the observed frames, predict, decode (:func:`aepromp.prediction.predict`), one
    at a time (the first trajectory) and all ``B`` at once (:func:`time_calls`). Rows:
    ``mode``, ``observed``, ``seconds``, ``repeats``, ``n_trajectories``.
    """
    rows = time_calls(
        lambda n: predict(space, predictor, trajectories[:n], k),
        len(trajectories), warmup=warmup, repeats=repeats, batched=batched,
    )  # fmt: skip
    return [{"mode": row.pop("mode"), "observed": k, **row} for row in rows]


def reference_predictor(promp: ProMP, n_frames: int, noise: float) -> Predictor | None:
    """movement_primitives' frame-by-frame conditioning of the same weight distribution
    (the way the thesis conditioned), one trajectory at a time; None when the library is
    not installed or has no such basis (:mod:`aepromp.reference`: Gaussian bases only)."""
    from . import reference

    if not reference.available() or promp.basis != "gaussian":
        return None
    mp = reference.MovementPrimitivesProMP.from_promp(promp, noise=noise)
    return lambda observed: mp.predict(observed[0], n_frames)[None]


def timing_table(
    spaces: Sequence[Space],
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    prediction: Mapping[str, Any],
    threads: int,
    learned: Mapping[str, Mapping[str, Any]] | None = None,
) -> pd.DataFrame:
    """Thesis figure 4.8: per space and number of observed frames, the seconds to predict
    one 50-frame trajectory (:func:`time_prediction`), for the test trajectories of the
    first action, with the ProMP fitted on its demonstrations; the velocity baselines and
    the ``learned`` baselines (space name -> method -> trained model) the same way; and the
    movement_primitives reference (single predictions, ``timing.reference_repeats`` of them,
    no warm-up).

    Columns: ``method``, ``space``, ``action``, ``mode``, ``observed``, ``seconds``,
    ``repeats``, ``n_trajectories``, ``threads``.
    """
    from .tables import trajectory_tensor

    config = prediction["timing"]
    ids, tensor = trajectory_tensor(trajectories)
    demos, batch = next(iter(action_batches(ids, tensor, split)))
    settings = PrompSettings(**promp)
    n_frames = tensor.shape[1]
    rows = []
    for space in spaces:
        fitted = settings.fit(space.encode(demos))
        reference = None
        if config["reference_repeats"]:
            reference = reference_predictor(fitted, n_frames, settings.noise)
        for k in observed_frames(prediction["observed"], n_frames):
            predictors = {"promp": promp_predictor(fitted, k, n_frames, settings.noise)}
            predictors.update({m: build(n_frames) for m, build in VELOCITY_BASELINES.items()})
            for method, model in (learned or {}).get(space.name, {}).items():
                predictors[method] = learned_predictor(model, n_frames)
            for method, predictor in predictors.items():
                timed = time_prediction(
                    space,
                    predictor,
                    batch.trajectories,
                    k,
                    warmup=config["warmup"],
                    repeats=config["repeats"],
                )
                rows += [{"method": method, "space": space.name, **row} for row in timed]
            if reference is not None:
                timed = time_prediction(
                    space,
                    reference,
                    batch.trajectories,
                    k,
                    warmup=0,
                    repeats=config["reference_repeats"],
                    batched=False,
                )
                rows += [{"method": "movement_primitives", "space": space.name, **row}
                         for row in timed]  # fmt: skip
    table = pd.DataFrame(rows).assign(action=batch.action, threads=threads)
    columns = ["method", "space", "action", "mode", "observed", "seconds", "repeats",
               "n_trajectories", "threads"]  # fmt: skip
    return table[columns]
