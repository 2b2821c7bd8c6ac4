"""Tests of aepromp.generation.metrics: FID, diversity, multimodality and the joint-space
metrics."""

from __future__ import annotations

import math

import numpy as np
import pytest

from aepromp.generation import metrics
from aepromp.skeleton import BONES, JOINT, N_JOINTS
from conftest import SEATED, STANDING, pose

FPS = 30.0

STANDING_PELVIS = 0.05 + 0.4 + 0.38 + 0.04  # hip drop + thigh + shank + ankle -> foot
SEATED_PELVIS = 0.05 + 0.38 + 0.04
LEG = 0.4 + 0.38
NAMES = {index: name for name, index in JOINT.items()}


def expected_lengths(offsets: dict[str, tuple[float, float, float]] = STANDING) -> np.ndarray:
    return np.array([math.hypot(*offsets[NAMES[child]]) for _, child in BONES])


def rotation(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rodrigues' rotation matrix."""
    x, y, z = axis / np.linalg.norm(axis)
    k = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def rigid_motions(n: int = 2, frames: int = 8, skeleton: np.ndarray | None = None) -> np.ndarray:
    """(n, frames, 25, 3): the skeleton rotated about a tilted axis and translated."""
    skeleton = pose() if skeleton is None else skeleton
    out = np.empty((n, frames, N_JOINTS, 3))
    for i in range(n):
        for t in range(frames):
            r = rotation(np.array([0.3, 1.0, 0.2 * i]), 0.4 * t + i)
            out[i, t] = skeleton @ r.T + np.array([0.1 * t, 0.02 * t * t, -0.3 * i])
    return out


def stretch(joints: np.ndarray, parent: str, child: str, factor: float) -> np.ndarray:
    """Lengthen the bone parent -> child by ``factor``, moving the child and its subtree."""
    joints = joints.copy()
    shift = (factor - 1.0) * (joints[..., JOINT[child], :] - joints[..., JOINT[parent], :])
    subtree = {JOINT[child]}
    for p, c in BONES:
        if p in subtree:
            subtree.add(c)
    joints[..., sorted(subtree), :] += shift[..., None, :]
    return joints


# --- frechet_distance ---------------------------------------------------------------------------


def correlated(n: int = 60, d: int = 4, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.normal(size=(n, d)) @ rng.normal(size=(d, d)) + rng.normal(size=d)


def test_fid_of_a_set_with_itself_is_zero() -> None:
    a = correlated()
    assert metrics.frechet_distance(a, a) < 1e-8
    assert metrics.frechet_distance(a, a[::-1]) < 1e-8  # order does not matter


def test_fid_is_the_squared_mean_shift_for_equal_covariances() -> None:
    a = correlated()
    direction = np.array([1.0, -2.0, 0.5, 3.0])
    values = [metrics.frechet_distance(a, a + s * direction) for s in (0.0, 0.1, 0.5, 1.0, 3.0)]
    assert np.all(np.diff(values) > 0)
    for s, value in zip((0.0, 0.1, 0.5, 1.0, 3.0), values, strict=True):
        assert value == pytest.approx(s**2 * direction @ direction, abs=1e-8)


def test_fid_one_dimensional_by_hand() -> None:
    a = np.array([[1.0], [2.0], [3.0], [4.0]])  # mean 2.5, variance (ddof=1) 5/3
    b = np.array([[0.0], [2.0], [4.0], [6.0], [8.0]])  # mean 4, variance 10
    expected = (2.5 - 4.0) ** 2 + (math.sqrt(5 / 3) - math.sqrt(10)) ** 2
    assert metrics.frechet_distance(a, b) == pytest.approx(expected, rel=1e-12)


def test_fid_two_dimensional_closed_form_for_non_commuting_covariances() -> None:
    # For 2x2 PSD A, B: tr sqrt(A^1/2 B A^1/2) = sqrt(tr(AB) + 2 sqrt(det A det B)).
    a, b = correlated(40, 2, seed=1), correlated(70, 2, seed=2) + 0.7
    cov_a, cov_b = np.cov(a, rowvar=False), np.cov(b, rowvar=False)
    assert abs(cov_a[0, 1]) > 0.1 and abs(cov_b[0, 1]) > 0.1  # not diagonal, not commuting
    cross = math.sqrt(np.trace(cov_a @ cov_b) + 2 * math.sqrt(np.linalg.det(cov_a @ cov_b)))
    mean = np.sum((a.mean(0) - b.mean(0)) ** 2)
    expected = mean + np.trace(cov_a) + np.trace(cov_b) - 2 * cross
    assert metrics.frechet_distance(a, b) == pytest.approx(expected, rel=1e-10)


def test_fid_of_diagonal_covariances_is_the_sum_of_squared_std_differences() -> None:
    # Rows +-c_i e_i: mean 0, sample covariance diag(2 c_i^2 / (2d - 1)).
    c_a, c_b = np.array([1.0, 2.0, 0.5]), np.array([3.0, 1.0, 0.5])
    a = np.concatenate([np.diag(c_a), -np.diag(c_a)])
    b = np.concatenate([np.diag(c_b), -np.diag(c_b)]) + np.array([0.0, 1.0, 2.0])
    expected = 5.0 + 2 / 5 * np.sum((c_a - c_b) ** 2)
    assert metrics.frechet_distance(a, b) == pytest.approx(expected, rel=1e-12)


def test_fid_is_symmetric_and_rotation_invariant() -> None:
    a, b = correlated(50, 3, seed=3), correlated(30, 3, seed=4)
    r = rotation(np.array([1.0, 2.0, 3.0]), 0.8)
    value = metrics.frechet_distance(a, b)
    assert value > 0.1
    assert metrics.frechet_distance(b, a) == pytest.approx(value, rel=1e-9)
    assert metrics.frechet_distance(a @ r.T, b @ r.T) == pytest.approx(value, rel=1e-9)


def test_fid_with_singular_covariances() -> None:
    a = correlated(3, 6, seed=5)  # 3 samples in 6 dimensions: rank-2 covariance
    assert metrics.frechet_distance(a, a) < 1e-8
    assert np.isfinite(metrics.frechet_distance(a, correlated(4, 6, seed=6)))


@pytest.mark.parametrize(
    ("a", "b", "match"),
    [
        (np.zeros((1, 3)), np.ones((5, 3)), r"a needs at least 2 samples, got 1"),
        (np.ones((5, 3)), np.zeros((1, 3)), r"b needs at least 2 samples, got 1"),
        (np.zeros(5), np.ones((5, 1)), r"a must be a 2-D \(n, d\) array .* got \(5,\)"),
        (np.zeros((4, 3)), np.ones((4, 2)), r"same feature dimension, got 3 and 2"),
        (np.array([[0.0, np.nan], [1.0, 1.0]]), np.ones((2, 2)), r"a must be finite, got 1"),
    ],
)
def test_fid_rejects_bad_input(a: np.ndarray, b: np.ndarray, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        metrics.frechet_distance(a, b)


# --- diversity and multimodality ----------------------------------------------------------------

SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])


def simplex(k: int, side: float, offset: float = 0.0, dim: int | None = None) -> np.ndarray:
    """(k, dim) points with all pairwise distances ``side`` (scaled unit vectors of the first
    k axes), shifted by ``offset`` along the last axis (dim > k, default k + 1)."""
    dim = k + 1 if dim is None else dim
    points = np.zeros((k, dim))
    points[:, :k] = np.eye(k) * side / math.sqrt(2)
    points[:, -1] = offset
    return points


def test_diversity_of_a_regular_simplex_is_its_side() -> None:
    for seed in range(5):
        rng = np.random.default_rng(seed)
        value, pairs = metrics.diversity(simplex(6, 2.5), 200, rng)
        assert value == pytest.approx(2.5, rel=1e-12)
        assert pairs == 6  # min(n_pairs, n)
    value, pairs = metrics.diversity(simplex(6, 2.5), 3, np.random.default_rng(0))
    assert (value, pairs) == (pytest.approx(2.5, rel=1e-12), 3)


def test_diversity_never_pairs_a_sample_with_itself() -> None:
    two = np.array([[0.0], [3.0]])
    for seed in range(20):
        assert metrics.diversity(two, 5, np.random.default_rng(seed)) == (3.0, 2)


def test_diversity_of_a_square() -> None:
    # 4 pairs over 4 corners close a cycle: the perimeter (mean 1) or two sides and the two
    # diagonals (mean (2 + 2 sqrt 2) / 4), with probabilities 1/3 and 2/3: expected mean
    # (2 + sqrt 2) / 3, the mean distance over all 6 pairs of corners.
    bowtie = (2 + 2 * math.sqrt(2)) / 4
    values = [metrics.diversity(SQUARE, 200, np.random.default_rng(s))[0] for s in range(3000)]
    for value in values:
        assert value == pytest.approx(1.0) or value == pytest.approx(bowtie)
    assert np.mean(values) == pytest.approx((4 + 2 * math.sqrt(2)) / 6, abs=0.01)
    single = np.array([metrics.diversity(SQUARE, 1, np.random.default_rng(s)) for s in range(50)])
    np.testing.assert_array_equal(single[:, 1], 1)
    is_side, is_diagonal = np.isclose(single[:, 0], 1.0), np.isclose(single[:, 0], math.sqrt(2))
    assert np.all(is_side | is_diagonal) and is_side.any() and is_diagonal.any()


def test_diversity_is_deterministic_for_a_seed() -> None:
    features = correlated(100, 5)
    first = metrics.diversity(features, 20, np.random.default_rng(7))
    assert metrics.diversity(features, 20, np.random.default_rng(7)) == first
    assert metrics.diversity(features, 20, np.random.default_rng(8)) != first


def test_two_far_clusters_are_diverse_but_not_multimodal() -> None:
    features = np.concatenate([simplex(4, 1.0, dim=7), simplex(6, 1.0, 100.0, dim=7)])
    labels = np.array([0] * 4 + [1] * 6)
    rng = np.random.default_rng(0)
    value, pairs = metrics.multimodality(features, labels, 20, rng)
    assert (value, pairs) == (pytest.approx(1.0, rel=1e-12), 4 + 6)
    # All 10 pairs of one permutation close a cycle, which crosses between clusters >= twice.
    spread, pairs = metrics.diversity(features, 200, rng)
    assert pairs == 10
    assert spread >= 2 * 100 / 10
    assert spread <= math.sqrt(1 + 100**2)


def test_multimodality_is_the_unweighted_mean_over_labels() -> None:
    features = np.concatenate([simplex(3, 1.0, dim=6), simplex(5, 3.0, 10.0), [[50.0] * 6]])
    labels = np.array(["b"] * 3 + ["a"] * 5 + ["c"])  # "c" has one sample: skipped
    value, pairs = metrics.multimodality(features, labels, 4, np.random.default_rng(1))
    assert value == pytest.approx((1.0 + 3.0) / 2, rel=1e-12)  # not weighted by size
    assert pairs == 3 + 4  # min(4, 3) + min(4, 5)
    a, a_pairs = metrics.label_multimodality(features[3:8], 4, np.random.default_rng(1))
    assert (a, a_pairs) == (pytest.approx(3.0, rel=1e-12), 4)


def test_multimodality_is_deterministic_for_a_seed() -> None:
    features = correlated(60, 3, seed=9)
    labels = np.arange(60) % 4
    first = metrics.multimodality(features, labels, 5, np.random.default_rng(3))
    assert metrics.multimodality(features, labels, 5, np.random.default_rng(3)) == first
    assert first[1] == 4 * 5
    per_label = [
        metrics.label_multimodality(features[labels == k], 5, rng)[0]
        for rng in [np.random.default_rng(3)]
        for k in range(4)
    ]
    assert first[0] == pytest.approx(np.mean(per_label), rel=1e-12)


def test_pair_metrics_reject_bad_input() -> None:
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match=r"features needs at least 2 samples, got 1"):
        metrics.diversity(np.zeros((1, 3)), 10, rng)
    with pytest.raises(ValueError, match=r"features needs at least 2 samples, got 1"):
        metrics.label_multimodality(np.zeros((1, 3)), 10, rng)
    with pytest.raises(ValueError, match=r"n_pairs must be an integer >= 1, got 0"):
        metrics.diversity(SQUARE, 0, rng)
    with pytest.raises(ValueError, match=r"n_pairs must be an integer >= 1, got 2.5"):
        metrics.diversity(SQUARE, 2.5, rng)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"rng must be a numpy.random.Generator, got int"):
        metrics.diversity(SQUARE, 2, 0)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match=r"features must be finite, got 1 non-finite"):
        metrics.diversity(np.array([[0.0], [np.inf]]), 2, rng)
    with pytest.raises(ValueError, match=r"labels must have shape \(4,\) like features, got"):
        metrics.multimodality(SQUARE, np.zeros(3), 2, rng)
    with pytest.raises(ValueError, match=r"needs a label with at least 2 samples, got 4"):
        metrics.multimodality(SQUARE, np.arange(4), 2, rng)
    with pytest.raises(ValueError, match=r"features must be a 2-D \(n, d\) array"):
        metrics.multimodality(np.zeros(4), np.zeros(4), 2, rng)


# --- bone lengths -------------------------------------------------------------------------------


def test_bone_lengths_of_the_standing_pose() -> None:
    lengths = metrics.bone_lengths(rigid_motions(2, 5))
    assert lengths.shape == (2, 5, 24)
    np.testing.assert_allclose(lengths, np.broadcast_to(expected_lengths(), (2, 5, 24)))
    np.testing.assert_allclose(metrics.bone_lengths(pose(SEATED)), expected_lengths(SEATED))


def test_reference_bone_lengths_is_the_median() -> None:
    motions = rigid_motions(3, 7)
    np.testing.assert_allclose(metrics.reference_bone_lengths(motions), expected_lengths())
    # 4 of 7 frames of one motion with the head 20 % long: the median is the long head.
    long_head = stretch(motions[:1], "neck", "head", 1.2)
    mixed = np.concatenate([motions[:1, :3], long_head[:, 3:]], axis=1)
    head = BONES.index((JOINT["neck"], JOINT["head"]))
    assert metrics.reference_bone_lengths(mixed[0])[head] == pytest.approx(0.12)


def test_bone_length_deviation_is_zero_for_a_rigid_motion() -> None:
    motions = rigid_motions(3, 9)
    assert metrics.bone_length_deviation(motions, expected_lengths()) < 1e-12
    assert metrics.bone_length_deviation(motions[1], expected_lengths()) < 1e-12


@pytest.mark.parametrize(
    ("bones", "frames", "expected"),
    [
        ([("neck", "head")], slice(None), 0.1 / 24),  # a leaf bone
        ([("knee_left", "ankle_left")], slice(None), 0.1 / 24),  # the foot moves along
        (
            [("knee_left", "ankle_left"), ("spine_shoulder", "shoulder_right")],
            slice(None),
            0.2 / 24,
        ),
        ([("spine_base", "spine_mid")], slice(0, 4), 0.1 / 24 / 2),  # half of the 8 frames
    ],
)
def test_bone_length_deviation_of_stretched_bones(
    bones: list[tuple[str, str]], frames: slice, expected: float
) -> None:
    motions = rigid_motions(2, 8)
    for parent, child in bones:
        motions[:, frames] = stretch(motions[:, frames], parent, child, 1.1)
    value = metrics.bone_length_deviation(motions, expected_lengths())
    assert value == pytest.approx(expected, rel=1e-9)
    assert metrics.bone_length_deviation(motions, expected_lengths() * 1.1) > value


def test_bone_metrics_reject_bad_input() -> None:
    motions, reference = rigid_motions(1, 4), expected_lengths()
    with pytest.raises(
        ValueError, match=r"joints must have shape \(\.\.\., 25, 3\), got \(4, 24, 3\)"
    ):
        metrics.bone_lengths(np.zeros((4, 24, 3)))
    with pytest.raises(ValueError, match=r"joints must have shape \(N, T, 25, 3\) or \(T, 25, 3\)"):
        metrics.bone_length_deviation(np.zeros((25, 3)), reference)
    with pytest.raises(ValueError, match=r"reference must have shape \(24,\), got \(23,\)"):
        metrics.bone_length_deviation(motions, reference[:-1])
    with pytest.raises(ValueError, match=r"reference bone lengths must be > 0, got minimum 0.0"):
        metrics.bone_length_deviation(motions, np.where(np.arange(24) == 3, 0.0, reference))
    with pytest.raises(ValueError, match=r"joints must be finite, got 1 non-finite"):
        bad = motions.copy()
        bad[0, 2, 7, 1] = np.nan
        metrics.bone_length_deviation(bad, reference)
    with pytest.raises(ValueError, match=r"joints needs at least 1 frames, got 0"):
        metrics.reference_bone_lengths(np.zeros((2, 0, 25, 3)))


# --- jerk ---------------------------------------------------------------------------------------


def test_mean_jerk_of_cubic_trajectories() -> None:
    rng = np.random.default_rng(0)
    a, b, c, d = (rng.normal(size=(3, N_JOINTS, 3)) for _ in range(4))  # per motion and joint
    t = (np.arange(12) / FPS)[None, :, None, None]
    joints = a[:, None] * t**3 + b[:, None] * t**2 + c[:, None] * t + d[:, None]
    expected = np.mean(6 * np.linalg.norm(a, axis=-1))
    assert metrics.mean_jerk(joints, FPS) == pytest.approx(expected, abs=1e-9)
    one = 6 * np.linalg.norm(a[1], axis=-1).mean()
    assert metrics.mean_jerk(joints[1], FPS) == pytest.approx(one, abs=1e-9)
    assert metrics.mean_jerk(joints[:, :4], FPS) == pytest.approx(expected, abs=1e-9)


def test_mean_jerk_of_a_rigid_translation_is_zero() -> None:
    t = (np.arange(6) / FPS)[:, None, None]
    joints = pose()[None] + t**2 * np.array([1.0, 2.0, 3.0])  # constant acceleration
    assert metrics.mean_jerk(joints, FPS) == pytest.approx(0.0, abs=1e-9)


def test_mean_jerk_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match=r"joints needs at least 4 frames, got 3"):
        metrics.mean_jerk(np.zeros((2, 3, 25, 3)), FPS)
    with pytest.raises(ValueError, match=r"fps must be a finite number > 0, got 0.0"):
        metrics.mean_jerk(np.zeros((2, 5, 25, 3)), 0.0)


# --- mean speed ---------------------------------------------------------------------------------


def test_mean_speed_of_motion_at_constant_velocity() -> None:
    velocity = np.array([0.3, 0.4, 0.0])  # m/s: speed 0.5
    t = (np.arange(10) / FPS)[:, None, None]
    walking = pose()[None] + t * velocity
    still = np.repeat(pose()[None], 10, axis=0)
    assert metrics.mean_speed(walking, FPS) == pytest.approx(0.5)
    assert metrics.mean_speed(np.stack([walking, still]), FPS) == pytest.approx(0.25)
    assert metrics.mean_speed(still, FPS) == 0.0
    assert metrics.mean_speed(walking[::2], FPS / 2) == pytest.approx(0.5)


def test_mean_speed_averages_the_joints_and_frames() -> None:
    joints = np.zeros((3, N_JOINTS, 3))
    joints[1, JOINT["hand_right"]] = [0.0, 0.1, 0.0]  # one joint moves 0.1 m and back
    assert metrics.mean_speed(joints, FPS) == pytest.approx(0.1 * FPS / N_JOINTS)


def test_mean_speed_rejects_bad_input() -> None:
    with pytest.raises(ValueError, match=r"joints needs at least 2 frames, got 1"):
        metrics.mean_speed(np.zeros((2, 1, 25, 3)), FPS)
    with pytest.raises(ValueError, match=r"fps must be a finite number > 0, got -1.0"):
        metrics.mean_speed(np.zeros((2, 5, 25, 3)), -1.0)


# --- pelvis height and seated share -------------------------------------------------------------


def test_pelvis_heights_of_standing_and_seated_poses() -> None:
    standing, seated = pose(), pose(SEATED)
    assert metrics.pelvis_heights(standing) == pytest.approx(STANDING_PELVIS)
    assert metrics.pelvis_heights(seated) == pytest.approx(SEATED_PELVIS)
    raised = standing.copy()
    raised[JOINT["foot_left"], 1] += 0.1  # the lower foot counts
    assert metrics.pelvis_heights(raised) == pytest.approx(STANDING_PELVIS)
    moved = np.stack([standing + [0.3, 1.0 * k, -2.0] for k in range(3)])  # shape (T, 25, 3)
    np.testing.assert_allclose(metrics.pelvis_heights(moved), [STANDING_PELVIS] * 3)
    assert metrics.pelvis_heights(np.stack([moved, moved])).shape == (2, 3)


def test_leg_length_is_thigh_plus_shank() -> None:
    reference = expected_lengths()
    assert metrics.leg_length(reference) == pytest.approx(LEG)
    longer = reference.copy()
    longer[BONES.index((JOINT["hip_left"], JOINT["knee_left"]))] = 0.5
    assert metrics.leg_length(longer) == pytest.approx(LEG + 0.05)
    with pytest.raises(ValueError, match=r"reference must have shape \(24,\), got \(2,\)"):
        metrics.leg_length(np.ones(2))


def test_seated_share() -> None:
    frames = np.stack([pose(SEATED) if t in (2, 5, 6) else pose() for t in range(10)])
    motions = np.stack([frames, frames[::-1] + [0.0, 0.5, 0.0]])  # (2, 10, 25, 3)
    leg = metrics.leg_length(metrics.reference_bone_lengths(motions))
    assert leg == pytest.approx(LEG)
    assert metrics.seated_share(motions, leg, 0.75) == pytest.approx(0.3)
    assert metrics.seated_share(frames, leg, 0.75) == pytest.approx(0.3)
    assert metrics.seated_share(motions, leg, 0.5) == 0.0  # 0.47 m is not below 0.39 m
    assert metrics.seated_share(motions, leg, 1.0) == pytest.approx(0.3)  # 0.87 m is not
    with pytest.raises(ValueError, match=r"ratio must be in \(0, 1\], got 0.0"):
        metrics.seated_share(motions, leg, 0.0)
    with pytest.raises(ValueError, match=r"ratio must be in \(0, 1\], got 1.5"):
        metrics.seated_share(motions, leg, 1.5)
    with pytest.raises(ValueError, match=r"leg must be a finite number > 0, got -1.0"):
        metrics.seated_share(motions, -1.0, 0.75)
