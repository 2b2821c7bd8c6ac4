"""The thesis' claims (:mod:`aepromp.claims`): the verdict rule, every claim on constructed
tables that make it hold, fail and stay inconclusive, the table and the ``claims`` command."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aepromp import cli
from aepromp.claims import CLAIM_TABLES, CLAIMS, NotMeasured, claims_table
from aepromp.claims.rows import mean_errors
from aepromp.claims.rule import EQUIVALENCE_VERDICTS, Margin, claimed_side, judge
from aepromp.figures.registry import FIGURES
from aepromp.prediction.compare import failure_rates
from aepromp.tables import CLAIM_UNITS, read_table, table_differences, write_table
from aepromp.tables import CLAIMS as CLAIMS_SCHEMA
from claims_tables import (
    EFFECTS,
    SEEDS,
    ae_tables,
    effect,
    generation_table,
    generation_timing,
    groups,
    main_runs,
    prediction_table,
    primitive_table,
    timing_table,
)

# ---------------------------------------------------------------- the rule


#: Student's t quantile of 97.5 % with 4 degrees of freedom (from a table, not scipy).
T_975_4 = 2.7764451051977987


@pytest.mark.parametrize(
    ("values", "verdict"),
    [
        ([0.5, 0.6, 0.4, 0.55, 0.45], "holds"),  # clear
        ([-0.5, -0.6, -0.4, -0.55, -0.45], "does not hold"),  # opposite
        ([0.01, -0.02, 0.0, 0.015, -0.005], "no meaningful difference"),  # absent
        ([0.06, 0.07, 0.05, 0.08, 0.065], "no meaningful difference"),  # certain but small
        ([0.5, -0.4, 0.3, -0.2, 0.1], "inconclusive"),  # straddling the margin
        ([0.15, 0.3, 0.05, 0.2, 0.1], "inconclusive"),  # above 0, not surely above the margin
        ([0.5], "inconclusive"),  # one unit: no interval
    ],
)  # fmt: skip
def test_judge_decides_by_the_interval_of_the_mean_against_the_margin(values, verdict) -> None:
    seeds = pd.Index(range(len(values)), name="seed")
    assert judge(pd.Series(values, index=seeds), margin=0.1).verdict == verdict


def test_the_interval_is_students_t_of_the_mean_over_the_units() -> None:
    values = np.array([0.5, 0.6, 0.4, 0.55, 0.45])
    half = T_975_4 * values.std(ddof=1) / np.sqrt(len(values))
    measured = judge(pd.Series(values, index=pd.Index(range(5), name="seed")), margin=0.1)
    assert measured.measured == pytest.approx(values.mean())
    assert (measured.ci_low, measured.ci_high) == pytest.approx(
        (values.mean() - half, values.mean() + half), rel=1e-12
    )
    # Below a threshold: the claimed side is negative, the interval stays on the value scale.
    below = judge(pd.Series(3.0 - values, index=pd.Index(range(5), name="seed")),
                  threshold=3.0, greater=False, margin=0.1)  # fmt: skip
    assert below.verdict == "holds"
    assert (below.ci_low, below.ci_high) == pytest.approx((3 - measured.ci_high,
                                                           3 - measured.ci_low))  # fmt: skip
    assert np.isnan(judge(pd.Series([1.0], index=pd.Index([0], name="seed"))).ci_low)


def test_the_probability_of_improvement_is_the_share_of_units_on_the_claimed_side() -> None:
    seeds = pd.Index(range(5), name="seed")
    assert judge(pd.Series([0.5, -0.1, 0.0, 0.2, 0.3], index=seeds)).p_improvement == 0.7
    below = judge(pd.Series([0.5, -0.1, 0.0, 0.2, 0.3], index=seeds), greater=False)
    assert below.p_improvement == pytest.approx(0.3)


def test_conditions_are_averaged_within_a_seed_and_the_joint_space_joins_every_seed() -> None:
    cells = pd.MultiIndex.from_tuples(
        [("lstm", 0.0), ("rnn", 0.0), ("lstm", 1.0), ("rnn", 1.0), ("joint", np.nan)],
        names=["space", "seed"],
    )
    measured = judge(pd.Series([1.0, 3.0, 5.0, 7.0, 9.0], index=cells))
    # seed 0: lstm 1, rnn 3, joint 9; seed 1: lstm 5, rnn 7, joint 9
    assert measured.values == (("seed=0.0", 13 / 3), ("seed=1.0", 7.0))
    assert dict(measured.conditions) == {"space=joint": 9.0, "space=lstm": 3.0, "space=rnn": 5.0}
    assert measured.units == 2


def test_a_unit_is_named_by_the_levels_of_its_index() -> None:
    cells = pd.MultiIndex.from_tuples([("lstm", 0), ("rnn", 1)], names=["model", "seed"])
    named = (("model=lstm", 1.0), ("model=rnn", 2.0))
    assert judge(pd.Series([1.0, 2.0], index=cells), unit=("model",)).values == named
    seeds = pd.Index([3, 4], name="seed")
    assert judge(pd.Series([1.0, 2.0], index=seeds)).values == (("seed=3", 1.0), ("seed=4", 2.0))
    with pytest.raises(ValueError, match=r"no level \['seed'\]"):
        judge(pd.Series([1.0, 2.0], index=pd.Index(["a", "b"], name="space")))


def test_judge_refuses_values_that_are_not_finite_and_empty_measurements() -> None:
    with pytest.raises(ValueError, match="not finite"):
        judge(pd.Series([0.1, np.inf], index=pd.Index([0, 1], name="seed")))
    with pytest.raises(NotMeasured):
        judge(pd.Series([], dtype=float))
    with pytest.raises(ValueError, match="margin must be finite and > 0"):
        Margin(0.0, "none")


def test_claimed_side_measures_the_effect_in_margins_from_the_threshold() -> None:
    assert claimed_side(2.0, 1.0, 5.0, 1.0, True, 0.5) == (2.0, 0.0, 8.0)
    assert claimed_side(2.0, 1.0, 5.0, 3.0, False, 2.0) == (0.5, -1.0, 1.0)


# ---------------------------------------------------------------- the claims, case by case


def ratio_runs(experiment, cells, values):
    """Runs of ``experiment``: ``cells`` (run parameters), metrics ``values(i, cell)``."""
    return ae_tables([(experiment, cell, values(i, cell)) for i, cell in enumerate(cells)])


def kl_runs(e, model):
    factors = (0.0, 1e-4, 1.0)
    return ae_tables([("kl", {"model": model, "kl_factor": f, "seed": s},
                       {"mse": effect(e, s) ** i}) for s in SEEDS
                      for i, f in enumerate(factors)])  # fmt: skip


#: The cells of the constructed basis sweeps.
SWEEP_CELLS = [("gaussian", n, w) for n in (5, 25) for w in (1e-3, 5e-2)]
#: The recurrent AEs' spaces of the constructed basis sweeps.
RECURRENT_SPACES = ("lstm", "rnn", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear")


def sweep_table(latent_unstable, diverged=None):
    """A basis sweep of the 4 :data:`SWEEP_CELLS` per space: in space s the first
    ``latent_unstable[s]`` cells have a latent error (mse_latent) 1000 times the others', and
    in the first ``diverged[s]`` cells a decoded prediction diverged (mse NaN)."""
    diverged = diverged or {}
    sweep_groups = [{"space": space, "method": "promp", "seed": None if space == "joint" else 0,
                     "promp_basis": b, "n_basis": n, "width": w}
                    for space in latent_unstable for b, n, w in SWEEP_CELLS]  # fmt: skip
    table = prediction_table(sweep_groups, lambda r: 1.0, experiment="basis_sweep",
                             actions=("A001",))  # fmt: skip
    cell = [SWEEP_CELLS.index(c) for c in zip(table["promp_basis"], table["n_basis"],
                                              table["width"], strict=True)]  # fmt: skip
    unstable = np.array(cell) < table["space"].map(latent_unstable).to_numpy()
    failed = (np.array(cell) < table["space"].map(diverged).fillna(0).to_numpy()) & table[
        "sample_id"
    ].str.startswith("S0").to_numpy()
    latent = table.assign(metric="mse_latent", value=np.where(unstable, 1000.0, 1.0))
    table.loc[failed, ["value", "status"]] = [np.nan, "diverged"]
    latent.loc[failed, "status"] = "diverged"
    return {"prediction": pd.concat([table, latent], ignore_index=True)}


def sweep(e):
    """2 latent-unstable cells of 4 in the linear AE's space; in a recurrent AE's 1 where
    the unit's ratio ``e`` is > 1, 2 where it is 1, else 3; 4 in the joint space (not
    compared)."""
    unstable = {"linear": 2, "joint": 4}
    unstable |= {s: int(2 - np.sign(np.log(effect(e, i)))) for i, s in enumerate(RECURRENT_SPACES)}
    return sweep_table(unstable)


def pred(groups_, value, **kw):
    return {"prediction": prediction_table(groups_, value, **kw)}


def unit(row):
    """A unit index of a prediction row: its seed (0 for the joint space) and observed."""
    seed = 0 if pd.isna(row["seed"]) else int(row["seed"])
    return seed + len(SEEDS) * (row["observed"] == 30)


def latent_only(e, r):
    """The unit's ratio in an autoencoder's space, 1 in the joint space (which joins every
    seed's unit)."""
    return 1.0 if r["space"] == "joint" else effect(e, unit(r))


def lstm_vae_pair(e):
    ae = ("lstm", "lstm_ae_linear")
    return pred(groups(["lstm", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear"], ["promp"]),
                lambda r: effect(e, unit(r)) if r["space"] in ae else 1.0)  # fmt: skip


def baselines(spaces, e, when=None):
    def value(r):
        ratio = effect(e, unit(r))
        if when is not None and r["observed"] != when:
            ratio = 1 / ratio  # the other observed fraction says the opposite
        return 1.0 if r["method"] == "promp" else ratio

    return pred(groups(spaces, ["promp", "lstm3lr", "gru"]), value)


def kl_prediction(e, model):
    """The ProMP's error falls with the KL factor where the unit's ratio is > 1."""
    factors = [0.0, 1e-4, 1.0]
    return pred([{**g, "kl_factor": f} for g in groups([model], ["promp"]) for f in factors],
                lambda r: effect(e, unit(r)) ** -factors.index(r["kl_factor"]),
                experiment="kl")  # fmt: skip


def main_case(e):
    """The main runs of the six autoencoders, consistent with every main-setting claim: MSE
    linear 1, LSTM AE Linear e, the others e²; the recurrent decoders' first frames e times
    the rest's, the linear decoders' equal; a decode spread of 4 mm for the recurrent decoders
    where e > 1, for the linear ones where e < 1, else 0."""

    def metrics(model, seed):
        ratio = effect(e, seed)
        recurrent = model in ("rnn", "lstm", "lstm_vae")
        spread = ratio > 1 if recurrent else ratio < 1
        return {"mse": {"linear": 1.0, "lstm_ae_linear": ratio}.get(model, ratio**2),
                "mse_first": ratio if recurrent else 1.0, "mse_rest": 1.0,
                "decode_spread": 0.004 if spread else 0.0}  # fmt: skip

    return main_runs(metrics, ["linear", "rnn", "lstm", "lstm_vae", "lstm_ae_linear",
                               "lstm_vae_linear"])  # fmt: skip


def ae_promp_timing(e, method, other=(1.0, 1.0)):
    """The joint-space ProMP ``10 e`` times slower than the AE-ProMPs with ``method``, and
    ``other`` times their seconds with the other algorithm (which the claim must not read)."""
    spaces = ("linear", "lstm", "rnn", "lstm_vae", "lstm_ae_linear")
    seconds = {}
    for name, factor in ((method, 1.0), *[(m, other[0]) for m in ("promp", "movement_primitives")
                                          if m != method]):  # fmt: skip
        seconds[(name, "joint")] = (1.0, 1.0)
        seconds |= {(name, s): (factor / (10 * effect(e, i)),) * 2 for i, s in enumerate(spaces)}
    return {"prediction_timing": timing_table(seconds)}


#: The (baseline, space) pairs of the constructed prediction timings.
TIMED_BASELINES = [("lstm3lr", "lstm"), ("gru", "lstm"), ("lstm3lr", "lstm_vae"),
                   ("gru", "lstm_vae"), ("lstm3lr", "lstm_ae_linear")]  # fmt: skip


def baseline_timing(e):
    seconds = {("promp", s): (1.0, 1.0) for _, s in TIMED_BASELINES}
    seconds |= {(b, s): (1 / effect(e, i),) * 2 for i, (b, s) in enumerate(TIMED_BASELINES)}
    return {"prediction_timing": timing_table(seconds)}


def generation_pairs(e, metric, bigger):
    models = ("lstm", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear")
    return {"generation": generation_table(
        lambda m, s: effect(e, s) if m in bigger else 1.0, metric, models)}  # fmt: skip


def future_generation(e, metric, thesis, future):
    """The thesis model's ``metric`` ``e`` times the future models' (1)."""
    return {"generation": generation_table(lambda m, s: effect(e, s), metric, (thesis,)),
            "generation_future": generation_table(lambda m, s: 1.0, metric, future)}  # fmt: skip


def future_nlpca(e):
    """The main runs of :func:`main_case` (the linear AE's errors 1) and NLPCA's errors
    1 / ``e``."""
    main = main_case(e)
    future = ae_tables([("future", {"model": "nlpca", "seed": s},
                         {"mse": 1 / effect(e, s), "mse_first": 1 / effect(e, s)})
                        for s in SEEDS])  # fmt: skip
    return {name: pd.concat([main[name], future[name]], ignore_index=True) for name in main}


def future_action_vae(e):
    """The shared LSTM VAE's error 1 (as in :func:`lstm_vae_pair`), the per-action VAEs'
    1 / ``e``."""
    shared = prediction_table(groups(["lstm_vae"], ["promp"]), lambda r: 1.0)
    own = prediction_table(groups(["lstm_vae_action"], ["promp"]),
                           lambda r: 1 / effect(e, unit(r)), experiment="future")  # fmt: skip
    return {"prediction": pd.concat([shared, own], ignore_index=True)}


def seed_spread(e, model, than):
    """Main runs of ``model`` and ``than`` whose log10 MSE lies (seed - 2) times the
    unit's log ratio from their median: ``model``'s where the ratio is > 1, ``than``'s where
    it is < 1 (the other model's MSE is 1 in every seed)."""

    def metrics(name, seed):
        log = np.log10(effect(e, seed))
        spread = max(log, 0.0) if name == model else max(-log, 0.0)
        return {"mse": 10 ** ((seed - 2) * spread)}

    return main_runs(metrics, [model, than])


def init_state_runs(e):
    """The LSTM decoders' first frames ``e`` times the rest's from a random initial state
    (as in :func:`main_case`), equal to it from zeros."""
    return ae_tables([("init_state", {"model": m, "seed": s, "init_state": init},
                       {"mse_first": effect(e, s) if init == "random" else 1.0, "mse_rest": 1.0})
                      for m in ("lstm", "lstm_vae") for s in SEEDS
                      for init in ("random", "zeros")])  # fmt: skip


def sweep_errors(value):
    """A basis sweep of 3 x 3 Gaussian cells (5, 10, 25 bases; widths 1e-3, 1e-2, 5e-2) in
    seven spaces, decoded MSE ``value(space index, n_basis, width)``."""
    spaces = ("joint", *RECURRENT_SPACES, "linear")
    cells = [{"space": s, "method": "promp", "seed": None if s == "joint" else 0,
              "promp_basis": "gaussian", "n_basis": n, "width": w}
             for s in spaces for n in (5, 10, 25) for w in (1e-3, 1e-2, 5e-2)]  # fmt: skip
    return pred(cells, lambda r: value(spaces.index(r["space"]), r["n_basis"], r["width"]),
                experiment="basis_sweep", actions=("A001",))  # fmt: skip


def best_width(e, i, n):
    """The best width at ``n`` bases in space ``i``: narrower with more bases where the
    unit's ratio is > 1, wider where it is < 1, the same where it is 1."""
    widths = {5: 0, 10: 1, 25: 2}
    ratio = effect(e, i)
    order = (5e-2, 1e-2, 1e-3) if ratio > 1 else (1e-3, 1e-2, 5e-2) if ratio < 1 else (1e-2,) * 3
    return order[widths[n]]


def latent_sweep(unstable):
    """A basis sweep of the 4 :data:`SWEEP_CELLS` whose latent error is 1000 times the
    others' in the cells ``unstable[space]`` (indices)."""
    tables = sweep_table(dict.fromkeys(unstable, 0))
    rows = tables["prediction"]
    cell = [SWEEP_CELLS.index(c) for c in zip(rows["promp_basis"], rows["n_basis"],
                                              rows["width"], strict=True)]  # fmt: skip
    bad = [c in unstable[s] for s, c in zip(rows["space"], cell, strict=True)]
    latent = rows["metric"] == "mse_latent"
    rows.loc[latent & np.array(bad), "value"] = 1000.0
    return tables


def corner_sweep(e):
    """The corner cell (25 bases, width 0.05) unstable where the unit's ratio is > 1, a
    cell outside it where < 1, none where 1; seven spaces."""
    spaces = ("joint", "linear", *RECURRENT_SPACES)
    pattern = {1: {3}, -1: {1}, 0: set()}
    return latent_sweep({s: pattern[int(np.sign(np.log(effect(e, i))))]
                         for i, s in enumerate(spaces)})  # fmt: skip


def throws(e):
    """FID per action of the linear-decoder AE-ProMPs: the throw's ``e``, the others' 1."""
    rows = generation_table(lambda m, s: 1.0, "fid", ("linear", "lstm_ae_linear"))
    one = rows[rows["action"] == "A001"]
    throw = one.assign(action="A007", value=[effect(e, s) for s in one["seed"]])
    rows.loc[rows["action"] == "A001", "value"] = 1.0
    return {"generation": pd.concat([rows, throw], ignore_index=True)}


def action_rows(values, metric, models, actions=("A001", "A007", "A023", "A032")):
    """``generation`` rows of ``metric`` per action of ``models`` x :data:`SEEDS` x two
    generation seeds, valued ``values(model, seed, action)``."""
    rows = generation_table(lambda m, s: 1.0, metric, models)
    base = rows[rows["action"] == "A001"]
    parts = [base.assign(action=a, value=[values(m, s, a) for m, s in
                                          zip(base["model"], base["seed"], strict=True)])
             for a in actions]  # fmt: skip
    return pd.concat([rows[rows["action"] == "all"], *parts], ignore_index=True)


#: Real motion's mean speed per action of the constructed generation tables.
REAL_SPEED = {"A001": 1.0, "A007": 2.0, "A023": 3.0, "A032": 4.0}


def static_case(e):
    """The generated speed over real's rises with real speed where the unit's ratio is > 1,
    falls where < 1, is 1 where 1."""

    def speed(model, seed, action):
        real = REAL_SPEED[action]
        if model == "real":
            return real
        return real * (real / 2.5) ** float(np.sign(np.log(effect(e, seed))))

    return {"generation": action_rows(speed, "mean_speed", ("real", "lstm", "linear"))}


def seated_case(e):
    """Real selfies 10 % seated; generated ones 30 % where the unit's ratio is > 1, 0 % where
    < 1, 10 % where 1."""

    def share(model, seed, action):
        if model == "real" or action != "A032":
            return 0.1
        return 0.1 + 0.2 * float(np.sign(np.log(effect(e, seed))))

    return {"generation": action_rows(lambda m, s, a: max(share(m, s, a), 0.0), "seated_share",
                                      ("real", "lstm", "linear"))}  # fmt: skip


def in_spaces(spaces, e):
    """Each of ``spaces``' LSTM-3LR rows of the generation table with value ``e`` where the
    space has an LSTM decoder, else 1."""
    rows = generation_table(lambda m, s: effect(e, s) if m in ("lstm", "lstm_vae") else 1.0,
                            "bone_length_deviation", spaces)  # fmt: skip
    return {"generation": rows.assign(model="lstm3lr")}


#: The claims measured on the main autoencoder runs.
MAIN_CLAIMS = ("ae_linear_lowest", "ae_lstm_ae_linear_next", "ae_lstm_first_frames",
               "ae_decode_spread", "ae_lstm_ae_linear_beats_lstm",
               "ae_rnn_first_frames")  # fmt: skip
FOUR_SPACES = ["lstm", "lstm_vae", "lstm_ae_linear", "lstm_vae_linear"]


#: claim id -> tables from the per-unit ratios.
def promp_larger(metric: str):
    """A case of the primitives' claims: the ProMP's ``metric`` is the effect, the ProDMP's 1."""
    return lambda e: primitive_table(
        lambda r: effect(e, r["seed"]) if (r["method"], r["metric"]) == ("promp", metric) else 1.0
    )


CASES = {
    **dict.fromkeys(MAIN_CLAIMS, main_case),
    "ae_small_latent_worse": lambda e: ratio_runs(
        "latent_hidden",
        [{"model": m, "hidden": h, "latent": z} for m, h in (("linear", 30), ("linear", 60),
                                                              ("lstm", 30)) for z in (2, 8)],
        lambda i, c: {"mse": effect(e, i // 2) if c["latent"] == 2 else 1.0}),
    "ae_large_batch_worse": lambda e: ratio_runs(
        "batch_seq",
        [{"model": m, "seq_len": n, "batch_size": b} for m, n in (("rnn", 10), ("rnn", 30),
                                                                  ("linear", 10))
         for b in (5, 10, 40)],
        lambda i, c: {"mse": 2 * effect(e, i // 3) if c["batch_size"] == 40 else 1.0}),
    "ae_lstm_short_sequences": lambda e: ratio_runs(
        "batch_seq",
        [{"model": m, "seq_len": n, "batch_size": b} for m in ("lstm", "rnn")
         for n in (10, 20, 30) for b in (5, 10, 40)],
        lambda i, c: {"mse": (effect(e, i) if c["seq_len"] < 30 else 1 / effect(e, i))
                      if c["model"] == "lstm" else 1.0}),
    "ae_kl_mse_lstm_vae": lambda e: kl_runs(e, "lstm_vae"),
    "ae_kl_mse_lstm_vae_linear": lambda e: kl_runs(e, "lstm_vae_linear"),
    "pred_basis_tolerance": sweep,
    "pred_ae_promp_faster": lambda e: ae_promp_timing(e, "movement_primitives"),
    "pred_ae_promp_faster_ours": lambda e: ae_promp_timing(e, "promp"),
    "pred_baselines_faster": baseline_timing,
    "pred_more_observed": lambda e: pred(
        groups(["joint", "lstm"], ["promp"]),
        lambda r: latent_only(e, r) if r["observed"] == 4 else 1.0),
    "pred_hardest_actions": lambda e: pred(
        groups(["joint", "lstm"], ["promp"]),
        lambda r: latent_only(e, r) if r["action"] in ("A023", "A032") else 1.0),
    "pred_vae_better": lstm_vae_pair,
    "pred_promp_beats_baselines_lstm": lambda e: baselines(["lstm", "lstm_vae"], e),
    "pred_baselines_beat_promp_linear": lambda e: baselines(
        ["lstm_ae_linear", "lstm_vae_linear"], [1 / x for x in e], when=4),
    "pred_promp_beats_baselines_linear_60": lambda e: baselines(
        ["lstm_ae_linear", "lstm_vae_linear"], e, when=30),
    "pred_kl_lstm_vae": lambda e: kl_prediction(e, "lstm_vae"),
    "pred_kl_lstm_vae_linear": lambda e: kl_prediction(e, "lstm_vae_linear"),
    "gen_faster_than_lstm3lr": lambda e: {"generation_timing": generation_timing(
        {**{(s, s): 1.0 for s in ("lstm", "lstm_vae", "rnn")},
         **{(b, s): effect(e, i) for i, (b, s) in enumerate(
             [(b, s) for b in ("lstm3lr", "lstm3lr_action")
              for s in ("lstm", "lstm_vae", "rnn")])}})},
    "gen_vae_static": lambda e: generation_pairs(e, "mean_speed", ("lstm", "lstm_ae_linear")),
    "gen_linear_stretch": lambda e: generation_pairs(
        e, "bone_length_deviation", ("lstm_ae_linear", "lstm_vae_linear")),
    "future_action_vae": future_action_vae,
    "future_adversarial_fid": lambda e: future_generation(e, "fid", "linear", ("linear_adv",)),
    "future_graph_bones": lambda e: future_generation(e, "bone_length_deviation", "linear",
                                                      ("graph", "graph_fk")),
    "future_nlpca": future_nlpca,
    "gen_linear_conservative": lambda e: {"generation": pd.concat([
        generation_table(lambda m, s: 1 / effect(e, s), "hand_travel",
                         ("linear", "lstm_ae_linear")),
        generation_table(lambda m, s: 1.0, "hand_travel", ("real",))], ignore_index=True)},
    "gen_linear_first_frame": lambda e: generation_pairs(e, "start_speed_ratio",
                                                         ("lstm", "lstm_vae")),
    "ae_lstm_vae_linear_unstable": lambda e: seed_spread(e, "lstm_vae_linear", "lstm_vae"),
    "ae_lstm_ae_linear_inconsistent": lambda e: seed_spread(e, "lstm_ae_linear", "linear"),
    "ae_small_batch_best": lambda e: ratio_runs(
        "batch_seq",
        [{"model": m, "seq_len": n, "batch_size": b} for m, n in (("rnn", 10), ("lstm", 30),
                                                                  ("linear", 10))
         for b in (5, 10, 40)],
        lambda i, c: {"mse": 1.0 if c["batch_size"] == 5 else effect(e, i // 3)}),
    "ae_random_state_first_frames": init_state_runs,
    "pred_basis_thesis_setting": lambda e: sweep_errors(
        lambda i, n, w: 1 / effect(e, i) if (n, w) == (25, 1e-3) else 1.0),
    "pred_more_bases_narrower": lambda e: sweep_errors(
        lambda i, n, w: 1.0 if w == best_width(e, i, n) else 2.0),
    "pred_ae_promp_as_accurate": lambda e: pred(
        groups(["joint", "lstm", "rnn"], ["promp"]),
        lambda r: 1.0 if r["space"] == "joint" else (1 if r["space"] == "lstm" else 2)
        / effect(e, unit(r))),
    "pred_drink_easiest": lambda e: pred(
        groups(["lstm", "rnn"], ["promp"]),
        lambda r: 1 / effect(e, unit(r)) if r["action"] == "A001" else 1.0,
        actions=("A001", "A007", "A023", "A038")),
    "pred_salute_before_throw": lambda e: pred(
        groups(["lstm", "rnn"], ["promp"]),
        lambda r: effect(e, unit(r)) if r["action"] == "A007" else 1.0,
        actions=("A001", "A007", "A023", "A038")),
    "pred_vae_spaces_lowest": lambda e: pred(
        groups(FOUR_SPACES, ["promp"]),
        lambda r: 1 / effect(e, unit(r)) if r["space"] in ("lstm_vae", "lstm_vae_linear")
        else 1.0),
    "pred_baselines_prefer_linear_decoder": lambda e: pred(
        groups(FOUR_SPACES, ["lstm3lr", "gru"]),
        lambda r: effect(e, unit(r)) if r["space"] in ("lstm", "lstm_vae") else 1.0),
    "pred_promp_prefers_lstm_decoder": lambda e: pred(
        groups(FOUR_SPACES, ["promp"]),
        lambda r: effect(e, unit(r)) if r["space"] not in ("lstm", "lstm_vae") else 1.0),
    "pred_kl_linear_higher": lambda e: pred(
        [{**g, "kl_factor": f} for g in groups(["lstm_vae", "lstm_vae_linear"], ["promp"])
         for f in (0.0, 1e-6, 1e-2)],
        lambda r: (effect(e, unit(r)) if r["kl_factor"] < 1e-5 else 1 / effect(e, unit(r)))
        if r["space"] == "lstm_vae_linear" else 1.0, experiment="kl"),
    "pred_vae_without_kl_worse": lambda e: {"prediction": pd.concat([
        prediction_table([{**g, "kl_factor": f} for g in groups(["lstm_vae"], ["promp"])
                          for f in (0.0, 1e-2)],
                         lambda r: effect(e, unit(r)) if r["kl_factor"] == 0 else 1.0,
                         experiment="kl"),
        prediction_table(groups(["lstm"], ["promp"]), lambda r: 1.0)], ignore_index=True)},
    "gen_faster_than_joint": lambda e: {"generation_timing": generation_timing(
        {("joint", "joint"): 1.0,
         **{(s, s): 1 / (10 * effect(e, i)) for i, s in enumerate(RECURRENT_SPACES)}})},
    "gen_faster_than_prediction": lambda e: {
        "generation_timing": generation_timing(
            {(s, s): 1.0 for s in ("joint", *RECURRENT_SPACES)}),
        "prediction_timing": timing_table(
            {("promp", s): (effect(e, i),) * 2
             for i, s in enumerate(("joint", *RECURRENT_SPACES))})},
    "gen_lstm_encoder_body_size": lambda e: {"generation": generation_table(
        lambda m, s: effect(e, s) if m == "linear" else 1.0, "bone_length_deviation",
        ("linear", "lstm_ae_linear"))},
    "gen_lstm3lr_inhuman_lstm_decoder": lambda e: in_spaces(FOUR_SPACES, e),
    "pred_few_bases_worse": lambda e: sweep_errors(
        lambda i, n, w: effect(e, i) if n <= 5 else 1.0),
    "pred_lstm_spaces_low_sweep": lambda e: sweep_errors(
        lambda i, n, w: 1 / effect(e, [5, 10, 25].index(n) * 3 + [1e-3, 1e-2, 5e-2].index(w))
        if i in (1, 3) else 1.0),
    "pred_many_wide_unstable": corner_sweep,
    "pred_linear_salute_trouble": lambda e: pred(
        groups(["linear", "lstm", "rnn"], ["promp"]),
        lambda r: effect(e, unit(r)) if (r["space"], r["action"], r["observed"])
        == ("linear", "A038", 4) else 1.0, actions=("A001", "A007", "A038")),
    "pred_rnn_hand_waving": lambda e: pred(
        groups(["linear", "lstm", "rnn"], ["promp"]),
        lambda r: 1 / effect(e, unit(r)) if (r["space"], r["action"], r["observed"])
        == ("rnn", "A023", 30) else 1.0, actions=("A001", "A023")),
    "pred_vae_gain_linear": lambda e: pred(
        groups(FOUR_SPACES, ["promp"]),
        lambda r: effect(e, unit(r)) if r["space"] == "lstm_ae_linear" else 1.0),
    "pred_baselines_worse_hard_actions": lambda e: pred(
        groups(FOUR_SPACES, ["promp", "lstm3lr", "gru"]),
        lambda r: effect(e, unit(r)) if r["method"] != "promp" and r["action"] in ("A023", "A032")
        else 1.0),
    "gen_all_faster_than_prediction": lambda e: {
        "generation_timing": generation_timing(
            {**{(s, s): 1.0 for s in ("lstm", "rnn", "linear")},
             **{("lstm3lr", s): 1.0 for s in ("lstm", "lstm_vae")}}),
        "prediction_timing": timing_table(
            {(m, s): (effect(e, i),) * 2 for i, (m, s) in enumerate(
                [("promp", "lstm"), ("promp", "rnn"), ("promp", "linear"), ("lstm3lr", "lstm"),
                 ("lstm3lr", "lstm_vae")])})},
    "gen_linear_throw_hardest": throws,
    "ae_recurrent_comparable": lambda e: main_runs(
        lambda m, s: {"mse": effect(e, s) if m == "rnn" else 1.0}, ["rnn", "lstm", "lstm_vae"]),
    "pred_vaes_comparable": lambda e: pred(
        groups(["lstm_vae", "lstm_vae_linear"], ["promp"]),
        lambda r: effect(e, unit(r)) if r["space"] == "lstm_vae" else 1.0),
    "pred_recurrent_overhead_negligible": lambda e: {"prediction_timing": timing_table(
        {("movement_primitives", "linear"): (1.0, 1.0),
         **{("movement_primitives", s): (effect(e, i),) * 2
            for i, s in enumerate(RECURRENT_SPACES)}})},
    "gen_recurrent_decoders_slower": lambda e: {"generation_timing": generation_timing(
        {**{(s, s): 1.0 for s in ("linear", "lstm_ae_linear")},
         **{(s, s): effect(e, i) for i, s in enumerate(("rnn", "lstm", "lstm_vae"))}})},
    "gen_static_where_little_moves": static_case,
    "gen_selfie_seated": seated_case,
    # ours: the ProMP's start jumps and errors over the ProDMP's are the effects
    "prim_prodmp_starts_at_the_motion": promp_larger("start_jump"),
    "prim_prodmp_keeps_the_velocity": promp_larger("velocity_jump"),
    "prim_prodmp_more_accurate": promp_larger("mse"),
    # the ProDMP gains the effect from the latent spaces, the ProMP nothing
    "prim_latent_helps_prodmp_alike": lambda e: primitive_table(
        lambda r: effect(e, r["seed"]) if (r["method"], r["space"]) == ("prodmp", "joint")
        else 1.0),
}  # fmt: skip


def test_every_claim_has_its_cases() -> None:
    assert sorted(CASES) == sorted(CLAIMS)


#: An equivalence claim's verdict for each verdict its effects would give a claim of a
#: difference (:data:`aepromp.claims.rule.EQUIVALENCE_VERDICTS`); a spread (max over min)
#: is never below 1, so the mixed effects put every seed beyond the margin.
EQUIVALENT = {**EQUIVALENCE_VERDICTS,
              ("ae_recurrent_comparable", "inconclusive"): "does not hold"}  # fmt: skip


@pytest.mark.parametrize("verdict", list(EFFECTS))
@pytest.mark.parametrize("claim_id", list(CLAIMS))
def test_every_claim_holds_fails_and_is_inconclusive_as_its_tables_say(claim_id, verdict):
    tables = CASES[claim_id](EFFECTS[verdict])
    expected = verdict
    if CLAIMS[claim_id].equivalent:
        expected = EQUIVALENT.get((claim_id, verdict), EQUIVALENCE_VERDICTS[verdict])
    assert CLAIMS[claim_id].evaluate(tables).verdict == expected


def test_an_equivalence_claim_is_inconclusive_where_the_interval_leaves_the_margin() -> None:
    tables = CASES["ae_recurrent_comparable"]((1.0, 3.0, 1.0, 3.0, 1.0))
    measured = CLAIMS["ae_recurrent_comparable"].evaluate(tables)
    assert measured.verdict == "inconclusive"
    assert measured.p_improvement == 0.6  # three seeds of five within the margin


def test_a_measurement_is_the_mean_and_interval_over_the_seeds() -> None:
    measured = CLAIMS["ae_linear_lowest"].evaluate(CASES["ae_linear_lowest"](EFFECTS["holds"]))
    logs = np.log10(EFFECTS["holds"])
    half = T_975_4 * logs.std(ddof=1) / np.sqrt(len(logs))
    assert measured.units == len(SEEDS) == 5
    assert measured.measured == pytest.approx(logs.mean())
    assert (measured.ci_low, measured.ci_high) == pytest.approx((logs.mean() - half,
                                                                 logs.mean() + half))  # fmt: skip
    assert measured.p_improvement == 1.0 and measured.margin == pytest.approx(np.log10(1.1))


def test_decode_spread_is_measured_in_millimetres() -> None:
    measured = CLAIMS["ae_decode_spread"].evaluate(CASES["ae_decode_spread"](EFFECTS["holds"]))
    assert measured.measured == pytest.approx(4.0)


def test_the_prediction_claims_compare_the_trajectories_every_group_scored() -> None:
    rows = prediction_table(groups(["lstm", "lstm_vae"], ["promp"], seeds=(0,)),
                            lambda r: 1.0 if r["space"] == "lstm" else 2.0)  # fmt: skip
    rows = rows[rows["estimate"] == "sample"].copy()
    hard = (rows["space"] == "lstm_vae") & (rows["sample_id"] == "S0A001")
    rows.loc[hard, "value"] = 100.0  # scored by the VAE, diverged in the AE's space:
    failed = (rows["space"] == "lstm") & (rows["sample_id"] == "S0A001")
    rows.loc[failed, ["value", "status"]] = [np.nan, "diverged"]
    means = mean_errors(rows, ["space", "seed"], ["space"])
    assert means["lstm_vae"] == pytest.approx(2.0)  # the trajectory is left out of both


def test_a_claim_names_the_metric_or_column_its_table_lacks() -> None:
    tables = CASES["ae_decode_spread"](EFFECTS["holds"])
    tables["ae_grid"] = tables["ae_grid"].assign(metric="mse")
    with pytest.raises(ValueError, match="decode_spread"):
        CLAIMS["ae_decode_spread"].evaluate(tables)
    timing = CASES["pred_ae_promp_faster"](EFFECTS["holds"])
    with pytest.raises(ValueError, match=r"\['path'\]"):
        CLAIMS["pred_ae_promp_faster"].evaluate(
            {"prediction_timing": timing["prediction_timing"].drop(columns="path")}
        )
    with pytest.raises(ValueError, match="missing"):
        CLAIMS["pred_ae_promp_faster"].evaluate({})


def test_a_comparison_the_config_does_not_make_is_not_measured() -> None:
    tables = CASES["ae_large_batch_worse"](EFFECTS["holds"])
    small = tables["ae_grid"]["batch_size"] < 40
    tables = {name: table[table["batch_size"] < 40] for name, table in tables.items()}
    assert small.any()
    with pytest.raises(NotMeasured, match="batch_size"):
        CLAIMS["ae_large_batch_worse"].evaluate(tables)


# ---------------------------------------------------------------- the registry and the table


def test_the_registry_names_known_figures_and_tables_in_thesis_order() -> None:
    assert all(claim.figure in FIGURES for claim in CLAIMS.values())
    assert all(set(claim.tables) <= set(CLAIM_TABLES) for claim in CLAIMS.values())
    sections = [tuple(map(int, c.section.split("."))) for c in CLAIMS.values()]
    assert sections == sorted(sections)
    assert all(c.claim.endswith(".") and c.thesis and c.quantity for c in CLAIMS.values())


def all_tables(verdict: str = "holds") -> dict[str, pd.DataFrame]:
    """Every claim's tables of ``verdict`` put together: where two claims' rows name the
    same thing (a run's metric, a prediction, a timing), the first claim's row."""
    parts: dict[str, list[pd.DataFrame]] = {}
    for make in CASES.values():
        for name, table in make(EFFECTS[verdict]).items():
            parts.setdefault(name, []).append(table)
    tables = {}
    for name in CLAIM_TABLES:
        table = pd.concat(parts[name], ignore_index=True)
        keys = [c for c in table.columns if c not in MEASURED_COLUMNS]
        tables[name] = table.drop_duplicates(keys, ignore_index=True)
    return tables


#: The columns of a measurement (the rest name what was measured).
MEASURED_COLUMNS = ("value", "status", "seconds", "low", "high", "n", "epochs")


def test_claims_table_has_one_row_per_claim_and_an_unmeasured_claim_is_inconclusive() -> None:
    tables = all_tables()
    tables["ae_runs"] = tables["ae_runs"][tables["ae_runs"]["experiment"] != "latent_hidden"]
    table, units = claims_table(tables, "synthetic", "0123abc")
    assert list(table.columns) == list(CLAIMS_SCHEMA.columns)
    assert list(table["claim_id"]) == list(CLAIMS)
    rows = table.set_index("claim_id")
    assert (rows.loc[list(MAIN_CLAIMS), "verdict"] == "holds").all()
    assert rows.loc["gen_vae_static", "verdict"] == "holds"
    assert (table["data_source"] == "synthetic").all() and (table["commit"] == "0123abc").all()
    for claim_id in MAIN_CLAIMS:  # a unit per seed, whatever the conditions within it
        assert rows.loc[claim_id, "n_units"] == len(SEEDS)
        assert rows.loc[claim_id, "margin"] == CLAIMS[claim_id].margin.value
        assert rows.loc[claim_id, "margin_reason"] == CLAIMS[claim_id].margin.reason
        assert rows.loc[claim_id, "side"] == "above" and rows.loc[claim_id, "threshold"] == 0
    unmeasured = rows.loc["ae_small_latent_worse"]
    assert unmeasured["verdict"] == "inconclusive" and np.isnan(unmeasured["measured"])
    assert unmeasured["n_units"] == 0
    assert "ae_small_latent_worse" not in set(units["claim_id"])  # no units: not measured
    per_seed = units[units["breakdown"] == "unit"]
    assert per_seed.groupby("claim_id", sort=False).size().to_dict() == {
        c: n for c, n in rows["n_units"].items() if n}  # fmt: skip
    # Every seed's value is the mean over the claim's conditions within the seed, and every
    # condition's the mean over the seeds: ae_lstm_first_frames has two models.
    values = CLAIMS["ae_lstm_first_frames"].measure(tables)
    got = units[units["claim_id"] == "ae_lstm_first_frames"].set_index(["breakdown", "label"])
    by_seed = values.groupby(level="seed").mean()
    for seed, value in by_seed.items():
        assert got.loc[("unit", f"seed={seed}"), "measured"] == pytest.approx(value)
    by_model = values.groupby(level="model").mean()
    for model, value in by_model.items():
        assert got.loc[("condition", f"model={model}"), "measured"] == pytest.approx(value)
    assert "Not measured: no runs of experiment 'latent_hidden'" in unmeasured["quantity"]
    assert rows.loc["pred_vae_better", "thesis"] == CLAIMS["pred_vae_better"].thesis


def test_claims_table_names_every_claim_a_table_stops() -> None:
    tables = all_tables()
    tables["generation"] = tables["generation"][tables["generation"]["metric"] != "mean_speed"]
    stopped = r"2 claim\(s\) cannot be measured: gen_vae_static: .*; gen_static_where_little"
    with pytest.raises(ValueError, match=stopped):
        claims_table(tables, "synthetic", "0123abc")


def test_the_claims_command_writes_the_table_with_its_schema(tmp_path) -> None:
    paths = {}
    for name, table in all_tables("does not hold").items():
        paths[name] = tmp_path / f"{name}.parquet"
        table.to_parquet(paths[name])
    out, out_units = tmp_path / "claims.parquet", tmp_path / "claim_units.parquet"
    args = [f"--{name.replace('_', '-')}={path}" for name, path in paths.items()]
    args += ["--data-source", "ntu", "--commit", "0123abc", "--units", str(out_units)]
    assert cli.main(["claims", *args, "--out", str(out)]) == 0
    table = read_table(out, CLAIMS_SCHEMA)
    expected, expected_units = claims_table(all_tables("does not hold"), "ntu", "0123abc")
    pd.testing.assert_frame_equal(table, expected)
    pd.testing.assert_frame_equal(read_table(out_units, CLAIM_UNITS), expected_units)
    assert (table.set_index("claim_id").loc[list(MAIN_CLAIMS), "verdict"] == "does not hold").all()
    paths["ae_grid"].write_bytes(b"")
    assert cli.main(["claims", *args, "--out", str(tmp_path / "again.parquet")]) == 2
    assert not (tmp_path / "again.parquet").exists()


def test_the_markdown_table_gives_each_claim_its_verdict_range_and_units(tmp_path, capsys):
    tables = all_tables()
    tables["ae_runs"] = tables["ae_runs"][tables["ae_runs"]["experiment"] != "latent_hidden"]
    table, _ = claims_table(tables, "synthetic", "0123abc")
    path = tmp_path / "claims.parquet"
    write_table(table, path, CLAIMS_SCHEMA)
    assert cli.main(["claims", "--markdown", str(path)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "Data source: synthetic; commit 0123abc."
    assert lines[2:4] == ["| claim | section | the thesis' statement | verdict | measured "
                          "[95 % CI] | claimed | P(improvement) | units |",
                          "| --- | --- | --- | --- | --- | --- | --- | --- |"]  # fmt: skip
    rows = lines[4:]
    assert [row.split(" | ")[0] for row in rows] == [f"| `{c}`" for c in CLAIMS]
    first = table.iloc[0]
    assert rows[0] == (f"| `{first.claim_id}` | {first.section} | {first.claim} | "
                       f"{first.verdict} | {first.measured:+.3g} [{first.ci_low:+.3g}, "
                       f"{first.ci_high:+.3g}] | > 0 ± {first.margin:.3g} | 1.00 | "
                       f"{len(SEEDS)} |")  # fmt: skip
    unmeasured = rows[list(CLAIMS).index("ae_small_latent_worse")]
    assert unmeasured.endswith("| inconclusive | not measured | > 0 ± 0.0414 |  | 0 |")


def test_the_claims_command_names_the_options_measuring_needs(caplog) -> None:
    assert cli.main(["claims", "--ae-grid", "grid.parquet", "--out", "claims.parquet"]) == 2
    assert "measuring the claims needs --ae-runs --prediction" in caplog.text
    assert "--data-source --commit --units (or --markdown)" in caplog.text


def test_compare_runs_compares_every_claim_but_the_wall_times(tmp_path) -> None:
    """Two runs of one config have the same tables, so the same claims, but for those of
    wall times (``timed``): their numbers and verdicts may differ, not which units they have."""
    table, units = claims_table(all_tables(), "synthetic", "0123abc")
    timed = table["timed"]
    assert set(table.loc[timed, "claim_id"]) == {c.id for c in CLAIMS.values() if
                                                 {"prediction_timing", "generation_timing"}
                                                 & set(c.tables)}  # fmt: skip
    names = {"claims": "results/tables/claims.parquet",
             "claim_units": "results/tables/claim_units.parquet"}  # fmt: skip
    schemas = {"claims": CLAIMS_SCHEMA, "claim_units": CLAIM_UNITS}
    slower = {"claims": table.assign(commit="4567def"), "claim_units": units}
    for frame in slower.values():
        frame.loc[frame["timed"], "measured"] *= 1.5
    slower["claims"].loc[timed, "verdict"] = "inconclusive"
    other = {"claims": table.copy(), "claim_units": units.copy()}
    other["claims"].loc[~timed, "measured"] *= 1.5  # a table of the run differed
    other["claim_units"].loc[~other["claim_units"]["timed"], "measured"] *= 1.5
    fewer = {"claims": table, "claim_units": units.iloc[1:]}
    for run, frames in [("a", {"claims": table, "claim_units": units}), ("b", slower),
                        ("c", other), ("d", fewer)]:  # fmt: skip
        for name, frame in frames.items():
            write_table(frame, tmp_path / run / names[name], schemas[name])
    paths = list(names.values())
    assert table_differences(tmp_path / "a", tmp_path / "b", paths) == []
    assert len(table_differences(tmp_path / "a", tmp_path / "c", paths)) == 2
    assert table_differences(tmp_path / "a", tmp_path / "d", paths) != []


# ---------------------------------------------------------------- measured anew (issue 31)


def test_basis_tolerance_counts_failures_in_the_latent_space_not_the_decoders_range() -> None:
    """The recurrent AEs' ProMPs fail in 3 cells of 4 in their latent space, but their
    bounded decoders never let a joint diverge; the linear AE's fails in 1 cell, and its
    decoder lets 2 diverge."""
    tables = sweep_table({"linear": 1, **dict.fromkeys(RECURRENT_SPACES, 3)},
                         diverged={"linear": 2})  # fmt: skip
    rows = tables["prediction"]
    decoded = rows[(rows["metric"] == "mse") & (rows["estimate"] == "sample")]
    # the old measure: a cell fails when a decoded prediction diverged
    cells = failure_rates(decoded, ["space", "promp_basis", "n_basis", "width"])
    failing = (cells["failures"] > 0).groupby(cells["space"]).mean()
    old = judge((failing["linear"] - failing[list(RECURRENT_SPACES)]).rename_axis("space"),
                margin=0.1, unit=("space",))  # fmt: skip
    assert old.verdict == "holds"  # wrong: the recurrent spaces tolerate nothing
    assert CLAIMS["pred_basis_tolerance"].evaluate(tables).verdict == "does not hold"


def test_the_ae_promp_speed_up_is_timed_with_one_algorithm_in_both_spaces() -> None:
    """With the thesis' algorithm the joint space is 80x slower; our pathwise sampling makes
    the AE-ProMPs' share of the time larger (16x their thesis-algorithm seconds): 5x."""
    tables = ae_promp_timing((8.0,) * 5, "movement_primitives", other=(16.0, 16.0))
    assert CLAIMS["pred_ae_promp_faster"].evaluate(tables).measured == pytest.approx(np.log10(80))
    assert CLAIMS["pred_ae_promp_faster"].evaluate(tables).verdict == "holds"
    # the old measure timed our algorithm: it says the thesis' statement does not hold
    ours = CLAIMS["pred_ae_promp_faster_ours"].evaluate(tables)
    assert ours.measured == pytest.approx(np.log10(5)) and ours.verdict == "does not hold"


def _hands_moving(length: float, noise: float, seed: int) -> np.ndarray:
    """20 motions of 50 frames whose hands move ``length`` m, every coordinate with i.i.d.
    noise of ``noise`` m."""
    from aepromp.generation.metrics import HANDS
    from conftest import pose

    motion = np.repeat(pose()[None], 50, axis=0)
    for hand in HANDS:
        motion[:, hand] += np.linspace(0.0, length, 50)[:, None] * np.array([0.6, 0.8, 0.0])
    motions = np.stack([motion] * 20)
    return motions + np.random.default_rng(seed).normal(0.0, noise, motions.shape)


def test_how_far_generated_motion_moves_is_measured_without_its_jitter() -> None:
    """Generated motion whose hands move 0.35 m with 3 cm of jitter against real motion
    whose hands move 0.5 m, smooth: it moves less far, which the range of motion hides."""
    from aepromp.generation import metrics

    real = _hands_moving(0.5, 0.0, 0)
    values = {}
    for name in ("range_of_motion", "hand_travel"):
        measure = getattr(metrics, name)
        values[name] = {s: measure(_hands_moving(0.35, 0.03, s)) for s in SEEDS}
        values[name]["real"] = measure(real)

    def tables(name):
        generated = generation_table(lambda m, s: values[name][s], name,
                                     ("linear", "lstm_ae_linear"))  # fmt: skip
        real_rows = generation_table(lambda m, s: values[name]["real"], name, ("real",))
        return {"generation": pd.concat([generated, real_rows], ignore_index=True)}

    old = tables("range_of_motion")["generation"].assign(metric="hand_travel")
    assert CLAIMS["gen_linear_conservative"].evaluate({"generation": old}).verdict == (
        "does not hold"
    )  # the jitter's extent reads as motion
    assert CLAIMS["gen_linear_conservative"].evaluate(tables("hand_travel")).verdict == "holds"


def test_the_first_frames_claim_of_generation_reads_generated_motion() -> None:
    """The LSTM decoders reconstruct their first frames badly (ae_grid), but their generated
    motion starts as smoothly as the linear decoders': the generation claim sees that."""
    from aepromp.claims.autoencoders import first_frame_excess
    from aepromp.claims.rows import DECODER_PAIRS as LSTM_DECODERS

    tables = {**main_case(EFFECTS["holds"]),
              **generation_pairs(EFFECTS["no meaningful difference"], "start_speed_ratio",
                                 ("lstm", "lstm_vae"))}  # fmt: skip
    excess = first_frame_excess(tables, [*LSTM_DECODERS, *LSTM_DECODERS.values()])
    old = pd.concat({lstm: excess[lstm] - excess[linear]
                     for lstm, linear in LSTM_DECODERS.items()})  # fmt: skip
    assert judge(old).verdict == "holds"  # the reconstruction's first frames
    assert CLAIMS["gen_linear_first_frame"].evaluate(tables).verdict == "no meaningful difference"


# ---------------------------------------------------------------- the catalogue


def test_the_catalogue_and_the_registry_are_in_step() -> None:
    """Every claim of the registry but ours checks a statement of the catalogue; every
    statement names a registered claim or says why it is not checkable, never both."""
    from aepromp.claims.catalogue import CATALOGUE

    named = {statement.claim for statement in CATALOGUE if statement.claim}
    assert named <= set(CLAIMS)
    assert named == {c.id for c in CLAIMS.values() if not c.ours}
    assert all(bool(s.claim) != bool(s.reason) for s in CATALOGUE)
    assert all(s.quote and s.section.split(".")[0] in ("4", "5", "6") for s in CATALOGUE)
    sections = [tuple(map(int, s.section.split("."))) for s in CATALOGUE]
    assert sections == sorted(sections)  # in the thesis' order
    assert len(CLAIMS) >= 40
