"""The prediction commands of :mod:`aepromp.cli.prediction` (the ``cli_prediction``
fixture)."""

from __future__ import annotations

import pandas as pd
import pytest

from aepromp import arguments, cli
from aepromp.arguments import SpaceFiles, Strip
from aepromp.models.baselines import load_baseline
from aepromp.tables import (
    BASELINE_HISTORY,
    PREDICTION,
    PREDICTION_PICTURES,
    PREDICTION_TIMING,
    PROMP_NOISE,
)
from conftest import (
    ACTIONS,
    BASELINES,
    CLI_GROUP,
    RUN,
    Files,
    as_json,
    replicate_arguments,
    shipped,
)
from conftest import PREDICTION as PREDICTION_SETTINGS

#: the command-line chain of the session fixtures is built once, on one worker
pytestmark = pytest.mark.xdist_group(CLI_GROUP)


def test_predict_labels_the_space_and_run_and_the_sweep_its_experiment(cli_prediction: Files):
    promp = pd.read_parquet(cli_prediction["promp"])
    assert list(promp.columns) == list(PREDICTION.columns)
    assert set(promp["space"]) == {"lstm"} and promp["experiment"].isna().all()
    assert (promp["seed"] == RUN["seed"]).all() and set(promp["estimate"]) == {
        "mean", "sample", "predictive"}  # fmt: skip
    predictive = promp[promp["estimate"] == "predictive"]
    assert set(predictive["variant"]) == {"raw", "model", "conformal"}
    # every primitive of the config on the same trajectories, estimates and variants
    assert list(promp["method"].unique()) == ["promp", "prodmp", "dmp"]
    keys = ["sample_id", "observed", "estimate", "variant", "metric", "frame"]
    by_method = {m: rows[keys].sort_values(keys, ignore_index=True)
                 for m, rows in promp.groupby("method")}  # fmt: skip
    pd.testing.assert_frame_equal(by_method["promp"], by_method["prodmp"])
    dmp = promp[promp["method"] == "dmp"]  # deterministic: the mean, conformal bands only
    assert set(dmp["estimate"]) == {"mean", "predictive"}
    assert set(dmp["variant"].dropna()) == {"raw", "conformal"}
    assert (dmp.loc[dmp["variant"] == "raw", "status"] == "deterministic").all()
    assert set(promp.loc[promp["method"] == "prodmp", "n_basis"]) == {10}
    assert promp.loc[promp["method"] == "prodmp", "width"].isna().all()
    noise = pd.read_parquet(cli_prediction["noise"])
    assert list(noise.columns) == list(PROMP_NOISE.columns) and set(noise["space"]) == {"lstm"}
    # per probabilistic primitive 2 shrinkages x 2 noise scales, one chosen
    assert noise.groupby("method")["chosen"].agg(["size", "sum"]).to_dict("index") == {
        "promp": {"size": 4, "sum": 1}, "prodmp": {"size": 4, "sum": 1}}  # fmt: skip
    sweep = pd.read_parquet(cli_prediction["sweep"])
    assert set(sweep["experiment"]) == {"basis_sweep"} and set(sweep["n_basis"]) == {5, 25}
    joint = pd.read_parquet(cli_prediction["joint"])
    assert set(joint["space"]) == {"joint"} and set(joint["experiment"]) == {"main"}
    assert joint["model"].isna().all()


def test_baselines_are_trained_and_predicted_in_the_space(cli_prediction: Files):
    for method in ("lstm3lr", "gru", "lstm3lr_action"):
        assert load_baseline(cli_prediction[method]).config.method == method
        history = pd.read_parquet(cli_prediction[f"{method}_history"])
        assert list(history.columns) == list(BASELINE_HISTORY.columns)
        assert set(history["method"]) == {method}
        assert history["val_mse"].notna().all() and history["best_epoch"].nunique() == 1
        assert 1 <= history["best_epoch"].iloc[0] <= len(history) <= BASELINES["max_epochs"]
    rows = pd.read_parquet(cli_prediction["baselines"])
    assert set(rows["method"]) == {"lstm3lr", "gru", "zero_velocity", "constant_velocity"}


def test_the_action_conditioned_baseline_knows_the_sorted_training_actions(cli_prediction: Files):
    assert load_baseline(cli_prediction["lstm3lr_action"]).config.actions == tuple(ACTIONS)
    assert load_baseline(cli_prediction["lstm3lr"]).config.actions == ()


def test_predict_baselines_refuses_the_action_conditioned_baseline(cli_prediction: Files, caplog):
    files = cli_prediction
    space = SpaceFiles(str(files["ae_model"]), {"lstm3lr_action": str(files["lstm3lr_action"])})
    argv = ["predict-baselines", "--space", arguments.dump_record(space), "--trajectories",
            files["trajectories"], "--split", files["split"], "--prediction",
            as_json(PREDICTION_SETTINGS), "--fps", 30, "--out",
            files.root / "refused.parquet"]  # fmt: skip
    code = cli.main([str(arg) for arg in argv])
    assert code != 0 and "not prediction baselines" in caplog.text


def test_gather_prediction_labels_every_row_with_its_experiment(cli_prediction: Files):
    rows = pd.read_parquet(cli_prediction["prediction"])
    assert list(rows.columns) == list(PREDICTION.columns)
    assert rows["experiment"].notna().all()
    assert set(rows["experiment"]) == {"main", "basis_sweep"}


def test_pictures_and_timing(cli_prediction: Files):
    pictures = pd.read_parquet(cli_prediction["pictures"])
    assert list(pictures.columns) == list(PREDICTION_PICTURES.columns)
    labels = pictures.drop_duplicates("label").sort_values("order")["label"].tolist()
    assert labels == ["ground truth", "joint-space ProMP", "LSTM AE"]
    band = pictures[["band_hand_left", "band_hand_right"]]
    predicted = (pictures["label"] != "ground truth") & (pictures["frame"] >= pictures["observed"])
    assert band[~predicted].isna().all().all() and (band[predicted] > 0).all().all()
    timing = pd.read_parquet(cli_prediction["prediction_timing"])
    assert list(timing.columns) == list(PREDICTION_TIMING.columns)
    lstm = set(timing.loc[timing["space"] == "lstm", "method"])
    assert lstm == {"promp", "zero_velocity", "constant_velocity", "lstm3lr", "gru"}
    assert set(timing.loc[timing["space"] == "joint", "method"]) == lstm - {"lstm3lr", "gru"}


def test_pictures_read_the_noise_model_the_protocol_chose(cli_prediction: Files, tmp_path):
    """A strip with its space's noise table (the protocol's choice) gets the band of the
    noise model chosen anew: the same picture, with one choice fewer to make."""
    strips = [Strip("fig4_16", "A007", "joint-space ProMP", None),
              Strip("fig4_16", "A007", "LSTM AE", str(cli_prediction["ae_model"]),
                    str(cli_prediction["noise"]))]  # fmt: skip
    out = tmp_path / "pictures.parquet"
    argv = ["predict-pictures", "--strips", arguments.dump(strips),
            *replicate_arguments(cli_prediction),
            "--promp", as_json(shipped()["promp"]), "--prediction", as_json(PREDICTION_SETTINGS),
            "--out", out]  # fmt: skip
    assert cli.main([str(a) for a in argv]) == 0
    chosen, expected = (pd.read_parquet(path).drop(columns="seconds")
                        for path in (out, cli_prediction["pictures"]))  # fmt: skip
    pd.testing.assert_frame_equal(chosen, expected, check_exact=True)
    noise = pd.read_parquet(cli_prediction["noise"])  # the ProMP's choice among others'
    promp = noise[noise["method"] == "promp"]
    assert promp["chosen"].sum() == 1 and len(promp) > 1 and len(noise) > len(promp)


def test_a_structured_argument_that_does_not_fit_names_the_fields(capsys) -> None:
    argv = ["time-prediction", "--spaces", '[{"model": null}]', "--trajectories", "t",
            "--split", "s", "--split-seed", "0", "--promp", "{}", "--prediction", "{}",
            "--out", "o"]  # fmt: skip
    with pytest.raises(SystemExit):
        cli.main(argv)
    assert "SpaceFiles record 0: expected an object with the fields ['model', 'baselines']" in (
        capsys.readouterr().err
    )
