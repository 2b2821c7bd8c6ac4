"""Tests of aepromp.generation.corruptions: graded corruptions of real motion that the quality
metrics must respond to."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from aepromp.generation import corruptions as cr
from aepromp.generation import metrics
from aepromp.generation.quality import joint_positions
from aepromp.skeleton import BONES, JOINT, N_JOINTS
from conftest import pose

N, T, FPS = 10, 16, 30.0
NAMES = ("joint_noise", "time_warp", "arm_stretch", "mode_drop", "demo_copies", "static_pose",
         "time_reversal")  # fmt: skip
RIGHT_ARM = ("elbow_right", "wrist_right", "hand_right", "hand_tip_right", "thumb_right")


def walks(n: int = N, frames: int = T, seed: int = 0) -> np.ndarray:
    """(n, frames, 75) motions of the rest skeleton (:func:`conftest.pose`) whose root and
    bone directions random-walk: every bone keeps its rest length in every frame."""
    rng = np.random.default_rng(seed)
    rest = pose()
    joints = np.empty((n, frames, N_JOINTS, 3))
    joints[:, :, 0] = [0.0, 0.9, 2.5] + np.cumsum(rng.normal(0, 0.02, (n, frames, 3)), axis=1)
    for parent, child in BONES:
        offset = rest[child] - rest[parent]
        length = np.linalg.norm(offset)
        direction = offset / length + np.cumsum(rng.normal(0, 0.1, (n, frames, 3)), axis=1)
        direction /= np.linalg.norm(direction, axis=-1, keepdims=True)
        joints[:, :, child] = joints[:, :, parent] + length * direction
    return joints.reshape(n, frames, 3 * N_JOINTS)


def apply(name: str, motion: np.ndarray, strength: float, seed: int = 0, **kw) -> np.ndarray:
    """Corruption ``name`` of ``motion`` with a fresh rng of ``seed`` (demos: ``walks`` of
    seed 99 unless given)."""
    spec = cr.CORRUPTIONS[name]
    rng = np.random.default_rng(seed)
    if spec.needs_demos:
        kw.setdefault("demos", walks(seed=99))
    return spec.function(motion, strength, rng, **kw)


def rows_equal(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(len(a), len(b)) whether row i of a equals row j of b exactly."""
    return (a[:, None] == b[None]).reshape(len(a), len(b), -1).all(axis=-1)


def distinct(motion: np.ndarray) -> int:
    return len(np.unique(motion.reshape(len(motion), -1), axis=0))


# --- the registry and what every corruption shares ----------------------------------------------


def test_the_registry_states_each_corruption_with_a_graded_strength_tuple() -> None:
    assert tuple(cr.CORRUPTIONS) == NAMES
    for name, spec in cr.CORRUPTIONS.items():
        assert spec.name == name and spec.function is getattr(cr, name)
        assert len(spec.strengths) >= 6 and spec.strengths[0] == 0
        assert all(b > a for a, b in zip(spec.strengths, spec.strengths[1:], strict=False))
        assert spec.unit == ("m" if name == "joint_noise" else "fraction")
        assert spec.description and "\n" not in spec.description
        assert spec.label == f"{name} ({spec.unit})"
        assert spec.needs_demos == (name == "demo_copies")
    assert cr.CORRUPTIONS["joint_noise"].strengths == (0.0, 0.005, 0.01, 0.02, 0.04, 0.08)
    assert cr.CORRUPTIONS["arm_stretch"].strengths == (0.0, 0.05, 0.1, 0.15, 0.2, 0.3)
    assert cr.CORRUPTIONS["time_warp"].strengths[-1] < 1


@pytest.mark.parametrize(
    "strengths", [(0.0, 0.1, 0.2), (0.1, 0.2, 0.3, 0.4, 0.5, 0.6), (0.0, 0.2, 0.1, 0.3, 0.4, 0.5),
                  (0.0, 0.2, 0.4, 0.6, 0.8, 1.2)],
)  # fmt: skip
def test_a_corruption_refuses_an_ungraded_strength_tuple(strengths: tuple[float, ...]) -> None:
    with pytest.raises(ValueError, match="strengths must"):
        cr.Corruption("x", cr.static_pose, strengths, "fraction", "x", cr.FRACTION)


@pytest.mark.parametrize("name", NAMES)
def test_strength_zero_returns_an_exact_new_copy(name: str) -> None:
    motion = walks()
    out = apply(name, motion, 0.0)
    assert out.dtype == np.float64 and np.array_equal(out, motion)
    assert not np.shares_memory(out, motion)


@pytest.mark.parametrize("name", NAMES)
def test_every_strength_leaves_the_input_alone_and_keeps_the_shape(name: str) -> None:
    motion = walks()
    before = motion.copy()
    for strength in cr.CORRUPTIONS[name].strengths:
        out = apply(name, motion, strength)
        assert out.shape == motion.shape and out.dtype == np.float64
        assert np.isfinite(out).all() and not np.shares_memory(out, motion)
        assert np.array_equal(motion, before)
        assert np.array_equal(out, motion) == (strength == 0)


@pytest.mark.parametrize("name", NAMES)
def test_a_seed_fixes_the_corruption_and_another_seed_changes_the_random_ones(name: str) -> None:
    motion, strength = walks(), cr.CORRUPTIONS[name].strengths[2]
    assert np.array_equal(apply(name, motion, strength, 7), apply(name, motion, strength, 7))
    random = name not in ("arm_stretch", "static_pose")
    assert (not np.array_equal(apply(name, motion, strength, 7),
                               apply(name, motion, strength, 8))) == random  # fmt: skip


def test_an_integer_motion_comes_back_as_float64() -> None:
    out = cr.static_pose(np.ones((2, 3, 75), dtype=np.int64), 0.5, np.random.default_rng(0))
    assert out.dtype == np.float64 and np.array_equal(out, np.ones((2, 3, 75)))


@pytest.mark.parametrize(
    ("strength", "n", "count"),
    [(0.0, 10, 0), (0.2, 10, 2), (0.5, 5, 2), (0.5, 7, 4), (0.95, 10, 10), (1.0, 7, 7)],
)
def test_fraction_corruptions_affect_round_strength_times_n_motions(
    strength: float, n: int, count: int
) -> None:
    assert cr.n_affected(strength, n) == count


# --- each corruption --------------------------------------------------------------------------


@pytest.mark.parametrize("strength", [0.005, 0.04])
def test_joint_noise_adds_centred_noise_of_the_stated_standard_deviation(strength: float) -> None:
    motion = walks(n=200, frames=20)
    noise = apply("joint_noise", motion, strength) - motion
    assert noise.std() == pytest.approx(strength, rel=0.01)
    assert abs(noise.mean()) < 0.01 * strength
    per_coordinate = noise.reshape(-1, 75).std(axis=0)
    np.testing.assert_allclose(per_coordinate, strength, rtol=0.1)
    correlation = np.corrcoef(noise.reshape(-1, 75).T)[np.triu_indices(75, 1)]
    assert np.abs(correlation).max() < 0.1  # 4000 samples: sd 0.016


def linear_in_time(n: int = 40, frames: int = 25) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(n, frames, 75) motion with coordinate k equal to ``a_k + b_k u``, u = t / (T - 1),
    coordinate 0 being u itself, and the intercepts a and slopes b."""
    rng = np.random.default_rng(4)
    a, b = rng.normal(size=75), rng.uniform(0.5, 2.0, size=75) * rng.choice([-1, 1], size=75)
    a[0], b[0] = 0.0, 1.0
    u = np.linspace(0.0, 1.0, frames)
    return np.broadcast_to(a + b * u[:, None], (n, frames, 75)).copy(), a, b


def test_time_warp_is_a_monotone_sine_warp_with_fixed_endpoints() -> None:
    motion, a, b = linear_in_time()
    u = np.linspace(0.0, 1.0, motion.shape[1])
    bumps = []
    for strength in cr.CORRUPTIONS["time_warp"].strengths[1:]:
        out = apply("time_warp", motion, strength, seed=3)
        tau = out[..., 0]  # linear interpolation of a linear motion is exact: coordinate 0 = tau
        np.testing.assert_allclose(out, a + b * tau[..., None], atol=1e-12)
        assert np.array_equal(out[:, [0, -1]], motion[:, [0, -1]])
        rate = np.diff(tau, axis=1) / np.diff(u)
        assert rate.min() >= 1 - strength - 1e-9 and rate.max() <= 1 + strength + 1e-9
        amplitude = (tau[:, 1:-1] - u[1:-1]) / (np.sin(np.pi * u[1:-1]) / np.pi)
        np.testing.assert_allclose(
            amplitude, amplitude[:, :1].repeat(amplitude.shape[1], 1), atol=1e-9
        )
        # every motion warped by the full strength, faster first or slower first
        np.testing.assert_allclose(np.abs(amplitude), strength, atol=1e-9)
        bumps.append(amplitude[:, 0] / strength)
    np.testing.assert_allclose(bumps, [bumps[0]] * len(bumps), atol=1e-9)
    assert set(np.sign(bumps[0]).tolist()) == {-1.0, 1.0}


def test_time_warp_interpolates_between_frames_so_bones_can_only_shrink() -> None:
    motion = walks()
    out = apply("time_warp", motion, 0.8)
    assert not np.allclose(out, motion)
    assert (out >= motion.min(axis=1, keepdims=True) - 1e-12).all()
    assert (out <= motion.max(axis=1, keepdims=True) + 1e-12).all()
    before = metrics.bone_lengths(joint_positions(motion))
    after = metrics.bone_lengths(joint_positions(out))
    assert (after <= before + 1e-12).all() and (after > 0.8 * before).all()


def test_the_right_arm_bones_are_those_of_the_skeleton() -> None:
    assert set(cr.ARM_BONES) <= set(BONES)
    children = {JOINT[name] for name in RIGHT_ARM}
    assert {child for _, child in cr.ARM_BONES} == children
    assert {(p, c) for p, c in BONES if c in children} == set(cr.ARM_BONES)


@pytest.mark.parametrize("strength", [0.05, 0.3, 1.5])
def test_arm_stretch_scales_the_right_arm_bones_and_nothing_else(strength: float) -> None:
    motion = walks()
    before, after = joint_positions(motion), joint_positions(apply("arm_stretch", motion, strength))
    lengths, stretched = metrics.bone_lengths(before), metrics.bone_lengths(after)
    arm = np.array([bone in cr.ARM_BONES for bone in BONES])
    assert arm.sum() == 5
    np.testing.assert_allclose(stretched[..., arm], (1 + strength) * lengths[..., arm], rtol=1e-12)
    assert np.array_equal(stretched[..., ~arm], lengths[..., ~arm])
    moved = np.isin(np.arange(N_JOINTS), [JOINT[name] for name in RIGHT_ARM])
    assert np.array_equal(after[:, :, ~moved], before[:, :, ~moved])
    assert not np.isclose(after[:, :, moved], before[:, :, moved]).all(axis=-1).any()
    shoulder = before[:, :, [JOINT["shoulder_right"]]]
    np.testing.assert_allclose(  # every bone on each path is scaled alike: the arm scales
        after[:, :, moved] - shoulder, (1 + strength) * (before[:, :, moved] - shoulder), atol=1e-12
    )


def test_stretch_bones_carries_the_joints_below_a_stretched_bone_rigidly_along() -> None:
    before = joint_positions(walks())
    spine = (JOINT["spine_base"], JOINT["spine_mid"])
    after = cr.stretch_bones(before, (spine,), 1.5)
    lengths, stretched = metrics.bone_lengths(before), metrics.bone_lengths(after)
    np.testing.assert_allclose(stretched[..., 0], 1.5 * lengths[..., 0], rtol=1e-12)
    np.testing.assert_allclose(stretched[..., 1:], lengths[..., 1:], rtol=1e-12)
    shift = (after - before)[:, :, [JOINT["spine_mid"]]]  # 0.5 times the spine bone
    np.testing.assert_allclose(shift[:, :, 0], 0.5 * (before[:, :, 1] - before[:, :, 0]))
    upper = [JOINT[name] for name in ("spine_mid", "neck", "head", "hand_tip_left", "thumb_right")]
    np.testing.assert_allclose(after[:, :, upper], before[:, :, upper] + shift, atol=1e-12)
    legs = [JOINT[name] for name in ("spine_base", "hip_left", "knee_right", "foot_left")]
    assert np.array_equal(after[:, :, legs], before[:, :, legs])


@pytest.mark.parametrize("strength", cr.CORRUPTIONS["mode_drop"].strengths + (1.0,))
def test_mode_drop_leaves_n_minus_round_strength_n_distinct_motions(strength: float) -> None:
    motion = walks()
    out = apply("mode_drop", motion, strength, seed=5)
    count = min(round(strength * N), N - 1)
    same = rows_equal(out, motion)
    kept = np.diag(same)
    assert distinct(out) == N - count and kept.sum() == N - count
    assert same[~kept].sum(axis=1).tolist() == [1] * count  # each copy is one input motion
    sources = np.flatnonzero(same[~kept].any(axis=0))
    assert len(sources) == min(cr.MODE_SOURCES, N - count, count) and kept[sources].all()


def test_mode_drop_takes_the_number_of_sources_as_a_keyword() -> None:
    motion = walks()
    out = apply("mode_drop", motion, 0.6, n_sources=1)
    assert distinct(out) == 4 and distinct(out[~np.diag(rows_equal(out, motion))]) == 1
    with pytest.raises(ValueError, match="n_sources >= 1"):
        apply("mode_drop", motion, 0.6, n_sources=0)


@pytest.mark.parametrize(("strength", "m"), [(0.2, 10), (0.6, 10), (1.0, 10), (1.0, 3)])
def test_demo_copies_replaces_exactly_round_strength_n_rows_by_demonstrations(
    strength: float, m: int
) -> None:
    motion, demos = walks(), walks(n=m, seed=99)
    out = apply("demo_copies", motion, strength, seed=2, demos=demos)
    count = round(strength * N)
    kept = np.diag(rows_equal(out, motion))
    copied = rows_equal(out, demos)
    assert kept.sum() == N - count and not copied[kept].any()
    assert copied[~kept].sum(axis=1).tolist() == [1] * count
    used = np.flatnonzero(copied.any(axis=0))
    if count <= m:  # without replacement while there are enough demonstrations
        assert len(used) == count
    else:
        assert len(used) <= m


def test_demo_copies_needs_demonstrations_of_the_motion_length() -> None:
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="needs the action's demonstrations"):
        cr.demo_copies(walks(), 0.5, rng, None)
    with pytest.raises(ValueError, match=f"demos must have the motion's {T} frames, got 12"):
        cr.demo_copies(walks(), 0.5, rng, walks(frames=12))
    with pytest.raises(ValueError, match="demos must have shape"):
        cr.demo_copies(walks(), 0.5, rng, walks()[:, :, :74])


@pytest.mark.parametrize("strength", cr.CORRUPTIONS["static_pose"].strengths)
def test_static_pose_scales_the_mean_speed_by_one_minus_strength(strength: float) -> None:
    motion = walks()
    out = apply("static_pose", motion, strength)
    speed = metrics.mean_speed(joint_positions(motion), FPS)
    assert metrics.mean_speed(joint_positions(out), FPS) == pytest.approx(
        (1 - strength) * speed, rel=1e-12, abs=1e-12
    )
    np.testing.assert_allclose(out.mean(axis=1), motion.mean(axis=1), atol=1e-12)
    if strength == 1:
        np.testing.assert_allclose(out, np.broadcast_to(out[:, :1], out.shape), atol=1e-12)


@pytest.mark.parametrize("strength", cr.CORRUPTIONS["time_reversal"].strengths)
def test_time_reversal_plays_round_strength_n_motions_backwards(strength: float) -> None:
    motion = walks()
    out = apply("time_reversal", motion, strength, seed=1)
    reversed_ = np.diag(rows_equal(out, motion[:, ::-1]))
    kept = np.diag(rows_equal(out, motion))
    assert reversed_.sum() == round(strength * N) and (reversed_ ^ kept).all()


# --- corrupt ----------------------------------------------------------------------------------


@pytest.mark.parametrize("name", NAMES)
def test_corrupt_applies_the_corruption_to_every_action_in_order_from_one_rng(name: str) -> None:
    motion = {"A009": walks(seed=1), "A001": walks(n=6, seed=2), "A008": walks(n=4, seed=3)}
    demos = {action: walks(n=5, seed=10 + i) for i, action in enumerate(motion)}
    strength = cr.CORRUPTIONS[name].strengths[3]
    out = cr.corrupt(name, strength, motion, demos, np.random.default_rng(11))
    assert list(out) == list(motion)
    rng = np.random.default_rng(11)
    for action, array in motion.items():
        extra = (demos[action],) if cr.CORRUPTIONS[name].needs_demos else ()
        assert np.array_equal(out[action], getattr(cr, name)(array, strength, rng, *extra))
    again = cr.corrupt(name, strength, motion, demos, np.random.default_rng(11))
    assert all(np.array_equal(out[a], again[a]) for a in motion)


def test_corrupt_copies_each_actions_own_demonstrations() -> None:
    motion = {"A001": walks(seed=1), "A002": walks(seed=2)}
    demos = {"A002": walks(n=4, seed=20), "A001": walks(n=4, seed=10)}
    out = cr.corrupt("demo_copies", 1.0, motion, demos, np.random.default_rng(0))
    for action in motion:
        assert rows_equal(out[action], demos[action]).any(axis=1).all()


def test_corrupt_refuses_an_unknown_name_listing_the_known_ones() -> None:
    with pytest.raises(ValueError, match="unknown corruption 'blur'; known: ") as error:
        cr.corrupt("blur", 0.1, {"A001": walks()}, {}, np.random.default_rng(0))
    assert all(name in str(error.value) for name in NAMES)


def test_corrupt_refuses_missing_demonstrations_for_demo_copies() -> None:
    motion = {"A001": walks(), "A002": walks(seed=1)}
    with pytest.raises(ValueError, match="demonstrations of action 'A002'"):
        cr.corrupt("demo_copies", 0.4, motion, {"A001": walks(seed=2)}, np.random.default_rng(0))
    out = cr.corrupt("time_reversal", 0.4, motion, {}, np.random.default_rng(0))
    assert list(out) == ["A001", "A002"]


def test_corrupt_checks_the_strength_even_without_motion() -> None:
    with pytest.raises(ValueError, match=re.escape("time_warp strength must be in [0, 1)")):
        cr.corrupt("time_warp", 1.0, {}, {}, np.random.default_rng(0))


# --- errors -----------------------------------------------------------------------------------


BAD_STRENGTHS = [(name, s) for name in NAMES for s in (-0.01, math.nan, math.inf, "strong")] + [
    (name, 1.01) for name in NAMES if cr.CORRUPTIONS[name].valid.high == 1
] + [("time_warp", 1.0)]  # fmt: skip


@pytest.mark.parametrize(("name", "strength"), BAD_STRENGTHS)
def test_a_strength_outside_the_valid_range_is_refused(name: str, strength: object) -> None:
    valid = cr.CORRUPTIONS[name].valid
    with pytest.raises(ValueError, match=re.escape(f"{name} strength must be in {valid}, got")):
        apply(name, walks(), strength)


def test_the_valid_ranges_read_as_intervals() -> None:
    assert str(cr.CORRUPTIONS["time_warp"].valid) == "[0, 1)"
    assert str(cr.CORRUPTIONS["mode_drop"].valid) == "[0, 1]"
    assert str(cr.CORRUPTIONS["joint_noise"].valid) == "[0, inf)"
    assert 1.0 in cr.FRACTION and 1.0 not in cr.RATE and -1e-9 not in cr.NONNEGATIVE


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("shape", [(N, T, 74), (T, 75), (N, 1, 75), (0, T, 75), (N, T, 25, 3)])
def test_a_motion_of_the_wrong_shape_is_refused(name: str, shape: tuple) -> None:
    with pytest.raises(ValueError, match=r"motion must have shape \(n >= 1, T >= 2, 75\), got"):
        apply(name, np.zeros(shape), 0.2)


@pytest.mark.parametrize("name", NAMES)
def test_a_non_finite_motion_is_refused(name: str) -> None:
    motion = walks()
    motion[3, 4, 5] = math.nan
    with pytest.raises(ValueError, match="motion must be finite, got 1 non-finite values"):
        apply(name, motion, 0.2)
