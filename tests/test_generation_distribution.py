"""Tests of aepromp.generation.distribution (KID, precision/recall/density/coverage) and of
the nearest-motion distance and range of motion of aepromp.generation.metrics."""

from __future__ import annotations

import numpy as np
import pytest

from aepromp.generation import distribution, metrics
from aepromp.skeleton import N_JOINTS
from conftest import pose

# --- KID ----------------------------------------------------------------------------------------


def kernel(a: np.ndarray, b: np.ndarray) -> float:
    return (float(np.dot(a, b)) / len(a) + 1.0) ** 3


def unbiased_mmd2(x: np.ndarray, y: np.ndarray) -> float:
    """The unbiased MMD^2 of the cubic kernel by explicit loops over the pairs."""
    m, n = len(x), len(y)
    xx = sum(kernel(x[i], x[j]) for i in range(m) for j in range(m) if i != j)
    yy = sum(kernel(y[i], y[j]) for i in range(n) for j in range(n) if i != j)
    xy = sum(kernel(x[i], y[j]) for i in range(m) for j in range(n))
    return xx / (m * (m - 1)) + yy / (n * (n - 1)) - 2 * xy / (m * n)


def brute_force_jackknife(x: np.ndarray, y: np.ndarray) -> float:
    """Jackknife standard error, recomputing the unbiased MMD^2 with each sample left out."""
    values = [unbiased_mmd2(np.delete(x, i, axis=0), y) for i in range(len(x))]
    values += [unbiased_mmd2(x, np.delete(y, j, axis=0)) for j in range(len(y))]
    values = np.array(values)
    total = len(values)
    return float(np.sqrt((total - 1) / total * np.sum((values - values.mean()) ** 2)))


@pytest.mark.parametrize(("m", "n", "d", "shift"), [(7, 5, 3, 0.0), (4, 9, 2, 0.7), (3, 3, 5, 2.0)])
def test_kid_and_its_error_match_a_direct_computation(m: int, n: int, d: int, shift: float) -> None:
    rng = np.random.default_rng(m * 100 + n)
    x, y = rng.normal(size=(m, d)), rng.normal(size=(n, d)) + shift
    kid, error = distribution.kernel_distance(x, y)
    assert kid == pytest.approx(unbiased_mmd2(x, y), rel=1e-10, abs=1e-12)
    assert error == pytest.approx(brute_force_jackknife(x, y), rel=1e-9)
    assert error > 0


def test_kid_is_symmetric_and_invariant_to_the_order_of_the_samples() -> None:
    rng = np.random.default_rng(1)
    x, y = rng.normal(size=(20, 4)), rng.normal(size=(30, 4)) + 0.5
    kid, error = distribution.kernel_distance(x, y)
    assert distribution.kernel_distance(y, x) == pytest.approx((kid, error), rel=1e-12)
    shuffled = distribution.kernel_distance(rng.permutation(x), rng.permutation(y))
    assert shuffled == pytest.approx((kid, error), rel=1e-12)


def test_kid_of_the_same_distribution_is_within_its_error_of_zero() -> None:
    rng = np.random.default_rng(2)
    results = np.array([distribution.kernel_distance(rng.normal(size=(150, 8)),
                                                     rng.normal(size=(120, 8)))
                        for _ in range(40)])  # fmt: skip
    kids, errors = results[:, 0], results[:, 1]
    assert np.all(np.abs(kids) < 3 * errors)
    assert np.any(kids < 0) and np.any(kids > 0)  # unbiased: no clamping at 0
    # On average 0: the mean of 40 estimates lies within 3 of its standard errors of 0.
    assert abs(kids.mean()) < 3 * kids.std(ddof=1) / np.sqrt(len(kids))
    # The jackknife error is the right size: close to the spread of the repeated estimates.
    assert 0.5 < errors.mean() / kids.std(ddof=1) < 2.0


def test_kid_grows_with_a_mean_shift() -> None:
    rng = np.random.default_rng(3)
    x, noise = rng.normal(size=(200, 6)), rng.normal(size=(200, 6))
    shifts = [0.0, 0.25, 0.5, 1.0, 2.0]
    results = [distribution.kernel_distance(x, noise + shift) for shift in shifts]
    kids = [kid for kid, _ in results]
    assert np.all(np.diff(kids) > 0), kids
    kid, error = results[2]  # a shift of half a standard deviation is detected
    assert kid > 3 * error
    assert abs(kids[0]) < 3 * results[0][1]


# --- precision, recall, density, coverage -------------------------------------------------------


def gaussian(n: int, d: int = 4, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).normal(size=(n, d))


def test_the_same_distribution_has_high_precision_and_recall() -> None:
    values = distribution.manifold_metrics(gaussian(500, seed=1), gaussian(500, seed=2), k=5)
    assert list(values) == list(distribution.MANIFOLD_METRICS)
    assert all(type(value) is float for value in values.values())
    assert values["precision"] > 0.8 and values["recall"] > 0.8
    assert values["coverage"] > 0.8
    assert 0.8 < values["density"] < 1.2


def test_a_far_shifted_set_has_no_precision_and_no_coverage() -> None:
    values = distribution.manifold_metrics(gaussian(300, seed=1), gaussian(300, seed=2) + 50, 5)
    assert values == {"precision": 0.0, "recall": 0.0, "density": 0.0, "coverage": 0.0}


def test_mode_collapse_has_high_precision_but_low_recall_and_coverage() -> None:
    real = gaussian(500, seed=1)
    generated = np.repeat(real[[3, 100, 250]], 100, axis=0)  # 300 copies of 3 real points
    values = distribution.manifold_metrics(real, generated, k=5)
    assert values["precision"] == 1.0
    assert values["recall"] < 0.05
    assert values["coverage"] < 0.1


def test_generated_points_on_the_real_ones_have_density_near_one_or_above() -> None:
    real = gaussian(500, seed=1)
    generated = real + np.random.default_rng(5).normal(scale=1e-3, size=real.shape)
    values = distribution.manifold_metrics(real, generated, k=5)
    assert values["density"] > 0.95
    assert values["precision"] == 1.0 and values["coverage"] == 1.0


def test_manifold_metrics_are_those_of_the_reference_code() -> None:
    real, generated = gaussian(60, d=3, seed=7), gaussian(40, d=3, seed=8) + 0.3
    values = distribution.manifold_metrics(real, generated, k=3)
    # precision: share of generated points within the 3rd-neighbour radius of a real point
    between = np.linalg.norm(real[:, None] - generated[None], axis=-1)
    within = np.linalg.norm(real[:, None] - real[None], axis=-1)
    radii = np.sort(within, axis=1)[:, 3]
    inside = between < radii[:, None]
    assert values["precision"] == pytest.approx(inside.any(axis=0).mean())
    assert values["density"] == pytest.approx(inside.sum(axis=0).mean() / 3)
    assert values["coverage"] == pytest.approx((between.min(axis=1) < radii).mean())


def test_the_smallest_sets_the_reference_code_accepts_are_accepted() -> None:
    values = distribution.manifold_metrics(gaussian(4), gaussian(4, seed=1), k=2)
    assert set(values) == {"precision", "recall", "density", "coverage"}


def test_manifold_metrics_print_nothing(capsys: pytest.CaptureFixture[str]) -> None:
    distribution.manifold_metrics(gaussian(20), gaussian(20, seed=1), k=2)
    assert capsys.readouterr().out == ""


@pytest.mark.parametrize(
    ("real", "generated", "k", "match"),
    [
        (np.zeros(10), np.zeros((10, 2)), 2, "real must be a 2-D"),
        (np.zeros((10, 2)), np.zeros((10, 2, 1)), 2, "generated must be a 2-D"),
        (np.zeros((10, 2)), np.zeros((10, 3)), 2, "same feature dimension, got 2 and 3"),
        (np.zeros((3, 2)), np.zeros((10, 2)), 2, "real needs at least 4 samples, got 3"),
        (np.zeros((10, 2)), np.zeros((6, 2)), 5, "generated needs at least 7 samples, got 6"),
        (np.full((10, 2), np.nan), np.zeros((10, 2)), 2, "real must be finite"),
        (np.zeros((10, 2)), np.full((10, 2), np.inf), 2, "generated must be finite"),
        (np.zeros((10, 2)), np.zeros((10, 2)), 0, "k must be an integer >= 1, got 0"),
        (np.zeros((10, 2)), np.zeros((10, 2)), 2.0, "k must be an integer >= 1, got 2.0"),
        (np.zeros((10, 2)), np.zeros((10, 2)), True, "k must be an integer >= 1, got True"),
    ],
)  # fmt: skip
def test_manifold_metrics_reject_bad_input(
    real: np.ndarray, generated: np.ndarray, k: object, match: str
) -> None:
    with pytest.raises(ValueError, match=match):
        distribution.manifold_metrics(real, generated, k)


@pytest.mark.parametrize(
    ("real", "generated", "match"),
    [
        (np.zeros((2, 2)), np.zeros((5, 2)), "real needs at least 3 samples, got 2"),
        (np.zeros((5, 2)), np.zeros((5, 4)), "same feature dimension, got 2 and 4"),
        (np.zeros((5, 2)), np.full((5, 2), np.nan), "generated must be finite"),
        (np.zeros((5,)), np.zeros((5, 2)), "real must be a 2-D"),
    ],
)  # fmt: skip
def test_kernel_distance_rejects_bad_input(
    real: np.ndarray, generated: np.ndarray, match: str
) -> None:
    with pytest.raises(ValueError, match=match):
        distribution.kernel_distance(real, generated)


# --- nearest motion distance and range of motion ------------------------------------------------


def motion_set(n: int, frames: int = 6, seed: int = 0) -> np.ndarray:
    """(n, frames, 25, 3) distinct random motions around the standing pose."""
    rng = np.random.default_rng(seed)
    return pose() + rng.normal(scale=0.05, size=(n, frames, N_JOINTS, 3))


def test_a_copy_of_a_reference_is_at_distance_zero() -> None:
    references = motion_set(8)
    motions = references[[5, 2]]
    assert np.array_equal(metrics.nearest_motion_distance(motions, references), [0.0, 0.0])


def test_a_constant_offset_of_every_joint_is_its_length() -> None:
    references = motion_set(1)
    offset = np.array([0.03, -0.04, 0.12])  # |v| = 0.13
    distances = metrics.nearest_motion_distance(references + offset, references)
    assert distances == pytest.approx([0.13], rel=1e-12)
    # The nearest of several references: each motion finds its own shifted original.
    references = np.concatenate([motion_set(4), motion_set(4) + 5.0])
    motions = references + offset * 0.01
    assert metrics.nearest_motion_distance(motions, references) == pytest.approx(
        np.full(8, 0.0013), rel=1e-10
    )


def test_the_nearest_motion_distance_is_the_minimum_mpjpe() -> None:
    motions, references = motion_set(5, seed=1), motion_set(7, seed=2)
    expected = [min(np.linalg.norm(a - b, axis=-1).mean() for b in references) for a in motions]
    assert metrics.nearest_motion_distance(motions, references) == pytest.approx(expected)


@pytest.mark.parametrize("per_chunk", [1, 2, 4])
def test_the_chunks_of_the_nearest_motion_distance_give_the_same_result(
    monkeypatch: pytest.MonkeyPatch, per_chunk: int
) -> None:
    motions, references = motion_set(9, seed=1), motion_set(4, seed=2)
    whole = metrics.nearest_motion_distance(motions, references)  # one chunk
    # per_chunk motions of (4 references, 6 frames * 25 joints) float64 per chunk
    monkeypatch.setattr(metrics, "_CHUNK_BYTES", per_chunk * 4 * 6 * N_JOINTS * 8)
    assert np.allclose(metrics.nearest_motion_distance(motions, references), whole, rtol=1e-14)


SET = np.zeros((2, 6, N_JOINTS, 3))


@pytest.mark.parametrize(
    ("motions", "references", "match"),
    [
        (SET[0], SET, r"motions must have shape \(N, T, 25, 3\) with N, T >= 1, got \(6, 25, 3\)"),
        (SET, SET[..., :24, :], r"references must have shape \(N, T, 25, 3\) .* \(2, 6, 24, 3\)"),
        (SET[:0], SET, r"N, T >= 1, got \(0, 6, 25, 3\)"),
        (SET, SET[:, :5], r"the same \(T, 25, 3\) shape, got \(6, 25, 3\) and \(5, 25, 3\)"),
        (SET + np.nan, SET, "motions must be finite, got 900 non-finite values"),
        (SET, SET + np.inf, "references must be finite, got 900 non-finite values"),
    ],
)  # fmt: skip
def test_nearest_motion_distance_rejects_bad_input(
    motions: np.ndarray, references: np.ndarray, match: str
) -> None:
    with pytest.raises(ValueError, match=match):
        metrics.nearest_motion_distance(motions, references)


def test_a_static_motion_has_no_range_of_motion() -> None:
    static = np.broadcast_to(pose(), (10, N_JOINTS, 3))
    assert metrics.range_of_motion(static) == 0.0
    assert metrics.range_of_motion(np.stack([static, static + 1.0])) == 0.0


def test_one_joint_along_a_one_metre_segment_gives_one_over_25() -> None:
    direction = np.array([2.0, -1.0, 2.0]) / 3.0  # unit vector, not along an axis
    moving = np.repeat(pose()[None], 11, axis=0)
    moving[:, 7] += np.linspace(0.0, 1.0, 11)[:, None] * direction
    assert metrics.range_of_motion(moving) == pytest.approx(1 / 25, rel=1e-12)
    # The mean over motions: with a static motion beside it, half of that.
    static = np.repeat(pose()[None], 11, axis=0)
    assert metrics.range_of_motion(np.stack([moving, static])) == pytest.approx(1 / 50)


def test_range_of_motion_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match="must have shape"):
        metrics.range_of_motion(np.zeros((2, 6, 24, 3)))
    with pytest.raises(ValueError, match="joints must be finite"):
        metrics.range_of_motion(np.full((6, N_JOINTS, 3), np.inf))


def _hands_along(length: float, frames: int) -> np.ndarray:
    """A pose whose two hands move along a straight segment of ``length`` m at constant
    speed (every other joint still)."""
    direction = np.array([2.0, -1.0, 2.0]) / 3.0
    moving = np.repeat(pose()[None], frames, axis=0)
    for hand in metrics.HANDS:
        moving[:, hand] += np.linspace(0.0, length, frames)[:, None] * direction
    return moving


def test_hand_travel_of_a_straight_segment_is_its_smoothed_percentile_range() -> None:
    frames, trim = 51, (metrics.TRAVEL_SMOOTHING - 1) // 2
    # The moving average of a line is the line, trimmed by half the window at either end;
    # of what is left the 5-95 % percentile range (numpy's linear interpolation).
    kept = np.linspace(0.0, 1.0, frames)[trim : frames - trim]
    expected = np.percentile(kept, 95) - np.percentile(kept, 5)
    assert metrics.hand_travel(_hands_along(1.0, frames)) == pytest.approx(expected, rel=1e-12)
    assert metrics.hand_travel(np.repeat(pose()[None], frames, axis=0)) == pytest.approx(0.0)


def test_hand_travel_hardly_responds_to_joint_noise_where_the_range_of_motion_does() -> None:
    motions = np.stack([_hands_along(0.5, 50)] * 20)
    noisy = motions + np.random.default_rng(0).normal(0.0, 0.02, motions.shape)
    travel = metrics.hand_travel(noisy) / metrics.hand_travel(motions)
    extent = metrics.range_of_motion(noisy) / metrics.range_of_motion(motions)
    assert abs(travel - 1.0) < 0.03  # 2 cm of noise on every coordinate
    assert extent > 2.0  # the still joints' extent is the noise's


def test_start_speed_ratio_sees_a_jump_at_the_start() -> None:
    steady = _hands_along(1.0, 30)
    assert metrics.start_speed_ratio(steady) == pytest.approx(1.0, rel=1e-12)
    jumping = steady.copy()
    jumping[0] += 0.3  # the first frame off by 30 cm in every coordinate: one big step
    assert metrics.start_speed_ratio(jumping) > 2.0
    still_start = steady.copy()
    still_start[:6] = steady[6]  # at rest for the first frames, then moving
    assert metrics.start_speed_ratio(still_start) < 0.5


def test_hand_travel_and_start_speed_ratio_reject_bad_input_and_keep_rest_finite() -> None:
    with pytest.raises(ValueError, match="at least 9 frames"):
        metrics.hand_travel(_hands_along(1.0, 8))
    with pytest.raises(ValueError, match="at least 11 frames"):
        metrics.start_speed_ratio(_hands_along(1.0, 10))
    # A motion at rest has no jump: 1, not 0 / 0.
    assert metrics.start_speed_ratio(np.repeat(pose()[None], 20, axis=0)) == 1.0
