"""Latent trajectories: a split of the aligned trajectories encoded by trained autoencoders.

The autoencoders map every frame of a ``(N, T, 75)`` trajectory tensor to a latent frame
(``(N, T, latent)``, DESIGN.md section 3); the 2-dimensional latent pictures of thesis
figures 4.6, A.2 and A.3 and the ProMPs of sections 4.4-4.5 work on these.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
import torch

from .actions import ACTION_NAMES
from .models import Autoencoder


def encode(model: Autoencoder, trajectories: np.ndarray) -> np.ndarray:
    """Latent trajectories ``(N, T, latent)`` float32 of ``(N, T, 75)`` trajectories.

    Deterministic: the VAEs average their posterior samples with the fixed default
    generator of :meth:`Autoencoder.encode`.
    """
    with torch.no_grad():
        return model.encode(torch.as_tensor(trajectories, dtype=torch.float32)).numpy()


def decode(model: Autoencoder, latent: np.ndarray) -> np.ndarray:
    """Joint-space trajectories ``(N, T, 75)`` float32 of latent trajectories ``(N, T, latent)``."""
    with torch.no_grad():
        return model.decode(torch.as_tensor(latent, dtype=torch.float32)).numpy()


def held_out_samples(split: pd.DataFrame, action: str, limit: int | None = None) -> list[str]:
    """The sorted test-split sample ids of ``action`` (the first ``limit`` of them)."""
    rows = split[(split["split"] == "test") & (split["action"] == action)]
    return sorted(rows["sample_id"])[:limit]


def latent2d_table(
    models: Sequence[Autoencoder],
    sample_ids: Sequence[str],
    trajectories: np.ndarray,
    split: pd.DataFrame,
    actions: Sequence[str],
    n_trajectories: int,
) -> pd.DataFrame:
    """2-dimensional latent trajectories of test samples (thesis figures 4.6, A.2, A.3).

    For every action of ``actions`` its first ``n_trajectories`` test samples (sorted by
    id) are encoded by every model of ``models`` (one latent-2 model per architecture;
    ``trajectories[i]`` belongs to ``sample_ids[i]``). Columns: ``model``, ``action``,
    ``action_name``, ``sample_id``, ``frame``, ``z0``, ``z1``.
    """
    names = [model.config.model for model in models]
    if len(set(names)) != len(names):
        raise ValueError(f"expected one latent-2 model per architecture, got {sorted(names)}")
    wrong = [m.config.model for m in models if m.config.latent != 2]
    if wrong:
        raise ValueError(f"expected latent-2 models, got other latent sizes for {wrong}")
    position = {sample_id: i for i, sample_id in enumerate(sample_ids)}
    parts = []
    for action in actions:
        chosen = held_out_samples(split, action, n_trajectories)
        if not chosen:
            continue
        batch = trajectories[[position[sample_id] for sample_id in chosen]]
        for model in models:
            z = encode(model, batch)
            n, n_frames, _ = z.shape
            parts.append(pd.DataFrame({
                "model": model.config.model, "action": action,
                "action_name": ACTION_NAMES[action], "sample_id": np.repeat(chosen, n_frames),
                "frame": np.tile(np.arange(n_frames), n), "z0": z[..., 0].ravel(),
                "z1": z[..., 1].ravel(),
            }))  # fmt: skip
    columns = ["model", "action", "action_name", "sample_id", "frame", "z0", "z1"]
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=columns)
