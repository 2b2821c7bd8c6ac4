"""The metrics' response to graded corruptions of real motion
(:mod:`aepromp.generation.sensitivity`): the table on a constructed data set, and the
monotonicity check on constructed tables."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aepromp.generation.corruptions import CORRUPTIONS
from aepromp.generation.metrics import METRICS
from aepromp.generation.sensitivity import EXPECTED, responses, sensitivity_table
from aepromp.tables import METRIC_SENSITIVITY
from generation_tables import QUALITY, classifier, data


@pytest.fixture(scope="module")
def table() -> pd.DataFrame:
    trajectories, split = data()
    return sensitivity_table(classifier(), trajectories, split, QUALITY)


def value(table: pd.DataFrame, corruption: str, strength: float, metric: str) -> np.ndarray:
    rows = table[(table["corruption"] == corruption) & (table["strength"] == strength)
                 & (table["metric"] == metric)]  # fmt: skip
    return rows.sort_values("generation_seed")["value"].to_numpy()


def test_every_corruption_strength_seed_and_metric_has_one_row(table) -> None:
    METRIC_SENSITIVITY.require(table)
    expected = {(c, float(s), g, m) for c, spec in CORRUPTIONS.items() for s in spec.strengths
                for g in QUALITY["seeds"] for m in METRICS}  # fmt: skip
    got = set(zip(table["corruption"], table["strength"], table["generation_seed"],
                  table["metric"], strict=True))  # fmt: skip
    assert got == expected and len(table) == len(expected)


def test_uncorrupted_motion_measures_alike_under_every_corruption(table) -> None:
    for metric in ("fid", "precision", "mean_speed"):
        first = value(table, "joint_noise", 0.0, metric)
        for corruption in CORRUPTIONS:
            np.testing.assert_array_equal(value(table, corruption, 0.0, metric), first)


def test_the_strongest_corruptions_do_what_they_say(table) -> None:
    assert (value(table, "static_pose", 1.0, "mean_speed") == 0).all()
    assert (value(table, "static_pose", 1.0, "range_of_motion") == 0).all()
    assert (value(table, "demo_copies", 1.0, "nearest_demo") == 0).all()
    stretched = value(table, "arm_stretch", 0.3, "bone_length_deviation")
    assert (stretched > value(table, "arm_stretch", 0.0, "bone_length_deviation") + 0.01).all()
    assert (
        value(table, "joint_noise", 0.08, "jerk") > 10 * value(table, "joint_noise", 0, "jerk")
    ).all()


def constructed(values_by_seed: dict[int, list[float]], metric="fid", corruption="mode_drop"):
    strengths = CORRUPTIONS[corruption].strengths
    return pd.DataFrame([
        {"corruption": corruption, "strength": float(s), "generation_seed": seed,
         "metric": metric, "value": v, "n": 10}
        for seed, values in values_by_seed.items() for s, v in zip(strengths, values, strict=True)
    ])  # fmt: skip


def verdict(table: pd.DataFrame, corruption="mode_drop", metric="fid") -> bool:
    checked = responses(table).set_index(["corruption", "metric"])
    return bool(checked.loc[(corruption, metric), "monotone"])


def test_a_metric_rising_with_the_corruption_responds() -> None:
    rising = {seed: [0.0, 1.0, 2.0, 3.0, 4.0, 5.0 + seed] for seed in range(3)}
    assert verdict(constructed(rising))
    # a small dip within the intervals of the two strengths is allowed
    dip = {seed: [0.0, 1.0 + 0.5 * seed, 1.2, 3.0, 4.0, 5.0] for seed in range(3)}
    assert verdict(constructed(dip))


@pytest.mark.parametrize(
    "values",
    [
        {seed: [0.0, 1.0, 2.0, 0.5, 4.0, 5.0] for seed in range(3)},  # a clear step back
        {seed: [0.0, -1.0, -2.0, -3.0, -4.0, -5.0] for seed in range(3)},  # the wrong way
        {seed: [0.0, 0.0, 0.0, 0.0, 0.0, (-1) ** seed] for seed in range(3)},  # noise only
    ],
)
def test_a_metric_that_does_not_rise_steadily_does_not_respond(values) -> None:
    assert not verdict(constructed(values))


def test_a_falling_metric_is_checked_against_its_expected_direction() -> None:
    assert EXPECTED["mode_drop"]["recall"] == -1
    falling = {seed: [1.0, 0.8, 0.6, 0.4, 0.2, 0.0] for seed in range(3)}
    assert verdict(constructed(falling, "recall"), metric="recall")
    assert not verdict(constructed({s: v[::-1] for s, v in falling.items()}, "recall"),
                       metric="recall")  # fmt: skip


def test_only_the_expected_pairs_are_checked(table) -> None:
    checked = responses(table)
    assert set(zip(checked["corruption"], checked["metric"], strict=True)) == {
        (c, m) for c, expected in EXPECTED.items() for m in expected
    }
    assert checked["monotone"].dtype == bool
