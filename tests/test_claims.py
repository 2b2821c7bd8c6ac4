"""The thesis' claims (:mod:`aepromp.claims`): the verdict rule, every claim on constructed
tables that make it hold, fail and stay inconclusive, the table and the ``claims`` command."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aepromp import cli
from aepromp.claims import CLAIM_TABLES, CLAIMS, NotMeasured, claims_table
from aepromp.claims.rows import mean_errors
from aepromp.claims.rule import claimed_side, judge
from aepromp.figures.registry import FIGURES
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
    timing_table,
)

# ---------------------------------------------------------------- the rule


def test_judge_holds_only_when_every_unit_is_on_the_claimed_side() -> None:
    assert judge(pd.Series([0.1, 0.3, 0.2])).verdict == "holds"
    assert judge(pd.Series([-0.1, -0.3, 0.0])).verdict == "does not hold"  # 0 is not above
    assert judge(pd.Series([0.1, -0.3, 0.2])).verdict == "inconclusive"
    assert judge(pd.Series([0.5])).verdict == "inconclusive"  # one unit: no spread
    below = judge(pd.Series([1.0, 2.0, 6.0]), threshold=3.0, greater=False)
    assert below.verdict == "inconclusive"
    assert (below.measured, below.low, below.high, below.units) == (3.0, 1.0, 6.0, 3)
    assert judge(pd.Series([1.0, 2.0]), threshold=3.0, greater=False).verdict == "holds"


def test_a_unit_is_named_by_the_levels_of_its_index() -> None:
    cells = pd.MultiIndex.from_tuples([("lstm", 0), ("rnn", 1)], names=["model", "seed"])
    named = (("model=lstm, seed=0", 1.0), ("model=rnn, seed=1", 2.0))
    assert judge(pd.Series([1.0, 2.0], index=cells)).values == named
    seeds = pd.Index([3, 4], name="seed")
    assert judge(pd.Series([1.0, 2.0], index=seeds)).values == (("seed=3", 1.0), ("seed=4", 2.0))
    assert [unit for unit, _ in judge(pd.Series([1.0, 2.0], index=["a", "b"])).values] == ["a", "b"]


def test_judge_refuses_values_that_are_not_finite_and_empty_measurements() -> None:
    with pytest.raises(ValueError, match="not finite"):
        judge(pd.Series([0.1, np.inf]))
    with pytest.raises(NotMeasured):
        judge(pd.Series([], dtype=float))


def test_claimed_side_puts_the_threshold_at_0_and_the_claimed_side_right() -> None:
    assert claimed_side(2.0, 1.0, 5.0, 1.0, True) == (0.25, 0.0, 1.0)
    assert claimed_side(2.0, 1.0, 5.0, 3.0, False) == (0.5, -1.0, 1.0)


# ---------------------------------------------------------------- the claims, case by case


def ratio_runs(experiment, cells, values):
    """Runs of ``experiment``: ``cells`` (run parameters), metrics ``values(i, cell)``."""
    return ae_tables([(experiment, cell, values(i, cell)) for i, cell in enumerate(cells)])


def kl_runs(e, model):
    factors = (0.0, 1e-4, 1.0)
    return ae_tables([("kl", {"model": model, "kl_factor": f, "seed": s},
                       {"mse": effect(e, s) ** i}) for s in SEEDS
                      for i, f in enumerate(factors)])  # fmt: skip


def sweep(e):
    """Basis sweep of 4 cells per space: 2 unstable cells (a diverged prediction) in the
    linear AE's space, 1 in a recurrent AE's where the unit's ratio ``e`` is > 1, else 3, and
    4 in joint space (not compared)."""
    cells = [("gaussian", n, w) for n in (5, 25) for w in (1e-3, 5e-2)]
    recurrent = ("lstm", "rnn", "lstm_vae")
    unstable = {"linear": 2, "joint": 4}
    unstable |= {s: 1 if effect(e, i) > 1 else 3 for i, s in enumerate(recurrent)}
    sweep_groups = [{"space": space, "method": "promp", "seed": None if space == "joint" else 0,
                     "promp_basis": b, "n_basis": n, "width": w}
                    for space in unstable for b, n, w in cells]  # fmt: skip

    def value(row):
        cell = cells.index((row["promp_basis"], row["n_basis"], row["width"]))
        failed = cell < unstable[row["space"]] and row["sample_id"].startswith("S0")
        return np.nan if failed else 1.0

    table = prediction_table(sweep_groups, value, experiment="basis_sweep", actions=("A001",))
    table.loc[table["value"].isna(), "status"] = "diverged"
    return {"prediction": table}


def pred(groups_, value, **kw):
    return {"prediction": prediction_table(groups_, value, **kw)}


def unit(row):
    """A unit index of a prediction row: its seed (0 for the joint space) and observed."""
    seed = 0 if pd.isna(row["seed"]) else int(row["seed"])
    return seed + 3 * (row["observed"] == 30)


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
    linear 1, LSTM AE Linear e, the others e²; the LSTM decoders' first frames e times the
    rest's, the linear decoders' equal; a decode spread of 4 mm for the recurrent decoders
    where e > 1, else 0."""

    def metrics(model, seed):
        ratio = effect(e, seed)
        lstm, recurrent = model in ("lstm", "lstm_vae"), model in ("rnn", "lstm", "lstm_vae")
        return {"mse": {"linear": 1.0, "lstm_ae_linear": ratio}.get(model, ratio**2),
                "mse_first": ratio if lstm else 1.0, "mse_rest": 1.0,
                "decode_spread": 0.004 if recurrent and ratio > 1 else 0.0}  # fmt: skip

    return main_runs(metrics, ["linear", "rnn", "lstm", "lstm_vae", "lstm_ae_linear",
                               "lstm_vae_linear"])  # fmt: skip


def ae_promp_timing(e):
    spaces = ("linear", "lstm", "rnn")
    seconds = {("promp", "joint"): (1.0, 1.0)}
    seconds |= {("promp", s): (1 / (10 * effect(e, i)),) * 2 for i, s in enumerate(spaces)}
    return {"prediction_timing": timing_table(seconds)}


def baseline_timing(e):
    seconds = {("promp", s): (1.0, 1.0) for s in ("lstm", "lstm_vae")}
    seconds |= {
        (b, s): (1 / effect(e, i), 1 / effect(e, i + 1))
        for i, (b, s) in enumerate([("lstm3lr", "lstm"), ("gru", "lstm_vae")])
    }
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


#: The claims measured on the main autoencoder runs.
MAIN_CLAIMS = ("ae_linear_lowest", "ae_lstm_ae_linear_next", "ae_lstm_first_frames",
               "gen_linear_first_frame", "ae_decode_spread")  # fmt: skip
#: claim id -> tables from the per-unit ratios.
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
        lambda i, c: {"mse": effect(e, i // 3) if c["batch_size"] == 40 else 1.0}),
    "ae_lstm_short_sequences": lambda e: ratio_runs(
        "batch_seq",
        [{"model": m, "seq_len": n, "batch_size": b} for m in ("lstm", "rnn")
         for n in (10, 30) for b in (5, 10, 40)],
        lambda i, c: {"mse": (effect(e, i % 3) if c["seq_len"] == 10 else 1 / effect(e, i % 3))
                      if c["model"] == "lstm" else 1.0}),
    "ae_kl_mse_lstm_vae": lambda e: kl_runs(e, "lstm_vae"),
    "ae_kl_mse_lstm_vae_linear": lambda e: kl_runs(e, "lstm_vae_linear"),
    "pred_basis_tolerance": sweep,
    "pred_ae_promp_faster": ae_promp_timing,
    "pred_baselines_faster": baseline_timing,
    "pred_more_observed": lambda e: pred(
        groups(["joint", "lstm"], ["promp"]),
        lambda r: effect(e, unit(r) % 3) if r["observed"] == 4 else 1.0),
    "pred_hardest_actions": lambda e: pred(
        groups(["joint", "lstm"], ["promp"]),
        lambda r: effect(e, unit(r)) if r["action"] in ("A023", "A032") else 1.0),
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
         **{("lstm3lr", s): effect(e, i) for i, s in enumerate(("lstm", "lstm_vae", "rnn"))}})},
    "gen_vae_static": lambda e: generation_pairs(e, "mean_speed", ("lstm", "lstm_ae_linear")),
    "gen_linear_stretch": lambda e: generation_pairs(
        e, "bone_length_deviation", ("lstm_ae_linear", "lstm_vae_linear")),
    "future_action_vae": future_action_vae,
    "future_adversarial_fid": lambda e: future_generation(e, "fid", "linear", ("linear_adv",)),
    "future_graph_bones": lambda e: future_generation(e, "bone_length_deviation", "linear",
                                                      ("graph", "graph_fk")),
    "future_nlpca": future_nlpca,
    "gen_linear_conservative": lambda e: {"generation": pd.concat([
        generation_table(lambda m, s: 1 / effect(e, s), "range_of_motion",
                         ("linear", "lstm_ae_linear")),
        generation_table(lambda m, s: 1.0, "range_of_motion", ("real",))], ignore_index=True)},
}  # fmt: skip


def test_every_claim_has_its_cases() -> None:
    assert sorted(CASES) == sorted(CLAIMS)


@pytest.mark.parametrize("verdict", list(EFFECTS))
@pytest.mark.parametrize("claim_id", list(CLAIMS))
def test_every_claim_holds_fails_and_is_inconclusive_as_its_tables_say(claim_id, verdict):
    tables = CASES[claim_id](EFFECTS[verdict])
    assert CLAIMS[claim_id].evaluate(tables).verdict == verdict


def test_a_measurement_is_the_mean_and_range_over_the_units() -> None:
    measured = CLAIMS["ae_linear_lowest"].evaluate(CASES["ae_linear_lowest"](EFFECTS["holds"]))
    logs = np.log10(EFFECTS["holds"])
    assert measured.units == 3
    assert measured.measured == pytest.approx(logs.mean())
    assert (measured.low, measured.high) == pytest.approx((logs.min(), logs.max()))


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
    """Every claim's tables of ``verdict`` put together (the main runs once; where two
    claims' rows overlap, their values mix)."""
    parts: dict[str, list[pd.DataFrame]] = {}
    for make in CASES.values():
        for name, table in make(EFFECTS[verdict]).items():
            parts.setdefault(name, []).append(table)
    return {name: pd.concat(parts[name], ignore_index=True).drop_duplicates(ignore_index=True)
            for name in CLAIM_TABLES}  # fmt: skip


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
    for claim_id in MAIN_CLAIMS:  # a unit per value of the measure (seed, or model and seed)
        assert rows.loc[claim_id, "n_units"] == len(CLAIMS[claim_id].measure(tables)) >= 3
    unmeasured = rows.loc["ae_small_latent_worse"]
    assert unmeasured["verdict"] == "inconclusive" and np.isnan(unmeasured["measured"])
    assert unmeasured["n_units"] == 0
    assert "ae_small_latent_worse" not in set(units["claim_id"])  # no units: not measured
    assert units.groupby("claim_id", sort=False).size().to_dict() == {
        c: n for c, n in rows["n_units"].items() if n}  # fmt: skip
    for claim_id in MAIN_CLAIMS:  # every unit's value, named by its index levels
        values = CLAIMS[claim_id].measure(tables)
        got = units[units["claim_id"] == claim_id]
        np.testing.assert_array_equal(got["measured"], values.to_numpy(dtype=float))
        first = values.index[0] if isinstance(values.index[0], tuple) else (values.index[0],)
        levels = zip(values.index.names, first, strict=True)
        assert got["unit"].iloc[0] == ", ".join(str(k) if n is None else f"{n}={k}"
                                                for n, k in levels)  # fmt: skip
    assert "Not measured: no runs of experiment 'latent_hidden'" in unmeasured["quantity"]
    assert rows.loc["pred_vae_better", "thesis"] == CLAIMS["pred_vae_better"].thesis


def test_claims_table_names_every_claim_a_table_stops() -> None:
    tables = all_tables()
    tables["generation"] = tables["generation"][tables["generation"]["metric"] != "mean_speed"]
    with pytest.raises(ValueError, match=r"1 claim\(s\) cannot be measured: gen_vae_static"):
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
    assert lines[2:4] == ["| claim | section | the thesis' statement | verdict |",
                          "| --- | --- | --- | --- |"]  # fmt: skip
    rows = lines[4:]
    assert [row.split(" | ")[0] for row in rows] == [f"| `{c}`" for c in CLAIMS]
    first = table.iloc[0]
    assert rows[0] == (f"| `{first.claim_id}` | {first.section} | {first.claim} | "
                       f"{first.verdict} ({first.measured:+.3g}, range {first.low:+.3g} to "
                       f"{first.high:+.3g}, {len(SEEDS)} units) |")  # fmt: skip
    unmeasured = rows[list(CLAIMS).index("ae_small_latent_worse")]
    assert unmeasured.endswith("| inconclusive (not measured) |")


def test_the_claims_command_names_the_options_measuring_needs(caplog) -> None:
    assert cli.main(["claims", "--ae-grid", "grid.parquet", "--out", "claims.parquet"]) == 2
    assert "measuring the claims needs --ae-runs --prediction" in caplog.text
    assert "--data-source --commit --units (or --markdown)" in caplog.text


def test_compare_runs_compares_which_units_a_claim_has_not_their_values(tmp_path) -> None:
    """Timing claims' units are wall times: two runs of one config differ in them."""
    table, units = claims_table(all_tables(), "synthetic", "0123abc")
    name = "results/tables/claim_units.parquet"
    for run, rows in [("a", units), ("b", units.assign(measured=units["measured"] * 1.5)),
                      ("c", units.iloc[1:])]:  # fmt: skip
        write_table(rows, tmp_path / run / name, CLAIM_UNITS)
    assert table_differences(tmp_path / "a", tmp_path / "b", [name]) == []
    assert table_differences(tmp_path / "a", tmp_path / "c", [name]) != []
