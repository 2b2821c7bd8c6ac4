"""The data of the prediction protocol: per action its ProMP demonstrations and its test
trajectories (thesis section 4.4: 25 demonstrations per action, the test split of the
cross-subject protocol), encoded in a space for the observed fractions."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..spaces import Space, for_action


@dataclass(frozen=True)
class Batch:
    """The test trajectories of one action: ``sample_ids``, ``trajectories`` ``(B, T, 75)``."""

    action: str
    sample_ids: list[str]
    trajectories: np.ndarray


#: The trajectories a batch can hold: the test split, or the calibration set (the training
#: split's validation performers, never demonstrations: performer-disjoint from both).
PARTS = ("test", "calibration")


def _part(group: pd.DataFrame, part: str) -> pd.Series:
    if part == "test":
        return group["split"] == "test"
    if part == "calibration":
        return (group["split"] == "train") & group["validation"] & ~group["promp_demo"]
    raise ValueError(f"part must be one of {PARTS}, got {part!r}")


def action_batches(
    sample_ids: Sequence[str], trajectories: np.ndarray, split: pd.DataFrame, part: str = "test"
) -> Iterator[tuple[np.ndarray, Batch]]:
    """Per action (sorted): its ProMP demonstrations ``(N, T, 75)`` and the batch of its
    ``part`` (:data:`PARTS`) of the split.

    ``trajectories[i]`` belongs to ``sample_ids[i]``; ``split`` has ``sample_id``,
    ``action``, ``split``, ``validation`` and ``promp_demo`` (``split.parquet``).
    """
    position = {sample_id: i for i, sample_id in enumerate(sample_ids)}
    rows = split[split["sample_id"].isin(position)]
    for action, group in rows.groupby("action", sort=True):
        demos = sorted(group.loc[group["promp_demo"], "sample_id"])
        test = sorted(group.loc[_part(group, part), "sample_id"])
        if len(demos) < 2 or not test:
            raise ValueError(
                f"action {action}: expected >= 2 ProMP demonstrations and >= 1 {part}"
                f" trajectory, got {len(demos)} and {len(test)}"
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
    the batch's encoding ``truth`` ``(B, T, D)``, per number of observed frames ``k`` the
    encoding of only those frames ``(B, k, D)``, and the ``space`` that encoded them and
    decodes the action's predictions (:func:`aepromp.spaces.for_action`: the action's own
    for a model of one autoencoder per action)."""

    demos: np.ndarray
    batch: Batch
    truth: np.ndarray
    observed: dict[int, np.ndarray]
    space: Space


def encode_cases(
    space: Space,
    sample_ids: Sequence[str],
    trajectories: np.ndarray,
    split: pd.DataFrame,
    fractions: Sequence[float],
    part: str = "test",
) -> list[Case]:
    """Every action of ``split`` encoded in ``space`` for the observed ``fractions``: its
    demonstrations and its ``part`` (:data:`PARTS`)."""
    cases = []
    for demos, batch in action_batches(sample_ids, trajectories, split, part):
        ks = observed_frames(fractions, batch.trajectories.shape[1])
        own = for_action(space, batch.action)
        observed = {k: own.encode(batch.trajectories[:, :k]) for k in ks}
        truth = own.encode(batch.trajectories)
        cases.append(Case(own.encode(demos), batch, truth, observed, own))
    return cases
