"""The claims of thesis section 4.4.2, prediction time (``prediction_timing``): wall times
to predict one trajectory, one at a time, on the full path (condition on the observed
frames, then predict), at AE seed 0; the unit is the timed model.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..models.registry import PREDICTION_BASELINES
from .rows import (
    having,
    log_ratio,
    prediction_seconds,
    require,
)
from .rule import TIME, Claim, NotMeasured, Tables

#: "much faster": at least this ratio of wall times (the thesis measured about 50).
MUCH_FASTER = 10.0


def recurrent_overhead(tables: Tables) -> pd.Series:
    """Per recurrent AE space: log10 of the seconds to predict one trajectory with the
    thesis' algorithm (:data:`THESIS_ALGORITHM`, the mean over the observed frames) in that
    space over those in the linear AE's."""
    seconds = prediction_seconds(tables)
    if THESIS_ALGORITHM not in seconds.index.get_level_values("method"):
        raise NotMeasured(f"{THESIS_ALGORITHM} was not timed")
    per_space = seconds.loc[THESIS_ALGORITHM].groupby(level="space").mean()
    require(per_space.reset_index(), "space", ["linear"], f"the {THESIS_ALGORITHM} timings")
    recurrent = per_space.drop(["linear", "joint"], errors="ignore")
    if recurrent.empty:
        raise NotMeasured("no recurrent AE's space was timed")
    return np.log10(recurrent / per_space["linear"]).rename_axis("space")


#: The ProMP's prediction as the thesis timed it (section 4.4.2: condition frame by frame,
#: form the posterior, predict; the movement_primitives library), and ours (condition all
#: frames in one update, draw the posterior sample pathwise: :mod:`aepromp.timing`).
THESIS_ALGORITHM, OUR_ALGORITHM = "movement_primitives", "promp"


def ae_promp_faster(method: str):
    """The measure of "an AE-ProMP predicts much faster than the joint-space ProMP" with
    the ProMP's algorithm ``method`` (the same in both spaces): per autoencoder space and
    observed frames, log10 of the joint-space ProMP's seconds over the AE-ProMP's."""

    def measure(tables: Tables) -> pd.Series:
        seconds = having(prediction_seconds(tables).reset_index(), "method", [method],
                         "the prediction timings")  # fmt: skip
        seconds = seconds[seconds["method"] == method]
        require(seconds, "space", ["joint"], f"the {method} timings")
        seconds = seconds.set_index(["space", "observed"])["seconds"]
        joint = seconds.loc["joint"]
        latent = seconds.drop("joint", level="space")
        if latent.empty:
            raise NotMeasured("no AE-ProMP was timed")
        return log_ratio(joint.reindex(latent.index, level="observed"), latent)

    return measure


def baselines_faster(tables: Tables) -> pd.Series:
    """Per learned baseline, space and observed frames: log10 of the ProMP's seconds over
    the baseline's in that space."""
    seconds = prediction_seconds(tables)
    methods = set(seconds.index.get_level_values("method"))
    timed = [b for b in PREDICTION_BASELINES if b in methods]
    if "promp" not in methods or not timed:
        raise NotMeasured("the ProMP or the learned baselines were not timed")
    return pd.concat({b: log_ratio(seconds.loc["promp"], seconds.loc[b]) for b in timed},
                     names=["method"])  # fmt: skip


CLAIMS: tuple[Claim, ...] = (
    Claim(
        "pred_ae_promp_faster",
        "Predicting with an AE-ProMP is much faster than with the joint-space ProMP.",
        "4.4.2",
        "log10 of the joint-space ProMP's wall time over an AE-ProMP's to predict one "
        "trajectory with the thesis' algorithm in both (movement_primitives: condition frame "
        "by frame, form the posterior, predict; prediction_timing, method "
        "movement_primitives, path full, mode single, AE seed 0), per AE space (mean over "
        'the observed frames); holds above log10(10) ("much": ten times; the thesis measured '
        "about 50)",
        '"To predict a 50 frame long sequence with the joint space ProMP takes on average '
        'five seconds, while the AE ProMPs only take a bit more than 0.1 seconds."',
        "fig4_8",
        ("prediction_timing",),
        ae_promp_faster(THESIS_ALGORITHM),
        TIME,
        np.log10(MUCH_FASTER),
        unit=("space",),
    ),
    Claim(
        "pred_ae_promp_faster_ours",
        "Ours: with our algorithm too, an AE-ProMP predicts much faster than the joint-space "
        "ProMP.",
        "4.4.2",
        "the same ratio with our algorithm in both spaces (one batched update on all observed "
        "frames, a pathwise posterior sample; prediction_timing, method promp, path full, mode "
        "single, AE seed 0), per AE space; holds above log10(10)",
        "(ours, beside the thesis' statement on its algorithm)",
        "fig4_8",
        ("prediction_timing",),
        ae_promp_faster(OUR_ALGORITHM),
        TIME,
        np.log10(MUCH_FASTER),
        unit=("space",),
        ours=True,
    ),
    Claim(
        "pred_recurrent_overhead_negligible",
        "A recurrent AE adds no meaningful time to a prediction over the linear AE.",
        "4.4.2",
        "log10 of the wall time to predict one trajectory with the thesis' algorithm "
        "(prediction_timing, method movement_primitives, path full, mode single, mean over "
        "the observed frames, AE seed 0) in a recurrent AE's space over that in the linear "
        "AE's, per recurrent AE space; an equivalence: holds within 0 ± log10 1.5",
        '"The overhead from using a recurrent AE instead of a linear one seems neglectable."',
        "fig4_8",
        ("prediction_timing",),
        recurrent_overhead,
        TIME,
        unit=("space",),
        equivalent=True,
    ),
    Claim(
        "pred_baselines_faster",
        "The learned baselines predict faster than the ProMP.",
        "4.4.2",
        "log10 of the ProMP's wall time over a learned baseline's (LSTM-3LR, GRU) in the same "
        "space to predict one trajectory (prediction_timing, path full, mode single), per "
        "baseline x space x observed frames; holds above 0",
        '"the baselines actually outperform all ProMP based models by quite a bit. This is '
        'the case because the conditioning takes a long time."',
        "fig4_8",
        ("prediction_timing",),
        baselines_faster,
        TIME,
        unit=("method", "space"),
    ),
)
