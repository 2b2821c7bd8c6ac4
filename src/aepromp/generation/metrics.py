"""Quality metrics of generated human motion (numpy only, float64).

The feature-space metrics are those of the action-conditioned motion generation literature:
Action2Motion (Guo et al., ACM MM 2020), ACTOR (Petrovich et al., ICCV 2021) and MDM
(Tevet et al., ICLR 2023) report

- FID, the Frechet distance between Gaussians fitted to the features of real and generated
  motions (Heusel et al., NeurIPS 2017): :func:`frechet_distance`;
- diversity, the mean feature distance between random pairs of motions of the whole set:
  :func:`diversity`;
- multimodality, the same within each action, averaged over the actions:
  :func:`multimodality` (per action: :func:`label_multimodality`).

The joint-space metrics check physical plausibility directly on ``(N, T, 25, 3)`` joint
positions in metres (``(T, 25, 3)`` for a single motion is accepted as well), in the aligned
frame whose y axis (index 1) points up along the spine:

- :func:`bone_length_deviation`: relative deviation of the bone lengths from reference
  lengths (:func:`reference_bone_lengths`, the median over the training data); a real
  skeleton is rigid, so any deviation is an artefact of the generator;
- :func:`mean_jerk`: mean norm of the third time derivative of the joint positions (m/s^3),
  a smoothness measure (jitter inflates it);
- :func:`mean_speed`: mean joint speed (m/s), how much the motion moves (thesis section 4.5
  finds the VAEs' generated motion "more static");
- :func:`seated_share`: share of frames whose pelvis height above the lower foot
  (:func:`pelvis_heights`) is below a fraction of the leg length (:func:`leg_length`);
- :func:`nearest_motion_distance`: for each motion the MPJPE to its nearest reference motion,
  a measure of novelty against memorisation;
- :func:`range_of_motion`: mean diagonal of the bounding box that each joint sweeps (m);
- :func:`hand_travel`: how far the hands travel (m), robust to joint noise;
- :func:`start_speed_ratio`: how much faster the first frames move than the rest.

Bones are those of :data:`aepromp.skeleton.BONES`. Every function raises ``ValueError`` on
wrong shapes, too few samples or frames, and non-finite values.
"""

from __future__ import annotations

import numpy as np

from ..skeleton import BONES, JOINT, N_JOINTS
from ..skeleton import bone_lengths as skeleton_bone_lengths

#: The quality metrics of generated motion (``aepromp.generation``), in table and figure order.
METRICS: tuple[str, ...] = ("fid", "kid", "kid_se", "precision", "recall", "density", "coverage",
                            "accuracy", "diversity", "multimodality", "bone_length_deviation",
                            "jerk", "mean_speed", "range_of_motion", "hand_travel",
                            "start_speed_ratio", "seated_share", "nearest_demo", "nearest_test",
                            "demo_ratio")  # fmt: skip

N_BONES = len(BONES)
_PARENTS, _CHILDREN = (np.array(side) for side in zip(*BONES, strict=True))
_UP = 1  # index of the y axis, up along the spine in the aligned frame


# --- input checks ------------------------------------------------------------------------------


def _check_finite(array: np.ndarray, name: str) -> None:
    """ValueError when ``array`` holds NaN or infinite values."""
    bad = int(np.count_nonzero(~np.isfinite(array)))
    if bad:
        raise ValueError(f"{name} must be finite, got {bad} non-finite values")


def _features(features: np.ndarray, name: str) -> np.ndarray:
    """``features`` as a finite float64 (n, d) array with n >= 2 and d >= 1."""
    features = np.asarray(features, dtype=np.float64)
    if features.ndim != 2 or features.shape[1] < 1:
        raise ValueError(f"{name} must be a 2-D (n, d) array with d >= 1, got {features.shape}")
    if features.shape[0] < 2:
        raise ValueError(f"{name} needs at least 2 samples, got {features.shape[0]}")
    _check_finite(features, name)
    return features


def _skeletons(joints: np.ndarray, name: str = "joints") -> np.ndarray:
    """``joints`` as a finite float64 (..., 25, 3) array."""
    joints = np.asarray(joints, dtype=np.float64)
    if joints.ndim < 2 or joints.shape[-2:] != (N_JOINTS, 3):
        raise ValueError(f"{name} must have shape (..., {N_JOINTS}, 3), got {joints.shape}")
    _check_finite(joints, name)
    return joints


def _motions(joints: np.ndarray, min_frames: int = 1) -> np.ndarray:
    """``joints`` (N, T, 25, 3) or (T, 25, 3) as a finite float64 (N, T, 25, 3) array with
    N >= 1 and T >= ``min_frames``."""
    joints = np.asarray(joints, dtype=np.float64)
    if joints.ndim == 3:
        joints = joints[None]
    if joints.ndim != 4 or joints.shape[-2:] != (N_JOINTS, 3):
        raise ValueError(
            f"joints must have shape (N, T, {N_JOINTS}, 3) or (T, {N_JOINTS}, 3),"
            f" got {np.shape(joints)}"
        )
    if joints.shape[0] < 1:
        raise ValueError("joints needs at least 1 motion, got 0")
    if joints.shape[1] < min_frames:
        raise ValueError(f"joints needs at least {min_frames} frames, got {joints.shape[1]}")
    _check_finite(joints, "joints")
    return joints


def _positive(value: float, name: str) -> float:
    """``value`` as a float; ValueError unless it is finite and > 0."""
    value = float(value)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0, got {value}")
    return value


def _reference(reference: np.ndarray) -> np.ndarray:
    """``reference`` as a float64 (24,) array of finite positive bone lengths."""
    reference = np.asarray(reference, dtype=np.float64)
    if reference.shape != (N_BONES,):
        raise ValueError(f"reference must have shape ({N_BONES},), got {reference.shape}")
    _check_finite(reference, "reference")
    if np.any(reference <= 0):
        raise ValueError(f"reference bone lengths must be > 0, got minimum {reference.min()}")
    return reference


def _n_pairs(n_pairs: int) -> int:
    """``n_pairs`` as an int; ValueError unless it is an integer >= 1."""
    if isinstance(n_pairs, bool) or not isinstance(n_pairs, int | np.integer) or n_pairs < 1:
        raise ValueError(f"n_pairs must be an integer >= 1, got {n_pairs!r}")
    return int(n_pairs)


# --- feature-space metrics ----------------------------------------------------------------------


def _mean_and_covariance(features: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sample mean (d,) and sample covariance (d, d) with ddof=1 of (n, d) features."""
    mean = features.mean(axis=0)
    centred = features - mean
    return mean, centred.T @ centred / (len(features) - 1)


def _symmetric_sqrt(matrix: np.ndarray) -> np.ndarray:
    """Square root of a symmetric positive semi-definite matrix by ``np.linalg.eigh``; tiny
    negative eigenvalues from rounding are clipped to 0."""
    values, vectors = np.linalg.eigh((matrix + matrix.T) / 2)
    return (vectors * np.sqrt(np.clip(values, 0.0, None))) @ vectors.T


def _trace_sqrt(matrix: np.ndarray) -> float:
    """Trace of the square root of a symmetric positive semi-definite matrix."""
    values = np.linalg.eigvalsh((matrix + matrix.T) / 2)
    return float(np.sqrt(np.clip(values, 0.0, None)).sum())


def frechet_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Frechet distance (FID) between Gaussians fitted to the feature sets ``a`` (n_a, d) and
    ``b`` (n_b, d) (Heusel et al., NeurIPS 2017; the FID of Action2Motion, ACTOR and MDM):

        |mu_a - mu_b|^2 + tr(S_a + S_b - 2 (S_a^{1/2} S_b S_a^{1/2})^{1/2})

    with sample means mu and sample covariances S (ddof=1). The matrix square roots are
    eigendecompositions of symmetric matrices (no ``sqrtm``, no inverse), so singular
    covariances (n <= d) are fine. Each set needs at least 2 samples; rounding below 0 is
    clamped to 0.
    """
    a, b = _features(a, "a"), _features(b, "b")
    if a.shape[1] != b.shape[1]:
        raise ValueError(
            f"a and b must have the same feature dimension, got {a.shape[1]} and {b.shape[1]}"
        )
    mean_a, cov_a = _mean_and_covariance(a)
    mean_b, cov_b = _mean_and_covariance(b)
    root_a = _symmetric_sqrt(cov_a)
    cross = _trace_sqrt(root_a @ cov_b @ root_a)
    value = np.sum((mean_a - mean_b) ** 2) + np.trace(cov_a) + np.trace(cov_b) - 2.0 * cross
    return max(float(value), 0.0)


def _random_pairs(n: int, n_pairs: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Index arrays (m,), (m,) of m = min(n_pairs, n) random pairs of distinct samples of n.

    A random permutation p of the n samples is drawn and sample p[k] is paired with
    p[(k + 1) mod n], k < m: as in ACTOR, the first and the second members are each a random
    subset of m distinct samples, paired index by index, and since n >= 2 no sample is ever
    paired with itself. Each pair is a uniformly random ordered pair of distinct samples, so
    the mean distance is an unbiased estimate of the mean over all pairs.
    """
    if not isinstance(rng, np.random.Generator):
        raise ValueError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    order = rng.permutation(n)
    m = min(n_pairs, n)
    return order[:m], np.roll(order, -1)[:m]


def _mean_pair_distance(
    features: np.ndarray, n_pairs: int, rng: np.random.Generator
) -> tuple[float, int]:
    """Mean Euclidean distance over :func:`_random_pairs` of checked (n, d) features."""
    first, second = _random_pairs(len(features), n_pairs, rng)
    distances = np.linalg.norm(features[first] - features[second], axis=1)
    return float(distances.mean()), len(first)


def diversity(features: np.ndarray, n_pairs: int, rng: np.random.Generator) -> tuple[float, int]:
    """Diversity of ACTOR (Petrovich et al., ICCV 2021, Sec. 4; after Action2Motion, Guo et
    al. 2020): the mean Euclidean distance between random pairs of distinct samples of the
    whole (n, d) feature set (ACTOR: S_d = 200 pairs).

    min(``n_pairs``, n) pairs are drawn from one random permutation p, pairing p[k] with
    p[(k + 1) mod n]: two random subsets of distinct samples paired index by index, as in
    ACTOR, never a sample with itself. Needs n >= 2. Returns (value, number of pairs used).
    """
    features = _features(features, "features")
    return _mean_pair_distance(features, _n_pairs(n_pairs), rng)


def label_multimodality(
    features: np.ndarray, n_pairs: int, rng: np.random.Generator
) -> tuple[float, int]:
    """Multimodality of one action (ACTOR, Petrovich et al., ICCV 2021, Sec. 4): the mean
    Euclidean distance over min(``n_pairs``, n) random pairs of distinct samples of the
    (n, d) features of that action (ACTOR: S_l = 20), drawn as in :func:`diversity`.
    Needs n >= 2. Returns (value, number of pairs used).
    """
    features = _features(features, "features")
    return _mean_pair_distance(features, _n_pairs(n_pairs), rng)


def _labels(labels: np.ndarray, n: int) -> np.ndarray:
    """``labels`` as a (n,) array; ValueError on a wrong shape or NaN labels."""
    labels = np.asarray(labels)
    if labels.shape != (n,):
        raise ValueError(f"labels must have shape ({n},) like features, got {labels.shape}")
    if labels.dtype.kind in "fc":
        _check_finite(labels, "labels")
    return labels


def multimodality(
    features: np.ndarray, labels: np.ndarray, n_pairs: int, rng: np.random.Generator
) -> tuple[float, int]:
    """Multimodality of ACTOR (Petrovich et al., ICCV 2021, Sec. 4; after Action2Motion, Guo
    et al. 2020): :func:`label_multimodality` of each label's samples of the (n, d) features
    (labels (n,), visited in sorted order so that a seed fixes the result), then the
    unweighted mean over the labels. Labels with fewer than 2 samples are skipped;
    ValueError when no label has 2. Returns (value, total number of pairs used).
    """
    features = np.asarray(features, dtype=np.float64)
    if features.ndim != 2 or features.shape[1] < 1:
        raise ValueError(f"features must be a 2-D (n, d) array with d >= 1, got {features.shape}")
    _check_finite(features, "features")
    labels = _labels(labels, len(features))
    n_pairs = _n_pairs(n_pairs)
    values, used = [], 0
    for label in np.unique(labels):
        members = features[labels == label]
        if len(members) >= 2:
            value, pairs = _mean_pair_distance(members, n_pairs, rng)
            values.append(value)
            used += pairs
    if not values:
        raise ValueError(
            f"multimodality needs a label with at least 2 samples, got {len(features)}"
            f" samples in {len(np.unique(labels))} labels with at most 1 each"
        )
    return float(np.mean(values)), used


# --- joint-space metrics ------------------------------------------------------------------------


def bone_lengths(joints: np.ndarray) -> np.ndarray:
    """Lengths (m) of the 24 bones of :data:`aepromp.skeleton.BONES` (Kinect v2 topology,
    Shahroudy et al., CVPR 2016): joints (..., T, 25, 3) -> (..., T, 24), in BONES order
    (:func:`aepromp.skeleton.bone_lengths` of finite, checked joints)."""
    return skeleton_bone_lengths(_skeletons(joints))


def reference_bone_lengths(joints: np.ndarray) -> np.ndarray:
    """(24,) median length of each bone over all motions and frames of joints (N, T, 25, 3)
    or (T, 25, 3): the reference of :func:`bone_length_deviation` (usually of the training
    data)."""
    lengths = bone_lengths(_motions(joints))
    return np.median(lengths.reshape(-1, N_BONES), axis=0)


def bone_length_deviation(joints: np.ndarray, reference: np.ndarray) -> float:
    """Mean relative bone-length deviation: the mean over motions, frames and bones of
    ``|L_b(t) - ref_b| / ref_b``, L_b(t) the length of bone b in frame t of joints
    (N, T, 25, 3) or (T, 25, 3) and ``reference`` (24,) positive reference lengths
    (:func:`reference_bone_lengths` of the training data). 0 for a rigid skeleton of the
    reference's proportions; one bone stretched by a fraction f in every frame gives f / 24.
    A real skeleton is rigid, so any deviation is an artefact of a generator that outputs
    joint positions, which nothing constrains to constant bone lengths.
    """
    lengths = bone_lengths(_motions(joints))
    reference = _reference(reference)
    return float(np.mean(np.abs(lengths - reference) / reference))


def mean_jerk(joints: np.ndarray, fps: float) -> float:
    """Mean jerk (m/s^3): the mean over motions, frames and joints of the norm of the third
    finite difference in time of the joint positions times ``fps**3``, joints (N, T, 25, 3)
    or (T, 25, 3) with T >= 4 (the standard smoothness measure of motion, Flash and Hogan,
    J. Neurosci. 1985). Exact for polynomials of degree <= 3: p(t) = a t^3 + ... gives 6|a|.
    """
    joints = _motions(joints, min_frames=4)
    fps = _positive(fps, "fps")
    third = np.diff(joints, n=3, axis=1) * fps**3
    return float(np.linalg.norm(third, axis=-1).mean())


def mean_speed(joints: np.ndarray, fps: float) -> float:
    """Mean joint speed (m/s): the mean over motions, frames and joints of the norm of the
    first finite difference in time of the joint positions times ``fps``, joints
    (N, T, 25, 3) or (T, 25, 3) with T >= 2. Exact for motion at constant velocity: every
    joint moving by d metres per frame gives ``d * fps``. Thesis section 4.5 judges by eye
    that the VAEs' motion is "more static, meaning that two frames next to each other differ
    less than other models"; this measures it, beside the same measure of real motion.
    """
    joints = _motions(joints, min_frames=2)
    fps = _positive(fps, "fps")
    return float(np.linalg.norm(np.diff(joints, axis=1), axis=-1).mean() * fps)


def pelvis_heights(joints: np.ndarray) -> np.ndarray:
    """Height (m) of the pelvis (spine_base) above the lower foot along the up axis y:
    ``y[spine_base] - min(y[foot_left], y[foot_right])``, joints (..., T, 25, 3) -> (..., T).
    Any leading shape (..., 25, 3) is accepted."""
    up = _skeletons(joints)[..., _UP]
    feet = np.minimum(up[..., JOINT["foot_left"]], up[..., JOINT["foot_right"]])
    return up[..., JOINT["spine_base"]] - feet


def _bone_index(parent: str, child: str) -> int:
    """Index in :data:`BONES` of the bone parent -> child; ValueError if there is none."""
    bone = (JOINT[parent], JOINT[child])
    if bone not in BONES:
        raise ValueError(f"BONES has no bone {parent} -> {child}")
    return BONES.index(bone)


def leg_length(reference: np.ndarray) -> float:
    """Leg length (m) from reference bone lengths (24,) (:func:`reference_bone_lengths`): the
    mean over both legs of the thigh (hip -> knee) plus shank (knee -> ankle) lengths. The
    scale of :func:`seated_share`."""
    reference = _reference(reference)
    legs = [
        reference[_bone_index(f"hip_{side}", f"knee_{side}")]
        + reference[_bone_index(f"knee_{side}", f"ankle_{side}")]
        for side in ("left", "right")
    ]
    return float(np.mean(legs))


def seated_share(joints: np.ndarray, leg: float, ratio: float) -> float:
    """Share of all frames of joints (N, T, 25, 3) or (T, 25, 3) whose
    :func:`pelvis_heights` is below ``ratio * leg``, ``leg`` a :func:`leg_length` (m) and
    ``ratio`` in (0, 1]. A standing pelvis is about one leg length above the feet, a seated
    one about a shank length, so a ratio of e.g. 0.75 separates the two.
    """
    heights = pelvis_heights(_motions(joints))
    leg = _positive(leg, "leg")
    ratio = float(ratio)
    if not 0.0 < ratio <= 1.0:
        raise ValueError(f"ratio must be in (0, 1], got {ratio}")
    return float(np.mean(heights < ratio * leg))


# --- checks shared with aepromp.generation.distribution ------------------------------------------


def checked_features(features: np.ndarray, name: str) -> np.ndarray:
    """``features`` as a finite float64 (n, d) array with n >= 2 and d >= 1; ValueError naming
    ``name`` otherwise (the check of every feature-space metric here)."""
    return _features(features, name)


# --- nearest motions and range of motion ---------------------------------------------------------

#: Size (bytes) of the temporary arrays of :func:`nearest_motion_distance`: small enough to
#: stay in cache (measured fastest at a few MB).
_CHUNK_BYTES = 4 * 2**20


def _motion_set(motions: np.ndarray, name: str) -> np.ndarray:
    """``motions`` as a finite float64 (N, T, 25, 3) array with N >= 1 and T >= 1."""
    motions = np.asarray(motions, dtype=np.float64)
    shape = motions.shape
    if len(shape) != 4 or shape[2:] != (N_JOINTS, 3) or shape[0] < 1 or shape[1] < 1:
        raise ValueError(
            f"{name} must have shape (N, T, {N_JOINTS}, 3) with N, T >= 1, got {shape}"
        )
    _check_finite(motions, name)
    return motions


def _motion_distances(motions: np.ndarray, references: np.ndarray) -> np.ndarray:
    """(N, M) MPJPE between checked motions (N, T, 25, 3) and references (M, T, 25, 3).

    Coordinates first, (N, 3, T * 25), so that each step works on contiguous rows; in chunks
    of motions whose (chunk, M, T * 25) temporaries hold about ``_CHUNK_BYTES`` each.
    """
    a, b = (np.ascontiguousarray(x.reshape(len(x), -1, 3).transpose(0, 2, 1))
            for x in (motions, references))  # fmt: skip
    chunk = max(1, _CHUNK_BYTES // (b.shape[0] * b.shape[2] * 8))
    out = np.empty((len(a), len(b)))
    for start in range(0, len(a), chunk):
        part = a[start : start + chunk, None]
        squares = np.square(part[:, :, 0] - b[None, :, 0])
        for axis in (1, 2):
            difference = part[:, :, axis] - b[None, :, axis]
            squares += np.square(difference, out=difference)
        out[start : start + chunk] = np.sqrt(squares, out=squares).mean(axis=-1)
    return out


def nearest_motion_distance(motions: np.ndarray, references: np.ndarray) -> np.ndarray:
    """(N,) distance (m) of each of the motions (N, T, 25, 3) to its nearest motion among the
    references (M, T, 25, 3) (joint positions in metres, the same T). The distance of two
    motions is their MPJPE: the mean over frames and joints of the Euclidean distance
    between corresponding joints. 0 for a copy of a reference; every joint offset by a
    vector v gives |v|. Generated motion against the training data: near 0 is memorised.
    """
    motions = _motion_set(motions, "motions")
    references = _motion_set(references, "references")
    if motions.shape[1:] != references.shape[1:]:
        raise ValueError(
            f"motions and references must have the same (T, {N_JOINTS}, 3) shape, got"
            f" {motions.shape[1:]} and {references.shape[1:]}"
        )
    return _motion_distances(motions, references).min(axis=1)


def range_of_motion(joints: np.ndarray) -> float:
    """Range of motion (m): the mean over motions and joints of the norm of the range
    (max - min over frames, per coordinate) of the joint's position, i.e. the diagonal of
    the box the joint sweeps, joints (N, T, 25, 3) or (T, 25, 3). 0 for a static motion; one
    joint moving along a 1 m segment (the rest still) gives 1 / 25.
    """
    joints = _motions(joints)
    return float(np.linalg.norm(np.ptp(joints, axis=1), axis=-1).mean())


#: The hand joints of :func:`hand_travel` (the thesis' remark on how far the motion moves,
#: section 4.5, is about the arms: every action of the data set is an arm movement).
HANDS = (JOINT["hand_left"], JOINT["hand_right"])
#: Frames of the centred moving average of :func:`hand_travel` (0.3 s at 30 fps: well below
#: the duration of an arm movement, long enough to average Kinect-scale jitter down 3x).
TRAVEL_SMOOTHING = 9
#: The percentiles of :func:`hand_travel`'s extent: the extremes of a trajectory are where
#: a noise spike or a one-frame glitch would land.
TRAVEL_PERCENTILES = (5.0, 95.0)
#: The first frames of :func:`start_speed_ratio` (those the thesis finds bad for the LSTM
#: decoders, sections 4.4.4 and 4.5; the first frames of ``mse_first`` too).
START_FRAMES = 5
#: A displacement per frame (m) below any sensor's resolution: :func:`start_speed_ratio`'s
#: floor of both speeds.
STILL = 1e-6


def hand_travel(joints: np.ndarray) -> float:
    """How far the hands travel (m), robust to joint noise: per motion and hand, the hand's
    trajectory smoothed by a centred moving average of :data:`TRAVEL_SMOOTHING` frames,
    then the norm of its per-coordinate 5-95 % percentile range; the mean over hands and
    motions. Joints (N, T, 25, 3) or (T, 25, 3) with T >= :data:`TRAVEL_SMOOTHING`. A hand
    moving along a straight segment of length L at constant speed gives 0.9 L less the
    smoothing's trim; noise of standard deviation s gives a still hand about 1.6 s (and
    :func:`range_of_motion` 7.8 s). On the default data's test motion noise of 2 cm raises
    it by 1.6 % (range of motion: 50 %).
    """
    joints = _motions(joints, min_frames=TRAVEL_SMOOTHING)
    hands = joints[:, :, list(HANDS)]
    kernel = np.full(TRAVEL_SMOOTHING, 1.0 / TRAVEL_SMOOTHING)
    smooth = np.apply_along_axis(np.convolve, 1, hands, kernel, mode="valid")
    low, high = np.percentile(smooth, TRAVEL_PERCENTILES, axis=1)
    return float(np.linalg.norm(high - low, axis=-1).mean())


def start_speed_ratio(joints: np.ndarray) -> float:
    """How much faster a motion moves in its first :data:`START_FRAMES` frames than in the
    rest: the mean joint displacement per frame over the first frames (frame differences
    1 to ``START_FRAMES``) over that of the later frames, of all motions together. Joints
    (N, T, 25, 3) or (T, 25, 3) with T > 2 ``START_FRAMES``. Real motion starts from rest
    (the idle-trimmed lead-in), so its ratio is below 1; a decoder that starts from a wrong
    pose and jumps to the motion (the LSTM decoders' random initial state, thesis 4.5)
    raises it. 1 for motion at constant velocity; both means get :data:`STILL` added, so
    that a motion at rest (a corruption's static pose) gives 1, not 0 / 0.
    """
    joints = _motions(joints, min_frames=2 * START_FRAMES + 1)
    steps = np.linalg.norm(np.diff(joints, axis=1), axis=-1)
    start, rest = steps[:, :START_FRAMES].mean(), steps[:, START_FRAMES:].mean()
    return float((start + STILL) / (rest + STILL))
