"""The movement-prediction protocol of thesis section 4.4, with its gaps closed.

Per action, a ProMP (:mod:`aepromp.promp`) is fitted on the action's ProMP
demonstrations encoded into a space: the latent space of a trained autoencoder, or the
joint space itself (the 75 coordinates). Every test trajectory of the action is encoded,
the first ``k`` latent frames are observed, and a predictor continues them to ``T``
frames: the ProMP's posterior mean (thesis eq. 2.14), or the mean error of ``n_samples``
draws from the posterior (the thesis "samples from it", eq. 2.15). The observed latent
frames followed by the predicted ones are decoded as one sequence, so that a recurrent
decoder is warmed up on the observation, and only the predicted frames are scored
against the true aligned skeleton: the joint-space MSE (m^2), the latent-space MSE, and
the MSE per predicted frame (the error over the horizon, Martinez et al. 2017).

Any predictor ``(B, k, D) observed latent frames -> (B, T - k, D)`` runs through the
same :func:`predict` and :func:`score` (the baselines reuse them). A prediction with
NaN/Inf, or with a decoded joint farther than ``divergence_m`` from the origin of the
aligned skeleton, is not scored: its ``status`` says why (:func:`prediction_status`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass
from functools import partial
from statistics import NormalDist
from typing import Any, Protocol

import numpy as np
import pandas as pd
import torch

from .actions import action_name
from .promp import ProMP

#: ``(B, k, D)`` observed latent frames -> ``(B, T - k, D)`` predicted latent frames.
Predictor = Callable[[np.ndarray], np.ndarray]
#: Columns of the per-trajectory tables, in order (the caller adds the experiment's keys).
ROW_COLUMNS = (
    "action", "action_name", "sample_id", "observed", "observed_fraction", "estimate",
    "promp_basis", "n_basis", "width", "metric", "frame", "value", "status",
)  # fmt: skip


@dataclass(frozen=True)
class PrompSettings:
    """The ProMP of a prediction (the ``promp`` config section; thesis: Gaussian bases,
    25 per dimension, width 0.001). ``noise`` is the observation noise variance of the
    conditioning, ``shrinkage`` and ``ridge`` those of :class:`aepromp.promp.ProMP`."""

    basis: str = "gaussian"
    n_basis: int = 25
    width: float = 1e-3
    noise: float = 1e-6
    shrinkage: float = 1e-3
    ridge: float = 1e-6

    def fit(self, demos: np.ndarray) -> ProMP:
        """A ProMP of these settings fitted on demonstrations ``(N, T, D)``."""
        promp = ProMP(
            self.n_basis, self.width, self.basis, ridge=self.ridge, shrinkage=self.shrinkage
        )
        return promp.fit(demos)


class Space(Protocol):
    """Where the ProMP lives: ``encode`` maps ``(N, T, 75)`` trajectories to ``(N, T, D)``,
    ``decode`` maps back."""

    name: str

    def encode(self, trajectories: np.ndarray) -> np.ndarray: ...

    def decode(self, latent: np.ndarray) -> np.ndarray: ...


@dataclass(frozen=True)
class JointSpace:
    """The joint space itself: the ProMP fits the 75 coordinates (thesis: "ProMP without AE")."""

    name: str = "joint"

    def encode(self, trajectories: np.ndarray) -> np.ndarray:
        return np.asarray(trajectories, dtype=np.float64)

    def decode(self, latent: np.ndarray) -> np.ndarray:
        return np.asarray(latent, dtype=np.float64)


@dataclass(frozen=True)
class LatentSpace:
    """The latent space of a trained autoencoder (VAEs: the mean of the configured number
    of posterior samples, :meth:`aepromp.models.Autoencoder.encode`)."""

    model: Any  # aepromp.models.Autoencoder (imported lazily: torch models are heavy)

    @property
    def name(self) -> str:
        return self.model.config.model

    def encode(self, trajectories: np.ndarray) -> np.ndarray:
        from .latent import encode

        return encode(self.model, trajectories).astype(np.float64)

    def decode(self, latent: np.ndarray) -> np.ndarray:
        from .latent import decode

        return decode(self.model, latent).astype(np.float64)


# ---------------------------------------------------------------- predictors


def promp_predictor(promp: ProMP, k: int, n_frames: int, noise: float) -> Predictor:
    """The ProMP's posterior mean given the first ``k`` frames (thesis eq. 2.14).

    The map from the observations to the posterior mean is computed once
    (:meth:`aepromp.promp.ProMP.mean_predictor`); each call is then a matrix product.
    """
    mean = promp.mean_predictor(k, noise=noise, T=n_frames)

    def predict_mean(observed: np.ndarray) -> np.ndarray:
        return mean(observed).numpy()[:, k:]

    return predict_mean


def promp_samples(
    promp: ProMP,
    observed: np.ndarray,
    n_frames: int,
    noise: float,
    n_samples: int,
    generator: torch.Generator,
) -> np.ndarray:
    """``n_samples`` draws from the posterior given observed frames ``(B, k, D)`` (eq.
    2.15): the predicted frames ``(B, n_samples, T - k, D)``."""
    k = observed.shape[1]
    posterior = promp.condition(observed, noise=noise, T=n_frames)
    return posterior.sample(n_samples, n_frames, generator=generator).numpy()[:, :, k:]


def zero_velocity(n_frames: int) -> Predictor:
    """Repeat the last observed frame (the baseline of Martinez et al. 2017)."""

    def predict_still(observed: np.ndarray) -> np.ndarray:
        k = observed.shape[1]
        return np.repeat(observed[:, -1:], n_frames - k, axis=1)

    return predict_still


def constant_velocity(n_frames: int) -> Predictor:
    """Extrapolate the last observed difference (zero velocity from a single frame)."""

    def predict_straight(observed: np.ndarray) -> np.ndarray:
        k = observed.shape[1]
        velocity = observed[:, -1:] - observed[:, -2:-1] if k > 1 else 0.0 * observed[:, -1:]
        steps = np.arange(1, n_frames - k + 1)[None, :, None]
        return observed[:, -1:] + steps * velocity

    return predict_straight


def learned_predictor(model: Any, n_frames: int) -> Predictor:
    """A learned baseline (:class:`aepromp.models.baselines.NextFramePredictor`) rolled out
    from the observed frames by feeding back its own predictions."""

    def predict_rollout(observed: np.ndarray) -> np.ndarray:
        frames = torch.as_tensor(observed, dtype=torch.float32)
        return model.predict(frames, n_frames - observed.shape[1]).numpy().astype(np.float64)

    return predict_rollout


#: The velocity baselines: method name -> predictor of a trajectory length.
VELOCITY_BASELINES: dict[str, Callable[[int], Predictor]] = {
    "zero_velocity": zero_velocity,
    "constant_velocity": constant_velocity,
}


# ---------------------------------------------------------------- protocol


@dataclass(frozen=True)
class Prediction:
    """Observed + predicted frames of a batch: ``latent`` ``(B, T, D)`` (the encoded
    observed frames, then the predicted ones) and its decoding ``joints`` ``(B, T, 75)``."""

    latent: np.ndarray
    joints: np.ndarray


def complete(space: Space, observed: np.ndarray, predicted: np.ndarray) -> Prediction:
    """Decode observed latent frames ``(B, k, D)`` followed by predicted ``(B, T - k, D)``
    as one sequence, so that a recurrent decoder is warmed up on the observation."""
    latent = np.concatenate([observed, predicted], axis=1)
    return Prediction(latent, space.decode(latent))


def predict(space: Space, predictor: Predictor, trajectories: np.ndarray, k: int) -> Prediction:
    """Encode the first ``k`` frames of ``trajectories`` ``(B, T, 75)``, continue them
    with ``predictor`` and decode observed + predicted frames (:func:`complete`).

    Only the observed frames are encoded: the predictor sees nothing of the future.
    """
    observed = space.encode(trajectories[:, :k])
    return complete(space, observed, predictor(observed))


def prediction_status(joints: np.ndarray, divergence_m: float) -> np.ndarray:
    """Per trajectory of ``joints`` ``(B, T, 75)``: "nan" if any value is NaN/Inf,
    "diverged" if a joint lies farther than ``divergence_m`` (m) from the origin of the
    aligned skeleton, else "ok"."""
    joints = np.asarray(joints, dtype=np.float64)
    finite = np.isfinite(joints).all(axis=(1, 2))
    valid = np.where(np.isfinite(joints), joints, 0.0)
    distance = np.linalg.norm(valid.reshape(len(joints), -1, 3), axis=-1)
    diverged = distance.max(axis=1, initial=0.0) > divergence_m
    return np.where(~finite, "nan", np.where(diverged, "diverged", "ok"))


def frame_errors(predicted: np.ndarray, truth: np.ndarray, k: int) -> np.ndarray:
    """Squared error per predicted frame, averaged over the coordinates: ``(B, T - k)``."""
    return np.mean((np.asarray(predicted)[:, k:] - np.asarray(truth)[:, k:]) ** 2, axis=-1)


@dataclass(frozen=True)
class Scores:
    """The errors of a batch of predictions (NaN where ``status`` is not "ok"):
    ``mse`` and ``mse_latent`` ``(B,)`` over the predicted frames, ``mse_frame``
    ``(B, T - k)`` per predicted frame (joint space), ``status`` ``(B,)``."""

    mse: np.ndarray
    mse_latent: np.ndarray
    mse_frame: np.ndarray
    status: np.ndarray


def score(
    prediction: Prediction,
    trajectories: np.ndarray,
    latent_truth: np.ndarray,
    k: int,
    divergence_m: float,
) -> Scores:
    """Score the predicted frames ``k..T-1`` of ``prediction`` against the true
    ``trajectories`` and their encoding ``latent_truth``."""
    status = prediction_status(prediction.joints, divergence_m)
    bad = status != "ok"
    with np.errstate(invalid="ignore", over="ignore"):
        per_frame = frame_errors(prediction.joints, trajectories, k)
        latent = frame_errors(prediction.latent, latent_truth, k).mean(axis=1)
    per_frame[bad] = np.nan
    latent[bad] = np.nan
    return Scores(per_frame.mean(axis=1), latent, per_frame, status)


def sample_scores(
    space: Space,
    observed: np.ndarray,
    samples: np.ndarray,
    trajectories: np.ndarray,
    latent_truth: np.ndarray,
    divergence_m: float,
) -> tuple[Scores, np.ndarray]:
    """The mean errors of posterior samples ``(B, S, T - k, D)`` continuing ``observed``
    ``(B, k, D)``: each sample is decoded and scored like a prediction, then the errors
    are averaged over the samples; a trajectory is only "ok" if all its samples are.
    Also returns the decoded samples ``(B, S, T, 75)``."""
    n, n_samples = samples.shape[:2]
    k = observed.shape[1]
    repeated = np.repeat(observed, n_samples, axis=0)
    flat = samples.reshape(n * n_samples, *samples.shape[2:])
    decoded = complete(space, repeated, flat)
    scores = score(
        decoded,
        np.repeat(trajectories, n_samples, axis=0),
        np.repeat(latent_truth, n_samples, axis=0),
        k,
        divergence_m,
    )
    status = _first_problem(scores.status.reshape(n, n_samples))
    # a sample that is not ok has NaN errors, so its trajectory's means are NaN too
    means = Scores(
        scores.mse.reshape(n, n_samples).mean(axis=1),
        scores.mse_latent.reshape(n, n_samples).mean(axis=1),
        scores.mse_frame.reshape(n, n_samples, -1).mean(axis=1),
        status,
    )
    return means, decoded.joints.reshape(n, n_samples, *decoded.joints.shape[1:])


#: Calibration metrics of a predictive distribution (a deterministic predictor has none).
CALIBRATION_METRICS = ("coverage_50", "coverage_95", "nll")
#: Half-widths of the central 50 % and 95 % intervals of a standard normal.
_HALF_WIDTH = {
    "coverage_50": NormalDist().inv_cdf(0.75),
    "coverage_95": NormalDist().inv_cdf(0.975),
}
#: Smallest predictive variance (m^2): a point mass would make the likelihood infinite.
MIN_VARIANCE = 1e-12


def calibration(
    mean: np.ndarray, variance: np.ndarray, truth: np.ndarray, status: np.ndarray
) -> dict[str, np.ndarray]:
    """Calibration of Gaussian predictions ``N(mean, variance)`` of ``truth`` ``(B, F, C)``
    (``variance`` broadcasts, floored at :data:`MIN_VARIANCE`), per trajectory: the fraction
    of true coordinates inside the central 50 % and 95 % intervals (a calibrated predictor
    gives 0.50 and 0.95) and the mean negative log-likelihood of the truth per coordinate.
    NaN where ``status`` is not "ok"."""
    variance = np.maximum(np.broadcast_to(variance, np.shape(truth)), MIN_VARIANCE)
    with np.errstate(invalid="ignore", over="ignore"):
        z = np.abs(np.asarray(truth) - mean) / np.sqrt(variance)
        nll = 0.5 * (np.log(2.0 * np.pi * variance) + z**2)
    metrics = {name: (z <= half).mean(axis=(1, 2)) for name, half in _HALF_WIDTH.items()}
    metrics["nll"] = nll.mean(axis=(1, 2))
    bad = np.asarray(status) != "ok"
    return {name: np.where(bad, np.nan, values) for name, values in metrics.items()}


def _first_problem(status: np.ndarray) -> np.ndarray:
    """Per row of ``status`` ``(B, S)``: its first entry that is not "ok", else "ok"."""
    bad = status != "ok"
    first = status[np.arange(len(status)), bad.argmax(axis=1)]
    return np.where(bad.any(axis=1), first, "ok")


# ---------------------------------------------------------------- tables


@dataclass(frozen=True)
class Batch:
    """The test trajectories of one action: ``sample_ids``, ``trajectories`` ``(B, T, 75)``."""

    action: str
    sample_ids: list[str]
    trajectories: np.ndarray


def score_rows(
    batch: Batch,
    k: int,
    estimate: str,
    settings: PrompSettings | None,
    scores: Scores,
    *,
    latent_metric: bool = True,
    per_frame: bool = True,
) -> pd.DataFrame:
    """Tidy rows (:data:`ROW_COLUMNS`) of one batch: per trajectory ``mse`` (and
    ``mse_latent`` when ``latent_metric``) and, when ``per_frame``, one ``mse_frame`` row
    per predicted frame with its frame index. ``settings`` None: not a ProMP (null
    ``promp_basis``, ``n_basis``, ``width``)."""
    metrics = {"mse": scores.mse, **({"mse_latent": scores.mse_latent} if latent_metric else {})}
    parts = [metric_rows(batch, k, estimate, settings, metrics, scores.status)]
    if per_frame:
        frames = np.arange(k, batch.trajectories.shape[1])
        parts.append(_rows(batch, k, estimate, settings, "mse_frame", scores.mse_frame, frames,
                           scores.status))  # fmt: skip
    return pd.concat(parts, ignore_index=True)


def metric_rows(
    batch: Batch,
    k: int,
    estimate: str,
    settings: PrompSettings | None,
    metrics: Mapping[str, np.ndarray],
    status: np.ndarray,
) -> pd.DataFrame:
    """One row per trajectory and metric of ``metrics`` (name -> ``(B,)`` values)."""
    return pd.concat(
        [_rows(batch, k, estimate, settings, metric, np.asarray(values, dtype=np.float64)[:, None],
               None, status) for metric, values in metrics.items()],
        ignore_index=True,
    )  # fmt: skip


def _rows(
    batch: Batch,
    k: int,
    estimate: str,
    settings: PrompSettings | None,
    metric: str,
    values: np.ndarray,
    frames: np.ndarray | None,
    status: np.ndarray,
) -> pd.DataFrame:
    """Rows of one metric: ``values`` ``(B, F)`` for ``F`` frames (or one value, F = 1)."""
    n, width = values.shape
    n_frames = batch.trajectories.shape[1]
    frame = pd.array(np.tile(frames, n) if frames is not None else [None] * n, dtype="Int64")
    basis = (None, None, None) if settings is None else (
        settings.basis, settings.n_basis, settings.width
    )  # fmt: skip
    return pd.DataFrame({
        "action": batch.action, "action_name": action_name(batch.action),
        "sample_id": np.repeat(batch.sample_ids, width), "observed": k,
        "observed_fraction": k / n_frames, "estimate": estimate, "promp_basis": basis[0],
        "n_basis": basis[1], "width": basis[2], "metric": metric, "frame": frame,
        "value": values.ravel(), "status": np.repeat(status, width),
    })  # fmt: skip


def failed_rows(
    batch: Batch, k: int, settings: PrompSettings, error: Exception, *, latent_metric: bool
) -> pd.DataFrame:
    """Rows of a batch whose ProMP could not be fitted or conditioned (status "failed")."""
    n = len(batch.sample_ids)
    status = np.full(n, f"failed: {error}")
    nan = np.full(n, np.nan)
    scores = Scores(nan, nan, nan[:, None], status)
    return score_rows(batch, k, "mean", settings, scores, latent_metric=latent_metric,
                      per_frame=False)  # fmt: skip


def typed(rows: pd.DataFrame) -> pd.DataFrame:
    """``rows`` with the column types of the prediction tables."""
    text = ["action", "action_name", "sample_id", "estimate", "promp_basis", "metric", "status"]
    numbers = {"observed": "int64", "observed_fraction": "float64", "n_basis": "Int64",
               "width": "Float64", "frame": "Int64", "value": "float64"}  # fmt: skip
    types = {**dict.fromkeys(text, "string"), **numbers}
    return rows.astype(types)


#: The key columns in front of :data:`ROW_COLUMNS` in ``prediction.parquet``: the
#: experiment, the space and method, and the autoencoder run (null for the joint space).
KEY_DTYPES = {
    "experiment": "string", "space": "string", "method": "string", "model": "string",
    "latent": "Int64", "hidden": "Int64", "batch_size": "Int64", "seq_len": "Int64",
    "kl_factor": "Float64", "init_state": "string", "seed": "Int64", "epochs": "Int64",
}  # fmt: skip


def with_keys(
    rows: pd.DataFrame,
    *,
    experiment: str | None,
    space: str,
    method: str,
    run: Mapping[str, Any] | None = None,
    epochs: int | None = None,
) -> pd.DataFrame:
    """``rows`` with the :data:`KEY_DTYPES` columns in front; ``run`` holds the autoencoder
    run parameters (None for the joint space) and ``experiment`` may be left null for the
    gather step to fill in (:func:`label_experiments`)."""
    keys = {name: None for name in KEY_DTYPES}
    keys.update(run or {})
    keys.update(experiment=experiment, space=space, method=method, epochs=epochs if run else None)
    front = pd.DataFrame({name: [value] * len(rows) for name, value in keys.items()})
    return pd.concat([front.astype(KEY_DTYPES), rows.reset_index(drop=True)], axis=1)


def label_experiments(
    rows: pd.DataFrame, runs: pd.DataFrame, experiments: Sequence[str]
) -> pd.DataFrame:
    """Rows whose ``experiment`` is null, once per experiment of ``experiments`` that uses
    their autoencoder run (``runs``: ``ae_runs.parquet``), with ``experiment`` set; rows
    with an experiment pass unchanged."""
    from .grid import RUN_PARAMS, experiment_rows

    labelled, unlabelled = rows[rows["experiment"].notna()], rows[rows["experiment"].isna()]
    parts = [labelled]
    for experiment in experiments:
        used = runs[runs["experiment"] == experiment]
        if used.empty or unlabelled.empty:
            continue
        chosen = experiment_rows(unlabelled.drop(columns="experiment"), used, experiment)
        parts.append(chosen.assign(experiment=experiment)[list(rows.columns)])
    nowhere = unlabelled.merge(runs[list(RUN_PARAMS)].drop_duplicates(), how="left",
                               on=list(RUN_PARAMS), indicator=True)  # fmt: skip
    if (nowhere["_merge"] == "left_only").any():
        raise ValueError("prediction rows of autoencoder runs that no experiment uses")
    return pd.concat(parts, ignore_index=True).astype(KEY_DTYPES)


# ---------------------------------------------------------------- experiments


def action_batches(
    sample_ids: Sequence[str], trajectories: np.ndarray, split: pd.DataFrame
) -> Iterator[tuple[np.ndarray, Batch]]:
    """Per action (sorted): its ProMP demonstrations ``(N, T, 75)`` and its test batch.

    ``trajectories[i]`` belongs to ``sample_ids[i]``; ``split`` has ``sample_id``,
    ``action``, ``split`` and ``promp_demo`` (``split.parquet``).
    """
    position = {sample_id: i for i, sample_id in enumerate(sample_ids)}
    rows = split[split["sample_id"].isin(position)]
    for action, group in rows.groupby("action", sort=True):
        demos = sorted(group.loc[group["promp_demo"], "sample_id"])
        test = sorted(group.loc[group["split"] == "test", "sample_id"])
        if len(demos) < 2 or not test:
            raise ValueError(
                f"action {action}: expected >= 2 ProMP demonstrations and >= 1 test trajectory,"
                f" got {len(demos)} and {len(test)}"
            )
        demo_x = trajectories[[position[s] for s in demos]]
        yield demo_x, Batch(str(action), test, trajectories[[position[s] for s in test]])


def observed_frames(fractions: Sequence[float], n_frames: int) -> list[int]:
    """The numbers of observed frames of ``fractions`` of ``n_frames`` (rounded, >= 1)."""
    frames = [max(1, int(round(fraction * n_frames))) for fraction in fractions]
    if any(k >= n_frames for k in frames):
        raise ValueError(
            f"observed fractions {list(fractions)} leave no frame of {n_frames} to predict"
        )
    return frames


@dataclass(frozen=True)
class Case:
    """One action in a space: its encoded demonstrations ``(N, T, D)``, its test ``batch``,
    the batch's encoding ``truth`` ``(B, T, D)`` and, per number of observed frames ``k``,
    the encoding of only those frames ``(B, k, D)``."""

    demos: np.ndarray
    batch: Batch
    truth: np.ndarray
    observed: dict[int, np.ndarray]


def encode_cases(
    space: Space,
    sample_ids: Sequence[str],
    trajectories: np.ndarray,
    split: pd.DataFrame,
    fractions: Sequence[float],
) -> list[Case]:
    """Every action of ``split`` encoded in ``space`` for the observed ``fractions``."""
    cases = []
    for demos, batch in action_batches(sample_ids, trajectories, split):
        ks = observed_frames(fractions, batch.trajectories.shape[1])
        observed = {k: space.encode(batch.trajectories[:, :k]) for k in ks}
        cases.append(Case(space.encode(demos), batch, space.encode(batch.trajectories), observed))
    return cases


def evaluate_promp(
    space: Space,
    cases: Sequence[Case],
    settings: PrompSettings,
    *,
    n_samples: int,
    seed: int,
    divergence_m: float,
) -> pd.DataFrame:
    """The ProMP prediction protocol in ``space`` (module docstring) for encoded ``cases``
    (:func:`encode_cases`): per action and number of observed frames, the posterior mean
    (``estimate`` "mean", with per-frame rows) and the mean error of ``n_samples``
    posterior samples ("sample"; none if 0).

    The samples of an action and ``k`` come from a generator seeded by ``(seed, action,
    k)`` (:func:`stream_seed`), so they do not depend on the other actions or fractions.

    Calibration rows (``estimate`` "predictive", :data:`CALIBRATION_METRICS`) judge the
    predictive distribution: in joint space the posterior's Gaussian of every predicted
    coordinate, in a latent space the Gaussian of the ``n_samples`` decoded samples (mean and
    variance per coordinate; none without samples).
    """
    latent = not isinstance(space, JointSpace)
    parts = []
    for case in cases:
        batch, n_frames = case.batch, case.batch.trajectories.shape[1]
        truth = batch.trajectories
        promp = settings.fit(case.demos)
        for k, observed in case.observed.items():
            predicted = promp_predictor(promp, k, n_frames, settings.noise)(observed)
            prediction = complete(space, observed, predicted)
            scores = score(prediction, truth, case.truth, k, divergence_m)
            parts.append(score_rows(batch, k, "mean", settings, scores, latent_metric=latent))
            if not latent:  # the joint-space posterior gives each coordinate a variance
                posterior = promp.condition(observed, noise=settings.noise, T=n_frames)
                variance = posterior.variance(n_frames).numpy()[None, k:]
                metrics = calibration(prediction.joints[:, k:], variance, truth[:, k:],
                                      scores.status)  # fmt: skip
                parts.append(metric_rows(batch, k, "predictive", settings, metrics,
                                         scores.status))  # fmt: skip
            if not n_samples:
                continue
            generator = torch.Generator().manual_seed(stream_seed(seed, int(batch.action[1:]), k))
            draws = promp_samples(promp, observed, n_frames, settings.noise, n_samples, generator)
            sampled, decoded = sample_scores(space, observed, draws, truth, case.truth,
                                             divergence_m)  # fmt: skip
            parts.append(score_rows(batch, k, "sample", settings, sampled, latent_metric=latent,
                                    per_frame=False))  # fmt: skip
            if latent:  # an AE-ProMP's predictive distribution: its decoded samples
                decoded = decoded[:, :, k:]
                metrics = calibration(decoded.mean(axis=1), decoded.var(axis=1, ddof=1),
                                      truth[:, k:], sampled.status)  # fmt: skip
                parts.append(metric_rows(batch, k, "predictive", settings, metrics,
                                         sampled.status))  # fmt: skip
    return typed(pd.concat(parts, ignore_index=True))


def evaluate_predictor(
    space: Space,
    cases: Sequence[Case],
    predictor: Callable[[int], Predictor],
    *,
    divergence_m: float,
) -> pd.DataFrame:
    """The protocol for a deterministic ``predictor`` (built per trajectory length): the
    ``mean`` estimate with per-frame rows, and calibration rows that say it has no
    predictive distribution (NaN values, status "deterministic")."""
    latent = not isinstance(space, JointSpace)
    parts = []
    for case in cases:
        batch, n_frames = case.batch, case.batch.trajectories.shape[1]
        predict_frames = predictor(n_frames)
        for k, observed in case.observed.items():
            prediction = complete(space, observed, predict_frames(observed))
            scores = score(prediction, batch.trajectories, case.truth, k, divergence_m)
            parts.append(score_rows(batch, k, "mean", None, scores, latent_metric=latent))
            none = np.full(len(batch.sample_ids), np.nan)
            status = np.full(len(batch.sample_ids), "deterministic")
            parts.append(metric_rows(batch, k, "predictive", None,
                                     dict.fromkeys(CALIBRATION_METRICS, none), status))  # fmt: skip
    return typed(pd.concat(parts, ignore_index=True))


def sweep_settings(base: PrompSettings, grid: Mapping[str, Sequence[Any]]) -> list[PrompSettings]:
    """``base`` with every combination of ``grid``'s ``basis``, ``n_basis`` and ``width``."""
    return [
        PrompSettings(**{**asdict(base), "basis": basis, "n_basis": int(n), "width": float(w)})
        for basis in grid["basis"]
        for n in grid["n_basis"]
        for w in grid["width"]
    ]


def sweep_promp(
    space: Space,
    cases: Sequence[Case],
    grid: Sequence[PrompSettings],
    *,
    divergence_m: float,
    progress: Callable[[Sequence[PrompSettings]], Iterator[PrompSettings]] = iter,
) -> pd.DataFrame:
    """The basis sweep (thesis figure 4.7): the posterior-mean protocol of every setting of
    ``grid`` on encoded ``cases``; a setting whose ProMP cannot be fitted or conditioned
    gives rows with status "failed: <error>" instead of stopping the sweep."""
    latent = not isinstance(space, JointSpace)
    parts = []
    for settings in progress(grid):
        for case in cases:
            batch, n_frames = case.batch, case.batch.trajectories.shape[1]
            try:
                promp = settings.fit(case.demos)
            except ValueError as error:
                parts += [failed_rows(batch, k, settings, error, latent_metric=latent)
                          for k in case.observed]  # fmt: skip
                continue
            for k, observed in case.observed.items():
                try:
                    with np.errstate(all="ignore"):
                        predicted = promp_predictor(promp, k, n_frames, settings.noise)(observed)
                        prediction = complete(space, observed, predicted)
                except ValueError as error:
                    parts.append(failed_rows(batch, k, settings, error, latent_metric=latent))
                    continue
                scores = score(prediction, batch.trajectories, case.truth, k, divergence_m)
                parts.append(score_rows(batch, k, "mean", settings, scores,
                                        latent_metric=latent, per_frame=False))  # fmt: skip
    return typed(pd.concat(parts, ignore_index=True))


def stream_seed(seed: int, *keys: int | str) -> int:
    """One integer seed for ``seed`` and ``keys`` (numbers, or names such as a model),
    independent of every other combination: a name enters as its length and UTF-8 bytes,
    so that different names never share a stream."""
    entropy = [seed]
    for key in keys:
        entropy += [key] if isinstance(key, int) else [len(key), *key.encode()]
    return int(np.random.SeedSequence(entropy).generate_state(1)[0])


# ---------------------------------------------------------------- pictures


def choose_sample(split: pd.DataFrame, action: str, seed: int) -> str:
    """One test sample of ``action``, drawn with ``numpy.random.default_rng(seed)`` from the
    sorted test samples (the sample of the prediction pictures, thesis 4.14-4.17)."""
    ids = sorted(split.loc[(split["split"] == "test") & (split["action"] == action), "sample_id"])
    if not ids:
        raise ValueError(f"action {action} has no test sample to picture")
    return ids[int(np.random.default_rng(seed).integers(len(ids)))]


def picture_rows(
    figure_id: str,
    variants: Sequence[tuple[str, Space]],
    demos: np.ndarray,
    sample_id: str,
    trajectory: np.ndarray,
    settings: PrompSettings,
    k: int,
    *,
    action: str,
    repeats: int,
) -> pd.DataFrame:
    """The strips of a prediction picture: the ground truth ``trajectory`` ``(T, 75)`` and,
    per ``(label, space)`` of ``variants``, the posterior-mean prediction from its first
    ``k`` frames by a ProMP fitted on ``demos`` (the action's demonstrations) in that
    space, with its ``mse`` over the predicted frames and ``seconds`` (median of
    ``repeats`` single predictions, :func:`aepromp.timing.median_seconds`).

    One row per strip and frame: ``figure``, ``label``, ``order`` (0: ground truth),
    ``sample_id``, ``action``, ``observed``, ``mse``, ``seconds``, ``frame``, the 75
    coordinates.
    """
    from .tables import COORD_COLUMNS
    from .timing import median_seconds

    x = trajectory[None].astype(np.float64)
    strips = [("ground truth", x[0], np.nan, np.nan)]
    for label, space in variants:
        predictor = promp_predictor(settings.fit(space.encode(demos)), k, len(trajectory),
                                    settings.noise)  # fmt: skip
        joints = predict(space, predictor, x, k).joints
        seconds = median_seconds(lambda s=space, p=predictor: predict(s, p, x, k), warmup=1,
                                 repeats=repeats)  # fmt: skip
        strips.append((label, joints[0], float(frame_errors(joints, x, k).mean()), seconds))
    parts = []
    for order, (label, joints, mse, seconds) in enumerate(strips):
        part = pd.DataFrame(joints.astype(np.float32), columns=COORD_COLUMNS)
        part.insert(0, "frame", np.arange(len(joints), dtype=np.int64))
        meta = {"figure": figure_id, "label": label, "order": order, "sample_id": sample_id,
                "action": action, "observed": k, "mse": mse, "seconds": seconds}  # fmt: skip
        parts.append(pd.concat([pd.DataFrame([meta] * len(joints)), part], axis=1))
    return pd.concat(parts, ignore_index=True)


# ---------------------------------------------------------------- tables of a pipeline step


def prediction_table(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    prediction: Mapping[str, Any],
    *,
    sweep: bool = False,
    experiment: str | None = None,
    run: Mapping[str, Any] | None = None,
    epochs: int | None = None,
) -> pd.DataFrame:
    """The per-trajectory rows of one space (``aepromp predict``): the protocol with the
    ``promp`` and ``prediction`` config sections, or with ``sweep`` the basis sweep of
    ``prediction.sweep`` (experiment "basis_sweep"), keyed by :func:`with_keys`."""
    from tqdm import tqdm

    from .tables import trajectory_tensor

    ids, tensor = trajectory_tensor(trajectories)
    cases = encode_cases(space, ids, tensor, split, prediction["observed"])
    settings = PrompSettings(**promp)
    divergence_m = prediction["divergence_m"]
    if sweep:
        grid = sweep_settings(settings, prediction["sweep"])
        rows = sweep_promp(
            space,
            cases,
            grid,
            divergence_m=divergence_m,
            progress=lambda g: tqdm(g, desc=f"sweep {space.name}", disable=None),
        )
        experiment = "basis_sweep"
    else:
        rows = evaluate_promp(space, cases, settings, n_samples=prediction["n_samples"],
                              seed=prediction["seed"], divergence_m=divergence_m)  # fmt: skip
    return with_keys(rows, experiment=experiment, space=space.name, method="promp", run=run,
                     epochs=epochs)  # fmt: skip


def pictures_table(
    pictures: Sequence[tuple[str, str, Sequence[tuple[str, Space]]]],
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    config: Mapping[str, Any],
) -> pd.DataFrame:
    """The prediction pictures ``(figure id, action, [(label, space), ...])`` of one test
    sample per action (:func:`choose_sample` with ``config["sample_seed"]``), observed for
    the fraction ``config["observed"]`` (:func:`picture_rows`)."""
    from .tables import trajectory_tensor

    ids, tensor = trajectory_tensor(trajectories)
    demos = {batch.action: d for d, batch in action_batches(ids, tensor, split)}
    (k,) = observed_frames([config["observed"]], tensor.shape[1])
    parts = []
    for figure_id, action, variants in pictures:
        if action not in demos:
            raise ValueError(f"figure {figure_id}: action {action} has no trajectories")
        sample_id = choose_sample(split, action, config["sample_seed"])
        parts.append(picture_rows(figure_id, variants, demos[action], sample_id,
                                  tensor[ids.index(sample_id)], PrompSettings(**promp), k,
                                  action=action, repeats=config["repeats"]))  # fmt: skip
    return pd.concat(parts, ignore_index=True)


def baseline_table(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    prediction: Mapping[str, Any],
    learned: Mapping[str, Any],
    *,
    run: Mapping[str, Any] | None = None,
    epochs: int | None = None,
) -> pd.DataFrame:
    """The baselines' rows of one space (``aepromp predict-baselines``, experiment "main"):
    the velocity baselines and the ``learned`` ones (method -> trained model), keyed by
    :func:`with_keys`."""
    from .tables import trajectory_tensor

    ids, tensor = trajectory_tensor(trajectories)
    cases = encode_cases(space, ids, tensor, split, prediction["observed"])
    predictors = {**VELOCITY_BASELINES}
    predictors.update(
        {method: partial(learned_predictor, model) for method, model in learned.items()}
    )
    parts = [
        with_keys(
            evaluate_predictor(space, cases, predictor, divergence_m=prediction["divergence_m"]),
            experiment="main", space=space.name, method=method, run=run, epochs=epochs,
        )
        for method, predictor in predictors.items()
    ]  # fmt: skip
    return pd.concat(parts, ignore_index=True)
