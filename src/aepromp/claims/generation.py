"""The claims of thesis section 4.5, motion generation (``generation``,
``generation_timing``), and the thesis' remarks on generated skeletons (section 4.4.7).

Generated motion is measured over all actions (``action`` all) and averaged over the
generation seeds; the unit is the AE seed, and each AE-ProMP is compared with the one of
the same architecture but one part (thesis figure 3.1). Ratios are compared on a log10
scale.
"""

from __future__ import annotations

import pandas as pd

from ..models.registry import GENERATION_BASELINES
from .prediction import VAE_PAIRS
from .rows import generation_seconds, generation_values, log_ratio
from .rule import RATIO, TIME, Claim, NotMeasured, Tables

#: Each autoencoder with a linear decoder and the one with the LSTM decoder on the same LSTM
#: encoder (thesis figure 3.1).
LINEAR_DECODER_PAIRS = {"lstm_ae_linear": "lstm", "lstm_vae_linear": "lstm_vae"}


def faster_than_lstm3lr(tables: Tables) -> pd.Series:
    """Per LSTM-3LR (:data:`GENERATION_BASELINES`: the thesis' and ours told the action) and
    space that has it: log10 of its seconds to generate one motion over the AE-ProMP's of
    that space."""
    seconds = generation_seconds(tables)
    timed = [b for b in GENERATION_BASELINES if b in seconds.index.get_level_values("model")]
    if not timed:
        raise NotMeasured("LSTM-3LR generation was not timed")
    ratios = {}
    for baseline in timed:
        lstm3lr = seconds.loc[baseline]
        promp = pd.Series({space: seconds.get((space, space)) for space in lstm3lr.index},
                          dtype="float64")  # fmt: skip
        ratios[baseline] = log_ratio(lstm3lr, promp)
    return pd.concat(ratios, names=["model"])


def paired(tables: Tables, metric: str, pairs: dict[str, str]) -> pd.Series:
    """Per pair (key over value of ``pairs``) and AE seed: log10 of ``metric`` of the first
    model's AE-ProMP over the second's."""
    values = generation_values(tables, metric, [*pairs, *pairs.values()])
    return pd.concat({first: log_ratio(values[first], values[second])
                      for first, second in pairs.items()}, names=["pair"])  # fmt: skip


def vae_static(tables: Tables) -> pd.Series:
    """Per AE/VAE pair and AE seed: log10 of the AE-ProMP's mean joint speed over the
    VAE-ProMP's."""
    return paired(tables, "mean_speed", {ae: vae for vae, ae in VAE_PAIRS.items()})


#: How far generated motion travels (:func:`aepromp.generation.metrics.hand_travel`: robust
#: to joint noise, where the range of motion is inflated by jitter and stretched bones).
TRAVEL = "hand_travel"


def linear_conservative(tables: Tables) -> pd.Series:
    """Per linear-decoder AE-ProMP of the thesis' remark (Linear AE, LSTM AE Linear) and AE
    seed: log10 of real motion's hand travel over the generated motion's."""
    models = ["linear", "lstm_ae_linear"]
    values = generation_values(tables, TRAVEL, models)
    rows = tables["generation"]
    real = rows[(rows["model"] == "real") & (rows["action"] == "all")
                & (rows["metric"] == TRAVEL)]["value"]  # fmt: skip
    if real.empty:
        raise NotMeasured("the real motion's hand travel was not measured")
    return pd.concat({m: log_ratio(pd.Series(real.mean(), index=values.index), values[m])
                      for m in models}, names=["model"])  # fmt: skip


def linear_first_frames(tables: Tables) -> pd.Series:
    """Per LSTM/linear decoder pair on one encoder and AE seed: log10 of the start speed
    ratio of the LSTM-decoder AE-ProMP's generated motion over the linear-decoder one's."""
    pairs = {lstm: linear for linear, lstm in LINEAR_DECODER_PAIRS.items()}
    return paired(tables, "start_speed_ratio", pairs)


def linear_stretch(tables: Tables) -> pd.Series:
    """Per linear/LSTM decoder pair and AE seed: log10 of the linear decoder's bone-length
    deviation over the LSTM decoder's."""
    return paired(tables, "bone_length_deviation", LINEAR_DECODER_PAIRS)


CLAIMS: tuple[Claim, ...] = (
    Claim(
        "gen_faster_than_lstm3lr",
        "The AE-ProMPs generate motion faster than LSTM-3LR.",
        "4.5",
        "log10 of LSTM-3LR's wall time over the AE-ProMP's to generate one 50-frame motion in "
        "the same latent space (generation_timing, mode single), per space; holds above 0",
        '"Both AE ProMPs outperform the baselines now, and still vastly outperform the joint '
        'space ProMP."',
        "fig4_18",
        ("generation_timing",),
        faster_than_lstm3lr,
        TIME,
        unit=("model", "space"),
    ),
    Claim(
        "gen_vae_static",
        "The VAE-ProMPs generate more static motion than the ProMPs of their AE counterparts.",
        "4.5",
        "log10 of the mean joint speed (m/s) of the AE-ProMP's generated motion over the "
        "VAE-ProMP's (LSTM AE - LSTM VAE, LSTM AE Linear - LSTM VAE Linear; generation "
        "mean_speed, all actions, mean over generation seeds; the real motion's is in the "
        "same table), per pair x AE seed; holds above 0",
        '"One result of using VAEs is that the movements are more static, meaning that two '
        'frames next to each other differ less than other models."',
        "fig_generation_magnitude",
        ("generation",),
        vae_static,
        RATIO,
    ),
    Claim(
        "gen_linear_conservative",
        "The ProMPs of the linear-decoder AEs (Linear AE, LSTM AE Linear) generate motion that "
        "moves less far than real motion.",
        "4.5",
        "log10 of the hand travel (per hand the norm of the 5-95 % range of its trajectory "
        "smoothed over 9 frames, mean over hands and motions; robust to joint noise, "
        "metric_sensitivity; generation hand_travel, all actions) of real test motion (mean "
        "over generation seeds) over the AE-ProMP's (mean over generation seeds), per model x "
        "AE seed; holds above 0",
        '"They also do seem to perform quite good in general, albeit much more conservative in '
        'how far they move."',
        "fig_generation_magnitude",
        ("generation",),
        linear_conservative,
        RATIO,
    ),
    Claim(
        "gen_linear_stretch",
        "Linear decoders stretch the skeleton: their bone lengths deviate more than the LSTM "
        "decoders'.",
        "4.4.7",
        "log10 of the bone-length deviation of the generated motion of a linear-decoder "
        "AE-ProMP over that of the LSTM-decoder one on the same encoder (LSTM AE Linear - LSTM "
        "AE, LSTM VAE Linear - LSTM VAE; generation bone_length_deviation, all actions, mean "
        "over generation seeds), per pair x AE seed; holds above 0",
        '"Here the linear decoder helps a little bit. You can see a bit more of the throwing '
        'movement, although not anatomically correct, because the arm gets a lot longer."',
        "fig_generation_quality",
        ("generation",),
        linear_stretch,
        RATIO,
    ),
    Claim(
        "gen_linear_first_frame",
        "The linear decoders generate good motion from the first frame, where the LSTM "
        "decoders do not.",
        "4.5",
        "log10 of the start speed ratio (mean joint displacement per frame over the first 5 "
        "frames over that of the rest; generation start_speed_ratio, all actions, mean over "
        "generation seeds) of the LSTM-decoder AE-ProMP's generated motion over its "
        "linear-decoder counterpart's (LSTM AE - LSTM AE Linear, LSTM VAE - LSTM VAE Linear), "
        "per pair x AE seed; holds above 0",
        '"the AE and the LSTM AE with the linear decoder produce as expected good results '
        'right away"',
        "fig4_19",
        ("generation",),
        linear_first_frames,
        RATIO,
    ),
)
