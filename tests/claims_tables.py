"""Small result tables for the claims' tests (:mod:`aepromp.claims`): each builder takes the
per-unit ratios ``effects`` (> 1: the way the claim says; < 1: the other way) and writes
them into the rows a claim compares."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence

import pandas as pd

from aepromp.generation.experiments import with_intervals
from aepromp.models.registry import RECURRENT_DECODERS
from aepromp.tables import SCHEMAS

#: Per-unit ratios of each verdict: all well above 1, all well below, all 1 (no difference:
#: every claim's margin is wider than none), and mixed. The builders scale them by a claim's
#: threshold where it has one (ten times faster, twice the error).
EFFECTS = {"holds": (5.0, 6.0, 4.0, 5.5, 4.5), "does not hold": (0.5, 0.4, 0.6, 0.45, 0.55),
           "no meaningful difference": (1.0,) * 5,
           "inconclusive": (3.0, 0.5, 3.0, 0.5, 3.0)}  # fmt: skip
MAIN = {"latent": 16, "hidden": 60, "batch_size": 10, "seq_len": 50, "kl_factor": 1e-6}
SEEDS = (0, 1, 2, 3, 4)


def effect(effects: Sequence[float], i: int) -> float:
    """The ``i``-th unit's ratio (cycling through ``effects``)."""
    return effects[i % len(effects)]


def full(name: str, rows: list[dict]) -> pd.DataFrame:
    """``rows`` as the table ``name``: every column of its schema (absent ones NA), cast to
    the declared dtypes; columns the schema does not declare (yet) are kept."""
    schema = SCHEMAS[name]
    frame = pd.DataFrame(rows)
    for column in schema.columns:
        if column not in frame:
            frame[column] = pd.NA
    extra = [c for c in frame.columns if c not in schema.columns]
    return frame[[*schema.columns, *extra]].astype(dict(schema.columns))


# ---------------------------------------------------------------- autoencoders


def ae_tables(runs: list[tuple[str, dict, dict[str, float]]]) -> dict[str, pd.DataFrame]:
    """``ae_grid`` and ``ae_runs`` of ``runs``: (experiment, run parameters over the main
    setting, metric -> value)."""
    grid, listed = [], []
    for experiment, params, metrics in runs:
        init = "random" if params["model"] in RECURRENT_DECODERS else "zeros"
        run = {**MAIN, "init_state": init, "seed": 0, **params}
        listed.append({"experiment": experiment, **run})
        grid += [{"metric": m, "value": v, **run, "epochs": 2} for m, v in metrics.items()]
    return {"ae_grid": full("ae_grid", grid), "ae_runs": full("ae_runs", listed)}


def main_runs(values: Callable[[str, int], dict[str, float]], models: Sequence[str]):
    """The main runs of ``models`` x :data:`SEEDS` with the metrics ``values(model, seed)``."""
    return ae_tables([("main", {"model": m, "seed": s}, values(m, s))
                      for m in models for s in SEEDS])  # fmt: skip


# ---------------------------------------------------------------- prediction

ACTIONS = ("A001", "A007", "A023", "A032")
OBSERVED = (4, 30)


def prediction_table(
    groups: Sequence[dict],
    value: Callable[[dict], float],
    experiment: str = "main",
    actions: Sequence[str] = ACTIONS,
    samples: int = 2,
) -> pd.DataFrame:
    """``prediction`` mse rows of ``groups`` (space, method, seed and kl_factor) x actions x
    observed frames x samples, valued ``value(row)``; the ProMP's rows come as the thesis'
    ``sample`` estimate and as a ``mean`` estimate of the opposite trend (1 / value), which
    the claims must not read."""
    rows = []
    for group, action, observed, sample in itertools.product(groups, actions, OBSERVED,
                                                             range(samples)):  # fmt: skip
        row = {"experiment": experiment, "model": None if group["space"] == "joint"
               else group["space"], "action": action, "sample_id": f"S{sample}{action}",
               "observed": observed, "observed_fraction": observed / 50, "metric": "mse",
               "status": "ok", **group}  # fmt: skip
        row["value"] = value(row)
        if row["method"] == "promp":
            rows += [{**row, "estimate": "sample"}, {**row, "estimate": "mean",
                                                     "value": 1 / row["value"]}]  # fmt: skip
        else:
            rows.append({**row, "estimate": "mean"})
    return full("prediction", rows)


def groups(spaces: Sequence[str], methods: Sequence[str], seeds=SEEDS, **extra) -> list[dict]:
    """Every space x method x seed (the joint space's ProMP in every replicate, its velocity
    baselines, which draw nothing, at one NA seed)."""
    return [{"space": space, "method": method, "seed": seed, **extra}
            for space in spaces for method in methods
            for seed in ([None] if space == "joint" and method != "promp" else seeds)]  # fmt: skip


def timing_table(seconds: dict[tuple[str, str], Sequence[float]]) -> pd.DataFrame:
    """``prediction_timing`` rows of (method, space) -> seconds at each observed frames, on
    the full path one at a time, and rows of the cached path and of batches (1 / seconds)
    that the claims must not read."""
    rows = []
    for (method, space), values in seconds.items():
        for observed, value in zip(OBSERVED, values, strict=True):
            base = {"method": method, "space": space, "action": "A001", "observed": observed,
                    "repeats": 5, "n_trajectories": 1, "threads": 1}  # fmt: skip
            rows += [{**base, "mode": "single", "path": "full", "seconds": value},
                     {**base, "mode": "single", "path": "cached", "seconds": 1 / value},
                     {**base, "mode": "batched", "path": "full", "seconds": 1 / value}]  # fmt: skip
    return full("prediction_timing", rows)


# ---------------------------------------------------------------- generation


def generation_table(values: Callable[[str, int], float], metric: str, models) -> pd.DataFrame:
    """``generation`` rows of ``metric`` of the AE-ProMPs of ``models`` x :data:`SEEDS` x two
    generation seeds, of all actions, valued ``values(model, seed)``, and an action's rows
    of the opposite trend that the claims must not read."""
    rows = []
    for model, seed, generation_seed in itertools.product(models, SEEDS, (0, 1)):
        base = {"model": model, "space": model, "seed": seed, "generation_seed": generation_seed,
                "metric": metric, "n": 10}  # fmt: skip
        rows += [{**base, "action": "all", "value": values(model, seed)},
                 {**base, "action": "A001", "value": 1 / values(model, seed)}]  # fmt: skip
    return with_intervals(full("generation_part", rows))


def generation_timing(seconds: dict[tuple[str, str], float]) -> pd.DataFrame:
    """``generation_timing`` rows of (model, space) -> seconds, one at a time, and batched
    rows (1 / seconds) that the claims must not read."""
    rows = [{"model": model, "space": space, "mode": mode, "seconds": time,
             "repeats": 5, "n_trajectories": 1, "threads": 1}
            for (model, space), value in seconds.items()
            for mode, time in (("single", value), ("batched", 1 / value))]  # fmt: skip
    return full("generation_timing", rows)


def primitive_table(value: Callable[[dict], float]) -> dict[str, pd.DataFrame]:
    """``prediction`` rows of the ProMP and the ProDMP in the joint space and two AE spaces
    x seeds x actions x observed frames x samples: the mse of both estimates and the start
    jumps of the posterior mean, valued ``value(row)``; the mse of the posterior mean comes
    as the opposite trend (1 / value), which the claims must not read."""
    rows = []
    for space, method, seed, action, observed, sample, metric in itertools.product(
        ("joint", "linear", "lstm"), ("promp", "prodmp"), SEEDS, ACTIONS[:2], OBSERVED,
        range(2), ("mse", "start_jump", "velocity_jump"),
    ):  # fmt: skip
        row = {"experiment": "main", "space": space, "method": method, "seed": seed,
               "model": None if space == "joint" else space, "action": action,
               "sample_id": f"S{sample}{action}", "observed": observed,
               "observed_fraction": observed / 50, "metric": metric, "status": "ok"}  # fmt: skip
        row["value"] = value(row)
        if metric == "mse":
            rows += [{**row, "estimate": "sample"},
                     {**row, "estimate": "mean", "value": 1 / row["value"]}]  # fmt: skip
        else:
            rows.append({**row, "estimate": "mean"})
    return {"prediction": full("prediction", rows)}
