"""Prediction, picture and timing tables of the prediction figures' tests, with their constants."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from aepromp.figures.select import prediction_rows
from aepromp.plots import timing as tm
from aepromp.tables import BAND_JOINTS, COORD_COLUMNS, PREDICTION, PREDICTION_TIMING

ACTIONS = {"A001": "drink water", "A007": "throw", "A023": "hand waving", "A032": "taking a selfie",
           "A038": "salute"}  # fmt: skip
N_FRAMES = 50
OBSERVED = (4, 30)
AE = {"latent": 16, "hidden": 60, "batch_size": 10, "seq_len": 50, "init_state": "zeros",
      "epochs": 5}  # fmt: skip
SPACES = ("joint", "linear", "rnn", "lstm", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear")
METHODS = ("promp", "lstm3lr", "gru", "zero_velocity", "constant_velocity")


def prediction_table(
    experiment: str = "main",
    spaces=("joint", "linear", "lstm_vae"),
    seeds=(0, 1),
    actions=("A001", "A007"),
    observed=OBSERVED,
    samples=3,
    bases=(("gaussian", 25, 1e-3),),
    kl_factors=(1e-6,),
    methods=("promp",),
    metric="mse",
    estimate="mean",
    seed=0,
    variant=None,
) -> pd.DataFrame:
    """A ``prediction`` table (:data:`aepromp.tables.PREDICTION`): every combination of the
    arguments, all status ok; ``variant`` defaults to "raw" for ``estimate="predictive"``
    (None otherwise).

    The joint space has no AE run (NA parameters, one NA seed); ``metric="mse_frame"`` gives
    one row per predicted frame k <= t < T.
    """
    rng = np.random.default_rng(seed)
    if variant is None and estimate == "predictive":
        variant = "raw"
    records = []
    for space, method, (basis, n_basis, width), kl in itertools.product(
        spaces, methods, bases, kl_factors
    ):
        run = {"model": None, **dict.fromkeys(AE), "kl_factor": None}
        if space != "joint":
            run = {"model": space, **AE, "kl_factor": kl}
        for s, action, k, sample in itertools.product(
            [None] if space == "joint" else seeds, actions, observed, range(samples)
        ):
            base = {"experiment": experiment, "space": space, "method": method, **run, "seed": s,
                    "action": action, "action_name": ACTIONS[action],
                    "sample_id": f"S001C001P001R{sample + 1:03d}{action}", "observed": k,
                    "observed_fraction": round(k / N_FRAMES, 2), "estimate": estimate,
                    "variant": variant, "promp_basis": basis, "n_basis": n_basis, "width": width,
                    "status": "ok"}  # fmt: skip
            frames = range(k, N_FRAMES) if metric == "mse_frame" else [None]
            for frame in frames:
                value = float(rng.lognormal(np.log(0.01), 0.5))
                records.append({**base, "metric": metric, "frame": frame, "value": value})
    return PREDICTION.conform(pd.DataFrame(records))


def selected(table: pd.DataFrame) -> pd.DataFrame:
    """The rows as a draw function hands them to a plot: with the column ``ok``."""
    return prediction_rows(table, "test")


def spoil(table: pd.DataFrame, where: pd.Series | pd.Index, status: str) -> pd.DataFrame:
    """``table`` with the rows ``where`` of ``status`` and without a value."""
    table = table.copy()
    table.loc[where, "status"] = status
    table.loc[where, "value"] = np.nan
    return table


def ok_mean(rows: pd.DataFrame, keys: list[str]) -> pd.Series:
    """Mean of the ok values per keys: an independent aggregation of the figures' cells."""
    return rows[rows["status"] == "ok"].groupby(keys)["value"].mean()


#: The band columns of the prediction pictures (m).
BAND_COLUMNS = [f"band_{joint}" for joint in BAND_JOINTS]


def picture_table(figure: str = "fig4_16", observed: int = 4) -> pd.DataFrame:
    """Ground truth and two predictions of one sample: a skeleton moving right over time."""
    rng = np.random.default_rng(3)
    pose = rng.normal(scale=0.3, size=(25, 3))
    records = []
    for order, label, mse, seconds in [(0, "ground truth", np.nan, np.nan),
                                       (1, "joint-space ProMP", 0.0123, 5.2),
                                       (2, "Linear AE", 0.0456, 0.104)]:  # fmt: skip
        for frame in range(N_FRAMES):
            coords = (pose + [0.01 * frame, 0, 0]).reshape(-1)
            records.append({"figure": figure, "label": label, "order": order,
                            "sample_id": "S001C001P001R001A007", "action": "A007",
                            "observed": observed, "mse": mse, "seconds": seconds,
                            "frame": frame,
                            **dict(zip(COORD_COLUMNS, coords, strict=True)),
                            **dict.fromkeys(BAND_COLUMNS, 0.05 * order
                                            if order and frame >= observed
                                            else np.nan)})  # fmt: skip
    return pd.DataFrame(records)


def prediction_timing(
    methods=(("promp", "linear", 0.02), ("promp", "joint", 0.5), ("promp", "lstm", 0.03),
             ("movement_primitives", "joint", 4.0)),
    observed=OBSERVED,
    cached=True,
) -> pd.DataFrame:  # fmt: skip
    """A ``prediction_timing`` table: per (method, space, seconds) of ``methods``, mode and
    observed count a row of path "full" (batched: a tenth of the time) and, if ``cached``,
    one of the ProMP's path "cached" at a fifth of its full time."""
    paths = [(m, s, t, "full") for m, s, t in methods]
    if cached:
        paths += [(m, s, t / 5, "cached") for m, s, t in methods if m == "promp"]
    records = [
        {"method": method, "space": space, "action": "A001", "path": path, "mode": mode,
         "observed": k, "seconds": seconds * (1 if mode == "single" else 0.1) * (1 + k / 100),
         "repeats": 5, "n_trajectories": 1 if mode == "single" else 40, "threads": 1}
        for (method, space, seconds, path), mode, k in itertools.product(paths, tm.MODES,
                                                                         observed)
    ]  # fmt: skip
    return PREDICTION_TIMING.conform(pd.DataFrame(records))
