"""The measured quality of generated motion (:mod:`aepromp.generation.quality`), its reference
halves (:func:`aepromp.split.performer_halves`) and the gathered intervals
(:func:`aepromp.generation.experiments.with_intervals`)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from aepromp.generation.distribution import kernel_distance
from aepromp.generation.experiments import (
    generation_references,
    generation_tables,
    real_tables,
    with_intervals,
)
from aepromp.generation.metrics import METRICS, frechet_distance
from aepromp.generation.quality import ALL, DISTRIBUTION_METRICS, quality_rows, real_halves
from aepromp.intervals import seed_interval
from aepromp.models.classifier import classifier_features
from aepromp.split import performer_halves
from aepromp.streams import replicate_seed
from aepromp.tables import GENERATION_PART
from generation_tables import (
    ACTIONS,
    AMPLITUDE,
    QUALITY,
    TEST_PERFORMERS,
    T,
    classifier,
    data,
    performers_of,
    waving,
)


def test_the_halves_split_the_test_performers_in_two_by_the_seed() -> None:
    _, split = data()
    first, second = performer_halves(split, 0)
    assert first.isdisjoint(second) and first | second == set(TEST_PERFORMERS)
    assert len(first) == len(second) == 3
    assert performer_halves(split, 0) == (first, second)
    assert any(performer_halves(split, seed)[0] != first for seed in range(1, 6))
    with pytest.raises(ValueError, match="the split has 1 test performer"):
        performer_halves(split[split["performer"].isin([1, 2, 3])], 0)


def test_the_reference_and_the_measured_half_share_no_performer() -> None:
    trajectories, split = data()
    model = classifier()
    for seed in (0, 1, 2):
        reference, measured = real_halves(model, trajectories, split, seed)
        for action in ACTIONS:
            assert reference.sizes[action] == len(measured[action]) == 6
            assert len(reference.joints[action]) == 6
            own, other = performers_of(measured[action]), performers_of(reference.joints[action])
            assert own.isdisjoint(other) and own | other == set(TEST_PERFORMERS)
            assert len(own) == len(other) == 3
            assert performers_of(reference.demos[action]) == {1, 2}
            np.testing.assert_allclose(
                reference.features[action],
                classifier_features(model, reference.joints[action].reshape(6, T, 75)),
            )


def test_every_metric_has_a_row_and_the_sets_over_all_actions_average_the_actions() -> None:
    trajectories, split = data()
    model = classifier()
    reference, measured = real_halves(model, trajectories, split, 0)
    rows = quality_rows(measured, model, reference, QUALITY, seed=0)
    assert set(zip(rows["action"], rows["metric"], strict=True)) == {
        *((a, m) for a in ACTIONS for m in METRICS if m != "diversity"),
        *((ALL, m) for m in METRICS),
    }
    values = rows.set_index(["action", "metric"])["value"]
    for metric in DISTRIBUTION_METRICS:
        if metric != "kid_se":
            mean = np.mean([values[(a, metric)] for a in ACTIONS])
            assert values[(ALL, metric)] == pytest.approx(mean)
    se = np.sqrt(sum(values[(a, "kid_se")] ** 2 for a in ACTIONS)) / 2
    assert values[(ALL, "kid_se")] == pytest.approx(se)
    features = classifier_features(model, measured["A007"])
    assert values[("A007", "fid")] == pytest.approx(
        frechet_distance(features, reference.features["A007"]))  # fmt: skip
    assert values[("A007", "kid")] == pytest.approx(
        kernel_distance(reference.features["A007"], features)[0])  # fmt: skip
    assert values[(ALL, "seated_share")] == 0.0  # the pose stands
    assert values[("A007", "range_of_motion")] > values[("A001", "range_of_motion")] > 0
    n = rows.set_index(["action", "metric"])["n"]
    assert n[(ALL, "fid")] == 12 and n[("A001", "fid")] == 6


def test_a_set_moved_away_from_the_reference_is_measured_worse_and_copies_of_demos_nearer() -> None:
    trajectories, split = data()
    model = classifier()
    reference, measured = real_halves(model, trajectories, split, 0)
    moved = {a: x + np.tile([0.5, 0.0, 0.0], 25) for a, x in measured.items()}
    demos = {a: reference.demos[a].reshape(-1, T, 75)[[0, 1, 2, 3, 0, 1]] for a in ACTIONS}
    tables = {name: quality_rows(m, model, reference, QUALITY, seed=0).set_index(
        ["action", "metric"])["value"] for name, m in
        (("real", measured), ("moved", moved), ("demos", demos))}  # fmt: skip
    real, far, copies = tables["real"], tables["moved"], tables["demos"]
    assert far[(ALL, "fid")] > 10 * real[(ALL, "fid")]
    assert far[(ALL, "nearest_test")] > real[(ALL, "nearest_test")] + 0.4
    assert copies[(ALL, "nearest_demo")] == 0.0 and copies[(ALL, "demo_ratio")] == 0.0
    assert real[(ALL, "demo_ratio")] > 0.5
    assert far[(ALL, "precision")] <= real[(ALL, "precision")]


class Recorder:
    """A generator that records the motions asked of it and returns waves of its action."""

    def __init__(self, amplitude: float) -> None:
        self.amplitude, self.asked = amplitude, []

    def __call__(self, n: int, seed: int) -> np.ndarray:
        self.asked.append(n)
        return waving(n, self.amplitude, np.random.default_rng(seed), 0.01) + np.tile(
            [0.0, 0.0, 0.05], 25)  # fmt: skip


def test_generators_make_as_many_motions_as_the_measured_half_and_real_is_measured_alike() -> None:
    trajectories, split = data()
    model = classifier()
    recorders = {a: Recorder(AMPLITUDE[a]) for a in ACTIONS}
    references = generation_references(model, trajectories, split, QUALITY, 3)
    quality, examples = generation_tables({"wave": recorders}, "joint", 3, model, references,
                                          QUALITY)  # fmt: skip
    assert all(r.asked == [6, 6] for r in recorders.values())
    assert sorted(quality["generation_seed"].unique()) == [0, 1]
    assert set(quality["seed"]) == {3} and set(examples["seed"]) == {3}
    assert len(examples) == len(ACTIONS) * T
    real, _ = real_tables(model, trajectories, split, QUALITY, 3)
    GENERATION_PART.require(real)
    assert set(real["model"]) == {"real"} and sorted(real["generation_seed"].unique()) == [0, 1]
    assert set(real["seed"]) == {3}
    for seed in (0, 1):
        # the replicate's stream of the generation seed draws the halves and the measures
        stream = replicate_seed(seed, 3)
        reference, measured = real_halves(model, trajectories, split, stream)
        expected = quality_rows(measured, model, reference, QUALITY, stream)
        got = real[real["generation_seed"] == seed].reset_index(drop=True)
        pd.testing.assert_series_equal(got["value"], expected["value"], check_names=False)
    other, _ = real_tables(model, trajectories, split, QUALITY, 4)
    assert not np.allclose(other["value"], real["value"])


def test_the_gathered_rows_carry_the_mean_and_interval_of_their_generator_action_and_metric():
    rng = np.random.default_rng(0)
    rows = pd.DataFrame([
        {"model": model, "space": model, "seed": seed, "generation_seed": g, "action": ALL,
         "metric": "fid", "value": float(rng.normal(1 if model == "a" else 2, 0.1)), "n": 10}
        for model in ("a", "b") for seed in (0, 1, 2) for g in (0, 1)
    ])  # fmt: skip
    gathered = with_intervals(GENERATION_PART.conform(rows))
    for model, part in gathered.groupby("model"):
        values = rows.loc[rows["model"] == model, "value"].to_numpy()
        np.testing.assert_allclose(part["mean"], values.mean())
        low, high = seed_interval(values)
        assert (part["ci_low"] == low).all() and (part["ci_high"] == high).all()
        assert (part["n_values"] == 6).all()
    assert gathered["value"].tolist() == rows["value"].tolist()
