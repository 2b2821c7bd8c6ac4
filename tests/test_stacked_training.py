"""Runs trained as one stacked model (:mod:`aepromp.stacked_training`, issue 30): each member
of a stack is the run it would be alone, up to floating-point reassociation, and a stack of
one is the run alone exactly."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
import torch

from aepromp.ae_runs import TrainingSets, train_run, train_runs
from aepromp.baseline_training import train_baseline, train_baselines
from aepromp.models.autoencoders import AEConfig
from aepromp.models.baselines import BaselineConfig
from aepromp.stacked_training import BaselineRun, fit_autoencoders, fit_baselines
from aepromp.train import TrainConfig, train_autoencoder
from test_train import SMALL, T, smooth_data

#: A stacked member's metrics against the run alone's (relative): floating-point
#: reassociation, grown over the epochs of the test (measured: 0 for the linear layers and
#: the LSTM, which run the same kernels, below 1e-6 for the written-out Elman RNN and GRU).
RTOL = 1e-4
EPOCHS = 3


@pytest.fixture(scope="module")
def data() -> tuple[np.ndarray, np.ndarray]:
    return smooth_data(12, seed=0), smooth_data(6, seed=1)


def _alone_and_stacked(model: str, inits: list[str], data):
    """Three runs of ``model`` (seeds 0, 1, 2; KL factors 1e-6, 1e-6, 1e-2): alone and stacked."""
    train, test = data
    model_cfgs = [AEConfig(model, **SMALL, init_state=init) for init in inits]
    train_cfgs = [TrainConfig(epochs=EPOCHS, lr=1e-2, batch_size=4, seq_len=T, kl_factor=f,
                              seed=s) for s, f in [(0, 1e-6), (1, 1e-6), (2, 1e-2)]]  # fmt: skip
    alone = [train_autoencoder(m, c, train, test, test_every=2, progress=False)
             for m, c in zip(model_cfgs, train_cfgs, strict=True)]  # fmt: skip
    return alone, fit_autoencoders(model_cfgs, train_cfgs, train, test, 2, progress=False)


def _metrics(result) -> pd.Series:
    table = result.metrics[result.metrics["metric"] != "seconds"]
    return table.set_index(["metric", "frame", "joint"])["value"]


@pytest.mark.parametrize(
    ("model", "inits"),
    [("linear", ["zeros"] * 3), ("nlpca", ["zeros"] * 3), ("rnn", ["random", "zeros", "random"]),
     ("lstm", ["random", "zeros", "random"]), ("lstm_vae", ["random", "zeros", "random"]),
     ("lstm_vae", ["learned"] * 3), ("rnn", ["learned"] * 3),
     ("lstm_ae_linear", ["zeros"] * 3), ("lstm_vae_linear", ["zeros"] * 3)],
)  # fmt: skip
def test_each_stacked_run_is_the_run_alone(model: str, inits: list[str], data) -> None:
    alone, stacked = _alone_and_stacked(model, inits, data)
    for one, member in zip(alone, stacked, strict=True):
        pd.testing.assert_series_equal(_metrics(member), _metrics(one), rtol=RTOL)
        columns = ["epoch", "train_loss", "train_mse", "train_kl", "test_mse"]
        pd.testing.assert_frame_equal(member.history[columns], one.history[columns], rtol=RTOL)
        for (name, a), b in zip(one.model.state_dict().items(),
                                member.model.state_dict().values(), strict=True):  # fmt: skip
            torch.testing.assert_close(b, a, rtol=RTOL, atol=1e-5, msg=name)
        assert not member.model.training
        assert member.seconds == pytest.approx(member.history["seconds"].sum())
    # the seeds and KL factors differ: so do the runs
    assert not np.allclose(_metrics(stacked[0]), _metrics(stacked[1]))


def test_a_member_does_not_depend_on_the_others_of_its_stack(data) -> None:
    """The stack's other runs leave a member's arithmetic alone: the same bits in a stack of
    two and of three."""
    train, test = data
    model_cfgs = [
        AEConfig("rnn", **SMALL, init_state=init) for init in ("random", "zeros", "zeros")
    ]
    train_cfgs = [TrainConfig(epochs=2, lr=1e-2, batch_size=4, seq_len=T, seed=s)
                  for s in (0, 1, 2)]  # fmt: skip
    three = fit_autoencoders(model_cfgs, train_cfgs, train, test, 1, progress=False)
    two = fit_autoencoders(model_cfgs[:2], train_cfgs[:2], train, test, 1, progress=False)
    for a, b in zip(two, three[:2], strict=True):
        pd.testing.assert_series_equal(_metrics(a), _metrics(b), rtol=0, atol=0)


def _run(model: str, seed: int) -> dict:
    return {"model": model, "latent": SMALL["latent"], "hidden": SMALL["hidden"],
            "batch_size": 4, "seq_len": T, "kl_factor": 1e-6,
            "init_state": "random" if model == "rnn" else "zeros", "seed": seed}  # fmt: skip


def test_a_job_trains_the_runs_of_a_shape_as_one_stack_and_a_lone_run_alone(data) -> None:
    train, test = data
    sets = TrainingSets(train, test, {}, {})
    settings = {"epochs": 2, "lr": 1e-2, "test_every": 1}
    runs = [_run("rnn", 0), _run("linear", 0), _run("rnn", 1)]
    results = dict(train_runs(runs, settings, sets))
    assert sorted(results) == [0, 1, 2]
    # the lone linear run is exactly the run alone
    alone = train_run(runs[1], settings, sets)
    got, expected = (r.metrics.assign(value=_values(r)) for r in (results[1], alone))
    pd.testing.assert_frame_equal(got, expected, check_exact=True)
    for a, b in zip(alone.model.state_dict().values(), results[1].model.state_dict().values(),
                    strict=True):  # fmt: skip
        assert torch.equal(a, b)
    # the two RNN runs: stacked, each within the tolerance of its run alone, keyed by its run
    for i in (0, 2):
        one = train_run(runs[i], settings, sets)
        pd.testing.assert_series_equal(_metrics(results[i]), _metrics(one), rtol=RTOL)
        assert (results[i].metrics["seed"] == runs[i]["seed"]).all()
        assert (results[i].history["model"] == "rnn").all()


def _values(result) -> np.ndarray:
    """The metric values, the wall time (seconds) left out."""
    values = result.metrics["value"].to_numpy().copy()
    values[result.metrics["metric"] == "seconds"] = 0.0
    return values


def _baseline_runs(method: str, n: int = 3) -> list[BaselineRun]:
    """``n`` baselines of ``method``, each on its own latent data and seed."""
    actions = ("A001", "A007") if method == "lstm3lr_action" else ()
    layers = 1 if method == "gru" else 2
    config = BaselineConfig(method=method, latent=3, hidden=6, layers=layers, actions=actions)
    runs = []
    for k in range(n):
        rng = np.random.default_rng(k)
        t = np.linspace(0, 1, 12)[None, :, None]
        latent = np.sin(2 * np.pi * (t + rng.uniform(size=(16, 1, 3)))).astype(np.float32)
        validation = np.sin(2 * np.pi * (t + rng.uniform(size=(6, 1, 3)))).astype(np.float32)
        labels = (torch.as_tensor(rng.integers(0, 2, 16)), torch.as_tensor(rng.integers(0, 2, 6)))
        if not config.n_actions:
            labels = (None, None)
        cfg = TrainConfig(epochs=40, lr=0.02, batch_size=5, seq_len=12, seed=k)
        runs.append(BaselineRun(config, cfg, latent, validation, *labels, patience=2))
    return runs


@pytest.mark.parametrize("method", ["gru", "lstm3lr", "lstm3lr_action"])
def test_each_stacked_baseline_is_the_baseline_alone(method: str) -> None:
    runs = _baseline_runs(method)
    stacked = fit_baselines(runs, progress=False)
    for run, member in zip(runs, stacked, strict=True):
        labels = {"actions": run.labels, "validation_actions": run.validation_labels}
        alone = train_baseline(run.config, run.train_cfg, run.latent, run.validation,
                               run.patience, **labels, progress=False)  # fmt: skip
        columns = ["epoch", "train_mse", "val_mse", "best_epoch"]
        pd.testing.assert_frame_equal(member.history[columns], alone.history[columns],
                                      rtol=RTOL)  # fmt: skip
        for a, b in zip(alone.model.state_dict().values(), member.model.state_dict().values(),
                        strict=True):  # fmt: skip
            torch.testing.assert_close(b, a, rtol=RTOL, atol=1e-5)
    # they stopped early (each at the epoch of its run alone, above)
    assert min(len(result.history) for result in stacked) < runs[0].train_cfg.epochs


@pytest.mark.parametrize(("method", "rtol"), [("lstm3lr", 0.0), ("gru", 1e-6)])
def test_a_baseline_does_not_depend_on_the_others_of_its_stack(method: str, rtol: float) -> None:
    """A member that stopped leaves the stack: the others train on as in a stack of them
    alone; with torch's LSTM kernel bit for bit, with the written-out GRU to the last bits
    (its batched products round a little differently for another number of members)."""
    runs = _baseline_runs(method)
    three, two = fit_baselines(runs, progress=False), fit_baselines(runs[:2], progress=False)
    assert len({len(result.history) for result in three}) > 1  # one left the stack first
    for a, b in zip(two, three[:2], strict=True):
        columns = ["epoch", "train_mse", "val_mse", "best_epoch"]
        pd.testing.assert_frame_equal(a.history[columns], b.history[columns],
                                      check_exact=not rtol, rtol=rtol or 1e-5)  # fmt: skip
        for x, y in zip(a.model.state_dict().values(), b.model.state_dict().values(),
                        strict=True):  # fmt: skip
            torch.testing.assert_close(x, y, rtol=rtol, atol=rtol)


def test_a_lone_baseline_is_exactly_the_baseline_alone() -> None:
    (run,) = _baseline_runs("gru", 1)
    (result,) = train_baselines([run], [{"method": "gru", **_run("gru", 0)}])
    alone = train_baseline(run.config, run.train_cfg, run.latent, run.validation, run.patience,
                           progress=False)  # fmt: skip
    columns = list(alone.history.columns.drop("seconds"))
    pd.testing.assert_frame_equal(result.history[columns], alone.history[columns])
    for a, b in zip(alone.model.state_dict().values(), result.model.state_dict().values(),
                    strict=True):  # fmt: skip
        assert torch.equal(a, b)


def test_a_stack_refuses_runs_of_different_settings(data) -> None:
    train, test = data
    cfgs = [TrainConfig(epochs=2, lr=lr, batch_size=4, seq_len=T) for lr in (1e-2, 1e-3)]
    with pytest.raises(ValueError, match="learning rate"):
        fit_autoencoders([AEConfig("linear", **SMALL)] * 2, cfgs, train, test, 1)
    runs = _baseline_runs("gru", 2)
    other = BaselineRun(runs[1].config, runs[1].train_cfg, runs[1].latent, runs[1].validation,
                        None, None, patience=3)  # fmt: skip
    with pytest.raises(ValueError, match="patience"):
        fit_baselines([runs[0], other])
