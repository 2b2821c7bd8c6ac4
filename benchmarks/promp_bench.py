"""Latency of ProMP prediction: :class:`aepromp.promp.ProMP` against ``movement_primitives``.

The task is the thesis' prediction task (Baierl 2020): a ProMP with 25 Gaussian basis
functions of width ``h = 0.001`` is fitted to 25 demonstrations of 50 frames; a new
trajectory is observed in its first ``k`` frames, ``k = 4`` (8 %) or ``k = 30`` (60 %),
and the prediction is the posterior mean of the remaining ``50 - k`` frames. This is
timed for ``D = 16`` (a latent space) and ``D = 75`` (25 joints x 3 coordinates):

- ``aepromp single``: one ``promp.condition(obs, noise=1e-6).mean()[k:]`` call with
  ``obs`` of shape ``(k, D)`` (a float64 tensor);
- ``aepromp batched``: the same call with ``obs`` of shape ``(B, k, D)``, ``B = 256``
  different trajectories; reported per prediction (call time / B);
- ``aepromp cached single`` / ``aepromp cached batched``: the same predictions from
  ``promp.mean_predictor(k, noise=1e-6)``, built once before timing (the posterior mean is
  affine in the observations), called as ``predictor(obs)[k:]``; its build time is printed
  in the sanity lines;
- ``movement_primitives``: the DFKI library's ``ProMP`` (``pip install -e '.[bench]'``),
  one prediction at a time as its API does it, through :mod:`aepromp.reference`:
  ``condition_position`` once per observed frame (observation covariance ``1e-6 I``, the
  same noise as aepromp's), then ``mean_trajectory`` of the 50 frames, sliced to the
  remaining ones.

The demonstrations are synthetic and smooth: per dimension a sum of three sinusoids (0.5,
1 and 1.5 cycles per trajectory) whose amplitudes, a shared timing shift and a
per-dimension offset vary from demonstration to demonstration (fixed seed). The observed
trajectories are further draws of the same process.

How the two libraries are made to solve the same task (details in :mod:`aepromp.reference`):
both use the phase ``z_t = t / (T - 1)`` and the same normalised Gaussian basis (the
library's ``overlap`` is set to give the width ``h = 0.001``; the printed sanity line
checks that both bases agree). Fitting is not timed. ``movement_primitives``' own
``imitate`` (EM) costs about 2.5 s per iteration at ``D = 16`` and about 280 s at
``D = 75`` on one thread, for up to 1,000 iterations, so its weight distribution is the
mean and sample covariance of its own per-demonstration least squares
(``MovementPrimitivesProMP.fit``). aepromp instead shrinks the sample covariance towards
a scaled identity, so the two predictions differ somewhat; the sanity lines print their
RMS difference relative to the data's RMS, and, as an exact cross-check of the
conditioning, the difference when ``movement_primitives`` is given aepromp's weight
distribution (``MovementPrimitivesProMP.from_promp``: conditioning on the frames one at a
time is then the same posterior as aepromp's joint update).

All timings use ``time.perf_counter``, warm-up calls before timing (``--warmup``, default
50), and the median over repeats (``--repeats``, default 300; ``movement_primitives`` at
``D = 75`` takes seconds per prediction and uses ``--slow-repeats``, default 3, after one
warm-up call). They run on ``--threads`` threads
(default 1): ``torch.set_num_threads`` for aepromp and ``OMP/OPENBLAS/MKL_NUM_THREADS``
for numpy's BLAS, which must be set before numpy loads, so the script re-executes itself
once with them set. The targets are printed as PASS/FAIL, never asserted.

Usage, from the repository root::

    python benchmarks/promp_bench.py                # the full benchmark (about two minutes)
    python benchmarks/promp_bench.py --quick        # smoke run: few repeats
    python benchmarks/promp_bench.py --quick --dims 16
    python benchmarks/promp_bench.py --threads 2 --repeats 50
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeVar

import numpy as np
import torch

from aepromp import reference
from aepromp.promp import ProMP
from aepromp.reference import MovementPrimitivesProMP

N_DEMOS = 25
N_FRAMES = 50
N_BASIS = 25
WIDTH = 1e-3
NOISE = 1e-6
OBSERVED = (4, 30)
DIMS = (16, 75)
BATCH = 256
SLOW_DIM = 75  # movement_primitives takes seconds per prediction here
THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
MP_MISSING = f"movement_primitives is not installed: its rows are skipped; {reference.INSTALL_HINT}"


@dataclass(frozen=True)
class Target:
    """A latency target of one method (printed as PASS/FAIL, never asserted)."""

    n_dims: int
    k: int
    method: str
    speedup: float | None = None  # at least this many times faster than movement_primitives
    ms: float | None = None  # under this many ms per prediction


TARGETS = (
    Target(16, 4, "aepromp single", speedup=50.0),
    Target(16, 30, "aepromp single", speedup=50.0),
    Target(16, 4, "aepromp batched", ms=0.05),
    Target(16, 30, "aepromp batched", ms=0.05),
    Target(75, 4, "aepromp single", ms=20.0),
    Target(75, 30, "aepromp single", ms=200.0),
    Target(16, 4, "aepromp cached single", speedup=100.0),
    Target(75, 4, "aepromp cached single", ms=0.2),
)

Result = TypeVar("Result")


# ---------------------------------------------------------------------- setup


def pin_threads(threads: int) -> None:
    """Limit torch and numpy's BLAS to ``threads`` threads.

    numpy's BLAS reads its thread count when it loads, so unless the environment already
    says ``threads``, the script re-executes itself once with the variables set.
    """
    wanted = str(threads)
    if any(os.environ.get(name) != wanted for name in THREAD_VARS):
        env = {**os.environ, **dict.fromkeys(THREAD_VARS, wanted)}
        sys.stdout.flush()
        os.execve(sys.executable, sys.orig_argv, env)
    torch.set_num_threads(threads)


def make_trajectories(rng: np.random.Generator, n: int, n_dims: int) -> np.ndarray:
    """``n`` smooth trajectories ``(n, N_FRAMES, n_dims)`` of one movement class.

    Per dimension, three sinusoids of 0.5, 1 and 1.5 cycles with fixed random amplitudes
    and phases; per trajectory, amplitude factors, a timing shift and an offset per
    dimension (drawn from ``rng``); the class itself depends only on ``n_dims``.
    """
    z = np.linspace(0.0, 1.0, N_FRAMES)
    freqs = np.array([0.5, 1.0, 1.5])
    class_rng = np.random.default_rng(12345 + n_dims)  # the movement class itself
    amp = class_rng.uniform(0.2, 1.0, (n_dims, 3)) / np.arange(1, 4)
    phi = class_rng.uniform(0.0, 2.0 * np.pi, (n_dims, 3))
    scale = 1.0 + 0.15 * rng.standard_normal((n, 1, 1, 3))
    shift = 0.05 * rng.standard_normal((n, 1, 1, 1))
    offset = 0.2 * rng.standard_normal((n, 1, n_dims))
    angle = 2.0 * np.pi * freqs * (z[None, :, None, None] - shift) + phi
    return (scale * amp * np.sin(angle)).sum(axis=-1) + offset


@dataclass
class Case:
    """The data of one dimension: demonstrations and trajectories to predict."""

    n_dims: int
    demos: np.ndarray  # (N_DEMOS, N_FRAMES, D)
    tests: np.ndarray  # (BATCH, N_FRAMES, D); tests[0] is the single prediction's


def make_case(n_dims: int, batch: int, seed: int) -> Case:
    rng = np.random.default_rng(seed)
    demos = make_trajectories(rng, N_DEMOS, n_dims)
    tests = make_trajectories(rng, batch, n_dims)
    return Case(n_dims, demos, tests)


# ---------------------------------------------------------------------- timing


def time_calls(fn: Callable[[], Result], repeats: int, warmup: int) -> tuple[float, Result]:
    """Median seconds of ``repeats`` calls of ``fn`` after ``warmup`` calls; its last result."""
    result = fn()
    for _ in range(warmup - 1):
        result = fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def rms(values: np.ndarray | torch.Tensor) -> float:
    return float(np.sqrt(np.mean(np.square(np.asarray(values)))))


@dataclass
class Row:
    n_dims: int
    k: int
    method: str
    repeats: int
    ms: float  # median milliseconds per prediction


def run_case(case: Case, k: int, args: argparse.Namespace, rows: list[Row]) -> list[str]:
    """Time the methods on ``case`` observing ``k`` frames; returns the sanity lines."""
    n_dims = case.n_dims
    promp = ProMP(n_basis=N_BASIS, width=WIDTH, basis="gaussian").fit(case.demos)
    obs_one = torch.as_tensor(case.tests[0, :k])
    obs_batch = torch.as_tensor(case.tests[:, :k])
    batch = obs_batch.shape[0]

    def add_row(
        method: str, seconds: float, per_call: int = 1, repeats: int = args.repeats
    ) -> None:
        rows.append(Row(n_dims, k, method, repeats, 1e3 * seconds / per_call))

    seconds, ae_pred = time_calls(
        lambda: promp.condition(obs_one, noise=NOISE).mean()[k:], args.repeats, args.warmup
    )
    add_row("aepromp single", seconds)
    seconds, ae_batch = time_calls(
        lambda: promp.condition(obs_batch, noise=NOISE).mean()[:, k:], args.repeats, args.warmup
    )
    add_row(f"aepromp batched (B={batch})", seconds, batch)

    build_seconds, predictor = time_calls(lambda: promp.mean_predictor(k, noise=NOISE), 3, 1)
    seconds, cached_pred = time_calls(lambda: predictor(obs_one)[k:], args.repeats, args.warmup)
    add_row("aepromp cached single", seconds)
    seconds, cached_batch = time_calls(
        lambda: predictor(obs_batch)[:, k:], args.repeats, args.warmup
    )
    add_row(f"aepromp cached batched (B={batch})", seconds, batch)

    truth = case.tests[0, k:]
    data_rms = rms(case.tests)
    ae_pred = ae_pred.numpy()
    batch_error = rms(ae_batch.numpy() - case.tests[:, k:]) / data_rms
    lines = [
        f"D={n_dims:<3} k={k:<2} aepromp: batched[0] vs single max |diff| "
        f"{float((ae_batch[0] - torch.as_tensor(ae_pred)).abs().max()):.1e}; "
        f"error vs the true continuation {rms(ae_pred - truth) / data_rms:.3f} x data RMS "
        f"({data_rms:.3f}), over all {batch} trajectories {batch_error:.3f}",
        f"D={n_dims:<3} k={k:<2} aepromp cached: built in {1e3 * build_seconds:.1f} ms; "
        f"max |cached - condition| single {np.abs(cached_pred.numpy() - ae_pred).max():.1e}, "
        f"batched {float((cached_batch - ae_batch).abs().max()):.1e}",
    ]
    if not reference.available():
        return lines

    mp_promp = MovementPrimitivesProMP.fit(case.demos, N_BASIS, WIDTH, noise=NOISE)
    slow = n_dims >= SLOW_DIM
    repeats = args.slow_repeats if slow else args.repeats
    warmup = 1 if slow else args.warmup
    obs_np = case.tests[0, :k]
    seconds, mp_pred = time_calls(lambda: mp_promp.predict(obs_np), repeats, warmup)
    add_row("movement_primitives", seconds, repeats=repeats)

    # The same posterior from aepromp's own weight distribution: equal up to rounding.
    mp_same_pred = MovementPrimitivesProMP.from_promp(promp, noise=NOISE).predict(obs_np)
    lines.append(
        f"D={n_dims:<3} k={k:<2} movement_primitives: error vs the true continuation "
        f"{rms(mp_pred - truth) / data_rms:.3f} x data RMS; RMS(aepromp - mp) = "
        f"{rms(ae_pred - mp_pred) / data_rms:.3f} x data RMS (own fits), "
        f"{rms(ae_pred - mp_same_pred) / data_rms:.1e} x data RMS (same weight distribution)"
    )
    return lines


# ---------------------------------------------------------------------- report


def verdict(ok: bool) -> str:
    return "PASS" if ok else "FAIL"


def check(target: Target, by_key: dict[tuple[int, int, str], Row]) -> str | None:
    """The target's line, or None if its case was not run."""
    row = by_key.get((target.n_dims, target.k, target.method))
    if row is None:
        return None
    name = f"D={target.n_dims:<3} k={target.k:<2} {target.method}"
    if target.ms is not None:
        ok = row.ms < target.ms
        return f"{name} < {target.ms:g} ms/prediction: {row.ms:.4f} ms {verdict(ok)}"
    goal = f"{name} >= {target.speedup:g}x faster than movement_primitives"
    mp = by_key.get((target.n_dims, target.k, "movement_primitives"))
    if mp is None:
        return f"{goal}: SKIP (movement_primitives missing)"
    speedup = mp.ms / row.ms
    return f"{goal}: {speedup:.1f}x {verdict(speedup >= target.speedup)}"


RATIOS = (  # (numerator, denominator) of the ratio table
    ("movement_primitives", "aepromp single"),
    ("movement_primitives", "aepromp cached single"),
    ("aepromp single", "aepromp cached single"),
    ("aepromp single", "aepromp batched"),
    ("aepromp cached single", "aepromp cached batched"),
)


def report(rows: list[Row], args: argparse.Namespace) -> None:
    by_key = {(row.n_dims, row.k, row.method.split(" (")[0]): row for row in rows}
    print()
    print(f"{'D':>3} {'k':>3}  {'method':<36} {'repeats':>7} {'median ms/prediction':>21}")
    for row in rows:
        print(f"{row.n_dims:>3} {row.k:>3}  {row.method:<36} {row.repeats:>7} {row.ms:>21.4f}")

    print()
    print("ratios of the median times (a / b):")
    for number, (top, bottom) in enumerate(RATIOS, start=1):
        print(f"  ({number}) {top} / {bottom}")
    print(f"{'D':>3} {'k':>3}  " + " ".join(f"{f'({n})':>8}" for n in range(1, len(RATIOS) + 1)))
    for n_dims in args.dims:
        for k in OBSERVED:
            cells = []
            for top, bottom in RATIOS:
                a, b = by_key.get((n_dims, k, top)), by_key[(n_dims, k, bottom)]
                cells.append(f"{a.ms / b.ms:.1f}x" if a else "n/a")
            print(f"{n_dims:>3} {k:>3}  " + " ".join(f"{cell:>8}" for cell in cells))

    print()
    print("targets (printed, not asserted):")
    for target in TARGETS:
        line = check(target, by_key)
        if line is not None:
            print(f"  {line}")


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=300, help="timed calls per fast case")
    parser.add_argument(
        "--slow-repeats",
        type=int,
        default=3,
        help=f"timed calls of movement_primitives at D={SLOW_DIM} (seconds each)",
    )
    parser.add_argument("--warmup", type=int, default=50, help="untimed calls before timing")
    parser.add_argument("--quick", action="store_true", help="smoke run: 3 repeats, 1 slow one")
    parser.add_argument("--threads", type=int, default=1, help="torch and BLAS threads")
    parser.add_argument("--batch", type=int, default=BATCH, help="B of the batched call")
    parser.add_argument("--dims", type=int, nargs="+", default=list(DIMS), choices=DIMS)
    parser.add_argument("--seed", type=int, default=0, help="seed of the synthetic data")
    args = parser.parse_args(argv)
    if args.quick:
        args.repeats, args.slow_repeats, args.warmup = 3, 1, 1
    if min(args.repeats, args.slow_repeats, args.warmup, args.threads, args.batch) < 1:
        parser.error("--repeats, --slow-repeats, --warmup, --threads and --batch must be >= 1")
    return args


def main(argv: list[str] | None = None) -> None:
    args = parse_args(argv)
    pin_threads(args.threads)
    print(
        f"ProMP prediction: {N_DEMOS} demos x {N_FRAMES} frames, {N_BASIS} Gaussian bases, "
        f"width {WIDTH:g}, noise {NOISE:g}; observe the first k of {N_FRAMES} frames, "
        f"predict the rest"
    )
    print(
        f"all timings on {args.threads} thread(s) (torch.set_num_threads, "
        f"{'/'.join(THREAD_VARS)}); torch {torch.__version__}, numpy {np.__version__}, "
        f"movement_primitives {reference.version() or 'missing'}"
    )
    load = ", ".join(f"{value:.1f}" for value in os.getloadavg())
    print(
        f"machine: {os.cpu_count()} CPU(s), load average {load} (1/5/15 min; other busy "
        "processes skew the timings)"
    )
    if not reference.available():
        print(MP_MISSING)
    else:
        flat = ProMP.from_distribution(np.zeros(N_BASIS), np.eye(N_BASIS), N_BASIS, WIDTH)
        mp_basis = MovementPrimitivesProMP.from_promp(flat).basis_matrix(N_FRAMES)
        ae_basis = flat.basis_matrix(N_FRAMES).numpy()
        print(
            f"movement_primitives basis overlap {reference.basis_overlap(N_BASIS, WIDTH):.4f} "
            f"(h = {WIDTH:g}); max |basis difference| to aepromp "
            f"{np.abs(mp_basis - ae_basis).max():.1e}"
        )
        print(
            f"movement_primitives at D={SLOW_DIM}: {args.slow_repeats} timed call(s) after 1 "
            "warm-up (seconds per prediction)"
        )

    rows: list[Row] = []
    sanity: list[str] = []
    for n_dims in args.dims:
        case = make_case(n_dims, args.batch, args.seed)
        for k in OBSERVED:
            print(f"timing D={n_dims} k={k} ...", flush=True)
            sanity += run_case(case, k, args, rows)
    report(rows, args)
    print()
    print("sanity (the libraries regularise differently, so the own-fit predictions differ):")
    for line in sanity:
        print(f"  {line}")
    if not reference.available():
        print()
        print(MP_MISSING)


if __name__ == "__main__":
    main()
