"""The prediction pictures of thesis figures 4.14-4.17: one test sample per action, its
ground truth and the ProMP's posterior-mean prediction in several spaces, as pose strips.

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
from ..spaces import PrompSettings, Space, load_space
from ..stopwatch import median_seconds
from ..tables import COORD_COLUMNS, PREDICTION_PICTURES
from .cases import action_batches, observed_frames
from .predictors import promp_predictor
from .protocol import frame_errors, predict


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
    ``repeats`` single predictions, :func:`aepromp.stopwatch.median_seconds`).

    One row per strip and frame: ``figure``, ``label``, ``order`` (0: ground truth),
    ``sample_id``, ``action``, ``observed``, ``mse``, ``seconds``, ``frame``, the 75
    coordinates.
    """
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


def pictures_table(
    strips: Sequence[Strip],
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    promp: Mapping[str, Any],
    config: Mapping[str, Any],
    load: Callable[[str | None, int], Space] = load_space,
) -> pd.DataFrame:
    """The prediction pictures of ``strips`` (grouped by figure and action in their order):
    per picture one test sample of its action (:func:`choose_sample` with
    ``config["sample_seed"]``), observed for the fraction ``config["observed"]``
    (:func:`picture_rows`), each strip predicted in the space that ``load`` makes of its
    model and ``config["seed"]`` (the seed of its decoder's random states; every model
    loaded once)."""
    ids, tensor = trajectory_tensor(trajectories)
    demos = {batch.action: d for d, batch in action_batches(ids, tensor, split)}
    (k,) = observed_frames([config["observed"]], tensor.shape[1])
    models = dict.fromkeys(strip.model for strip in strips)
    spaces = {model: load(model, config["seed"]) for model in models}
    pictures: dict[tuple[str, str], list[tuple[str, Space]]] = {}
    for strip in strips:
        pictures.setdefault((strip.figure, strip.action), []).append(
            (strip.label, spaces[strip.model])
        )
    parts = []
    for (figure_id, action), variants in pictures.items():
        if action not in demos:
            raise ValueError(f"figure {figure_id}: action {action} has no trajectories")
        sample_id = choose_sample(split, action, config["sample_seed"])
        parts.append(picture_rows(figure_id, variants, demos[action], sample_id,
                                  tensor[ids.index(sample_id)], PrompSettings(**promp), k,
                                  action=action, repeats=config["repeats"]))  # fmt: skip
    return PREDICTION_PICTURES.conform(pd.concat(parts, ignore_index=True))
