"""Cross-subject train/test split and the ProMP demonstrations per action.

The NTU RGB-D cross-subject protocol (Shahroudy et al. 2016) trains on a fixed list
of performers and tests on the rest; the thesis (section 4.4) gives every ProMP 25
demonstrations of its action, drawn here from the training split with a fixed seed.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import pandas as pd

from .tables import trajectory_tensor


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
    out["split"] = out["split"].astype("string")
    return out.reset_index(drop=True)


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
