"""The rows of the prediction table and their keys (:mod:`aepromp.prediction.rows`)."""

from __future__ import annotations

import pandas as pd
import pytest

from aepromp.prediction.rows import KEY_COLUMNS, label_experiments, with_keys
from prediction_cases import ROW_COLUMNS, run_protocol


def test_keys_and_experiment_labels() -> None:
    rows, _ = run_protocol(n_samples=0)
    run = {"model": "lstm_vae", "latent": 16, "hidden": 60, "batch_size": 10, "seq_len": 50,
           "kl_factor": 1e-6, "init_state": "zeros", "seed": 0}  # fmt: skip
    ae = with_keys(rows, experiment=None, space="lstm_vae", method="promp", run=run, epochs=3)
    joint = with_keys(rows, experiment="main", space="joint", method="promp")
    assert list(ae.columns) == [*KEY_COLUMNS, *ROW_COLUMNS]
    assert joint["model"].isna().all() and joint["epochs"].isna().all()
    runs = pd.DataFrame([{"experiment": e, **run} for e in ("main", "kl", "latent_hidden")])
    labelled = label_experiments(pd.concat([ae, joint]), runs, ["main", "kl"])
    counts = labelled.groupby(["experiment", "space"]).size().to_dict()
    assert counts == {("kl", "lstm_vae"): len(rows), ("main", "joint"): len(rows),
                      ("main", "lstm_vae"): len(rows)}  # fmt: skip
    with pytest.raises(ValueError, match=r"runs that none of the experiments \['main'\] uses"):
        label_experiments(ae, runs.assign(seed=1), ["main"])
    # a run of an experiment that is not listed would lose its rows: refused, not dropped
    future = runs.assign(experiment="future")
    with pytest.raises(ValueError, match=r"none of the experiments \['main', 'kl'\]"):
        label_experiments(ae, future, ["main", "kl"])
    assert set(label_experiments(ae, future, ["main", "kl", "future"])["experiment"]) == {"future"}
