"""The 2-dimensional latent trajectories of thesis figures 4.6, A.2 and A.3: test samples of
each action encoded by the autoencoders trained with a latent dimension of 2 (the encoding
itself is :func:`aepromp.spaces.encode`)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from .actions import ACTION_NAMES
from .frames import trajectory_tensor
from .models.autoencoders import Autoencoder
from .spaces import encode
from .tables import AE_LATENT2D


def held_out_samples(split: pd.DataFrame, action: str, limit: int | None = None) -> list[str]:
    """The sorted test-split sample ids of ``action`` (the first ``limit`` of them)."""
    rows = split[(split["split"] == "test") & (split["action"] == action)]
    return sorted(rows["sample_id"])[:limit]


def latent2d_table(
    models: Sequence[Autoencoder],
    trajectories: pd.DataFrame,
    split: pd.DataFrame,
    actions: Sequence[str],
    n_trajectories: int,
) -> pd.DataFrame:
    """2-dimensional latent trajectories of test samples (thesis figures 4.6, A.2, A.3).

    For every action of ``actions`` its first ``n_trajectories`` test samples (sorted by
    id; ``trajectories``: the trajectories table) are encoded by every model of ``models``
    (one latent-2 model per architecture). Columns: :data:`aepromp.tables.AE_LATENT2D`.
    """
    names = [model.config.model for model in models]
    if len(set(names)) != len(names):
        raise ValueError(f"expected one latent-2 model per architecture, got {sorted(names)}")
    wrong = [m.config.model for m in models if m.config.latent != 2]
    if wrong:
        raise ValueError(f"expected latent-2 models, got other latent sizes for {wrong}")
    sample_ids, tensor = trajectory_tensor(trajectories)
    position = {sample_id: i for i, sample_id in enumerate(sample_ids)}
    parts = []
    for action in actions:
        chosen = held_out_samples(split, action, n_trajectories)
        if not chosen:
            continue
        batch = tensor[[position[sample_id] for sample_id in chosen]]
        for model in models:
            z = encode(model, batch)
            n, n_frames, _ = z.shape
            parts.append(pd.DataFrame({
                "model": model.config.model, "action": action,
                "action_name": ACTION_NAMES[action], "sample_id": np.repeat(chosen, n_frames),
                "frame": np.tile(np.arange(n_frames), n), "z0": z[..., 0].ravel(),
                "z1": z[..., 1].ravel(),
            }))  # fmt: skip
    return (
        AE_LATENT2D.conform(pd.concat(parts, ignore_index=True)) if parts else AE_LATENT2D.empty()
    )
