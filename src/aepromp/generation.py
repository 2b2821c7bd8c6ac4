"""Motion generation (thesis section 4.5) and its measured quality.

Three generators make ``(n, T, 75)`` joint-space motion of one action:

- an **AE-ProMP**: the ProMP fitted on the action's encoded demonstrations is sampled
  without conditioning (thesis: 7 Gaussian bases of width 0.05 in a latent space) and the
  samples are decoded;
- the **joint-space ProMP**: the same in the 75 coordinates (thesis: 25 bases, 0.001);
- **LSTM-3LR** (Fragkiadaki et al. 2015, the baseline of section 4.4.4): a first latent
  frame drawn from the Gaussian of the action's training encodings' first frames (the
  thesis "randomly initialised" it), then the model's own rollout, decoded.

The thesis judges generated motion by eye. Here every generator is also measured the way
the action-conditioned generation literature does (Action2Motion, Guo et al. 2020; ACTOR,
Petrovich et al. 2021; MDM, Tevet et al. 2023): the features and labels of an action
classifier (:mod:`aepromp.models.classifier`) give the FID against real test motion, the
recognition accuracy, the diversity and the multimodality (:mod:`aepromp.metrics`); the
skeleton gives the bone-length deviation, the jerk and the share of seated frames. Real
test motion measured against real training motion is the ``real`` row that makes the
numbers readable (the floor of the FID, the ceiling of the accuracy).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import torch

from .metrics import METRICS
from .prediction import PrompSettings, Space, stream_seed
from .tables import COORD_COLUMNS

#: ``generate(n, seed) -> (n, T, 75)`` joint-space motion of one action.
Generator = Callable[[int, int], np.ndarray]
#: The ``action`` of the rows over the whole generated set.
ALL = "all"
QUALITY_DTYPES = {"model": "string", "space": "string", "seed": "int64",
                  "generation_seed": "int64", "action": "string", "metric": "string",
                  "value": "float64", "n": "int64"}  # fmt: skip


def generator_keys(models: Sequence[str], baseline_models: Sequence[str]) -> list[tuple[str, str]]:
    """``(model, space)`` of every generator of the pipeline (the ``generation`` table's
    keys): real motion, the joint-space ProMP, the AE-ProMPs of ``models`` and LSTM-3LR in
    the spaces of ``baseline_models``."""
    return [("real", "real"), ("joint", "joint"), *((m, m) for m in models),
            *(("lstm3lr", m) for m in baseline_models)]  # fmt: skip


def generator_file(model: str, space: str) -> str:
    """The file name (no suffix) of a generator's GIF: ``real``, ``joint_promp``,
    ``promp_<space>`` or ``<model>_<space>``."""
    if model in ("real", "joint"):
        return {"real": "real", "joint": "joint_promp"}[model]
    return f"promp_{space}" if model == space else f"{model}_{space}"


def generation_settings(
    promp: Mapping[str, Any], generation: Mapping[str, Any], space: str
) -> PrompSettings:
    """The ProMP of generation in ``space``: the ``promp`` config section with the basis of
    ``generation.promp`` (latent spaces) or ``generation.joint_promp`` (joint space)."""
    basis = generation["joint_promp" if space == "joint" else "promp"]
    return PrompSettings(**{**promp, **basis})


def promp_generator(space: Space, demos: np.ndarray, settings: PrompSettings) -> Generator:
    """Samples of the ProMP fitted on ``demos`` ``(N, T, 75)`` encoded in ``space``, decoded
    (thesis section 4.5: no conditioning, so every sample is a new motion)."""
    promp = settings.fit(space.encode(demos))
    n_frames = demos.shape[1]

    def sample(n: int, seed: int) -> np.ndarray:
        generator = torch.Generator().manual_seed(seed)
        latent = promp.sample(n, n_frames, generator=generator).numpy()
        return space.decode(latent)

    return sample


@dataclass(frozen=True)
class FirstFrames:
    """The Gaussian of the first latent frames of an action's training encodings, from
    which LSTM-3LR starts (thesis section 4.5: "the first frame was randomly initialized")."""

    mean: np.ndarray
    cov: np.ndarray

    @classmethod
    def of(cls, latent: np.ndarray) -> FirstFrames:
        """Fitted on latent trajectories ``(N, T, L)``, ``N >= 2`` (a small ridge keeps the
        covariance positive definite when ``N <= L``)."""
        if latent.ndim != 3 or len(latent) < 2:
            raise ValueError(f"expected >= 2 latent trajectories (N, T, L), got {latent.shape}")
        first = np.asarray(latent[:, 0], dtype=np.float64)
        cov = np.atleast_2d(np.cov(first, rowvar=False))
        ridge = 1e-6 * max(float(np.trace(cov)) / len(cov), 1e-12)
        return cls(first.mean(axis=0), cov + ridge * np.eye(len(cov)))

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """``n`` first frames ``(n, L)``."""
        factor = np.linalg.cholesky(self.cov)
        return self.mean + rng.standard_normal((n, len(self.mean))) @ factor.T


def rollout_generator(space: Space, model: Any, start: FirstFrames, n_frames: int) -> Generator:
    """LSTM-3LR generation: a first latent frame from ``start``, then ``model``'s rollout of
    ``n_frames - 1`` frames (:func:`aepromp.models.baselines.rollout`), decoded."""

    def sample(n: int, seed: int) -> np.ndarray:
        first = start.sample(n, np.random.default_rng(seed))[:, None]
        with torch.no_grad():
            observed = torch.as_tensor(first, dtype=torch.float32)
            rest = model.predict(observed, n_frames - 1).numpy()
        return space.decode(np.concatenate([first, rest], axis=1))

    return sample


# ---------------------------------------------------------------- quality


@dataclass(frozen=True)
class Real:
    """What generated motion is measured against, from real motion of every action: the
    classifier's ``features`` ``(n, 30)`` of the real test motion per action, the median
    training ``bones`` lengths ``(24,)`` and the classifier's class ``actions``."""

    features: Mapping[str, np.ndarray]
    bones: np.ndarray
    actions: Sequence[str]


def _joints(motion: np.ndarray) -> np.ndarray:
    """``(n, T, 75)`` as ``(n, T, 25, 3)``."""
    if motion.ndim != 3 or motion.shape[-1] != len(COORD_COLUMNS):
        raise ValueError(f"expected motion (n, T, {len(COORD_COLUMNS)}), got {motion.shape}")
    return motion.reshape(*motion.shape[:2], -1, 3)


def skeleton_metrics(joints: np.ndarray, bones: np.ndarray, cfg: Mapping[str, Any]) -> dict:
    """Bone-length deviation, jerk and seated share of ``(n, T, 25, 3)`` joints."""
    from . import metrics

    leg = metrics.leg_length(bones)
    return {
        "bone_length_deviation": metrics.bone_length_deviation(joints, bones),
        "jerk": metrics.mean_jerk(joints, cfg["fps"]),
        "seated_share": metrics.seated_share(joints, leg, cfg["seated_ratio"]),
    }


def _set_values(
    features: np.ndarray,
    hits: np.ndarray,
    joints: np.ndarray,
    against: np.ndarray,
    bones: np.ndarray,
    cfg: Mapping[str, Any],
) -> dict[str, tuple[float, int]]:
    """Metric -> (value, motions) of one set of motions: the FID of its ``features``
    against ``against``, the share of ``hits`` and :func:`skeleton_metrics`."""
    from .metrics import frechet_distance

    n = len(features)
    values = {"fid": (frechet_distance(features, against), n), "accuracy": (float(hits.mean()), n)}
    values.update({k: (v, n) for k, v in skeleton_metrics(joints, bones, cfg).items()})
    return values  # fmt: skip


def quality_rows(
    motion: Mapping[str, np.ndarray],
    against: Mapping[str, np.ndarray],
    classifier: Any,
    real: Real,
    cfg: Mapping[str, Any],
    seed: int,
) -> pd.DataFrame:
    """The metrics of generated ``motion`` (action -> ``(n, T, 75)``) per action and over
    all actions (``action`` "all"): the FID of its classifier features against ``against``
    (action -> features), the share the classifier recognises as the action, the
    multimodality (``cfg["multimodality_pairs"]`` same-action pairs per action; over all
    actions their mean), the diversity (``cfg["diversity_pairs"]`` random pairs of the
    whole set: ``all`` only) and :func:`skeleton_metrics`. Rows: ``action``, ``metric``,
    ``value``, ``n`` (motions, or feature pairs for diversity and multimodality)."""
    from . import metrics
    from .models.classifier import classifier_features, predicted_labels

    rng = np.random.default_rng(stream_seed(seed, "quality"))
    classes = list(real.actions)
    parts = {action: (classifier_features(classifier, x),
                      predicted_labels(classifier, x) == classes.index(action), _joints(x))
             for action, x in motion.items()}  # fmt: skip
    rows = []
    for action, (features, hits, joints) in parts.items():
        values = _set_values(features, hits, joints, against[action], real.bones, cfg)
        values["multimodality"] = metrics.label_multimodality(
            features, cfg["multimodality_pairs"], rng
        )
        rows += [(action, metric, *values[metric]) for metric in METRICS if metric in values]
    features, hits, joints = (np.concatenate(part) for part in zip(*parts.values(), strict=True))
    reference = np.concatenate([against[action] for action in parts])
    values = _set_values(features, hits, joints, reference, real.bones, cfg)
    labels = np.concatenate([np.full(len(part[0]), a) for a, part in parts.items()])
    values["diversity"] = metrics.diversity(features, cfg["diversity_pairs"], rng)
    values["multimodality"] = metrics.multimodality(features, labels, cfg["multimodality_pairs"],
                                                    rng)  # fmt: skip
    rows += [(ALL, metric, *values[metric]) for metric in METRICS]
    return pd.DataFrame(rows, columns=["action", "metric", "value", "n"])


def real_reference(
    classifier: Any, train: Mapping[str, np.ndarray], test: Mapping[str, np.ndarray]
) -> Real:
    """The :class:`Real` of the real ``train`` and ``test`` motion (action -> ``(n, T, 75)``)."""
    from .metrics import reference_bone_lengths
    from .models.classifier import classifier_features

    bones = reference_bone_lengths(np.concatenate([_joints(x) for x in train.values()]))
    features = {action: classifier_features(classifier, x) for action, x in test.items()}
    return Real(features, bones, list(classifier.config.actions))


# ---------------------------------------------------------------- tables of a pipeline step


def motions_by_action(
    trajectories: pd.DataFrame, split: pd.DataFrame, which: str
) -> dict[str, np.ndarray]:
    """Action -> ``(n, T, 75)`` trajectories of the split part ``which`` (``train``,
    ``test``, or ``demos``: the ProMP demonstrations), sorted by sample id."""
    from .tables import trajectory_tensor

    ids, tensor = trajectory_tensor(trajectories)
    position = {sample_id: i for i, sample_id in enumerate(ids)}
    rows = split[split["sample_id"].isin(position)]
    chosen = rows["promp_demo"] if which == "demos" else rows["split"] == which
    out = {}
    for action, group in rows[chosen].groupby("action", sort=True):
        out[str(action)] = tensor[[position[s] for s in sorted(group["sample_id"])]]
    if not out:
        raise ValueError(f"no {which} trajectories in the split")
    return out


def generators(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
    lstm3lr: Any = None,
) -> dict[str, dict[str, Generator]]:
    """Generator name (``space.name`` for the ProMP; ``lstm3lr`` when its trained model is
    given) -> action -> :data:`Generator`."""
    demos = motions_by_action(trajectories, split, "demos")
    settings = generation_settings(promp, generation, space.name)
    out = {space.name: {a: promp_generator(space, d, settings) for a, d in demos.items()}}
    if lstm3lr is not None:
        train = motions_by_action(trajectories, split, "train")
        n_frames = next(iter(demos.values())).shape[1]
        out["lstm3lr"] = {
            action: rollout_generator(space, lstm3lr, FirstFrames.of(space.encode(x)), n_frames)
            for action, x in train.items() if action in demos
        }  # fmt: skip
    return out


def example_rows(motion: np.ndarray, **keys: Any) -> pd.DataFrame:
    """Motions ``(n, T, 75)`` as rows: ``keys``, ``sample``, ``frame``, the coordinates."""
    n, n_frames, _ = motion.shape
    part = pd.DataFrame(motion.reshape(n * n_frames, -1).astype(np.float32), columns=COORD_COLUMNS)
    part.insert(0, "frame", np.tile(np.arange(n_frames, dtype=np.int64), n))
    part.insert(0, "sample", np.repeat(np.arange(n, dtype=np.int64), n_frames))
    for i, (name, value) in enumerate(keys.items()):
        part.insert(i, name, value)
    return part


def generation_tables(
    named: Mapping[str, Mapping[str, Generator]],
    space: str,
    ae_seed: int,
    classifier: Any,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    generation: Mapping[str, Any],
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The quality rows of every generator of ``named`` (:func:`generators`) over the
    ``generation.seeds`` (``generation.n_samples`` motions per action and seed), and its
    examples: the first ``generation.n_examples`` of the motions measured at the first
    seed."""
    real = real_reference(classifier, motions_by_action(trajectories, split, "train"),
                          motions_by_action(trajectories, split, "test"))  # fmt: skip
    first = generation["seeds"][0]
    quality, examples = [], []
    for model, by_action in named.items():
        for seed in generation["seeds"]:
            motion = {action: generate(generation["n_samples"], stream_seed(seed, model, action))
                      for action, generate in by_action.items()}  # fmt: skip
            rows = quality_rows(motion, real.features, classifier, real, generation, seed)
            quality.append(rows.assign(model=model, space=space, seed=ae_seed,
                                       generation_seed=seed))  # fmt: skip
            if seed == first:
                examples += [example_rows(x[: generation["n_examples"]], model=model, space=space,
                                          seed=ae_seed, action=action)
                             for action, x in motion.items()]  # fmt: skip
    return _typed(pd.concat(quality, ignore_index=True)), pd.concat(examples, ignore_index=True)


def real_tables(
    classifier: Any, trajectories: pd.DataFrame, split: pd.DataFrame, generation: Mapping
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The ``real`` row: real test motion measured against real training motion (its
    features stand where the real test features stand for a generator), per generation
    seed (the pairs of diversity and multimodality); and the first test motions as
    examples."""
    from .models.classifier import classifier_features

    train = motions_by_action(trajectories, split, "train")
    test = motions_by_action(trajectories, split, "test")
    real = real_reference(classifier, train, test)
    against = {action: classifier_features(classifier, x) for action, x in train.items()}
    quality = [
        quality_rows(test, against, classifier, real, generation, seed).assign(
            model="real", space="real", seed=0, generation_seed=seed)
        for seed in generation["seeds"]
    ]  # fmt: skip
    examples = [example_rows(x[: generation["n_examples"]], model="real", space="real", seed=0,
                             action=action) for action, x in test.items()]  # fmt: skip
    return _typed(pd.concat(quality, ignore_index=True)), pd.concat(examples, ignore_index=True)


def _typed(rows: pd.DataFrame) -> pd.DataFrame:
    return rows[list(QUALITY_DTYPES)].astype(QUALITY_DTYPES)


def timing_rows(
    named: Mapping[str, Mapping[str, Generator]],
    space: str,
    *,
    n_batch: int,
    warmup: int,
    repeats: int,
) -> list[dict[str, Any]]:
    """Thesis figure 4.18: seconds to generate one motion of the first action per
    generator (fitting excluded, decoding included), one at a time and ``n_batch`` at once
    (:func:`aepromp.timing.time_calls`). Rows: ``model``, ``space``, ``mode``,
    ``seconds``, ``repeats``, ``n_trajectories``."""
    from .timing import time_calls

    rows = []
    for model, by_action in named.items():
        generate = next(iter(by_action.values()))
        timed = time_calls(lambda n, g=generate: g(n, 0), n_batch, warmup=warmup, repeats=repeats)
        rows += [{"model": model, "space": space, **row} for row in timed]
    return rows


def timing_table(
    sources: Sequence[tuple[Space, Any]],
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
    threads: int,
) -> pd.DataFrame:
    """Thesis figure 4.18 (:func:`timing_rows`) of every ``(space, LSTM-3LR model or
    None)`` of ``sources``, ``generation.n_samples`` motions per batched call."""
    timing = generation["timing"]
    rows = []
    for space, lstm3lr in sources:
        named = generators(space, trajectories, split, promp, generation, lstm3lr)
        rows += timing_rows(named, space.name, n_batch=generation["n_samples"],
                            warmup=timing["warmup"], repeats=timing["repeats"])  # fmt: skip
    return pd.DataFrame(rows).assign(threads=threads)


def sample_action(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    generation: Mapping[str, Any],
    action: str,
    n: int,
    seed: int,
) -> np.ndarray:
    """``n`` motions ``(n, T, 75)`` of ``action`` sampled with ``seed`` from the ProMP
    fitted on its demonstrations in ``space`` (``aepromp generate``)."""
    demos = motions_by_action(trajectories, split, "demos")
    if action not in demos:
        raise ValueError(f"action {action} has no ProMP demonstrations; the split has "
                         f"{', '.join(demos)}")  # fmt: skip
    settings = generation_settings(promp, generation, space.name)
    return promp_generator(space, demos[action], settings)(n, seed)


def motion_frames(motion: np.ndarray, prefix: str) -> pd.DataFrame:
    """Motions ``(n, T, 75)`` as a frames table (:func:`aepromp.tables.frames_table`): one
    sample ``<prefix>_<i>`` per motion, body 0, every joint tracked."""
    from .ntu import Body
    from .tables import frames_table

    joints = _joints(motion)
    n, n_frames = joints.shape[:2]
    tracked = np.full((n_frames, joints.shape[2]), 2, dtype=np.int8)
    return pd.concat(
        [frames_table(f"{prefix}_{i:03d}", [Body(0, np.arange(n_frames), joints[i], tracked)])
         for i in range(n)], ignore_index=True,
    )  # fmt: skip
