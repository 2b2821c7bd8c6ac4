"""The prediction pictures of thesis figures 4.14-4.17: one test sample per action, its
ground truth and the ProMP's posterior-mean prediction in several spaces, as pose strips,
with the radius of the 95 % band around the hand joints (ours: the ``model`` variant of
:mod:`aepromp.prediction.uncertainty`, its noise chosen on the calibration performers).

Which strips a picture has (its spaces, labels and autoencoder runs) is experiment design
(:func:`aepromp.grid.picture_runs`); the rule passes them as
:class:`aepromp.arguments.Strip` records.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ..arguments import Strip
from ..frames import trajectory_tensor
from ..skeleton import JOINT_NAMES
from ..spaces import PrompSettings, Space, load_space
from ..stopwatch import median_seconds
from ..tables import BAND_JOINTS, COORD_COLUMNS, PREDICTION_PICTURES
from .calibration import central_half_width
from .cases import Batch, Case, action_batches, observed_frames
from .experiments import Uncertainty, promp_uncertainty
from .predictors import primitive_predictor
from .protocol import frame_errors, predict
from .uncertainty import model_predictive


def choose_sample(split: pd.DataFrame, action: str, seed: int) -> str:
    """One test sample of ``action``, drawn with ``numpy.random.default_rng(seed)`` from the
    sorted test samples (the sample of the prediction pictures, thesis 4.14-4.17)."""
    ids = sorted(split.loc[(split["split"] == "test") & (split["action"] == action), "sample_id"])
    if not ids:
        raise ValueError(f"action {action} has no test sample to picture")
    return ids[int(np.random.default_rng(seed).integers(len(ids)))]


def picture_rows(
    figure_id: str,
    variants: Sequence[tuple[str, Space, Uncertainty]],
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
    per ``(label, space, uncertainty)`` of ``variants``, the posterior-mean prediction from
    its first ``k`` frames by a ProMP fitted on ``demos`` (the action's demonstrations) in
    that space, with its ``mse`` over the predicted frames, ``seconds`` (median of
    ``repeats`` single predictions, :func:`aepromp.stopwatch.median_seconds`) and the 95 %
    band radius of the hand joints (:func:`band_radius`).

    One row per strip and frame: ``figure``, ``label``, ``order`` (0: ground truth),
    ``sample_id``, ``action``, ``observed``, ``mse``, ``seconds``, ``frame``, the 75
    coordinates, ``band_<joint>`` (m; NaN for the ground truth and the observed frames).
    """
    x = trajectory[None].astype(np.float64)
    no_band = np.full((len(trajectory), len(BAND_JOINTS)), np.nan)
    strips = [("ground truth", x[0], np.nan, np.nan, no_band)]
    batch = Batch(action, [sample_id], x)
    for label, space, uncertainty in variants:
        predictor = primitive_predictor(settings.fit(space.encode(demos)), k, len(trajectory),
                                    settings.noise)  # fmt: skip
        joints = predict(space, predictor, x, k).joints
        seconds = median_seconds(lambda s=space, p=predictor: predict(s, p, x, k), warmup=1,
                                 repeats=repeats)  # fmt: skip
        radius = band_radius(space, uncertainty, demos, batch, k)
        strips.append((label, joints[0], float(frame_errors(joints, x, k).mean()), seconds,
                       radius))  # fmt: skip
    parts = []
    for order, (label, joints, mse, seconds, radius) in enumerate(strips):
        part = pd.DataFrame(joints.astype(np.float32), columns=COORD_COLUMNS)
        part.insert(0, "frame", np.arange(len(joints), dtype=np.int64))
        for j, joint in enumerate(BAND_JOINTS):
            part[f"band_{joint}"] = radius[:, j]
        meta = {"figure": figure_id, "label": label, "order": order, "sample_id": sample_id,
                "action": action, "observed": k, "mse": mse, "seconds": seconds}  # fmt: skip
        parts.append(pd.concat([pd.DataFrame([meta] * len(joints)), part], axis=1))
    return pd.concat(parts, ignore_index=True)


def band_radius(
    space: Space, uncertainty: Uncertainty, demos: np.ndarray, batch: Batch, k: int
) -> np.ndarray:
    """Per frame and joint of :data:`aepromp.tables.BAND_JOINTS`, the radius (m) of the
    central 95 % interval of the ``model`` variant (:mod:`aepromp.prediction.uncertainty`)
    given the first ``k`` frames of ``batch``'s one trajectory: ``z_0.975`` times the RMS of
    the joint's three coordinate standard deviations; NaN for the observed frames."""
    encoded = space.encode(batch.trajectories)
    case = Case(space.encode(demos), batch, encoded, {k: encoded[:, :k]}, space)
    model = uncertainty.model
    gaussian = model_predictive(space, model, model.fit(case.demos), case, k,
                                uncertainty.sampling, "picture")  # fmt: skip
    variance = np.broadcast_to(gaussian.variance, gaussian.mean.shape)[0]
    per_joint = variance.reshape(len(variance), len(JOINT_NAMES), 3).mean(axis=-1)
    index = [JOINT_NAMES.index(joint) for joint in BAND_JOINTS]
    radius = np.full((batch.trajectories.shape[1], len(BAND_JOINTS)), np.nan)
    radius[k:] = central_half_width(0.95) * np.sqrt(per_joint[:, index])
    return radius


def pictures_table(
    strips: Sequence[Strip],
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    prediction: Mapping[str, Any],
    load: Callable[[str | None, int], Space] = load_space,
    noise: Mapping[str, pd.DataFrame] | None = None,
) -> pd.DataFrame:
    """The prediction pictures of ``strips`` (grouped by figure and action in their order):
    per picture one test sample of its action (:func:`choose_sample` with the
    ``sample_seed`` of ``prediction["pictures"]``), observed for its fraction ``observed``
    (:func:`picture_rows`), each strip predicted in the space that ``load`` makes of its
    model and the pictures' ``seed`` (the seed of its decoder's random states; every model
    loaded once), its band from the noise model that the protocol chooses in that space
    (:func:`aepromp.prediction.experiments.promp_uncertainty` with ``prediction``): the
    one it chose, read from ``noise`` (the ``promp_noise`` rows of a strip's ``noise``
    table), where it has chosen one."""
    config = prediction["pictures"]
    ids, tensor = trajectory_tensor(trajectories)
    demos = {batch.action: d for d, batch in action_batches(ids, tensor, split)}
    (k,) = observed_frames([config["observed"]], tensor.shape[1])
    settings = PrompSettings(**promp)
    chosen = {strip.model: _promp_rows((noise or {})[strip.noise]) for strip in strips
              if strip.noise}  # fmt: skip
    models = dict.fromkeys(strip.model for strip in strips)
    spaces = {model: load(model, config["seed"]) for model in models}
    bands = {model: promp_uncertainty(space, ids, tensor, split, settings, prediction,
                                      chosen.get(model))[0]
             for model, space in spaces.items()}  # fmt: skip
    pictures: dict[tuple[str, str], list[tuple[str, Space, Uncertainty]]] = {}
    for strip in strips:
        pictures.setdefault((strip.figure, strip.action), []).append(
            (strip.label, spaces[strip.model], bands[strip.model])
        )
    parts = []
    for (figure_id, action), variants in pictures.items():
        if action not in demos:
            raise ValueError(f"figure {figure_id}: action {action} has no trajectories")
        sample_id = choose_sample(split, action, config["sample_seed"])
        parts.append(picture_rows(figure_id, variants, demos[action], sample_id,
                                  tensor[ids.index(sample_id)], settings, k,
                                  action=action, repeats=config["repeats"]))  # fmt: skip
    return PREDICTION_PICTURES.conform(pd.concat(parts, ignore_index=True))


def _promp_rows(choices: pd.DataFrame) -> pd.DataFrame:
    """The ProMP's candidates of a space's noise models (the pictures show the ProMP)."""
    return choices[choices["method"] == "promp"]
