"""Medians of repeated wall times: the one timing harness of prediction and generation.

Wall times on a shared machine are noisy, so every number is the median of ``repeats``
timed calls after ``warmup`` untimed ones (which also fill caches and let torch pick its
kernels), with the thread count the caller set (the pipeline pins one thread). A batched
call is reported per item, so that "one at a time" and "all at once" compare directly
(thesis figure 4.8 times one 50-frame prediction). A leaf module: it imports nothing of
the package.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np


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
