"""Medians of repeated wall times: the one timing harness of prediction and generation.

Wall times on a shared machine are noisy, so every number is the median of ``repeats``
timed calls after ``warmup`` untimed ones (which also fill caches and let torch pick its
kernels), with the thread count the caller set (the pipeline pins one thread). Calls that
are compared are timed side by side (:func:`interleaved_medians`): round by round, each
call once, so a slow phase of the machine falls on all of them alike and their ratios hold
still where one block of repeats per call would let the machine's load drift between the
blocks (the guide's "ratios measured side by side in one run"). A batched call is reported
per item, so that "one at a time" and "all at once" compare directly (thesis figure 4.8
times one 50-frame prediction). A leaf module: it imports nothing of the package.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Hashable, Mapping
from typing import TypeVar

import numpy as np

K = TypeVar("K", bound=Hashable)


def interleaved_medians(
    calls: Mapping[K, Callable[[], object]], *, warmup: int, repeats: int
) -> dict[K, float]:
    """The median wall time (s) of each of ``calls`` over ``repeats`` rounds after
    ``warmup`` untimed rounds; a round calls every one once, its order rotated by one from
    the round before, so that no call always follows the same neighbour."""
    if repeats < 1 or warmup < 0:
        raise ValueError(f"need repeats >= 1 and warmup >= 0, got {repeats} and {warmup}")
    keys = list(calls)
    times = np.empty((repeats, len(keys)))
    for round_ in range(warmup + repeats):
        for step in range(len(keys)):
            i = (round_ + step) % len(keys)
            start = time.perf_counter()
            calls[keys[i]]()
            if round_ >= warmup:
                times[round_ - warmup, i] = time.perf_counter() - start
    return {key: float(median) for key, median in zip(keys, np.median(times, axis=0), strict=True)}


def median_seconds(fn: Callable[[], object], *, warmup: int, repeats: int) -> float:
    """The median wall time (s) of ``repeats`` calls of ``fn`` after ``warmup`` calls."""
    return interleaved_medians({0: fn}, warmup=warmup, repeats=repeats)[0]


def time_calls(
    calls: Mapping[K, Callable[[int], object]],
    n_batch: int,
    *,
    warmup: int,
    repeats: int,
    batched: bool = True,
) -> dict[K, list[dict[str, object]]]:
    """Seconds per item of every ``call(n)`` of ``calls``, which handles ``n`` items
    (trajectories, motions), all timed side by side (:func:`interleaved_medians`).

    "single": ``call(1)``, median of ``repeats`` after ``warmup``; "batched" (if
    ``batched``): ``call(n_batch)``, the median divided by ``n_batch``, with a tenth of the
    warm-up and repeats (at least 1 and 3): each call already averages over the batch.
    Per key, rows: ``mode``, ``seconds``, ``repeats``, ``n_trajectories``.
    """
    modes = {"single": (1, warmup, repeats)}
    if batched:
        modes["batched"] = (n_batch, max(1, warmup // 10), max(3, repeats // 10))
    rows: dict[K, list[dict[str, object]]] = {key: [] for key in calls}
    for mode, (n, warm, count) in modes.items():
        medians = interleaved_medians(
            {key: (lambda call=call, n=n: call(n)) for key, call in calls.items()},
            warmup=warm, repeats=count,
        )  # fmt: skip
        for key, seconds in medians.items():
            rows[key].append({"mode": mode, "seconds": seconds / n, "repeats": count,
                              "n_trajectories": n})  # fmt: skip
    return rows
