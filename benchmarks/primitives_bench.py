"""Latency of the ProDMP's and the DMP's prediction against their reference libraries.

The task is the thesis' prediction task for a primitive beside the ProMP: 25
demonstrations of 50 frames in ``D`` dimensions (``--dims``, default 16, a latent space;
75 is the joint space), a new trajectory observed in its first ``k = 4`` frames, and the
prediction continued from the last observed frame. Timed, one trajectory at a time
("single") and ``B = 256`` at once ("batched", per trajectory), side by side
(:func:`aepromp.stopwatch.interleaved_medians`, medians over ``--repeats`` rounds):

- ``prodmp cached``: :class:`aepromp.primitives.prodmp.ProDMP`'s cached map of its
  posterior mean (``mean_predictor(k)``, built once): the weights conditioned on the
  observed frames and rolled out from the last of them;
- ``mp_pytorch``: the authors' library (0.1.4, float64) on the part of the task it has, the
  rollout of given weights from the last observed position and velocity
  (``update_inputs`` + ``get_traj_pos``; it has no conditioning on observed frames, so it
  does less than ours);
- ``dmp cached``: :class:`aepromp.primitives.dmp.DMP`'s cached map (``mean_predictor(k)``):
  the action's DMP from the last observed state, in closed form;
- ``movement_primitives``: its DMP integrated from the same state (``dmp_open_loop``, its
  compiled Euler step at ``int_dt`` 1e-3, the library's default), one trajectory per call
  (its API has no batch).

The targets (issue 32: a cached path at least 10x faster than its reference) are printed
as PASS/FAIL, never asserted. The demonstrations are DMP trajectories of random weights
(fixed seed). Run on ``--threads`` torch threads (default 1)::

    python benchmarks/primitives_bench.py            # about a minute
    python benchmarks/primitives_bench.py --quick    # smoke run
"""

from __future__ import annotations

import argparse

import numpy as np
import torch
from movement_primitives.dmp import DMP as LibraryDMP
from movement_primitives.dmp._dmp import DMP_STEP_FUNCTIONS, dmp_open_loop
from mp_pytorch.mp import MPFactory

from aepromp.primitives.dmp import DMP
from aepromp.primitives.prodmp import ProDMP, state_at
from aepromp.stopwatch import interleaved_medians

T, K, N_BASIS, BATCH = 50, 4, 10, 256


def demos(count: int, n_dims: int, seed: int) -> torch.Tensor:
    """DMP trajectories ``(count, T, n_dims)`` of random weights, start and goal."""
    generator = torch.Generator().manual_seed(seed)
    weights = torch.randn(count, n_dims, N_BASIS + 1, dtype=torch.float64, generator=generator)
    start = 0.1 * torch.randn(count, n_dims, dtype=torch.float64, generator=generator)
    return DMP(N_BASIS).trajectory(weights, start, torch.zeros_like(start), T)


def library_prodmp(n_dims: int, batch: int, observed: torch.Tensor, weights: torch.Tensor):
    """mp_pytorch's rollout of ``weights`` ``(batch, D (n_basis + 1))`` from the last of the
    ``observed`` frames, as a call."""
    args = {"num_basis": N_BASIS, "basis_bandwidth_factor": 3, "num_basis_outside": 0,
            "alpha": 25, "alpha_phase": 3, "dt": 1.0 / ((T - 1) * 10), "weights_scale": 1,
            "goal_scale": 1, "relative_goal": False, "auto_scale_basis": False}  # fmt: skip
    mp = MPFactory.init_mp(mp_type="prodmp", num_dof=n_dims, tau=1.0, learn_tau=False,
                           learn_delay=False, mp_args=args, dtype=torch.float64,
                           device="cpu")  # fmt: skip
    times = torch.linspace(0, 1, T, dtype=torch.float64).expand(batch, T)
    position, velocity = state_at(observed, T)

    def rollout() -> torch.Tensor:
        mp.update_inputs(times=times, params=weights, init_time=times[:, K - 1],
                         init_pos=position, init_vel=velocity)  # fmt: skip
        return mp.get_traj_pos()[:, K:]

    return rollout


def library_dmp(n_dims: int, observed: np.ndarray, goal: np.ndarray):
    """movement_primitives' DMP from the last observed state towards ``goal``, as a call
    (one trajectory; ``observed`` ``(k, D)``)."""
    library = LibraryDMP(n_dims, execution_time=1.0, dt=1 / (T - 1), n_weights_per_dim=N_BASIS)
    step = DMP_STEP_FUNCTIONS["euler-cython"]
    position, velocity = state_at(torch.as_tensor(observed), T)
    start, start_velocity = position.numpy(), velocity.numpy()

    def rollout() -> np.ndarray:
        constants = library.alpha_y, library.beta_y, library.forcing_term, None, None
        return dmp_open_loop(1.0, (K - 1) / (T - 1), 1 / (T - 1), start.copy(), goal,
                             *constants, library.int_dt, step,
                             start_yd=start_velocity.copy())[1]  # fmt: skip

    return rollout


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dims", type=int, default=16)
    parser.add_argument("--repeats", type=int, default=200)
    parser.add_argument("--warmup", type=int, default=20)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--quick", action="store_true", help="few repeats (a smoke run)")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    repeats, warmup = (5, 1) if args.quick else (args.repeats, args.warmup)
    train, test = demos(25, args.dims, seed=0), demos(BATCH, args.dims, seed=1)
    prodmp, dmp = ProDMP(N_BASIS).fit(train), DMP(N_BASIS).fit(train)
    observed = test[:, :K]
    weights = torch.randn(BATCH, args.dims * (N_BASIS + 1), dtype=torch.float64)
    ours = {"prodmp": prodmp.mean_predictor(K, T=T), "dmp": dmp.mean_predictor(K, T=T)}
    goal = test[0, -1].numpy()
    calls = {
        ("prodmp cached", "single"): lambda: ours["prodmp"](observed[:1]),
        ("prodmp cached", "batched"): lambda: ours["prodmp"](observed),
        ("mp_pytorch", "single"): library_prodmp(args.dims, 1, observed[:1], weights[:1]),
        ("mp_pytorch", "batched"): library_prodmp(args.dims, BATCH, observed, weights),
        ("dmp cached", "single"): lambda: ours["dmp"](observed[:1]),
        ("dmp cached", "batched"): lambda: ours["dmp"](observed),
        ("movement_primitives", "single"): library_dmp(args.dims, observed[0].numpy(), goal),
    }
    medians = interleaved_medians(calls, warmup=warmup, repeats=repeats)
    per_item = {key: s / (BATCH if key[1] == "batched" else 1) for key, s in medians.items()}
    print(f"D = {args.dims}, k = {K}, {repeats} repeats, {args.threads} thread(s): "
          "seconds per trajectory (median)")  # fmt: skip
    for (name, mode), seconds in per_item.items():
        print(f"  {name:20s} {mode:8s} {seconds * 1e6:10.1f} us")
    pairs = (("prodmp cached", "mp_pytorch", "single"), ("prodmp cached", "mp_pytorch", "batched"),
             ("dmp cached", "movement_primitives", "single"))  # fmt: skip
    for ours_name, reference, mode in pairs:
        ratio = per_item[reference, mode] / per_item[ours_name, mode]
        verdict = "PASS" if ratio >= 10 else "FAIL"
        print(f"  {ours_name} vs {reference} ({mode}): {ratio:.1f}x faster "
              f"(target >= 10x: {verdict})")  # fmt: skip


if __name__ == "__main__":
    main()
