"""The cross-subject split and the ProMP demonstrations per action (:mod:`aepromp.split`)."""

from __future__ import annotations

import logging

import pandas as pd
import pytest

from aepromp.split import split_aligned_samples, split_samples


def samples_grid(performers: range, actions: list[str]) -> pd.DataFrame:
    rows = [
        {"sample_id": f"S001C00{c}P{p:03d}R001{a}", "action": a, "performer": p}
        for p in performers for a in actions for c in (1, 2, 3)
    ]  # fmt: skip
    return pd.DataFrame(rows)


def test_split_is_cross_subject_and_deterministic() -> None:
    samples = samples_grid(range(1, 11), ["A001", "A007"])
    split = split_samples(samples, [1, 2, 4, 5], n_promp_demos=5, seed=3)
    assert len(split) == len(samples)
    train = split[split["split"] == "train"]
    assert set(train["performer"]) == {1, 2, 4, 5}
    assert set(split.loc[split["split"] == "test", "performer"]) == {3, 6, 7, 8, 9, 10}
    demos = split[split["promp_demo"]]
    assert demos.groupby("action").size().to_dict() == {"A001": 5, "A007": 5}
    assert (demos["split"] == "train").all()
    again = split_samples(samples.sample(frac=1, random_state=1), [1, 2, 4, 5], 5, 3)
    pd.testing.assert_frame_equal(split, again)
    other = split_samples(samples, [1, 2, 4, 5], 5, 4)
    assert set(other.loc[other["promp_demo"], "sample_id"]) != set(demos["sample_id"])


def test_split_says_when_demos_are_too_few() -> None:
    samples = samples_grid(range(1, 4), ["A001"])
    with pytest.raises(ValueError, match=r"'split.n_promp_demos': 25 .* has only 6 samples"):
        split_samples(samples, [1, 2], 25, 0)
    with pytest.raises(ValueError, match=r"'split.train_performers': no training samples"):
        split_samples(samples_grid(range(5, 7), ["A001"]), [1, 2], 2, 0)


def test_split_aligned_samples_leaves_out_the_unaligned_ones_and_says_so(caplog) -> None:
    samples = samples_grid(range(1, 5), ["A007"])
    report = samples.assign(status="kept")
    report.loc[0, "status"] = "too_short"  # dropped by the filter: neither split nor warning
    unaligned = {samples["sample_id"][1]: "cannot align: spine_base and spine_shoulder are 0 m",
                 samples["sample_id"][5]: "non-finite coordinates in 1 frames"}  # fmt: skip
    trims = pd.DataFrame({
        "sample_id": samples["sample_id"],
        "status": ["degenerate_skeleton" if s in unaligned else "aligned"
                   for s in samples["sample_id"]],
        "detail": [unaligned.get(s, "") for s in samples["sample_id"]],
    })  # fmt: skip
    with caplog.at_level(logging.WARNING, logger="aepromp.split"):
        split = split_aligned_samples(report, trims, [1, 2], n_promp_demos=2, seed=0)
    left_out = {report["sample_id"][0], *unaligned}
    assert set(split["sample_id"]) == set(samples["sample_id"]) - left_out
    pd.testing.assert_frame_equal(
        split, split_samples(report[~report["sample_id"].isin(left_out)], [1, 2], 2, 0)
    )
    warnings = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == len(unaligned)
    for sample_id, detail in unaligned.items():
        (message,) = [m for m in warnings if sample_id in m]
        assert "degenerate_skeleton" in message and detail in message
    assert not any(report["sample_id"][0] in m for m in warnings)
