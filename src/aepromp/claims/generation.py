"""The claims of thesis section 4.5, motion generation (``generation``,
``generation_timing``), and the thesis' remarks on generated skeletons (section 4.4.7).

Generated motion is measured over all actions (``action`` all) and averaged over the
generation seeds; the unit is the AE seed (the timed model for wall times), and each
AE-ProMP is compared with the one of the same architecture but one part (thesis figure
3.1). Ratios are compared on a log10 scale.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..models.registry import GENERATION_BASELINES, RECURRENT_DECODERS
from .autoencoders import rank_correlation
from .prediction import VAE_PAIRS
from .rows import (
    DECODER_PAIRS,
    generation_seconds,
    generation_values,
    having,
    log_ratio,
    metric_rows,
    prediction_seconds,
    require,
    table,
)
from .rule import FRAMES, RANK, RATIO, TIME, Claim, NotMeasured, Tables

#: The throw action (thesis section 4.5: the linear decoders' hardest to generate).
THROW = "A007"
#: The selfie action (section 4.5: some of its generated samples look seated).
SELFIE = "A032"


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


def promp_seconds(seconds: pd.Series, joint: bool = True) -> pd.Series:
    """The ProMPs' rows of ``seconds`` (:func:`generation_seconds`: a generator is an
    AE-ProMP where its model is its space) per space, the joint space's too with ``joint``."""
    return pd.Series({space: value for (model, space), value in seconds.items()
                      if model == space and (joint or space != "joint")},
                     dtype="float64").rename_axis("space")  # fmt: skip


def faster_than_joint(tables: Tables) -> pd.Series:
    """Per autoencoder space: log10 of the joint-space ProMP's seconds to generate one
    motion over the AE-ProMP's."""
    seconds = generation_seconds(tables)
    if ("joint", "joint") not in seconds.index:
        raise NotMeasured("the joint-space ProMP's generation was not timed")
    latent = promp_seconds(seconds, joint=False)
    if latent.empty:
        raise NotMeasured("no AE-ProMP's generation was timed")
    return np.log10(seconds[("joint", "joint")] / latent).rename_axis("space")


def generates_faster_than_predicts(tables: Tables) -> pd.Series:
    """Per space (the joint space's too): log10 of the ProMP's seconds to predict one
    trajectory (the thesis' path, mean over the observed frames) over its seconds to
    generate one motion."""
    predict = prediction_seconds(tables)
    if "promp" not in predict.index.get_level_values("method"):
        raise NotMeasured("the ProMP's prediction was not timed")
    predict = predict.loc["promp"].groupby(level="space").mean()
    return log_ratio(predict, promp_seconds(generation_seconds(tables))).rename_axis("space")


def all_generate_faster(tables: Tables) -> pd.Series:
    """Per generator (the ProMP: :func:`generates_faster_than_predicts`; LSTM-3LR) and space:
    log10 of its seconds to predict one trajectory (the mean over the observed frames) over
    its seconds to generate one motion."""
    ratios = {"promp": generates_faster_than_predicts(tables)}
    predict, generate = prediction_seconds(tables), generation_seconds(tables)
    if "lstm3lr" in predict.index.get_level_values("method") and "lstm3lr" in (
        generate.index.get_level_values("model")
    ):
        lstm3lr = predict.loc["lstm3lr"].groupby(level="space").mean()
        ratios["lstm3lr"] = log_ratio(lstm3lr, generate.loc["lstm3lr"]).rename_axis("space")
    return pd.concat(ratios, names=["method"])


def throw_hardest(tables: Tables) -> pd.Series:
    """Per linear-decoder AE-ProMP (Linear AE, LSTM AE Linear) and AE seed: log10 of the FID
    of its generated throws (A007) over the mean FID of its other actions."""
    rows = table(tables, "generation", ["model", "space", "seed", "action", "metric", "value"])
    rows = metric_rows(rows, "generation", ["fid"])
    models = ["linear", "lstm_ae_linear"]
    rows = having(rows[rows["model"] == rows["space"]], "model", models, "the FID rows")
    rows = rows[rows["model"].isin(models) & (rows["action"] != "all")]
    require(rows, "action", [THROW], "the FID rows")
    fid = rows.groupby(["model", "seed", "action"])["value"].mean().unstack("action")
    return log_ratio(fid[THROW], fid.drop(columns=THROW).mean(axis=1))


def recurrent_decoders_slower(tables: Tables) -> pd.Series:
    """Per pair of an AE-ProMP with a recurrent decoder and one with a linear decoder: log10
    of the first's seconds to generate one motion over the second's."""
    latent = promp_seconds(generation_seconds(tables), joint=False)
    recurrent = [s for s in latent.index if s in RECURRENT_DECODERS]
    linear = [s for s in latent.index if s not in RECURRENT_DECODERS]
    if not recurrent or not linear:
        raise NotMeasured("the generation timing lacks a recurrent or a linear decoder")
    pairs = {(r, s): np.log10(latent[r] / latent[s]) for r in recurrent for s in linear}
    return pd.Series(pairs, dtype="float64").rename_axis(["recurrent", "linear"])


def per_action(tables: Tables, metric: str) -> pd.DataFrame:
    """``metric`` of the generated motion of every action (not ``all``) of the AE-ProMPs and
    of real motion, mean over the generation seeds: a table of (model, seed) x action."""
    rows = table(tables, "generation", ["model", "space", "seed", "action", "metric", "value"])
    rows = metric_rows(rows, "generation", [metric])
    rows = rows[(rows["action"] != "all") & (rows["model"] == rows["space"])]
    require(rows, "model", ["real"], f"the {metric} rows")
    return rows.groupby(["model", "seed", "action"])["value"].mean().unstack("action")


def static_where_little_moves(tables: Tables) -> pd.Series:
    """Per AE-ProMP and AE seed: Spearman's rank correlation over the actions between real
    motion's mean speed and the generated motion's mean speed relative to it (real motion
    of the seed's replicate: the same test-performer halves)."""
    speeds = per_action(tables, "mean_speed")
    real = speeds.loc["real"]
    generated = speeds.drop(index=["real", "joint"], level="model", errors="ignore")
    if generated.empty or real.shape[1] < 3:
        raise NotMeasured("fewer than 3 actions or no AE-ProMP's generated speeds")
    relative = generated.div(real, level="seed").dropna(how="all")
    return relative.apply(lambda row: rank_correlation(pd.DataFrame(
        {"real": real.loc[row.name[1]], "ratio": row})), axis=1)  # fmt: skip


def selfie_seated(tables: Tables) -> pd.Series:
    """Per AE-ProMP and AE seed: the share of seated frames of its generated selfies (A032)
    minus that of real selfies (of the seed's replicate)."""
    seated = per_action(tables, "seated_share")
    require(seated.columns.to_frame(), "action", [SELFIE], "the seated_share rows")
    real = seated.loc["real", SELFIE]
    generated = seated.drop(index=["real", "joint"], level="model", errors="ignore")[SELFIE]
    if generated.empty:
        raise NotMeasured("no AE-ProMP's generated selfies")
    return generated.sub(real, level="seed").dropna()


def baseline_values(tables: Tables, metric: str, baseline: str) -> pd.DataFrame:
    """``metric`` of the generated motion of all actions of ``baseline`` (a generation
    baseline) per space, mean over the generation seeds, as a table of AE seeds x spaces."""
    rows = table(tables, "generation", ["model", "space", "seed", "action", "metric", "value"])
    rows = metric_rows(rows, "generation", [metric])
    rows = having(rows[rows["action"] == "all"], "model", [baseline], f"the {metric} rows")
    rows = rows[rows["model"] == baseline]
    return rows.groupby(["seed", "space"])["value"].mean().unstack("space")


def lstm3lr_inhuman_with_lstm_decoder(tables: Tables) -> pd.Series:
    """Per LSTM/linear decoder pair and AE seed: log10 of LSTM-3LR's bone-length deviation
    in the LSTM-decoder space over that in the linear-decoder counterpart's."""
    values = baseline_values(tables, "bone_length_deviation", "lstm3lr")
    missing = [s for s in [*DECODER_PAIRS, *DECODER_PAIRS.values()] if s not in values]
    if missing:
        raise NotMeasured(f"LSTM-3LR generated no motion in the spaces {missing}")
    return pd.concat({lstm: log_ratio(values[lstm], values[linear])
                      for lstm, linear in DECODER_PAIRS.items()}, names=["pair"])  # fmt: skip


def lstm_encoder_body_size(tables: Tables) -> pd.Series:
    """Per AE seed: log10 of the linear AE-ProMP's bone-length deviation of generated motion
    over the LSTM AE Linear's (the same linear decoder, an LSTM encoder)."""
    return paired(tables, "bone_length_deviation", {"linear": "lstm_ae_linear"})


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
    seed: log10 of real motion's hand travel (of the seed's replicate) over the generated
    motion's."""
    models = ["linear", "lstm_ae_linear"]
    values = generation_values(tables, TRAVEL, [*models, "real"])
    return pd.concat({m: log_ratio(values["real"], values[m]) for m in models},
                     names=["model"])  # fmt: skip


def linear_first_frames(tables: Tables) -> pd.Series:
    """Per LSTM/linear decoder pair on one encoder and AE seed: log10 of the start speed
    ratio of the LSTM-decoder AE-ProMP's generated motion over the linear-decoder one's."""
    return paired(tables, "start_speed_ratio", DECODER_PAIRS)


def linear_stretch(tables: Tables) -> pd.Series:
    """Per linear/LSTM decoder pair and AE seed: log10 of the linear decoder's bone-length
    deviation over the LSTM decoder's."""
    linear_first = {linear: lstm for lstm, linear in DECODER_PAIRS.items()}
    return paired(tables, "bone_length_deviation", linear_first)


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
    Claim(
        "gen_faster_than_joint",
        "The AE-ProMPs generate motion vastly faster than the joint-space ProMP.",
        "4.5",
        "log10 of the joint-space ProMP's wall time over an AE-ProMP's to generate one "
        "motion (generation_timing, mode single, AE seed 0), per AE space; holds above "
        'log10(10) ("vastly": ten times; our reading)',
        '"Both AE ProMPs outperform the baselines now, and still vastly outperform the joint '
        'space ProMP."',
        "fig4_18",
        ("generation_timing",),
        faster_than_joint,
        TIME,
        np.log10(10.0),
        unit=("space",),
    ),
    Claim(
        "gen_faster_than_prediction",
        "The ProMPs generate motion faster than they predict it.",
        "5",
        "log10 of the ProMP's wall time to predict one trajectory (prediction_timing, method "
        "promp, path full, mode single, mean over the observed frames) over its wall time to "
        "generate one motion (generation_timing, mode single), AE seed 0, per space (the "
        "joint space's too); holds above 0",
        '"The conditioning also takes a lot of time, which means that the ProMPs generate '
        'motions faster than they can predict them."',
        "fig4_18",
        ("prediction_timing", "generation_timing"),
        generates_faster_than_predicts,
        TIME,
        unit=("space",),
    ),
    Claim(
        "gen_lstm_encoder_body_size",
        "The LSTM encoder keeps the body size of generated motion more constant than the "
        "linear encoder (both with a linear decoder).",
        "4.5",
        "log10 of the bone-length deviation of the linear AE-ProMP's generated motion over the "
        "LSTM AE Linear's (generation bone_length_deviation, all actions, mean over "
        "generation seeds), per AE seed; holds above 0",
        '"The models using an LSTM as an encoder have in common that the size of the human '
        'body is more constant than without using one."',
        "fig_generation_quality",
        ("generation",),
        lstm_encoder_body_size,
        RATIO,
    ),
    Claim(
        "gen_lstm3lr_inhuman_lstm_decoder",
        "LSTM-3LR's generated motion is less of human shape with an LSTM decoder than with a "
        "linear one.",
        "4.5",
        "log10 of the bone-length deviation of LSTM-3LR's generated motion in the LSTM-decoder "
        "space over that in its linear-decoder counterpart's (LSTM AE - LSTM AE Linear, LSTM "
        "VAE - LSTM VAE Linear; generation bone_length_deviation, all actions, mean over "
        "generation seeds), per pair x AE seed; holds above 0",
        '"Most trajectories generated from the LSTM-3LR with an LSTM decoder could barely be '
        'considered of human shape"',
        "fig_generation_quality",
        ("generation",),
        lstm3lr_inhuman_with_lstm_decoder,
        RATIO,
    ),
    Claim(
        "gen_all_faster_than_prediction",
        "Every generator (the ProMPs and LSTM-3LR) generates motion faster than it predicts it.",
        "4.5",
        "log10 of a generator's wall time to predict one trajectory (prediction_timing, "
        "method promp or lstm3lr, path full, mode single, mean over the observed frames) over "
        "its wall time to generate one motion (generation_timing, mode single), AE seed 0, "
        "per generator x space; holds above 0",
        '"All models became faster because there was nothing to encode, and in the case of the '
        'ProMPs also no necessary conditioning."',
        "fig4_18",
        ("prediction_timing", "generation_timing"),
        all_generate_faster,
        TIME,
        unit=("method", "space"),
    ),
    Claim(
        "gen_linear_throw_hardest",
        "Of the actions, the linear-decoder AE-ProMPs generate the throw worst.",
        "4.5",
        "log10 of the FID of the generated throws (A007) over the mean FID of the other "
        "actions, of the Linear AE's and the LSTM AE Linear's ProMPs (generation fid, per "
        "action, mean over generation seeds), per model x AE seed; holds above 0",
        '"So the only action the linear decoder models struggled with a lot was the throw action."',
        "fig4_19",
        ("generation",),
        throw_hardest,
        RATIO,
    ),
    Claim(
        "gen_recurrent_decoders_slower",
        "The AE-ProMPs with recurrent decoders generate noticeably slower than those with "
        "linear decoders.",
        "4.5",
        "log10 of the wall time to generate one motion of an AE-ProMP with a recurrent decoder "
        "(RNN AE, LSTM AE, LSTM VAE) over one with a linear decoder (Linear AE, LSTM AE "
        "Linear, LSTM VAE Linear; generation_timing, mode single, AE seed 0), per pair; holds "
        "above 0",
        '"Now there is a noticeable difference in how fast the different AEs decode."',
        "fig4_18",
        ("generation_timing",),
        recurrent_decoders_slower,
        TIME,
        unit=("recurrent", "linear"),
    ),
    Claim(
        "gen_static_where_little_moves",
        "Generated motion is most static, against real motion, for the actions that move least.",
        "4.5",
        "Spearman's rank correlation over the actions between real motion's mean joint speed "
        "and the AE-ProMP's generated mean speed over real's (generation mean_speed, per "
        "action, mean over generation seeds), per AE-ProMP x AE seed; holds above 0",
        "\"This seems to happen more often when the motion doesn't actually have that much "
        'movement in it."',
        "fig_generation_magnitude",
        ("generation",),
        static_where_little_moves,
        RANK,
    ),
    Claim(
        "gen_selfie_seated",
        "The AE-ProMPs generate more seated selfies than real motion has.",
        "4.5",
        "the share of seated frames of the AE-ProMP's generated selfies (A032) minus that of "
        "real selfies (generation seated_share, mean over generation seeds), per AE-ProMP x "
        "AE seed; holds above 0",
        '"some of the samples retrieved from the ProMPs also look like the movement is '
        'performed while the person is sitting"',
        "fig4_20",
        ("generation",),
        selfie_seated,
        FRAMES,
    ),
)
