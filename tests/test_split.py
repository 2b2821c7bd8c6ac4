"""The cross-subject split, the validation performers and the ProMP demonstrations per action
(:mod:`aepromp.split`)."""

from __future__ import annotations

import logging

import numpy as np
import pandas as pd
import pytest

from aepromp.split import (
    RECORDING,
    baseline_sets,
    baseline_tensors,
    replicate_split,
    split_aligned_samples,
    split_samples,
)
from aepromp.tables import COORD_COLUMNS


def samples_grid(performers: range, actions: list[str], replications: int = 1) -> pd.DataFrame:
    """Every performer x action x replication recorded by three cameras (three samples)."""
    rows = [
        {"sample_id": f"S001C00{c}P{p:03d}R{r:03d}{a}", "setup": 1, "camera": c, "performer": p,
         "replication": r, "action": a}
        for p in performers for a in actions for r in range(1, replications + 1)
        for c in (1, 2, 3)
    ]  # fmt: skip
    return pd.DataFrame(rows)


def test_split_is_cross_subject_and_deterministic() -> None:
    samples = samples_grid(range(1, 11), ["A001", "A007"])
    split = split_samples(samples, [1, 2, 4, 5, 6], [6], n_promp_demos=4, seed=3)
    assert len(split) == len(samples)
    train = split[split["split"] == "train"]
    assert set(train["performer"]) == {1, 2, 4, 5, 6}
    assert set(split.loc[split["split"] == "test", "performer"]) == {3, 7, 8, 9, 10}
    demos = split[split["promp_demo"]]
    assert demos.groupby("action").size().to_dict() == {"A001": 4, "A007": 4}
    assert (demos["split"] == "train").all() and not demos["validation"].any()
    again = split_samples(samples.sample(frac=1, random_state=1), [1, 2, 4, 5, 6], [6], 4, 3)
    pd.testing.assert_frame_equal(split, again)
    other = split_samples(samples, [1, 2, 4, 5, 6], [6], 4, 4)
    assert set(other.loc[other["promp_demo"], "sample_id"]) != set(demos["sample_id"])


def test_a_replicate_draws_its_own_demonstrations_from_the_same_performers() -> None:
    samples = samples_grid(range(1, 11), ["A001", "A007"], replications=2)
    split = split_samples(samples, [1, 2, 4, 5, 6], [6], n_promp_demos=4, seed=3)
    drawn = {r: replicate_split(split, 3, r) for r in range(4)}
    for replicate, ours in drawn.items():
        pd.testing.assert_frame_equal(ours.drop(columns="promp_demo"),
                                      split.drop(columns="promp_demo"))  # fmt: skip
        demos = ours[ours["promp_demo"]][["sample_id"]].merge(samples, on="sample_id")
        assert demos.groupby("action").size().to_dict() == {"A001": 4, "A007": 4}
        assert set(demos["performer"]) <= {1, 2, 4, 5} and not demos.duplicated(RECORDING).any()
        pd.testing.assert_frame_equal(ours, replicate_split(split.iloc[::-1], 3, replicate))
    chosen = {r: frozenset(d.loc[d["promp_demo"], "sample_id"]) for r, d in drawn.items()}
    assert len(set(chosen.values())) == 4
    assert frozenset(split.loc[split["promp_demo"], "sample_id"]) not in set(chosen.values())
    assert frozenset(replicate_split(split, 4, 0).query("promp_demo")["sample_id"]) != chosen[0]


def test_a_split_without_demonstrations_has_no_replicate() -> None:
    split = split_samples(samples_grid(range(1, 5), ["A001"]), [1, 2], [2], 1, 0)
    with pytest.raises(ValueError, match="no ProMP demonstrations"):
        replicate_split(split.assign(promp_demo=False), 0, 1)


def test_demonstrations_are_one_view_of_distinct_recordings() -> None:
    # 4 training performers (one of them validation) x 2 replications = 6 demonstrable
    # recordings of 3 views each per action: all 6 are demonstrations, one view each, and the
    # seed chooses which view.
    samples = samples_grid(range(1, 7), ["A001", "A038"], replications=2)
    views = []
    for seed in range(4):
        split = split_samples(samples, [1, 2, 3, 4], [4], n_promp_demos=6, seed=seed)
        demos = samples.merge(split.loc[split["promp_demo"], ["sample_id"]], on="sample_id")
        assert len(demos) == 12 and 4 not in set(demos["performer"])
        assert not demos.duplicated(RECORDING).any()
        views.append(tuple(demos["camera"]))
    assert len(set(views)) > 1
    # a near-complete draw (5 of 6) repeated over seeds never takes two views of one take
    for seed in range(20):
        split = split_samples(samples, [1, 2, 3, 4], [4], n_promp_demos=5, seed=seed)
        demos = samples.merge(split.loc[split["promp_demo"], ["sample_id"]], on="sample_id")
        assert demos.groupby("action").size().tolist() == [5, 5]
        assert not demos.duplicated(RECORDING).any()


def test_validation_marks_the_validation_performers_and_keeps_them_in_training() -> None:
    samples = samples_grid(range(1, 6), ["A001"], replications=2)
    split = split_samples(samples, [1, 2, 3], [2, 3], n_promp_demos=2, seed=0)
    assert split["validation"].dtype == bool
    assert set(split.loc[split["promp_demo"], "performer"]) == {1}  # never a validation one
    assert set(split.loc[split["validation"], "performer"]) == {2, 3}
    assert (split.loc[split["validation"], "split"] == "train").all()
    assert not split.loc[split["split"] == "test", "validation"].any()


def test_split_says_when_demos_are_too_few_or_the_performers_do_not_fit() -> None:
    samples = samples_grid(range(1, 4), ["A001"])
    # three training performers, one of them validation: only 2 demonstrable recordings
    with pytest.raises(ValueError, match=r"'split.n_promp_demos': 3 .* only 2 recordings"):
        split_samples(samples, [1, 2, 3], [3], 3, 0)
    with pytest.raises(ValueError, match=r"'split.train_performers': no training samples"):
        split_samples(samples_grid(range(5, 7), ["A001"]), [1, 2], [2], 2, 0)
    with pytest.raises(ValueError, match=r"no training samples outside .* for action\(s\) A007"):
        split_samples(pd.concat([samples, samples_grid([2], ["A007"])]), [1, 2], [2], 1, 0)
    with pytest.raises(ValueError, match=r"'split.validation_performers': .*\[3\] are not"):
        split_samples(samples, [1, 2], [2, 3], 2, 0)
    with pytest.raises(ValueError, match=r"'split.validation_performers': holds every"):
        split_samples(samples, [1, 2], [1, 2], 2, 0)


def test_baseline_tensors_are_the_training_split_without_and_with_the_validation_part() -> None:
    samples = samples_grid(range(1, 5), ["A001"])
    split = split_samples(samples, [1, 2, 3], [3], n_promp_demos=2, seed=0)
    # every sample's trajectory: 2 frames, all coordinates its performer's number
    trajectories = pd.DataFrame(
        [{"sample_id": s, "frame": f, **dict.fromkeys(COORD_COLUMNS, float(p))}
         for s, p in zip(samples["sample_id"], samples["performer"], strict=True)
         for f in (0, 1)]
    )  # fmt: skip
    fit, validation = baseline_tensors(trajectories, split)
    assert fit.shape == (6, 2, 75) and validation.shape == (3, 2, 75)
    assert set(np.unique(fit)) == {1.0, 2.0} and set(np.unique(validation)) == {3.0}
    with pytest.raises(ValueError, match="'split.validation_performers': no trajectories"):
        baseline_tensors(trajectories[trajectories["sample_id"].str.contains("P00[12]")], split)


def test_baseline_sets_give_the_action_of_every_baseline_trajectory_in_its_order() -> None:
    samples = samples_grid(range(1, 5), ["A001", "A007"])
    split = split_samples(samples, [1, 2, 3], [3], n_promp_demos=2, seed=0)
    # every sample's trajectory: 2 frames, all coordinates its action's number
    trajectories = pd.DataFrame(
        [{"sample_id": s, "frame": f, **dict.fromkeys(COORD_COLUMNS, float(a[1:]))}
         for s, a in zip(samples["sample_id"], samples["action"], strict=True)
         for f in (0, 1)]
    )  # fmt: skip
    fit, validation, fit_actions, validation_actions = baseline_sets(trajectories, split)
    for tensor, actions in [(fit, fit_actions), (validation, validation_actions)]:
        assert actions.shape == (len(tensor),) and set(actions) == {"A001", "A007"}
        np.testing.assert_array_equal(tensor[:, 0, 0], [float(a[1:]) for a in actions])
    tensors = baseline_tensors(trajectories, split)
    np.testing.assert_array_equal(tensors[0], fit)
    np.testing.assert_array_equal(tensors[1], validation)


def test_split_aligned_samples_leaves_out_the_unaligned_ones_and_says_so(caplog) -> None:
    samples = samples_grid(range(1, 5), ["A007"], replications=2)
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
        split = split_aligned_samples(report, trims, [1, 2], [2], n_promp_demos=2, seed=0)
    left_out = {report["sample_id"][0], *unaligned}
    assert set(split["sample_id"]) == set(samples["sample_id"]) - left_out
    pd.testing.assert_frame_equal(
        split, split_samples(report[~report["sample_id"].isin(left_out)], [1, 2], [2], 2, 0)
    )
    warnings = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == len(unaligned)
    for sample_id, detail in unaligned.items():
        (message,) = [m for m in warnings if sample_id in m]
        assert "degenerate_skeleton" in message and detail in message
    assert not any(report["sample_id"][0] in m for m in warnings)
