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
- ``movement_primitives``: the DFKI library's ``ProMP`` (``pip install -e '.[bench]'``),
  one prediction at a time as its API does it: ``condition_position`` once per observed
  frame (observation covariance ``1e-6 I``, the same noise as aepromp's), then
  ``mean_trajectory`` of the 50 frames, sliced to the remaining ones.

The demonstrations are synthetic and smooth: per dimension a sum of three sinusoids (0.5,
1 and 1.5 cycles per trajectory) whose amplitudes, a shared timing shift and a
per-dimension offset vary from demonstration to demonstration (fixed seed). The observed
trajectories are further draws of the same process.

How the two libraries are made to solve the same task:

- Phase and basis: both use the phase ``z_t = t / (T - 1)``, centres
  ``linspace(0, 1, 25)`` and normalised Gaussians ``exp(-(z - c)^2 / (2 h))``.
  ``movement_primitives`` has no width parameter; it sets ``h = -1 / (8 n^2 ln(overlap))``
  from an ``overlap`` (default 0.7, the activation of a basis function half a spacing
  ``1 / n`` from its centre), i.e. ``h = 5.7e-4`` for ``n = 25``. The benchmark uses
  ``overlap = exp(-1 / (8 n^2 h)) = exp(-0.2) = 0.819``, which gives exactly ``h = 0.001``
  (a subclass passes it to the library's basis methods, which take ``overlap`` as a
  keyword; the printed sanity line checks that both bases agree).
- Fitting is not timed. ``movement_primitives``' own ``imitate`` (EM) costs about 2.5 s
  per iteration at ``D = 16`` and about 280 s at ``D = 75`` on one thread, for up to 1,000
  iterations, so its weight distribution is set with ``from_weight_distribution`` from
  its own per-demonstration regression (the least squares of ``ProMP.weights`` with its
  ``lmbda = 1e-12``, computed per dimension on its own basis, which is the same because
  its basis matrix is block diagonal) and the sample covariance of those weights.
  aepromp instead shrinks the sample covariance towards a scaled identity, so the two
  predictions differ somewhat; the sanity lines print their RMS difference relative to
  the data's RMS, and, as an exact cross-check of the conditioning, the difference when
  ``movement_primitives`` is given aepromp's weight distribution (conditioning on the
  frames one at a time is then the same posterior as aepromp's joint update).

All timings use ``time.perf_counter``, warm-up calls before timing, and the median over
repeats (``--repeats``, default 20; ``movement_primitives`` at ``D = 75`` takes seconds
per prediction and uses ``--slow-repeats``, default 3). They run on ``--threads`` threads
(default 1): ``torch.set_num_threads`` for aepromp and ``OMP/OPENBLAS/MKL_NUM_THREADS``
for numpy's BLAS, which must be set before numpy loads, so the script re-executes itself
once with them set. The targets are printed as PASS/MISS, never asserted.

Usage, from the repository root::

    python benchmarks/promp_bench.py                # the full benchmark (about a minute)
    python benchmarks/promp_bench.py --quick        # smoke run: few repeats
    python benchmarks/promp_bench.py --quick --dims 16
    python benchmarks/promp_bench.py --threads 2 --repeats 50
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, TypeVar

import numpy as np
import torch

from aepromp.promp import ProMP, basis_functions

try:
    from movement_primitives import __version__ as MP_VERSION
    from movement_primitives.promp import ProMP as MpProMP
except ImportError:  # optional: pip install -e '.[bench]'
    MP_VERSION = None
    MpProMP = None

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
MP_MISSING = (
    "movement_primitives is not installed: its rows are skipped. "
    "Install it with: pip install -e '.[bench]'"
)

# The targets (printed as PASS/MISS, never asserted).
SPEEDUP_TARGET_D16 = 50.0  # movement_primitives / aepromp single, D = 16
BATCHED_TARGET_MS_D16 = 0.05  # aepromp batched, ms per prediction, D = 16
SINGLE_TARGET_MS_D75 = {4: 20.0, 30: 200.0}  # aepromp single, ms, D = 75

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


def mp_overlap(n_basis: int, width: float) -> float:
    """The ``overlap`` for which movement_primitives' basis has the variance ``width``.

    It sets ``h = -1 / (8 n^2 ln(overlap))``, so ``overlap = exp(-1 / (8 n^2 h))``.
    """
    return math.exp(-1.0 / (8.0 * n_basis**2 * width))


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


# ---------------------------------------------------------------------- movement_primitives


def make_mp_class(overlap: float) -> type:
    """movement_primitives' ``ProMP`` with the basis ``overlap`` fixed (see module doc)."""
    assert MpProMP is not None

    class WidthProMP(MpProMP):  # type: ignore[misc, valid-type]
        basis_overlap = overlap

        def _rbfs_1d_point(self, t: float, t_max: float = 1.0, overlap: Any = None) -> Any:
            return super()._rbfs_1d_point(t, t_max, self.basis_overlap)

        def _rbfs_1d_sequence(
            self, T: np.ndarray, overlap: Any = None, normalize: bool = True
        ) -> Any:
            return super()._rbfs_1d_sequence(T, self.basis_overlap, normalize)

        def condition_position(self, *args: Any, **kwargs: Any) -> Any:
            conditional = super().condition_position(*args, **kwargs)
            conditional.__class__ = type(self)  # the library returns a plain ProMP
            return conditional

    return WidthProMP


def fit_mp(mp_class: type, demos: np.ndarray) -> Any:
    """A movement_primitives ProMP with its regression weights' mean and sample covariance."""
    n_demos, n_frames, n_dims = demos.shape
    promp = mp_class(n_dims, N_BASIS)
    phi = promp._rbfs_1d_sequence(np.linspace(0.0, 1.0, n_frames)).T  # (T, n_basis)
    # ProMP.weights(T, Y, lmbda=1e-12) on the block-diagonal basis, one dimension at a time.
    solver = np.linalg.pinv(phi.T @ phi + 1e-12 * np.eye(N_BASIS)) @ phi.T
    weights = np.einsum("it,ntd->ndi", solver, demos).reshape(n_demos, n_dims * N_BASIS)
    return promp.from_weight_distribution(weights.mean(axis=0), np.cov(weights, rowvar=False))


def mp_predict(promp: Any, obs: np.ndarray) -> np.ndarray:
    """movement_primitives' prediction of the frames after the ``k`` observed ones."""
    k, n_dims = obs.shape
    y_cov = NOISE * np.eye(n_dims)
    for frame in range(k):
        promp = promp.condition_position(obs[frame], y_cov=y_cov, t=frame / (N_FRAMES - 1))
    return promp.mean_trajectory(np.linspace(0.0, 1.0, N_FRAMES))[k:]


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
    """Time the three methods on ``case`` observing ``k`` frames; returns the sanity lines."""
    n_dims = case.n_dims
    promp = ProMP(n_basis=N_BASIS, width=WIDTH, basis="gaussian").fit(case.demos)
    obs_one = torch.as_tensor(case.tests[0, :k])
    obs_batch = torch.as_tensor(case.tests[:, :k])
    batch = obs_batch.shape[0]

    seconds, ae_pred = time_calls(
        lambda: promp.condition(obs_one, noise=NOISE).mean()[k:], args.repeats, args.warmup
    )
    rows.append(Row(n_dims, k, "aepromp single", args.repeats, 1e3 * seconds))
    seconds, ae_batch = time_calls(
        lambda: promp.condition(obs_batch, noise=NOISE).mean()[:, k:], args.repeats, args.warmup
    )
    rows.append(Row(n_dims, k, f"aepromp batched (B={batch})", args.repeats, 1e3 * seconds / batch))

    truth = case.tests[0, k:]
    data_rms = rms(case.tests)
    ae_pred = ae_pred.numpy()
    batch_error = rms(ae_batch.numpy() - case.tests[:, k:]) / data_rms
    lines = [
        f"D={n_dims:<3} k={k:<2} aepromp: batched[0] vs single max |diff| "
        f"{float((ae_batch[0] - torch.as_tensor(ae_pred)).abs().max()):.1e}; "
        f"error vs the true continuation {rms(ae_pred - truth) / data_rms:.3f} x data RMS "
        f"({data_rms:.3f}), over all {batch} trajectories {batch_error:.3f}"
    ]
    if MpProMP is None:
        return lines

    mp_class = make_mp_class(mp_overlap(N_BASIS, WIDTH))
    mp_promp = fit_mp(mp_class, case.demos)
    slow = n_dims >= SLOW_DIM
    repeats = args.slow_repeats if slow else args.repeats
    warmup = 1 if slow else args.warmup
    obs_np = case.tests[0, :k]
    seconds, mp_pred = time_calls(lambda: mp_predict(mp_promp, obs_np), repeats, warmup)
    rows.append(Row(n_dims, k, "movement_primitives", repeats, 1e3 * seconds))

    # The same posterior from aepromp's own weight distribution: equal up to rounding.
    mp_same = mp_class(n_dims, N_BASIS).from_weight_distribution(
        promp.weight_mean.numpy(), promp.weight_cov.numpy()
    )
    mp_same_pred = mp_predict(mp_same, obs_np)
    lines.append(
        f"D={n_dims:<3} k={k:<2} movement_primitives: error vs the true continuation "
        f"{rms(mp_pred - truth) / data_rms:.3f} x data RMS; RMS(aepromp - mp) = "
        f"{rms(ae_pred - mp_pred) / data_rms:.3f} x data RMS (own fits), "
        f"{rms(ae_pred - mp_same_pred) / data_rms:.1e} x data RMS (same weight distribution)"
    )
    return lines


# ---------------------------------------------------------------------- report


def verdict(ok: bool) -> str:
    return "PASS" if ok else "MISS"


def report(rows: list[Row], args: argparse.Namespace) -> None:
    by_key = {(row.n_dims, row.k, row.method.split(" (")[0]): row for row in rows}
    print()
    print(f"{'D':>3} {'k':>3}  {'method':<28} {'repeats':>7} {'median ms/prediction':>21}")
    for row in rows:
        print(f"{row.n_dims:>3} {row.k:>3}  {row.method:<28} {row.repeats:>7} {row.ms:>21.4f}")

    print()
    print(f"{'D':>3} {'k':>3}  {'mp / aepromp single':>20} {'single / batched':>17}")
    for n_dims in args.dims:
        for k in OBSERVED:
            single = by_key[(n_dims, k, "aepromp single")].ms
            batched = by_key[(n_dims, k, "aepromp batched")].ms
            mp = by_key.get((n_dims, k, "movement_primitives"))
            speedup = f"{mp.ms / single:.1f}x" if mp else "n/a"
            print(f"{n_dims:>3} {k:>3}  {speedup:>20} {f'{single / batched:.1f}x':>17}")

    print()
    print("targets (printed, not asserted):")
    for n_dims, k, method in sorted(by_key):
        row = by_key[(n_dims, k, method)]
        if n_dims == 16 and method == "aepromp single":
            mp = by_key.get((16, k, "movement_primitives"))
            target = f"D=16 k={k:<2} one prediction >= {SPEEDUP_TARGET_D16:.0f}x faster than mp"
            if mp is None:
                print(f"  {target}: SKIP (movement_primitives missing)")
            else:
                speedup = mp.ms / row.ms
                print(f"  {target}: {speedup:.1f}x {verdict(speedup >= SPEEDUP_TARGET_D16)}")
        elif n_dims == 16 and method == "aepromp batched":
            print(
                f"  D=16 k={k:<2} batched < {BATCHED_TARGET_MS_D16} ms/prediction: "
                f"{row.ms:.4f} ms {verdict(row.ms < BATCHED_TARGET_MS_D16)}"
            )
        elif n_dims == 75 and method == "aepromp single" and k in SINGLE_TARGET_MS_D75:
            limit = SINGLE_TARGET_MS_D75[k]
            print(
                f"  D=75 k={k:<2} one prediction < {limit:.0f} ms: "
                f"{row.ms:.3f} ms {verdict(row.ms < limit)}"
            )


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=20, help="timed calls per fast case")
    parser.add_argument(
        "--slow-repeats",
        type=int,
        default=3,
        help=f"timed calls of movement_primitives at D={SLOW_DIM} (seconds each)",
    )
    parser.add_argument("--warmup", type=int, default=3, help="untimed calls before timing")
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
        f"movement_primitives {MP_VERSION or 'missing'}"
    )
    load = ", ".join(f"{value:.1f}" for value in os.getloadavg())
    print(
        f"machine: {os.cpu_count()} CPU(s), load average {load} (1/5/15 min; other busy "
        "processes skew the timings)"
    )
    if MpProMP is None:
        print(MP_MISSING)
    else:
        overlap = mp_overlap(N_BASIS, WIDTH)
        grid = np.linspace(0.0, 1.0, N_FRAMES)
        mp_basis = make_mp_class(overlap)(1, N_BASIS)._rbfs_1d_sequence(grid).T
        ae_basis = basis_functions(torch.as_tensor(grid), N_BASIS, WIDTH, "gaussian").numpy()
        print(
            f"movement_primitives basis overlap {overlap:.4f} (h = {WIDTH:g}); "
            f"max |basis difference| to aepromp {np.abs(mp_basis - ae_basis).max():.1e}"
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
    if MpProMP is None:
        print()
        print(MP_MISSING)


if __name__ == "__main__":
    main()
