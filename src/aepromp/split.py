"""Cross-subject train/test split, the baselines' validation performers and the ProMP
demonstrations per action.

The NTU RGB-D cross-subject protocol (Shahroudy et al. 2016) trains on a fixed list
of performers and tests on the rest. A few training performers (``validation``) are held
out for the early stopping of the learned baselines (not in the thesis: section 4.4.4 gives
no training budget; the design's "equal effort" trains them to convergence on a validation
set of training performers, never the test split); the same performers are the
calibration set of the predictive distributions (:mod:`aepromp.prediction.uncertainty`).
The autoencoders use the whole training split. The thesis (section 4.4) gives every ProMP 25
demonstrations of its action, drawn here with a fixed seed from the training split without
the validation performers, so that calibration and demonstrations never share a performer.
Every replicate (an autoencoder seed, :func:`replicate_split`) draws its own demonstrations
from the same performers, so that the spread over seeds covers the choice of demonstrations
(not in the thesis, which draws one set).
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np
import pandas as pd

from .frames import trajectory_tensor
from .ntu.records import SampleName
from .streams import stream_seed
from .tables import SPLIT

log = logging.getLogger(__name__)

#: The columns that name a recording (one performance, seen by every camera of its setup).
RECORDING = ["setup", "performer", "replication", "action"]


def split_aligned_samples(
    report: pd.DataFrame,
    trims: pd.DataFrame,
    train_performers: Iterable[int],
    validation_performers: Iterable[int],
    n_promp_demos: int,
    seed: int,
) -> pd.DataFrame:
    """The split (:func:`split_samples`) of the samples that the filter kept (``report``:
    ``filter_report.parquet``, with its ``setup`` and ``replication`` columns) and
    align_trim aligned (``trims``: ``trims.parquet``); every kept sample that could not be
    aligned is left out with a logged warning that says why."""
    unaligned = trims[trims["status"] != "aligned"]
    for sample_id, status, detail in unaligned[["sample_id", "status", "detail"]].itertuples(
        index=False
    ):
        log.warning("split: %s left out, align_trim found it %s: %s", sample_id, status, detail)
    usable = set(trims.loc[trims["status"] == "aligned", "sample_id"])
    kept = report[(report["status"] == "kept") & report["sample_id"].isin(usable)]
    split = split_samples(kept, train_performers, validation_performers, n_promp_demos, seed)
    log.info("split: %s; %d validation samples; %d ProMP demonstrations",
             split.groupby("split").size().to_dict(), int(split["validation"].sum()),
             int(split["promp_demo"].sum()))  # fmt: skip
    return split


def split_samples(
    samples: pd.DataFrame,
    train_performers: Iterable[int],
    validation_performers: Iterable[int],
    n_promp_demos: int,
    seed: int,
) -> pd.DataFrame:
    """Assign ``split`` (train/test), ``validation`` and ``promp_demo`` to every sample.

    ``samples`` needs ``sample_id``, ``setup``, ``performer``, ``replication`` and
    ``action``, one row per sample (a camera view of a recording, :data:`RECORDING`).
    ``validation`` marks the training samples of ``validation_performers`` (a subset of the
    training performers; their split stays ``train``). Per action, ``n_promp_demos``
    recordings of the other training performers are drawn without replacement with
    ``numpy.random.default_rng([seed, action number])``, independent of the other actions,
    and then one camera view of each: the thesis (4.4) says 25 demonstrations; that they
    are distinct performances is our choice (not in the thesis: after alignment the views
    of one recording are near copies, so two of them would add one performance twice).
    """
    train = set(int(p) for p in train_performers)
    held_out = _validation_set(train, validation_performers)
    out = samples[["sample_id", *RECORDING]].sort_values("sample_id").reset_index(drop=True)
    out["split"] = np.where(out["performer"].isin(train), "train", "test")
    out["validation"] = out["performer"].isin(held_out)
    missing = sorted(set(out["action"]) - set(out.loc[_demonstrators(out), "action"]))
    if missing:
        raise ValueError(
            f"config key 'split.train_performers': no training samples outside"
            f" split.validation_performers for action(s) {', '.join(missing)}"
        )
    counts = dict.fromkeys(sorted(set(out["action"])), n_promp_demos)
    out["promp_demo"] = _drawn_demonstrations(out, counts, lambda action: [seed, action])
    return SPLIT.conform(out[list(SPLIT.columns)])


def replicate_split(split: pd.DataFrame, split_seed: int, replicate: int) -> pd.DataFrame:
    """``split`` with the ProMP demonstrations of replicate ``replicate`` (an autoencoder
    seed): per action as many as ``split`` has, drawn like :func:`split_samples` from the
    same recordings (the training split without the validation performers; a recording's
    setup and replication read from its NTU sample name), with
    ``numpy.random.default_rng(stream_seed(split_seed, "demonstrations", replicate,
    action number))``; train, test and validation stay as they are."""
    counts = split[split["promp_demo"]].groupby("action").size().to_dict()
    if not counts:
        raise ValueError("the split has no ProMP demonstrations to draw again")
    out = split.sort_values("sample_id").reset_index(drop=True)
    names = [SampleName.parse(str(sample_id)) for sample_id in out["sample_id"]]
    out["setup"] = [name.setup for name in names]
    out["replication"] = [name.replication for name in names]
    out["promp_demo"] = _drawn_demonstrations(
        out, counts, lambda action: stream_seed(split_seed, "demonstrations", replicate, action)
    )
    return SPLIT.conform(out[list(SPLIT.columns)])


def _demonstrators(samples: pd.DataFrame) -> pd.Series:
    """The samples a ProMP demonstration may be: training split, not a validation performer."""
    return (samples["split"] == "train") & ~samples["validation"]


def _drawn_demonstrations(
    samples: pd.DataFrame, counts: dict[str, int], entropy: Callable[[int], Any]
) -> np.ndarray:
    """The ``promp_demo`` column of ``samples`` (sorted by sample id, a default index): per
    action of ``counts`` that many demonstrations (:func:`_demonstrations`), drawn with
    ``numpy.random.default_rng(entropy(action number))``."""
    chosen = np.zeros(len(samples), dtype=bool)
    demonstrators = samples[_demonstrators(samples)]
    for action, group in demonstrators.groupby("action", sort=True):
        if str(action) in counts:
            rng = np.random.default_rng(entropy(int(str(action).lstrip("A"))))
            chosen[_demonstrations(group, counts[str(action)], rng, str(action))] = True
    return chosen


def _validation_set(train: set[int], validation_performers: Iterable[int]) -> set[int]:
    """The validation performers, if they are training performers and leave some out."""
    held_out = set(int(p) for p in validation_performers)
    if not held_out <= train:
        raise ValueError(
            f"config key 'split.validation_performers': performer(s)"
            f" {sorted(held_out - train)} are not training performers (split.train_performers)"
        )
    if held_out == train:
        raise ValueError(
            "config key 'split.validation_performers': holds every training performer, which"
            " leaves the baselines nothing to train on"
        )
    return held_out


def _demonstrations(
    group: pd.DataFrame, n: int, rng: np.random.Generator, action: str
) -> np.ndarray:
    """Index labels of ``n`` training samples of ``action`` (``group``, sorted by sample
    id): ``n`` distinct recordings, then one view of each, all from the stream ``rng``."""
    views = [rows.index.to_numpy() for _, rows in group.groupby(RECORDING, dropna=False)]
    if len(views) < n:
        raise ValueError(
            f"config key 'split.n_promp_demos': {n} demonstrations requested for action"
            f" {action}, but its training split has only {len(views)} recordings outside"
            " split.validation_performers"
            f" ({len(group)} samples; a demonstration is one view of a distinct recording)"
        )
    chosen = rng.choice(len(views), size=n, replace=False)
    return np.array([rng.choice(views[i]) for i in sorted(chosen)])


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


def baseline_tensors(
    trajectories: pd.DataFrame, split: pd.DataFrame
) -> tuple[np.ndarray, np.ndarray]:
    """The (fit, validation) ``(N, T, 75)`` tensors of the learned baselines: the training
    split without, and only, its ``validation`` samples (sample-id order)."""
    fit, validation, _, _ = baseline_sets(trajectories, split)
    return fit, validation


def baseline_sets(
    trajectories: pd.DataFrame, split: pd.DataFrame
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """:func:`baseline_tensors` and the action ids of their trajectories (in the same
    order): (fit, validation, fit actions ``(N,)``, validation actions ``(M,)``)."""
    ids, tensor = trajectory_tensor(trajectories)
    rows = split.set_index("sample_id").reindex(ids)
    train = (rows["split"] == "train").to_numpy()
    held_out = rows["validation"].eq(True).to_numpy()
    if not (train & held_out).any():
        raise ValueError("config key 'split.validation_performers': no trajectories of them")
    fit, validation = train & ~held_out, train & held_out
    actions = rows["action"].astype(str).to_numpy()
    return tensor[fit], tensor[validation], actions[fit], actions[validation]


def motions_by_action(
    trajectories: pd.DataFrame, split: pd.DataFrame, which: str
) -> dict[str, np.ndarray]:
    """Action -> ``(n, T, 75)`` trajectories of the split part ``which`` (``train``,
    ``test``, ``demos``: the ProMP demonstrations, ``fit``: training samples outside the
    validation performers, ``validation``: theirs), sorted by sample id."""
    ids, tensor = trajectory_tensor(trajectories)
    position = {sample_id: i for i, sample_id in enumerate(ids)}
    rows = split[split["sample_id"].isin(position)]
    chosen = _part(rows, which)
    out = {}
    for action, group in rows[chosen].groupby("action", sort=True):
        out[str(action)] = tensor[[position[s] for s in sorted(group["sample_id"])]]
    if not out:
        raise ValueError(f"no {which} trajectories in the split")
    return out


def _part(rows: pd.DataFrame, which: str) -> pd.Series:
    """The rows of ``split`` in the part ``which`` (:func:`motions_by_action`)."""
    parts = {
        "train": lambda: rows["split"] == "train",
        "test": lambda: rows["split"] == "test",
        "demos": lambda: rows["promp_demo"],
        "fit": lambda: _demonstrators(rows),
        "validation": lambda: (rows["split"] == "train") & rows["validation"],
    }
    if which not in parts:
        raise ValueError(f"unknown split part {which!r}; expected one of {', '.join(parts)}")
    return parts[which]()


def performer_halves(split: pd.DataFrame, seed: int) -> tuple[frozenset[int], frozenset[int]]:
    """The test performers in two random halves of (as nearly as possible) equal size,
    drawn with ``seed``: the ``real`` reference of generated motion (one half is measured
    against the other, as every generator is). Performer-disjoint, so that no recording of
    one half is a view of a recording of the other."""
    performers = np.sort(split.loc[split["split"] == "test", "performer"].dropna().unique())
    if len(performers) < 2:
        raise ValueError(f"the split has {len(performers)} test performer(s); halves need 2")
    order = np.random.default_rng(seed).permutation(performers.astype(np.int64))
    half = len(order) // 2
    return frozenset(order[:half].tolist()), frozenset(order[half:].tolist())
