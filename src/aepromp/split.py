"""Cross-subject train/test split and the ProMP demonstrations per action.

The NTU RGB-D cross-subject protocol (Shahroudy et al. 2016) trains on a fixed list
of performers and tests on the rest; the thesis (section 4.4) gives every ProMP 25
demonstrations of its action, drawn here from the training split with a fixed seed.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable

import numpy as np
import pandas as pd

from .frames import trajectory_tensor
from .tables import SPLIT

log = logging.getLogger(__name__)


def split_aligned_samples(
    report: pd.DataFrame,
    trims: pd.DataFrame,
    train_performers: Iterable[int],
    n_promp_demos: int,
    seed: int,
) -> pd.DataFrame:
    """The split (:func:`split_samples`) of the samples that the filter kept (``report``:
    ``filter_report.parquet``) and align_trim aligned (``trims``: ``trims.parquet``); every
    kept sample that could not be aligned is left out with a logged warning that says why."""
    unaligned = trims[trims["status"] != "aligned"]
    for sample_id, status, detail in unaligned[["sample_id", "status", "detail"]].itertuples(
        index=False
    ):
        log.warning("split: %s left out, align_trim found it %s: %s", sample_id, status, detail)
    usable = set(trims.loc[trims["status"] == "aligned", "sample_id"])
    kept = report[(report["status"] == "kept") & report["sample_id"].isin(usable)]
    split = split_samples(kept, train_performers, n_promp_demos, seed)
    log.info("split: %s; %d ProMP demonstrations", split.groupby("split").size().to_dict(),
             int(split["promp_demo"].sum()))  # fmt: skip
    return split


def split_samples(
    samples: pd.DataFrame,
    train_performers: Iterable[int],
    n_promp_demos: int,
    seed: int,
) -> pd.DataFrame:
    """Assign ``split`` (train/test) and ``promp_demo`` to every sample.

    ``samples`` needs ``sample_id``, ``action`` and ``performer``, one row per sample.
    Per action, ``n_promp_demos`` training samples are drawn without replacement with
    ``numpy.random.default_rng([seed, action number])``, independent of the other actions.
    """
    train = set(int(p) for p in train_performers)
    out = samples[["sample_id", "action", "performer"]].sort_values("sample_id").copy()
    out["split"] = np.where(out["performer"].isin(train), "train", "test")
    out["promp_demo"] = False
    for action, group in out[out["split"] == "train"].groupby("action", sort=True):
        if len(group) < n_promp_demos:
            raise ValueError(
                f"config key 'split.n_promp_demos': {n_promp_demos} demonstrations requested"
                f" for action {action}, but its training split has only {len(group)} samples"
            )
        rng = np.random.default_rng([seed, int(str(action).lstrip("A"))])
        chosen = rng.choice(group.index.to_numpy(), size=n_promp_demos, replace=False)
        out.loc[chosen, "promp_demo"] = True
    missing = sorted(set(out["action"]) - set(out.loc[out["split"] == "train", "action"]))
    if missing:
        raise ValueError(
            f"config key 'split.train_performers': no training samples for action(s)"
            f" {', '.join(missing)}"
        )
    return SPLIT.conform(out.reset_index(drop=True))


def first_demonstrations(split: pd.DataFrame) -> dict[str, str]:
    """Per action (sorted), the first of its ProMP demonstrations by sample id.

    Thesis figure A.1 shows this sample of every action.
    """
    demos = split[split["promp_demo"]]
    return {
        str(action): str(min(group["sample_id"]))
        for action, group in demos.groupby("action", sort=True)
    }


def split_tensors(trajectories: pd.DataFrame, split: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """The (train, test) ``(N, T, 75)`` tensors of a trajectories table, by ``split``.

    Samples are in sample-id order; trajectories without a split row belong to neither.
    """
    ids, tensor = trajectory_tensor(trajectories)
    labels = split.set_index("sample_id")["split"].reindex(ids).to_numpy()
    return tensor[labels == "train"], tensor[labels == "test"]


def motions_by_action(
    trajectories: pd.DataFrame, split: pd.DataFrame, which: str
) -> dict[str, np.ndarray]:
    """Action -> ``(n, T, 75)`` trajectories of the split part ``which`` (``train``,
    ``test``, or ``demos``: the ProMP demonstrations), sorted by sample id."""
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
