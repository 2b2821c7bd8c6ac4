"""The rules of the comparison figures: estimates, common trajectories and failure rates
(:mod:`aepromp.plots.estimates`)."""

from __future__ import annotations

import pandas as pd
import pytest

from aepromp.plots import estimates as es
from prediction_tables import prediction_table, selected, spoil


def _table() -> pd.DataFrame:
    promp = prediction_table(spaces=("lstm",), seeds=(0,))
    sample = promp.assign(estimate="sample")
    gru = prediction_table(spaces=("lstm",), seeds=(0,), methods=("gru",))
    return selected(pd.concat([promp, sample, gru], ignore_index=True))


def test_the_promp_keeps_its_estimates_and_a_baseline_is_drawn_with_each():
    rows = es.with_estimates(_table(), "test")
    counts = rows.groupby(["method", "Estimate"]).size().to_dict()
    assert counts == {
        ("gru", "posterior mean (ours)"): 12, ("gru", "sampled estimate (thesis)"): 12,
        ("promp", "posterior mean (ours)"): 12, ("promp", "sampled estimate (thesis)"): 12,
    }  # fmt: skip
    assert es.estimate_labels(rows) == ["sampled estimate (thesis)", "posterior mean (ours)"]
    # without sampled ProMP rows a baseline appears once, beside the posterior mean
    table = _table()
    alone = es.with_estimates(table[table["estimate"] == "mean"], "test")
    assert set(alone["Estimate"]) == {"posterior mean (ours)"} and len(alone) == 24


def test_estimates_are_checked():
    table = _table()
    with pytest.raises(ValueError, match=r"test: estimates \['predictive'\]"):
        es.with_estimates(table.assign(estimate="predictive"), "test")
    with pytest.raises(ValueError, match="deterministic method"):
        es.with_estimates(table.assign(estimate="sample"), "test")


def test_common_rows_and_their_text():
    table = _table()
    failed = spoil(table, table.index[table["method"] == "gru"][:2], "diverged")
    rows = es.with_estimates(failed, "test")
    common = es.common_rows(rows, ["method", "Estimate"], "test")
    assert len(common) == len(rows) - 2 * 4  # 2 trajectories x 2 methods x 2 estimates
    text = es.common_text(rows, common, "method")
    assert text == "means over the 10 of 12 trajectories that every method scored"
    everything = spoil(table, table.index[table["method"] == "gru"], "nan")
    with pytest.raises(ValueError, match=r"no test trajectory that every method x Estimate.*"
                                         r"'failure_rate': 1\.0"):  # fmt: skip
        es.common_rows(es.with_estimates(everything, "test"), ["method", "Estimate"], "test")


def test_failure_texts():
    assert [es.percent(r) for r in (0.0, 0.0004, 0.043, 0.25, 1.0)] == [
        "0 %", "<0.1 %", "4.3 %", "25 %", "100 %"]  # fmt: skip
    table = _table()
    assert es.failure_text(table, "method", str) == "no failed predictions"
    failed = spoil(table, table.index[table["method"] == "gru"][:3], "diverged")
    assert es.failure_text(failed, "method", str.upper) == "failed: GRU 25 %"
    long = es.failure_text(failed.assign(method="a very long method name " * 3), "method", str,
                           width=30)  # fmt: skip
    assert all(len(line) <= 30 for line in long.splitlines()) and "\n" in long
