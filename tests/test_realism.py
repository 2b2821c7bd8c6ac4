"""Tests of aepromp.realism, the Kinect v2 realism statistics (their figure:
tests/test_plots_realism.py)."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from aepromp import realism, synthetic
from aepromp.frames import bodies_by_sample
from aepromp.ntu import SampleName
from aepromp.skeleton import BONES, INFERRED, JOINT, N_JOINTS, NOT_TRACKED, TRACKED
from conftest import SEATED, STANDING, pose
from realism_helpers import CONFIG, REFERENCE, SYNTHETIC, default_samples, generated, realism_inputs

FPS = 30.0


def skeleton(sitting: bool = False) -> np.ndarray:
    """(25, 3) joints of a standing (or sitting: thighs forward) performer, 3 m from the camera."""
    return pose(SEATED if sitting else STANDING, root=(0.0, 0.0, 3.0))


def tracked(n: int) -> np.ndarray:
    """(n, 25) tracking states: every joint tracked."""
    return np.full((n, N_JOINTS), TRACKED, dtype=np.int8)


def chi3_median() -> float:
    """The median of the chi distribution with 3 degrees of freedom (Maxwell), by bisection."""
    low, high = 0.0, 5.0
    for _ in range(60):
        x = (low + high) / 2
        cdf = math.erf(x / math.sqrt(2)) - math.sqrt(2 / math.pi) * x * math.exp(-(x**2) / 2)
        low, high = (x, high) if cdf < 0.5 else (low, x)
    return low


# ---------------------------------------------------------------- statistics


def test_white_noise_gives_the_analytic_jitter_and_acceleration() -> None:
    """Per-axis sigma: distance to the 5-frame mean has per-axis variance 0.8 sigma^2, the
    second difference 6 sigma^2; their norms' medians are sqrt of that times chi_3's median."""
    sigma, n = 0.002, 4000
    rng = np.random.default_rng(0)
    joints = skeleton() + sigma * rng.standard_normal((n, N_JOINTS, 3))
    frames, states = np.arange(n), tracked(n)
    median = chi3_median()
    assert median == pytest.approx(1.5382, abs=1e-4)
    jitter = 1000 * math.sqrt(0.8) * sigma * median
    assert realism.jitter_mm(frames, joints, states) == pytest.approx(jitter, rel=0.02)
    assert realism.hand_jitter_mm(frames, joints, states) == pytest.approx(jitter, rel=0.02)
    acceleration = math.sqrt(6) * sigma * median * FPS**2
    assert realism.acceleration_m_s2(frames, joints, states, FPS) == pytest.approx(
        acceleration, rel=0.02
    )


def test_a_bone_length_modulation_gives_its_standard_deviation() -> None:
    """Every bone stretched by a (1 + a sin) over whole periods: std a L / sqrt 2, CV a / sqrt 2."""
    n, a = 200, 0.1
    stretch = 1.0 + a * np.sin(2 * np.pi * np.arange(n) / 20)
    rest = skeleton()
    joints = np.zeros((n, N_JOINTS, 3))
    for parent, child in BONES:
        joints[:, child] = joints[:, parent] + stretch[:, None] * (rest[child] - rest[parent])
    lengths = [np.linalg.norm(rest[child] - rest[parent]) for parent, child in BONES]
    frames, states = np.arange(n), tracked(n)
    expected_mm = 1000 * a / math.sqrt(2) * np.mean(lengths)
    assert realism.bone_length_std_mm(frames, joints, states) == pytest.approx(expected_mm)
    assert realism.bone_length_cv(frames, joints, states) == pytest.approx(a / math.sqrt(2))
    rigid = np.broadcast_to(rest, joints.shape)
    assert realism.bone_length_std_mm(frames, rigid, states) == pytest.approx(0.0, abs=1e-9)


def test_frame_gaps_are_respected() -> None:
    """A joint moving uniformly in time has no jitter and no acceleration across dropouts;
    counting the observations as consecutive frames would see a kink at every gap."""
    velocity = np.array([0.01, -0.004, 0.02])  # m per frame
    for statistic, block in ((realism.jitter_mm, 5), (realism.acceleration_m_s2, 3)):
        frames = np.concatenate([np.arange(8 * k, 8 * k + block) for k in range(8)])
        joints = skeleton() + frames[:, None, None] * velocity
        states = tracked(len(frames))
        assert statistic(frames, joints, states) == pytest.approx(0.0, abs=1e-9)
        assert statistic(np.arange(len(frames)), joints, states) > 1.0
        sparse = np.arange(0, 2 * len(frames), 2)  # no two consecutive frames
        assert np.isnan(statistic(sparse, joints, states))
    with pytest.raises(ValueError, match="strictly increasing"):
        realism.jitter_mm(frames[::-1], joints, states)


def test_untracked_observations_are_excluded() -> None:
    """Garbage at state-0 observations changes nothing; inferred (state 1) ones count."""
    n = 60
    rng = np.random.default_rng(1)
    clean = skeleton() + np.arange(n)[:, None, None] * np.array([0.005, 0.0, 0.002])
    lost = rng.random((n, N_JOINTS)) < 0.1
    garbage = clean + np.where(lost[..., None], rng.normal(0.0, 0.5, clean.shape), 0.0)
    states = np.where(lost, NOT_TRACKED, TRACKED).astype(np.int8)
    frames = np.arange(n)
    statistics = realism.sample_statistics(frames, garbage, states)
    assert statistics["bone_length_std_mm"] == pytest.approx(0.0, abs=1e-9)
    assert statistics["bone_length_cv"] == pytest.approx(0.0, abs=1e-9)
    assert statistics["jitter_mm"] == pytest.approx(0.0, abs=1e-9)
    assert statistics["hand_jitter_mm"] == pytest.approx(0.0, abs=1e-9)
    assert statistics["acceleration_m_s2"] == pytest.approx(0.0, abs=1e-9)
    assert statistics["height_m"] == pytest.approx(realism.height_m(frames, clean, tracked(n)))
    inferred = np.where(lost, INFERRED, TRACKED).astype(np.int8)
    assert realism.jitter_mm(frames, garbage, inferred) > 0.0
    assert realism.bone_length_std_mm(frames, garbage, inferred) > 1.0


def test_height_only_for_standing_performers() -> None:
    standing, sitting = skeleton(), skeleton(sitting=True)
    feet = standing[[JOINT["foot_left"], JOINT["foot_right"]]].mean(axis=0)
    expected = np.linalg.norm(standing[JOINT["head"]] - feet)
    frames, states = np.arange(10), tracked(10)
    for_frames = np.broadcast_to(standing, (10, N_JOINTS, 3))
    assert realism.is_standing(for_frames, states)
    assert realism.height_m(frames, for_frames, states) == pytest.approx(expected)
    seated = np.broadcast_to(sitting, (10, N_JOINTS, 3))
    assert realism.leg_straightness(seated, states) == pytest.approx(
        math.sqrt(0.4**2 + 0.38**2) / 0.78
    )
    assert not realism.is_standing(seated, states)
    assert np.isnan(realism.height_m(frames, seated, states))


def test_the_standing_rule_agrees_with_the_manifest() -> None:
    """Leg straightness tells the sitting performances of the synthetic set from the standing
    ones, on the noisy data, for every performer (hand waving is often done sitting)."""
    sitting = []
    for performer in range(1, SYNTHETIC["n_performers"] + 1):
        name = SampleName(synthetic.setup_of(performer), 1 + performer % 3, performer, 1, 23)
        body, row = generated(name)
        assert realism.is_standing(body.joints, body.tracking) == (not row["sitting"])
        sitting.append(row["sitting"])
    assert 5 <= sum(sitting) <= len(sitting) - 5


def test_the_default_synthetic_set_is_as_noisy_as_a_kinect() -> None:
    """The embedded data set against real NTU RGB-D: 60 fault-free samples of the default
    config (its seed, performers, cameras, replications; 12 per action) generated in memory;
    for every action and every statistic of aepromp.realism the median over the action's
    samples lies in the config's realism.reference range. The sensor model before issue 7
    (smooth AR(1) jitter, a skeleton of 93 % of the stature) fails every statistic: its
    bones are too steady, its noise too small and its performers too tall."""
    rows = []
    for name in default_samples(12):
        body, row = generated(name)
        statistics = realism.sample_statistics(body.frames, body.joints, body.tracking, FPS)
        rows += [(row["action"], metric, value) for metric, value in statistics.items()]
    table = pd.DataFrame(rows, columns=["action", "metric", "value"])
    medians = table.groupby(["metric", "action"])["value"].median()
    assert set(medians.index.get_level_values("action")) == set(CONFIG["data"]["actions"])
    outside = {
        key: round(value, 4)
        for key, value in medians.items()
        if not REFERENCE[key[0]][0] <= value <= REFERENCE[key[0]][1]
    }
    assert not outside, f"per-action medians outside {REFERENCE}: {outside}"


# ---------------------------------------------------------------- table


@pytest.fixture(scope="module")
def table_inputs() -> tuple[pd.DataFrame, pd.DataFrame, dict[str, bool]]:
    """A frames table of 10 main bodies (at least one sitting) and their samples table."""
    return realism_inputs()


def test_realism_table_is_tidy_and_leaves_out_undefined_heights(table_inputs) -> None:
    kept, samples, sitting = table_inputs
    table = realism.realism_table(kept, samples, REFERENCE)
    assert list(table.columns) == [
        "source", "action", "action_name", "sample_id", "metric", "value", "reference_low",
        "reference_high",
    ]  # fmt: skip
    assert table["value"].dtype == np.float64 and table["reference_low"].dtype == np.float64
    order = {metric: i for i, metric in enumerate(realism.METRICS)}
    keys = list(zip(table["source"], table["action"], table["sample_id"],
                    table["metric"].map(order), strict=True))  # fmt: skip
    assert keys == sorted(keys)
    heights = set(table.loc[table["metric"] == "height_m", "sample_id"])
    assert heights == {sample_id for sample_id, sits in sitting.items() if not sits}
    assert (
        table.groupby("sample_id").size() == [5 + (s in heights) for s in sorted(sitting)]
    ).all()
    for metric, (low, high) in REFERENCE.items():
        rows = table[table["metric"] == metric]
        assert (rows["reference_low"] == low).all() and (rows["reference_high"] == high).all()
    assert set(table["action_name"]) >= {"hand waving"}
    first = samples["sample_id"].iloc[0]
    body = kept[kept["sample_id"] == first].sort_values("frame")
    (one,) = bodies_by_sample(body)[first]
    expected = realism.sample_statistics(one.frames, one.joints, one.tracking)
    got = table[table["sample_id"] == first].set_index("metric")["value"]
    for metric, value in got.items():
        assert value == pytest.approx(expected[metric])


def test_realism_table_checks_its_inputs(table_inputs) -> None:
    kept, samples, _ = table_inputs
    with pytest.raises(ValueError, match="'height_m' to \\[low, high\\]"):
        realism.realism_table(
            kept, samples, {k: v for k, v in REFERENCE.items() if k != "height_m"}
        )
    with pytest.raises(ValueError, match="samples has no row"):
        realism.realism_table(kept, samples.iloc[1:], REFERENCE)
    second_body = kept[kept["sample_id"] == samples["sample_id"].iloc[0]].assign(body_id=1)
    with pytest.raises(ValueError, match="several bodies"):
        realism.realism_table(pd.concat([kept, second_body]), samples, REFERENCE)


def test_the_table_of_the_actions_parts_is_the_table_of_them_all(table_inputs) -> None:
    """One part per action, read one at a time (a generator), as data-realism reads the kept
    frames of every action: the same table as the frames at once; a sample in two parts is
    an error."""
    kept, samples, _ = table_inputs
    action = kept["sample_id"].str[-4:]
    assert action.nunique() > 1
    parts = (kept[action == a] for a in sorted(action.unique(), reverse=True))
    got = realism.realism_of_parts(parts, samples, REFERENCE)
    pd.testing.assert_frame_equal(got, realism.realism_table(kept, samples, REFERENCE),
                                  check_exact=True)  # fmt: skip
    twice = kept[kept["sample_id"] == samples["sample_id"].iloc[0]]
    with pytest.raises(ValueError, match="in more than one part"):
        realism.realism_of_parts([kept, twice], samples, REFERENCE)
