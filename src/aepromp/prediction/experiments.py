"""The prediction experiments of thesis section 4.4 in one space: the protocol of a movement
primitive (the ProMP's posterior mean, thesis eq. 2.14, and posterior samples, eq. 2.15,
with calibration rows; the same for every primitive of :mod:`aepromp.primitives`), the
deterministic baselines and the basis sweep (thesis figure 4.7), and the tables of the
pipeline steps ``aepromp predict`` and ``aepromp predict-baselines``.

Per action, a primitive (the ProMP of :mod:`aepromp.promp`, or another one of
:mod:`aepromp.primitives`) is fitted on the action's ProMP demonstrations encoded into a
space (:mod:`aepromp.spaces`). Every test trajectory of the action is
encoded, the first ``k`` frames are observed, and a predictor continues them to ``T``
frames (:mod:`aepromp.prediction.protocol`); only the predicted frames are scored against
the true aligned skeleton.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import asdict, dataclass
from functools import partial
from typing import Any

import numpy as np
import pandas as pd
import torch
from tqdm import tqdm

from ..frames import trajectory_tensor
from ..primitives import PRIMITIVES, PrimitiveSettings, run_settings
from ..promp import ProMP
from ..spaces import JointSpace, PrompSettings, Space
from ..streams import replicate_seed, stream_seed
from .calibration import CALIBRATION_METRICS, calibration, conformal_metrics
from .cases import Case, encode_cases
from .predictors import (
    VELOCITY_BASELINES,
    Predictor,
    check_prediction_baselines,
    fitted_predictor,
    learned_predictor,
    per_length,
    primitive_predictor,
    primitive_samples,
)
from .protocol import Scores, complete, prediction_status, sample_scores, score
from .rows import (
    Rows,
    failed_rows,
    metric_rows,
    noise_choice_keys,
    replicate_run,
    score_rows,
    typed,
    with_keys,
)
from .uncertainty import (
    Gaussian,
    ModelSampling,
    NoiseGrid,
    NoiseModel,
    choose_noise,
    chosen_noise,
    decoder_variance,
    model_predictive,
    pooled_bands,
)


def evaluate_primitive(
    space: Space,
    cases: Sequence[Case],
    settings: PrimitiveSettings,
    *,
    n_samples: int,
    seed: int,
    divergence_m: float,
    fps: float,
    uncertainty: Uncertainty | None = None,
) -> pd.DataFrame:
    """The prediction protocol of the primitive of ``settings`` in ``space`` (module
    docstring) for encoded ``cases`` (:func:`encode_cases`) of ``fps`` frames per second:
    per action and number of observed frames, the posterior mean
    (``estimate`` "mean", with per-frame rows) and the mean error of ``n_samples``
    posterior samples ("sample"; none if 0).

    The samples of an action and ``k`` come from a generator seeded by ``(seed, action,
    k)`` (:func:`stream_seed`), so they do not depend on the other actions or fractions.

    Calibration rows (``estimate`` "predictive", :data:`CALIBRATION_METRICS`) judge the
    predictive distribution: in joint space the posterior's Gaussian of every predicted
    coordinate, in a latent space the Gaussian of the ``n_samples`` decoded samples (mean and
    variance per coordinate; none without samples): the variant "raw". With ``uncertainty``
    also the variants "model" and "conformal" (:mod:`aepromp.prediction.uncertainty`).
    """
    latent = not isinstance(space, JointSpace)
    parts = []
    for case in cases:
        batch, n_frames = case.batch, case.batch.trajectories.shape[1]
        truth = batch.trajectories
        promp = settings.fit(case.demos)
        for k, observed in case.observed.items():
            predicted = primitive_predictor(promp, k, n_frames, settings.noise)(observed)
            prediction = complete(case.space, observed, predicted, truth[:, :k])
            scores = score(prediction, truth, case.truth, k, divergence_m, fps)
            parts += score_rows(batch, k, "mean", settings, scores, latent_metric=latent)
            if not latent:  # the joint-space posterior gives each coordinate a variance
                posterior = promp.condition(observed, noise=settings.noise, T=n_frames)
                variance = posterior.variance(n_frames).numpy()[None, k:]
                metrics = calibration(prediction.joints[:, k:], variance, truth[:, k:],
                                      scores.status)  # fmt: skip
                parts += (metric_rows(batch, k, "predictive", settings, metrics,
                                         scores.status, "raw"))  # fmt: skip
            if not n_samples:
                continue
            sampled, decoded = _sampled(space, promp, case, k, settings.noise,
                                        Sampling(n_samples, seed, divergence_m, fps))  # fmt: skip
            parts += (score_rows(batch, k, "sample", settings, sampled, latent_metric=latent,
                                    per_frame=False))  # fmt: skip
            if latent:  # an AE-ProMP's predictive distribution: its decoded samples
                decoded = decoded[:, :, k:]
                metrics = calibration(decoded.mean(axis=1), decoded.var(axis=1, ddof=1),
                                      truth[:, k:], sampled.status)  # fmt: skip
                parts += (metric_rows(batch, k, "predictive", settings, metrics,
                                         sampled.status, "raw"))  # fmt: skip
    if uncertainty is not None:
        model = uncertainty.model
        promps = {case.batch.action: model.fit(case.demos) for case in cases}
        parts += _variant_rows(cases, uncertainty, model.settings, partial(
            _promp_predictive, space, model, promps, uncertainty.sampling))  # fmt: skip
    return typed(parts)


@dataclass(frozen=True)
class Uncertainty:
    """What the "model" and "conformal" variants need (:mod:`aepromp.prediction.uncertainty`):
    the encoded calibration ``cases``, the chosen noise ``model`` (None for a method without
    a predictive distribution) and how a latent space's model variant is drawn."""

    cases: list[Case]
    model: NoiseModel | None
    sampling: ModelSampling | None


def _promp_predictive(
    space: Space, model: NoiseModel, promps: Mapping[str, Any], sampling: ModelSampling,
    case: Case, k: int, part: str,
) -> Gaussian:  # fmt: skip
    promp = promps[case.batch.action]
    return model_predictive(space, model, promp, case, k, sampling, part)


def _variant_rows(
    cases: Sequence[Case],
    uncertainty: Uncertainty,
    settings: PrimitiveSettings | None,
    predictive: Callable[[Case, int, str], Gaussian],
) -> list[Rows]:
    """Per observed fraction: split-conformal bands from the calibration cases' predictions
    (pooled over actions) and, on the test ``cases``, the rows of the "model" variant (with a
    noise model) and of the "conformal" one (status :data:`UNCALIBRATED` without any ok
    calibration prediction)."""
    parts = []
    for k in cases[0].observed:
        calibrated = [predictive(case, k, "calibration") for case in uncertainty.cases]
        bands = pooled_bands(calibrated, [c.batch.trajectories[:, k:] for c in uncertainty.cases])
        for case in cases:
            gaussian, truth = predictive(case, k, "test"), case.batch.trajectories[:, k:]
            if uncertainty.model is not None:
                metrics = calibration(gaussian.mean, gaussian.variance, truth, gaussian.status)
                parts += (metric_rows(case.batch, k, "predictive", settings, metrics,
                                         gaussian.status, "model"))  # fmt: skip
            status = gaussian.status if bands is not None else np.full_like(
                gaussian.status, UNCALIBRATED, dtype=object)  # fmt: skip
            metrics = (dict.fromkeys(CALIBRATION_METRICS, np.full(len(status), np.nan))
                       if bands is None else conformal_metrics(
                           bands, gaussian.mean, gaussian.scale, truth, status))  # fmt: skip
            parts += (metric_rows(case.batch, k, "predictive", settings, metrics, status,
                                     "conformal"))  # fmt: skip
    return parts


#: The status of conformal rows when no calibration prediction of their method is ok.
UNCALIBRATED = "uncalibrated: no calibration prediction is ok"


@dataclass(frozen=True)
class Sampling:
    """Prediction by sampling (thesis section 4.4: condition the ProMP on the first frames,
    then sample from it): ``n_samples`` posterior draws per trajectory from generators
    seeded by ``seed``, scored with the divergence bound ``divergence_m`` at ``fps`` frames
    per second."""

    n_samples: int
    seed: int
    divergence_m: float
    fps: float


def _sampled(
    space: Space, promp: Any, case: Case, k: int, noise: float, sampling: Sampling
) -> tuple[Scores, np.ndarray]:
    """The mean errors of ``sampling.n_samples`` posterior draws given the first ``k``
    frames of ``case`` (:func:`sample_scores`), and the decoded draws. The generator is
    seeded by ``(seed, action, k)`` (:func:`stream_seed`): the same draws of the standard
    normal for every setting of a sweep."""
    batch = case.batch
    generator = torch.Generator().manual_seed(stream_seed(sampling.seed, int(batch.action[1:]), k))
    draws = primitive_samples(promp, case.observed[k], batch.trajectories.shape[1], noise,
                          sampling.n_samples, generator)  # fmt: skip
    return sample_scores(case.space, case.observed[k], draws, batch.trajectories, case.truth,
                         sampling.divergence_m, sampling.fps)  # fmt: skip


def evaluate_predictor(
    space: Space,
    cases: Sequence[Case],
    predictor: Callable[[Case], Predictor],
    *,
    divergence_m: float,
    fps: float,
    uncertainty: Uncertainty | None = None,
    settings: PrimitiveSettings | None = None,
) -> pd.DataFrame:
    """The protocol for a deterministic ``predictor`` (built per case: a baseline per
    trajectory length, a deterministic primitive of ``settings`` fitted on the case's
    demonstrations) on cases of ``fps`` frames per second: the ``mean`` estimate with
    per-frame rows, and calibration rows that say it has no
    predictive distribution (variant "raw": NaN values, status "deterministic"); with
    ``uncertainty`` the split-conformal variant's rows (scores not normalised)."""
    latent = not isinstance(space, JointSpace)
    parts, tested = [], {}
    for case in cases:
        batch = case.batch
        predict_frames = predictor(case)
        for k, observed in case.observed.items():
            prediction = complete(case.space, observed, predict_frames(observed),
                                  batch.trajectories[:, :k])  # fmt: skip
            scores = score(prediction, batch.trajectories, case.truth, k, divergence_m, fps)
            tested[batch.action, k] = Gaussian(prediction.joints[:, k:], np.ones(1), scores.status)
            parts += score_rows(batch, k, "mean", settings, scores, latent_metric=latent)
            none = np.full(len(batch.sample_ids), np.nan)
            status = np.full(len(batch.sample_ids), "deterministic")
            parts += (metric_rows(batch, k, "predictive", settings,
                                     dict.fromkeys(CALIBRATION_METRICS, none), status,
                                     "raw"))  # fmt: skip
    if uncertainty is not None:
        parts += _variant_rows(cases, uncertainty, settings, partial(
            _point_predictive, space, predictor, divergence_m, tested))  # fmt: skip
    return typed(parts)


def _point_predictive(
    space: Space, predictor: Callable[[Case], Predictor], divergence_m: float,
    tested: Mapping[tuple[str, int], Gaussian], case: Case, k: int, part: str,
) -> Gaussian:  # fmt: skip
    """A deterministic prediction as a "Gaussian" of unit scale (its conformal scores are
    the absolute errors); the test predictions are those already scored (``tested``, by
    action and ``k``), the calibration ones are predicted here."""
    if part == "test":
        return tested[case.batch.action, k]
    observed, seen = case.observed[k], case.batch.trajectories[:, :k]
    joints = complete(case.space, observed, predictor(case)(observed), seen).joints
    return Gaussian(joints[:, k:], np.ones(1), prediction_status(joints, divergence_m))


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
    sampling: Sampling,
    *,
    progress: Callable[[Sequence[PrompSettings]], Iterator[PrompSettings]] = iter,
) -> pd.DataFrame:
    """The basis sweep (thesis figure 4.7): per setting of ``grid`` on encoded ``cases``
    the posterior mean (``estimate`` "mean") and, with ``sampling.n_samples``, the mean
    error of posterior samples ("sample", the thesis' estimate); per trajectory and
    estimate one row per metric, no per-frame rows. A setting whose ProMP cannot be fitted,
    conditioned or sampled gives rows with status "failed: <error>" instead of stopping
    the sweep."""
    latent = not isinstance(space, JointSpace)
    estimates = ("mean", "sample") if sampling.n_samples else ("mean",)
    parts = []
    for settings in progress(grid):
        for case in cases:
            try:
                promp = settings.fit(case.demos)
            except ValueError as error:
                parts += [row for k in case.observed for estimate in estimates
                          for row in failed_rows(case.batch, k, settings, error, estimate,
                                                 latent_metric=latent)]  # fmt: skip
                continue
            for k in case.observed:
                for estimate in estimates:
                    parts += _sweep_rows(space, promp, case, k, settings, estimate, sampling)
    return typed(parts)


def _sweep_rows(
    space: Space,
    promp: ProMP,
    case: Case,
    k: int,
    settings: PrompSettings,
    estimate: str,
    sampling: Sampling,
) -> list[Rows]:
    """The rows of one setting, case, ``k`` and ``estimate`` of the sweep (its status
    "failed: <error>" if the conditioning or sampling raises)."""
    latent = not isinstance(space, JointSpace)
    batch, observed = case.batch, case.observed[k]
    try:
        with np.errstate(all="ignore"):
            if estimate == "sample":
                scores, _ = _sampled(space, promp, case, k, settings.noise, sampling)
            else:
                n_frames = batch.trajectories.shape[1]
                predicted = primitive_predictor(promp, k, n_frames, settings.noise)(observed)
                prediction = complete(case.space, observed, predicted, batch.trajectories[:, :k])
                scores = score(prediction, batch.trajectories, case.truth, k,
                               sampling.divergence_m, sampling.fps)  # fmt: skip
    except ValueError as error:
        return failed_rows(batch, k, settings, error, estimate, latent_metric=latent)
    return score_rows(batch, k, estimate, settings, scores, latent_metric=latent,
                      per_frame=False, jumps=False)  # fmt: skip


def prediction_table(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    prediction: Mapping[str, Any],
    *,
    fps: float,
    primitives: Mapping[str, Any] | None = None,
    sweep: bool = False,
    calibrate: bool = False,
    experiment: str | None = None,
    run: Mapping[str, Any] | None = None,
    epochs: int | None = None,
    replicate: int | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """The per-trajectory rows of one space (``aepromp predict``): the protocol of every
    primitive of ``primitives["run"]`` (the ``primitives`` config section; None: the ProMP
    alone) with its settings (the ``promp`` section, or its own of ``primitives``) and the
    ``prediction`` config section on trajectories of ``fps`` frames per second, or with
    ``sweep`` the ProMP's basis sweep of
    ``prediction.sweep`` (experiment "basis_sweep"), keyed by :func:`with_keys` with the
    primitive as ``method``; and each primitive's choice of the noise model on the
    calibration trajectories with ``calibrate``
    (:func:`aepromp.prediction.uncertainty.choose_noise`, keyed like the rows; None without,
    for the sweep and for a latent space with fewer than 2 posterior samples).

    ``split`` holds the demonstrations of ``replicate`` (the run's seed, or the joint
    space's replicate, its rows' ``seed``), whose posterior samples draw from streams of
    their own (:func:`aepromp.streams.replicate_seed`)."""
    ids, tensor = trajectory_tensor(trajectories)
    cases = encode_cases(space, ids, tensor, split, prediction["observed"])
    divergence_m = prediction["divergence_m"]
    prediction = replicate_prediction(prediction, replicate)
    keys = {"space": space.name, "run": replicate_run(run, replicate), "epochs": epochs}
    if sweep:
        grid = sweep_settings(PrompSettings(**promp), prediction["sweep"])
        sampling = Sampling(prediction["sweep"]["n_samples"], prediction["seed"], divergence_m,
                            fps)  # fmt: skip
        rows = sweep_promp(space, cases, grid, sampling,
                           progress=lambda g: tqdm(g, desc=f"sweep {space.name}",
                                                   disable=None))  # fmt: skip
        return with_keys(rows, experiment="basis_sweep", method="promp", **keys), None
    # the calibration cases, and the decoder's error on them, once for every primitive
    calibration = None if not calibrate else encode_cases(
        space, ids, tensor, split, prediction["observed"], part="calibration")  # fmt: skip
    sampled = calibrate and (isinstance(space, JointSpace) or prediction["n_samples"] >= 2)
    decoder = decoder_variance(calibration) if sampled else None
    parts, noise = [], []
    for primitive, settings in run_settings(promp, primitives).items():
        if not PRIMITIVES[primitive].probabilistic:  # conformal bands, like the baselines'
            uncertainty = None if calibration is None else Uncertainty(calibration, None, None)
            rows = evaluate_predictor(space, cases, fitted_predictor(settings),
                                      divergence_m=divergence_m, fps=fps,
                                      uncertainty=uncertainty, settings=settings)  # fmt: skip
            parts.append(with_keys(rows, experiment=experiment, method=primitive, **keys))
            continue
        uncertainty = None
        if sampled:
            uncertainty, choices = noise_uncertainty(calibration, decoder, settings, prediction)
            noise.append(noise_choice_keys(choices, method=primitive, **keys))
        rows = evaluate_primitive(space, cases, settings, n_samples=prediction["n_samples"],
                                  seed=prediction["seed"], divergence_m=divergence_m,
                                  fps=fps, uncertainty=uncertainty)  # fmt: skip
        parts.append(with_keys(rows, experiment=experiment, method=primitive, **keys))
    choices = pd.concat(noise, ignore_index=True) if noise else None
    return pd.concat(parts, ignore_index=True), choices


def replicate_prediction(prediction: Mapping[str, Any], replicate: int | None) -> dict[str, Any]:
    """The ``prediction`` config section with the seed of its posterior samples in
    ``replicate`` (:func:`aepromp.streams.replicate_seed`)."""
    return {**prediction, "seed": replicate_seed(prediction["seed"], replicate)}


def promp_uncertainty(
    space: Space, ids: list[str], tensor: np.ndarray, split: pd.DataFrame,
    settings: PrimitiveSettings, prediction: Mapping[str, Any],
    chosen: pd.DataFrame | None = None,
) -> tuple[Uncertainty, pd.DataFrame]:  # fmt: skip
    """:func:`noise_uncertainty` on the calibration cases of ``space``, encoded here."""
    cases = encode_cases(space, ids, tensor, split, prediction["observed"], part="calibration")
    return noise_uncertainty(cases, decoder_variance(cases), settings, prediction, chosen)


def noise_uncertainty(
    cases: list[Case], decoder: np.ndarray, settings: PrimitiveSettings,
    prediction: Mapping[str, Any], chosen: pd.DataFrame | None = None,
) -> tuple[Uncertainty, pd.DataFrame]:  # fmt: skip
    """The calibration ``cases`` with the decoder's error variance on them (``decoder``,
    :func:`~aepromp.prediction.uncertainty.decoder_variance`), the noise model chosen on
    them for the observed fractions of ``prediction`` (or the one of the table ``chosen``,
    the candidates that :func:`~aepromp.prediction.uncertainty.choose_noise` gave in this
    space before) and how its latent-space distribution is sampled."""
    if chosen is None:
        grid = NoiseGrid(**{key: tuple(values) for key, values in
                            prediction["calibration"].items()})  # fmt: skip
        model, choices = choose_noise(cases, settings, grid)
    else:
        model, choices = chosen_noise(chosen, settings), chosen
    sampling = ModelSampling(prediction["n_samples"], prediction["seed"],
                             prediction["divergence_m"], decoder)  # fmt: skip
    return Uncertainty(cases, model, sampling), choices


def baseline_table(
    space: Space,
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    prediction: Mapping[str, Any],
    learned: Mapping[str, Any],
    *,
    fps: float,
    run: Mapping[str, Any] | None = None,
    epochs: int | None = None,
) -> pd.DataFrame:
    """The baselines' rows of one space (``aepromp predict-baselines``, experiment "main"):
    the velocity baselines and the ``learned`` ones (method -> trained model, of
    :data:`aepromp.models.registry.PREDICTION_BASELINES`), keyed by :func:`with_keys`, with
    their split-conformal intervals from the calibration cases."""
    check_prediction_baselines(learned)
    ids, tensor = trajectory_tensor(trajectories)
    fractions = prediction["observed"]
    cases = encode_cases(space, ids, tensor, split, fractions)
    calibration = encode_cases(space, ids, tensor, split, fractions, part="calibration")
    uncertainty = Uncertainty(calibration, None, None)
    predictors = {method: per_length(build) for method, build in VELOCITY_BASELINES.items()}
    predictors.update(
        {method: per_length(partial(learned_predictor, model)) for method, model in learned.items()}
    )
    parts = [
        with_keys(
            evaluate_predictor(space, cases, predictor, divergence_m=prediction["divergence_m"],
                               fps=fps, uncertainty=uncertainty),
            experiment="main", space=space.name, method=method, run=run, epochs=epochs,
        )
        for method, predictor in predictors.items()
    ]  # fmt: skip
    return pd.concat(parts, ignore_index=True)
